#pragma once
// Readers of space meshes (input of `tents pitch`) and space-time meshes (input of
// `tents certify`). Every reader throws tents::InputError (file, line, message) on bad
// input: truncated files, garbage numbers, NaN or infinite values, wrong element types,
// indices out of range, counts that do not match. They never crash or hang.

#include <istream>
#include <string>
#include <vector>

#include "tents/meshes/mesh_data.hpp"
#include "tents/number/rational.hpp"

namespace tents {

// Chooses the reader from the file extension: .msh (Gmsh 2.2 or 4.1, detected from
// $MeshFormat), .sm (native), .off/.obj (read exactly), .ply (OpenMesh); z must be 0.
SpaceMeshData read_space_mesh(const std::string& path);

// .msh (Gmsh 2.2 / 4.1: triangles for 1D x TIME, tetrahedra for 2D x TIME), .vtk (legacy
// ASCII unstructured grid), .vtu (VTK XML ASCII), .stm (native, any n).
SpaceTimeMeshData read_spacetime_mesh(const std::string& path);

struct SpaceTimeReadOptions {
  // The compact form of SpaceTimeMeshData (doubles with a side table of exact exceptions,
  // run-length line numbers, no tent ids): what the certifier needs, a fraction of the
  // memory. A .stm file is then read by the fast reader (read_spacetime_native_compact);
  // the other formats are read as without it (their Rationals are built while reading
  // anyway, and their line numbers need not increase). The certifier takes either form.
  bool compact = false;
};
SpaceTimeMeshData read_spacetime_mesh(const std::string& path, const SpaceTimeReadOptions& options);

// The compact form of `mesh`: the same exact numbers and lines, the tent ids dropped. Meant
// for meshes whose vertex and simplex lines increase (each run of them costs 16 bytes).
SpaceTimeMeshData make_compact(SpaceTimeMeshData mesh);

// Individual readers, on a stream; `name` is used in error messages.
SpaceMeshData read_space_gmsh(std::istream& in, const std::string& name);
SpaceMeshData read_space_native(std::istream& in, const std::string& name);
// Through OpenMesh (any format it reads; used for .ply). OpenMesh stores coordinates as
// floats on the way, so values like 0.1 do not come back exactly: prefer .off/.obj/.sm.
SpaceMeshData read_space_openmesh(const std::string& path);
// ASCII OFF and OBJ triangle meshes read directly, so that every number is exact.
SpaceMeshData read_space_off(std::istream& in, const std::string& name);
SpaceMeshData read_space_obj(std::istream& in, const std::string& name);
SpaceTimeMeshData read_spacetime_gmsh(std::istream& in, const std::string& name);
SpaceTimeMeshData read_spacetime_vtk_legacy(std::istream& in, const std::string& name);
SpaceTimeMeshData read_spacetime_vtu(std::istream& in, const std::string& name);
SpaceTimeMeshData read_spacetime_native(std::istream& in, const std::string& name);
// The same file read straight into the compact form: numbers that are exactly doubles
// (hex floats, short dyadic decimals) parsed to doubles without a Rational, the others read
// exactly into the side table; in parallel with oneTBB. Any input the fast path does not
// take (or rejects) is read again by read_spacetime_native, so that results and messages are
// that reader's, byte for byte.
SpaceTimeMeshData read_spacetime_native_compact(std::istream& in, const std::string& name);

// A slope file: one number (decimal or p/q) per line, blank lines and lines starting with
// '#' ignored; exactly `expected_count` values; each must be finite and > 0.
std::vector<Rational> read_slope_file(const std::string& path, std::size_t expected_count);
std::vector<Rational> read_slope_stream(std::istream& in, const std::string& name,
                                        std::size_t expected_count);

}  // namespace tents
