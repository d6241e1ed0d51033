# Machine-checked Coq proofs of the lemmas of Ungor & Sheffer (see README.md).
find_program(COQC coqc)
if(COQC)
  add_test(NAME proofs.coq COMMAND make -C ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(proofs.coq PROPERTIES LABELS proofs)
else()
  message(STATUS "coqc not found: the Coq proofs in proofs/ are not tested")
endif()
