#pragma once
// The header of a PLY file, read here before OpenMesh reads the file: OpenMesh believes the
// header's counts and reserves for them, so counts the file cannot hold (10^18 vertices in a
// few bytes) are refused first, with the header line that announces them.

#include <cstdint>
#include <string>
#include <vector>

namespace tents::detail {

struct PlyElement {
  std::string name;
  std::uintmax_t count = 0;
  long line = 0;                 // the `element NAME COUNT` line
  std::size_t properties = 0;    // scalar and list properties
  std::uintmax_t min_bytes = 0;  // the least one instance takes in the file's encoding
};

struct PlyHeader {
  bool ascii = true;
  std::vector<PlyElement> elements;
  long end_line = 0;  // the `end_header` line
  const PlyElement* find(const std::string& name) const;
};

// Reads and checks the header of the PLY file `path`: the `ply` magic, a known format, known
// property types, and element counts whose instances fit in the bytes after the header.
// Throws InputError(path, line, ...).
PlyHeader read_ply_header(const std::string& path);

}  // namespace tents::detail
