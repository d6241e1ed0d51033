# Property-based verification of the paper's lemmas on the kernel's output (issue 4). One
# source per lemma; RapidCheck is linked here only (its static library is not PIC).
add_executable(property_tests
  property_support.cpp
  definition5_apex.cpp
  lemma1_validity.cpp
  lemma2_cone_satisfaction.cpp
  lemma3_k_bound.cpp
  lemma4_degree.cpp
  theorem1_termination.cpp
  exactness.cpp
  certifier_order.cpp
  apex_maximality.cpp
  box_progress.cpp
)
# tents_support_non_acute: the non-acute mesh families of box_progress.cpp (issue 11), with
# CGAL's Delaunay meshes when CGAL was found (verify/support/CMakeLists.txt).
target_link_libraries(property_tests PRIVATE
  tents_support_non_acute tents_support tents_support_a15 tents_certify tents_kernel rapidcheck
  rapidcheck_gtest GTest::gtest_main)

# 200 cases per property in ctest (RapidCheck's default is 100); a long campaign overrides
# RC_PARAMS on the command line (README.md). Counterexamples go to the build tree.
set(TENTS_PROPERTY_CASES 200 CACHE STRING "RapidCheck cases per property under ctest")
gtest_discover_tests(property_tests
  TEST_PREFIX "properties."
  DISCOVERY_TIMEOUT 60
  PROPERTIES
    LABELS properties
    TIMEOUT 600
    ENVIRONMENT "RC_PARAMS=max_success=${TENTS_PROPERTY_CASES};TENTS_COUNTEREXAMPLES=${CMAKE_CURRENT_BINARY_DIR}/counterexamples")

# One number, one cone (issue 17): a property over the `tents` program itself (pitch, then
# three certificates), so it needs the CLI built; fewer cases, each runs four processes.
add_executable(cli_property_tests one_cone_three_ways.cpp)
target_link_libraries(cli_property_tests PRIVATE
  tents_support tents_support_a15 tents_number rapidcheck rapidcheck_gtest GTest::gtest_main)
add_dependencies(cli_property_tests tents)
target_compile_definitions(cli_property_tests PRIVATE TENTS_BIN_PATH="$<TARGET_FILE:tents>")
set(TENTS_CLI_PROPERTY_CASES 100 CACHE STRING "RapidCheck cases per CLI property under ctest")
gtest_discover_tests(cli_property_tests
  TEST_PREFIX "properties."
  DISCOVERY_TIMEOUT 60
  PROPERTIES
    LABELS "properties;cli"
    TIMEOUT 900
    ENVIRONMENT "RC_PARAMS=max_success=${TENTS_CLI_PROPERTY_CASES}")
