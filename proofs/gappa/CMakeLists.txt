# The floating-point filter's proofs (see README.md). The constants check is plain text and
# always runs; the Coq proofs need coqc, gappa and the Coq libraries Gappa and Flocq (Debian:
# coq gappa libcoq-gappa libcoq-flocq, which scripts/setup.sh installs).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  # Each C++ filter constant equals the value its proof uses, and none lacks a proof.
  add_test(NAME proofs.gappa.constants
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_constants.py
                   --root ${PROJECT_SOURCE_DIR})
  # The check itself: it must reject a constant changed on one side only, or unproved.
  add_test(NAME proofs.gappa.check_rejects
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_rejects.sh)
  set_tests_properties(proofs.gappa.constants proofs.gappa.check_rejects PROPERTIES LABELS proofs)
endif()

find_program(COQC coqc)
find_program(TENTS_GAPPA gappa)
set(tents_gappa_missing "")
if(NOT COQC)
  set(tents_gappa_missing "coqc")
elseif(NOT TENTS_GAPPA)
  set(tents_gappa_missing "gappa")
else()
  execute_process(COMMAND ${COQC} -where OUTPUT_VARIABLE tents_coqlib
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE tents_coq_where)
  if(NOT tents_coq_where EQUAL 0
     OR NOT EXISTS ${tents_coqlib}/user-contrib/Gappa/Gappa_tactic.vo)
    set(tents_gappa_missing "the Coq library Gappa (libcoq-gappa)")
  elseif(NOT EXISTS ${tents_coqlib}/user-contrib/Flocq/Core/Core.vo)
    set(tents_gappa_missing "the Coq library Flocq (libcoq-flocq)")
  endif()
endif()
if(tents_gappa_missing STREQUAL "")
  # The gappa tactic runs the gappa program found on PATH.
  get_filename_component(tents_gappa_dir ${TENTS_GAPPA} DIRECTORY)
  add_test(NAME proofs.gappa.coq COMMAND make -C ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME proofs.gappa.assumptions
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_assumptions.sh)
  add_test(NAME proofs.gappa.scripts COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/run_scripts.sh)
  # The assumptions check itself: it must reject an Admitted proof and an Axiom.
  add_test(NAME proofs.gappa.assumptions_reject
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/assumptions_reject.sh)
  set_tests_properties(proofs.gappa.coq proofs.gappa.assumptions proofs.gappa.scripts
                       proofs.gappa.assumptions_reject PROPERTIES
                       LABELS proofs RESOURCE_LOCK coq_build TIMEOUT 1800
                       ENVIRONMENT "PATH=${tents_gappa_dir}:$ENV{PATH}")
  set_tests_properties(proofs.gappa.assumptions PROPERTIES DEPENDS proofs.gappa.coq)
else()
  message(STATUS "${tents_gappa_missing} not found: the filter proofs in proofs/gappa are not "
                 "checked (scripts/setup.sh installs coq gappa libcoq-gappa libcoq-flocq)")
endif()
