add_library(tents_kernel STATIC
  src/number/rational.cpp
  src/number/parse.cpp
  src/number/format.cpp
  src/number/dyadic.cpp
  src/mesh/space_mesh.cpp
  src/field/cone_field.cpp
  src/pitch/pitcher.cpp
  src/pitch/pitch_slab.cpp
)
target_include_directories(tents_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(tents_kernel SYSTEM PUBLIC ${Boost_INCLUDE_DIRS} ${GMP_INCLUDE_DIR})
target_link_libraries(tents_kernel PUBLIC ${GMP_LIBRARY})

if(TENTS_BUILD_TESTS)
  add_subdirectory(tests)
endif()
