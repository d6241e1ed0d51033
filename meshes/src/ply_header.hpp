#pragma once
// The header of a PLY file, read here before OpenMesh reads the file: OpenMesh believes the
// header's counts and reserves for them, so counts the file cannot hold (10^18 vertices in a
// few bytes) are refused first, with the header line that announces them.

#include <cstdint>
#include <string>
#include <vector>

namespace tents::detail {

struct PlyProperty {
  bool list = false;
  std::uintmax_t size = 0;       // a scalar's bytes, or a list's count's bytes
  bool count_signed = false;     // a list's count type is signed
  std::uintmax_t item_size = 0;  // a list item's bytes
};

struct PlyElement {
  std::string name;
  std::uintmax_t count = 0;
  long line = 0;                 // the `element NAME COUNT` line
  std::size_t properties = 0;    // scalar and list properties
  std::uintmax_t min_bytes = 0;  // the least one instance takes in the file's encoding
  std::vector<PlyProperty> property_types;
  bool has_list() const;
};

struct PlyHeader {
  bool ascii = true;
  bool big_endian = false;
  std::vector<PlyElement> elements;
  long end_line = 0;  // the `end_header` line
  const PlyElement* find(const std::string& name) const;
};

// Reads and checks the header of the PLY file `path`: the `ply` magic, a known format, known
// property types, and element counts whose instances fit in the bytes after the header.
// When an element has list properties, the data is scanned too: every list's count must fit
// in the bytes that follow it (OpenMesh reserves for a list's count before reading it).
// Throws InputError(path, line, ...).
PlyHeader read_ply_header(const std::string& path);

}  // namespace tents::detail
