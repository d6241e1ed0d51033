# Machine-checked Coq proofs of the lemmas of Ungor & Sheffer (see README.md).
find_program(COQC coqc)
if(COQC)
  add_test(NAME proofs.coq COMMAND make -C ${CMAKE_CURRENT_SOURCE_DIR})
  # Every name of every file: no axiom beyond the standard reals, no Admitted.
  add_test(NAME proofs.assumptions COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_assumptions.sh)
  # The check itself: it must reject an Admitted proof and an Axiom.
  add_test(NAME proofs.check_rejects COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/tests/check_rejects.sh)
  set_tests_properties(proofs.coq proofs.assumptions proofs.check_rejects PROPERTIES LABELS proofs)
  set_tests_properties(proofs.assumptions PROPERTIES DEPENDS proofs.coq TIMEOUT 900)
  set_tests_properties(proofs.coq proofs.assumptions PROPERTIES RESOURCE_LOCK coq_build)
else()
  message(STATUS "coqc not found: the Coq proofs in proofs/ are not tested")
endif()
# The extracted reference certifier and its differential tests (refcert/README.md).
add_subdirectory(refcert)
# The floating-point filter's proofs (Flocq, Gappa) and the check of its constants.
add_subdirectory(gappa)
