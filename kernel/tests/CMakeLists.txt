add_executable(kernel_tests
  number_test.cpp
  filtered_bounds_test.cpp
  double_word_test.cpp
  apex_margin_filter_test.cpp
  apex_face_test.cpp
  predicates_test.cpp
  space_mesh_test.cpp
  space_mesh_embedding_test.cpp
  space_mesh_measure_test.cpp
  pitcher_test.cpp
  largest_true_double_test.cpp
  distinct_cones_test.cpp
  exact_cone_test.cpp
  own_cone_apex_test.cpp
  scale_invariance_test.cpp
  progress_rules_test.cpp
  ngstents_rules_test.cpp
  double_reference_pitcher_test.cpp
  pitcher_speed_test.cpp
  parallel_pitch_test.cpp
)
# The pitch layer's internal headers (the apex search, the distinct cones of a face) are
# tested on their own.
target_include_directories(kernel_tests PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src/pitch
                                                ${PROJECT_SOURCE_DIR}/kernel/src/mesh)
target_link_libraries(kernel_tests PRIVATE tents_kernel tents_support GTest::gtest_main)

# ParseDouble.IndependentOfTheLocale needs a locale whose decimal point is a comma; most
# machines install none, so de_DE.UTF-8 is compiled into the build tree (no root needed) and
# found through LOCPATH. Without localedef or its sources the test is skipped.
set(kernel_test_environment "")
find_program(TENTS_LOCALEDEF localedef)
if(TENTS_LOCALEDEF AND EXISTS /usr/share/i18n/locales/de_DE)
  set(locale_dir ${CMAKE_CURRENT_BINARY_DIR}/locales)
  add_custom_command(
    OUTPUT ${locale_dir}/de_DE.stamp
    COMMAND ${CMAKE_COMMAND} -E make_directory ${locale_dir}
    # localedef exits 1 on mere warnings; the test skips if the locale did not come out.
    COMMAND sh -c "'${TENTS_LOCALEDEF}' -i de_DE -f UTF-8 '${locale_dir}/de_DE.UTF-8' || true"
    COMMAND ${CMAKE_COMMAND} -E touch ${locale_dir}/de_DE.stamp
    COMMENT "Compiling the de_DE.UTF-8 locale for the kernel's locale test"
    VERBATIM)
  add_custom_target(kernel_test_locale DEPENDS ${locale_dir}/de_DE.stamp)
  add_dependencies(kernel_tests kernel_test_locale)
  set(kernel_test_environment ENVIRONMENT LOCPATH=${locale_dir})
endif()
gtest_discover_tests(kernel_tests TEST_PREFIX "kernel." PROPERTIES LABELS kernel
                     ${kernel_test_environment})

# Watchdog tests (extreme scales and starts): each must end quickly, so they run on their own
# with a timeout instead of hanging a CI run.
add_executable(kernel_watchdog_tests extreme_scale_watchdog_test.cpp)
target_link_libraries(kernel_watchdog_tests PRIVATE tents_kernel tents_support GTest::gtest_main)
gtest_discover_tests(kernel_watchdog_tests TEST_PREFIX "kernel.watchdog." PROPERTIES LABELS kernel
                     TIMEOUT 60)

# ngstents' rules on the bundled meshes (meshes/data): they need the readers, which a
# kernel-only build leaves out.
if(NOT TENTS_KERNEL_ONLY)
  add_executable(kernel_ngstents_mesh_tests ngstents_bundled_meshes_test.cpp)
  target_compile_definitions(kernel_ngstents_mesh_tests PRIVATE
    TENTS_MESHES_DATA_DIR="${PROJECT_SOURCE_DIR}/meshes/data")
  target_link_libraries(kernel_ngstents_mesh_tests PRIVATE tents_meshes tents_kernel tents_support
                        GTest::gtest_main)
  gtest_discover_tests(kernel_ngstents_mesh_tests TEST_PREFIX "kernel." PROPERTIES LABELS kernel)
endif()
