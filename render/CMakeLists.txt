# Pictures of space-time and space meshes (tents render, docs/render.md): an SVG writer
# with no dependency beyond the standard library, and the scenes it draws, whose facts come
# from the certifier and the exact predicates.
add_library(tents_render STATIC
  src/svg.cpp
  src/colours.cpp
  src/frame.cpp
  src/slab_picture.cpp
  src/space_picture.cpp
  src/scene.cpp
)
target_include_directories(tents_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tents_render PUBLIC tents_certify tents_number tents_predicates tents_mesh_data)
