# Issue 16: the paper cases (docs/paper-cases.md), each built, pitched and certified by
# scripts/paper_case.sh, one test per case (label cases); the *-gmsh ones need gmsh.
if(TENTS_BUILD_TESTS)
  find_program(GMSH gmsh)
  file(GLOB PAPER_CASES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.case)
  foreach(case_file ${PAPER_CASES})
    get_filename_component(case ${case_file} NAME_WE)
    if(case MATCHES "-gmsh$" AND NOT GMSH)
      continue()
    endif()
    add_test(NAME cases.${case}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/paper_cases_test.sh
                     $<TARGET_FILE:tents> "${GMSH}" ${case})
    set_tests_properties(cases.${case} PROPERTIES LABELS cases TIMEOUT 300)
  endforeach()
  if(NOT GMSH)
    message(STATUS "gmsh not found: the cases.*-gmsh tests are skipped")
  endif()
endif()
if(TENTS_BUILD_TESTS)
  # The default heuristic per dimension, Section 5's 1D count, the split's k from a zigzag
  # start.
  add_test(NAME cases.section5_1d
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/section5_1d_test.sh $<TARGET_FILE:tents>)
  set_tests_properties(cases.section5_1d PROPERTIES LABELS cases TIMEOUT 300)
endif()
