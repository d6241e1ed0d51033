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
