# Test support: deterministic meshes, fields and scenarios, the in-memory collecting sink and
# the counterexample writer. It must not link RapidCheck (its static library is not PIC and
# this library is linked into benchmarks and tools); the RapidCheck generators are a
# header (tents/support/generators.hpp) that only the property tests include.
add_library(tents_support STATIC
  src/acute_meshes.cpp
  src/collecting_sink.cpp
  src/scenario.cpp
  src/counterexample.cpp
)
target_include_directories(tents_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tents_support PUBLIC tents_kernel)

# A15 blocks for the property tests: they come from the meshes layer, which the kernel-only
# build does not have, so they are a library of their own.
if(NOT TENTS_KERNEL_ONLY)
  add_library(tents_support_a15 STATIC src/a15_blocks.cpp)
  target_link_libraries(tents_support_a15 PUBLIC tents_support tents_meshes)
endif()

# Non-acute meshes for the progress-rule properties (issue 11), a library of its own so that
# CGAL, a test-only dependency (its Delaunay families), reaches the test executables that
# link this and nothing else: never the kernel, the `tents` program or the benchmarks.
if(TENTS_BUILD_TESTS AND TENTS_BUILD_PROPERTIES)
  add_library(tents_support_non_acute STATIC src/non_acute_meshes.cpp)
  target_link_libraries(tents_support_non_acute PUBLIC tents_support)
  find_package(CGAL CONFIG QUIET)
  if(CGAL_FOUND)
    message(STATUS "CGAL ${CGAL_VERSION}: the Delaunay mesh families of the property tests are built")
    target_link_libraries(tents_support_non_acute PRIVATE CGAL::CGAL)
    target_compile_definitions(tents_support_non_acute PRIVATE TENTS_HAVE_CGAL=1)
  else()
    message(STATUS "CGAL not found (Debian: libcgal-dev): the Delaunay mesh families of the "
                   "property tests are left out; the other non-acute families still run")
  endif()
endif()
