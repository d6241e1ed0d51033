# Builds the Coq proofs: `make -C proofs`.
# CoqMakefile is generated from _CoqProject by coq_makefile.
COQ_MAKEFILE ?= coq_makefile

.PHONY: all clean assumptions

all: CoqMakefile
	$(MAKE) -f CoqMakefile

CoqMakefile: _CoqProject
	$(COQ_MAKEFILE) -f _CoqProject -o CoqMakefile

assumptions: all
	./print_assumptions.sh

clean:
	if [ -f CoqMakefile ]; then $(MAKE) -f CoqMakefile clean; fi
	rm -f CoqMakefile CoqMakefile.conf .CoqMakefile.d
