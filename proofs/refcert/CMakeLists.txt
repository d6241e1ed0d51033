# tents-refcert: the Coq reference certifier (RefCert.v), extracted to OCaml with Zarith
# (Extract.v) behind an .stm reader (ocaml/main.ml). Built when coqc, ocamlfind and zarith
# are present; its CTest tests (label refcert) hold it against `tents certify`.
find_program(REFCERT_COQC coqc)
find_program(REFCERT_OCAMLFIND ocamlfind)
find_program(REFCERT_PYTHON python3)
set(REFCERT_ZARITH FALSE)
if(REFCERT_OCAMLFIND)
  execute_process(COMMAND ${REFCERT_OCAMLFIND} query zarith RESULT_VARIABLE zarith_missing
                  OUTPUT_QUIET ERROR_QUIET)
  if(zarith_missing EQUAL 0)
    set(REFCERT_ZARITH TRUE)
  endif()
endif()
if(NOT (REFCERT_COQC AND REFCERT_ZARITH))
  message(STATUS "tents-refcert not built: needs coqc, ocamlfind and zarith "
                 "(ocaml ocaml-findlib libzarith-ocaml-dev coq)")
  return()
endif()

set(work ${CMAKE_CURRENT_BINARY_DIR}/extraction)
set(here ${CMAKE_CURRENT_SOURCE_DIR})
set(refcert ${CMAKE_BINARY_DIR}/bin/tents-refcert)
file(MAKE_DIRECTORY ${work}/refcert)
# The .v files are compiled in the build directory, so that the extraction writes its .ml
# there and not into the source tree.
add_custom_command(
  OUTPUT ${refcert}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/bin
  COMMAND ${CMAKE_COMMAND} -E copy ${here}/RefCert.v ${here}/Extract.v ${work}/refcert/
  COMMAND ${CMAKE_COMMAND} -E copy ${here}/ocaml/zz.ml ${here}/ocaml/main.ml ${work}/
  COMMAND ${REFCERT_COQC} -q -R . Tents refcert/RefCert.v
  COMMAND ${REFCERT_COQC} -q -R . Tents refcert/Extract.v
  COMMAND ${REFCERT_OCAMLFIND} ocamlopt -package zarith -linkpkg -w -a zz.ml
          refcert_extracted.mli refcert_extracted.ml main.ml -o ${refcert}
  WORKING_DIRECTORY ${work}
  DEPENDS ${here}/RefCert.v ${here}/Extract.v ${here}/ocaml/zz.ml ${here}/ocaml/main.ml
  COMMENT "tents-refcert: Coq extraction and ocamlopt"
  VERBATIM)
add_custom_target(tents-refcert ALL DEPENDS ${refcert})

if(NOT TARGET tents OR NOT REFCERT_PYTHON)
  return()
endif()
set(cases ${CMAKE_CURRENT_BINARY_DIR}/cases)
set(compare ${REFCERT_PYTHON} ${here}/compare.py $<TARGET_FILE:tents> ${refcert} --quiet)
# The certifier's hostile cases (attacks_test.cpp and friends) written as .stm files.
add_test(NAME refcert.hostile
         COMMAND sh -c "mkdir -p '${cases}/hostile' && '${REFCERT_PYTHON}' '${here}/hostile.py' '${cases}/hostile' > '${cases}/hostile.list' && exec \"$@\" '@${cases}/hostile.list'"
                 sh ${compare})
# Every bundled and test .stm of the repository.
add_test(NAME refcert.repository_meshes
         COMMAND ${compare} ${PROJECT_SOURCE_DIR}/verify/certify/data
                 ${PROJECT_SOURCE_DIR}/fuzz/corpus/native_spacetime)
# Slabs tents pitches now (1D, 2D, 3D; uniform, per-vertex, anisotropic cones; the split).
add_test(NAME refcert.pitched_meshes
         COMMAND sh -c "sh '${here}/pitch_cases.sh' '$<TARGET_FILE:tents>' '${PROJECT_SOURCE_DIR}' '${cases}/pitched' > '${cases}/pitched.list' && exec \"$@\" '@${cases}/pitched.list'"
                 sh ${compare})
# The certifier's fuzz corpus, decoded to .stm (fuzz/refcert_campaign.sh, no mutations).
add_test(NAME refcert.fuzz_corpus
         COMMAND sh ${PROJECT_SOURCE_DIR}/fuzz/refcert_campaign.sh $<TARGET_FILE:tents> ${refcert}
                 0 ${cases}/corpus)
set_tests_properties(refcert.hostile refcert.repository_meshes refcert.pitched_meshes
                     refcert.fuzz_corpus PROPERTIES LABELS refcert TIMEOUT 900)
