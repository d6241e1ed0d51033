#pragma once
// Streaming writers of space-time meshes. Vertices and simplices are handed over as the
// pitcher makes them; memory stays bounded (they go to temporary files beside the output),
// and `finish()` assembles the final file and renames it into place atomically, so a run
// that fails or is interrupted never leaves a file that looks complete. Every number is
// written as exactly the double it is (tents/number/format.hpp).

#include <memory>
#include <optional>
#include <span>
#include <string>

namespace tents {

// How the text formats spell a double; every style is exact (the text denotes the double
// itself). decimal: the shortest decimal when it IS the double (0.5, 3), else the exact
// decimal expansion (up to 767 significant digits). hex: the shortest decimal when it IS
// the double, else the shortest C99 hexadecimal float ("0x1.5555555555555p-2", at most 24
// characters), which strtod, std::from_chars (hex) and Python's float.fromhex read exactly.
enum class NumberStyle { decimal, hex };

// How a .vtu holds its arrays: ascii (numbers as text in the number style) or base64 (VTK's
// inline format="binary": raw little-endian Float64 / Int64 bytes after a UInt64 byte
// count, base64-encoded; exact, and what ParaView writes itself).
enum class VtuEncoding { ascii, base64 };

struct WriterOptions {
  // Unset: the format's default, hex for .stm (tents reads it back; fastest) and decimal
  // for .msh and an ascii .vtu (other tools' readers, some of which take no hex floats).
  std::optional<NumberStyle> numbers;
  VtuEncoding vtu_encoding = VtuEncoding::base64;
};

class SpaceTimeWriter {
 public:
  virtual ~SpaceTimeWriter() = default;
  // Coordinates: n space coordinates then the time. Returns the vertex id (0-based, in order).
  // The vertex's isotropic cone is |g| <= slope / speed (tents/predicates/cone.hpp): a slope
  // cone has speed 1, a wave-speed cone slope 1. Every format stores the cone exactly: the
  // native format writes slope / speed (p/q when it is not a double); Gmsh and VTU, whose
  // readers expect floats, write slope / speed when it is a double and otherwise the slope
  // with a per-vertex "speed". `metric`: empty for an isotropic cone, else the n(n+1)/2
  // packed entries of M in the anisotropic cone g^T M g <= (slope / speed)^2, stored by
  // every format (a "metric" section or per-vertex data).
  virtual long add_vertex(std::span<const double> space_and_time, double slope, double speed = 1.0,
                          std::span<const double> metric = {}) = 0;
  // n + 2 vertex ids, positively oriented; the tent it belongs to and that tent's level.
  // Its coupled group is the tent (a tent is one group unless it is split).
  virtual void add_simplex(std::span<const long> vertex_ids, long tent, long level) = 0;
  // The same with the simplex's coupled group (the simplices joined across non-causal
  // faces; the pitcher numbers them in the order it makes them). Only .vtu stores groups;
  // the other formats drop them.
  virtual void add_simplex(std::span<const long> vertex_ids, long tent, long level, long group) = 0;
  // Writes the final file. Before finish() the output path is untouched.
  virtual void finish() = 0;
  // Removes temporary files; the output path is left untouched. Called by the destructor if
  // finish() was never called.
  virtual void abort() = 0;
};

// The file that writing `path` replaces: `path` itself, or, when `path` is a symbolic link,
// the file its chain of links ends at (which need not exist yet; relative links resolve
// from the link's directory). Output files are renamed into place from a temporary file
// beside this target, so that a link stays a link and the file it names gets the content.
// Throws tents::InputError for a chain of more than 40 links (a loop).
std::string output_target(const std::string& path);

// Chooses the format from the extension of `path`: .msh (Gmsh 4.1 ASCII, n <= 2), .vtu
// (VTK XML with tent id, level, group and slope ratio as cell data, n <= 2; formats.md),
// .stm (native, any n).
// Throws tents::InputError for an unknown extension or a dimension the format cannot hold.
std::unique_ptr<SpaceTimeWriter> make_spacetime_writer(const std::string& path, int space_dimension,
                                                       const WriterOptions& options = {});

}  // namespace tents
