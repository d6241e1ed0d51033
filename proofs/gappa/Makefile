# Builds the Coq proofs of the floating-point filter: `make -C proofs/gappa`.
# The gappa tactic runs the gappa program: it must be on PATH (Debian: gappa, libcoq-gappa,
# libcoq-flocq). CoqMakefile is generated from _CoqProject by coq_makefile.
COQ_MAKEFILE ?= coq_makefile

.PHONY: all clean

all: CoqMakefile
	$(MAKE) -f CoqMakefile

CoqMakefile: _CoqProject
	$(COQ_MAKEFILE) -f _CoqProject -o CoqMakefile

clean:
	if [ -f CoqMakefile ]; then $(MAKE) -f CoqMakefile clean; fi
	rm -f CoqMakefile CoqMakefile.conf .CoqMakefile.d
