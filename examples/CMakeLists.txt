# The C++ API example (docs/api.md), built in the tree against the same targets the
# installed package exports (tents::kernel, tents::certify), and the test that builds it
# again as an outside project against a fresh install.
add_executable(api_example consumer/solver.cpp)
target_link_libraries(api_example PRIVATE tents::kernel tents::certify)

if(TENTS_BUILD_TESTS)
  add_test(NAME example.api COMMAND api_example)
  set_tests_properties(example.api PROPERTIES LABELS "package" PASS_REGULAR_EXPRESSION
                                              "CERTIFIED: k = ")
  # The sanitizer build's libraries need its runtime flags, which the package does not carry
  # (nor should it): the install test is for the plain builds.
  if(NOT TENTS_SANITIZE)
    add_test(NAME package.consumer
             COMMAND ${CMAKE_COMMAND} -DTENTS_BUILD_DIR=${PROJECT_BINARY_DIR}
                     -DTENTS_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                     -DTENTS_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package-test
                     -DTENTS_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                     -DTENTS_GENERATOR=${CMAKE_GENERATOR}
                     "-DTENTS_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                     "-DTENTS_PYTHON=$<$<TARGET_EXISTS:_tents>:${Python_EXECUTABLE}>"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/package_test.cmake)
    # cmake --install needs everything the install rules name to be built.
    set_tests_properties(package.consumer PROPERTIES LABELS "package" TIMEOUT 900
                                                     DEPENDS example.api)
  endif()
endif()
