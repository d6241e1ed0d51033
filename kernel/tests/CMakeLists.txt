add_executable(kernel_tests
  number_test.cpp
  predicates_test.cpp
  space_mesh_test.cpp
  pitcher_test.cpp
)
target_link_libraries(kernel_tests PRIVATE tents_kernel tents_support GTest::gtest_main)
gtest_discover_tests(kernel_tests TEST_PREFIX "kernel." PROPERTIES LABELS kernel)
