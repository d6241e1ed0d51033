# The certifier: the trusted base. It uses the kernel's number layer and exact predicates
# only (never kernel/pitch, never the space mesh), so that it judges the pitcher's output
# independently of the code that built it.
add_library(tents_certify STATIC
  src/prepare.cpp
  src/fixed_point.cpp
  src/weld.cpp
  src/volumes.cpp
  src/face_table.cpp
  src/coverage.cpp
  src/causality.cpp
  src/cone_test.cpp
  src/groups.cpp
  src/order.cpp
  src/report.cpp
  src/certify.cpp
)
target_include_directories(tents_certify PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(tents_certify PUBLIC tents_number tents_predicates tents_mesh_data)
set_target_properties(tents_certify PROPERTIES EXPORT_NAME certify)
add_library(tents::certify ALIAS tents_certify)
install(TARGETS tents_certify EXPORT tentsTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT devel)
# oneTBB (Debian libtbb-dev) spreads the per-face and per-vertex decisions over the cores;
# without it the same loops run serially, with the same verdict and report.
find_package(TBB CONFIG QUIET)
if(TBB_FOUND)
  target_link_libraries(tents_certify PRIVATE TBB::tbb)
  target_compile_definitions(tents_certify PRIVATE TENTS_CERTIFY_TBB)
  message(STATUS "certify: parallel with oneTBB ${TBB_VERSION}")
else()
  message(STATUS "certify: oneTBB not found, serial")
endif()

if(TENTS_BUILD_TESTS)
  add_executable(certify_tests
    tests/tent_mesh_test.cpp
    tests/coverage_test.cpp
    tests/mutation_test.cpp
    tests/rational_test.cpp
    tests/dimensions_test.cpp
    tests/report_test.cpp
    tests/gmsh_box_test.cpp
    tests/attacks_test.cpp
    tests/cones_test.cpp
    tests/causality_formulation_test.cpp
    tests/scale_test.cpp
    tests/volumes_test.cpp
    tests/fast_paths_test.cpp
    tests/compact_input_test.cpp
    # certify --field is evaluated in the CLI; its tests are with the cones'.
    ${PROJECT_SOURCE_DIR}/cli/field_options.cpp
  )
  target_include_directories(certify_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/src
                                                   ${PROJECT_SOURCE_DIR}/cli)
  target_compile_definitions(certify_tests PRIVATE
    TENTS_CERTIFY_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_link_libraries(certify_tests PRIVATE tents_certify tents_meshes CLI11::CLI11
                                            GTest::gtest_main)
  if(TBB_FOUND)  # scale_test runs on one and on two threads
    target_link_libraries(certify_tests PRIVATE TBB::tbb)
    target_compile_definitions(certify_tests PRIVATE TENTS_CERTIFY_TBB)
  endif()
  gtest_discover_tests(certify_tests TEST_PREFIX "certify." PROPERTIES LABELS certify)
endif()
