find_package(nlohmann_json 3 REQUIRED)
add_executable(tents
  main.cpp
  run_guarded.cpp
  field_options.cpp
  pitch_command.cpp
  certify_command.cpp
  generate_command.cpp
  bench_command.cpp
  render_command.cpp
)
target_compile_definitions(tents PRIVATE TENTS_VERSION="${PROJECT_VERSION}")
target_link_libraries(tents PRIVATE tents_kernel tents_meshes tents_certify tents_render CLI11::CLI11
                                    nlohmann_json::nlohmann_json)
set_target_properties(tents PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS tents EXPORT tentsTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT runtime)

if(TENTS_BUILD_TESTS)
  add_test(NAME cli.errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_errors_test.sh $<TARGET_FILE:tents>)
  set_tests_properties(cli.errors PROPERTIES LABELS cli)
endif()
if(TENTS_BUILD_TESTS)
  add_test(NAME cli.pitch_certifies COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_pitch_certify_test.sh
                                            $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/data)
  set_tests_properties(cli.pitch_certifies PROPERTIES LABELS cli)
  # Issue 17: one number, one cone (certify with the field, the stored cones, pitch --certify).
  add_test(NAME cli.one_cone COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_one_cone_test.sh
                                     $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/data)
  set_tests_properties(cli.one_cone PROPERTIES LABELS cli)
  add_test(NAME cli.cleanup COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_cleanup_test.sh
                                    $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/generate_lattice.py)
  set_tests_properties(cli.cleanup PROPERTIES LABELS cli)
  # Issue 11: the progress modes (auto, box, hybrid, erickson; stalls).
  add_test(NAME cli.modes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_modes_test.sh
                                  $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/data)
  set_tests_properties(cli.modes PROPERTIES LABELS cli)
  # Issue 14: tents bench pitch / bench certify (JSON keys, tents > 0, exit 2 on bad input).
  add_test(NAME cli.bench COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_bench_test.sh
                                  $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/data)
  set_tests_properties(cli.bench PROPERTIES LABELS cli)
  # Issue 16: tents render (SVG checked with check_svg.py; PNG through rsvg-convert).
  add_test(NAME cli.render COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_render_test.sh
                                   $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/data)
  set_tests_properties(cli.render PROPERTIES LABELS cli)
  # Issue 14: pitch --threads 2 gives the serial run's tents (canonical form), certified.
  add_test(NAME cli.parallel_pitch COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_parallel_pitch_test.sh
                                           $<TARGET_FILE:tents> ${PROJECT_SOURCE_DIR}/meshes/data
                                           ${PROJECT_SOURCE_DIR}/meshes/generate_lattice.py)
  set_tests_properties(cli.parallel_pitch PROPERTIES LABELS cli)
  # Issue 11: meshes Gmsh makes at test time from meshes/geo/*.geo (Debian package gmsh).
  find_program(GMSH gmsh)
  if(GMSH)
    add_test(NAME cli.gmsh_meshes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_gmsh_meshes_test.sh
                                          $<TARGET_FILE:tents> ${GMSH} ${PROJECT_SOURCE_DIR}/meshes/geo)
    set_tests_properties(cli.gmsh_meshes PROPERTIES LABELS "cli;gmsh")
  else()
    message(STATUS "gmsh not found: cli.gmsh_meshes skipped (scripts/setup.sh installs it)")
  endif()
endif()
if(TENTS_BUILD_TESTS)
  # The failures that no input provokes on purpose (out of memory, a bug) are shown here.
  add_executable(cli_tests tests/run_guarded_test.cpp run_guarded.cpp)
  target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(cli_tests PRIVATE tents_kernel GTest::gtest_main)
  gtest_discover_tests(cli_tests TEST_PREFIX "cli." PROPERTIES LABELS cli)
endif()
if(TENTS_BUILD_TESTS)
  # Issue 11: an acute A15 block of at least 10^4 vertices pitched in the paper's mode and
  # certified (about 20 s in release, mostly the certificate); a 3 x 3 x 3 block under the
  # sanitizers.
  if(TENTS_SANITIZE)
    set(TENTS_A15_CLI_ARGS 3,3,3 0.25 0)
  else()
    set(TENTS_A15_CLI_ARGS 11,11,11 0.25 10000)
  endif()
  add_test(NAME cli.a15_paper_mode COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cli_a15_test.sh
                                           $<TARGET_FILE:tents> ${TENTS_A15_CLI_ARGS})
  set_tests_properties(cli.a15_paper_mode PROPERTIES LABELS cli)
endif()
