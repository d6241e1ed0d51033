add_library(tents_support STATIC src/acute_meshes.cpp)
target_include_directories(tents_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tents_support PUBLIC tents_kernel)
