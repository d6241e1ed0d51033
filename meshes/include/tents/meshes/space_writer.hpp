#pragma once
// Writing space meshes (the input of `tents pitch`), e.g. generated ones: the native `.sm`
// (any dimension, with the optional times and slopes sections) or Gmsh 4.1 ASCII `.msh`
// (lines, triangles or tetrahedra). The file is written beside its target under a temporary
// name and renamed into place once complete (spacetime_writer.hpp's output_target).

#include <string>

#include "tents/meshes/mesh_data.hpp"

namespace tents {

// Chooses the format from the extension of `path`. Every number is written exactly: a
// coordinate that is a double as its exact decimal; in `.sm` any other rational as p/q.
// Throws tents::InputError for an unknown extension, for a `.msh` that would need a number
// that is not a double or a times or slopes section, and when the file cannot be written.
void write_space_mesh(const SpaceMeshData& mesh, const std::string& path);

}  // namespace tents
