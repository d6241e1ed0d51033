// Legacy VTK ASCII unstructured grids as space-time meshes: triangles (cell type 5) with
// (x, t, 0) for 1D x TIME, tetrahedra (cell type 10) with (x, y, t) for 2D x TIME, as
// written by ngstents' DrawPitchedTentsVTK. Both CELLS layouts are read: the classic one
// (`n i j k` per cell) and the VTK 5.x one (OFFSETS and CONNECTIVITY arrays). Numbers may
// wrap lines anywhere, so the file is read token by token.

#include <algorithm>
#include <array>
#include <cctype>
#include <limits>
#include <optional>

#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"
#include "vtk_cells.hpp"

namespace tents {
namespace {

using detail::TextScanner;

std::string uppercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return out;
}

// The words that start a section or an attribute.
bool is_keyword(std::string_view token) {
  static const char* kKeywords[] = {"POINTS",
                                    "CELLS",
                                    "CELL_TYPES",
                                    "POINT_DATA",
                                    "CELL_DATA",
                                    "SCALARS",
                                    "FIELD",
                                    "VECTORS",
                                    "NORMALS",
                                    "TENSORS",
                                    "TEXTURE_COORDINATES",
                                    "COLOR_SCALARS",
                                    "LOOKUP_TABLE",
                                    "GLOBAL_IDS",
                                    "PEDIGREE_IDS",
                                    "OFFSETS",
                                    "CONNECTIVITY",
                                    "METADATA"};
  const std::string word = uppercase(token);
  return std::find(std::begin(kKeywords), std::end(kKeywords), word) != std::end(kKeywords);
}

class VtkLegacyParser {
 public:
  VtkLegacyParser(std::istream& in, const std::string& name) : scan_(in, name, false) {}

  SpaceTimeMeshData parse() {
    header();
    std::string_view token;
    while (scan_.next_token(&token)) {
      const std::string keyword = uppercase(token);
      if (keyword == "POINTS") {
        points();
      } else if (keyword == "CELLS") {
        cells();
      } else if (keyword == "CELL_TYPES") {
        cell_types();
      } else if (keyword == "POINT_DATA") {
        attributes(&point_count_, "POINT_DATA", {"slope"}, &slopes_);
      } else if (keyword == "CELL_DATA") {
        attributes(&cell_count_, "CELL_DATA", {"tent", "tentnumber"}, &tents_);
      } else if (keyword == "FIELD") {
        field(0, "FIELD", {}, nullptr);
      } else if (keyword == "METADATA") {
        skip_metadata();
      } else {
        scan_.fail("unexpected " + detail::quoted(token) + " in a VTK unstructured grid");
      }
    }
    return assemble();
  }

 private:
  const std::string& file() const { return scan_.name(); }

  void header() {
    if (!scan_.next_raw_line() || uppercase(scan_.text()).rfind("# VTK DATAFILE VERSION", 0) != 0) {
      scan_.fail("not a legacy VTK file: expected '# vtk DataFile Version x.y'");
    }
    if (!scan_.next_raw_line()) scan_.fail_end_of_file("the VTK header");  // free title
    scan_.expect_line("the VTK header");
    const std::string encoding = uppercase(scan_.text());
    if (encoding == "BINARY") scan_.fail("binary VTK files are not supported; write ASCII");
    if (encoding != "ASCII") scan_.fail("expected ASCII, got " + detail::quoted(scan_.text()));
    if (uppercase(scan_.expect_token("the VTK header")) != "DATASET") {
      scan_.fail("expected 'DATASET UNSTRUCTURED_GRID'");
    }
    const std::string dataset = uppercase(scan_.expect_token("the VTK header"));
    if (dataset != "UNSTRUCTURED_GRID") {
      scan_.fail("dataset " + detail::quoted(dataset) +
                 " is not supported (expected UNSTRUCTURED_GRID)");
    }
  }

  // A token inside a run of values. A keyword there means the header announced more values
  // than the section holds.
  std::string_view value_token(const char* section) {
    const std::string_view token = scan_.expect_token(section);
    if (is_keyword(token)) {
      scan_.fail("unexpected " + std::string(token) + " in " + section +
                 ": fewer values than its header announces");
    }
    return token;
  }

  std::size_t count(const char* context) {
    // The token first: scan_.line() must be read after the token moved it.
    const std::string_view token = scan_.expect_token(context);
    return detail::parse_count(token, "count", file(), scan_.line());
  }

  // After a header's count: `count` items of `tokens` numbers each must fit in the rest of
  // the file before any is read.
  void require_room(std::size_t count, std::size_t tokens, const char* what) {
    detail::ByteBudget(scan_.bytes_left()).take(count, 2 * tokens, what, file(), scan_.line());
  }

  // count x per_item, refused when it does not fit in a size_t (it could not fit in the
  // file either).
  std::size_t product(std::size_t count, std::size_t per_item, const char* what) {
    if (per_item != 0 && count > std::numeric_limits<std::size_t>::max() / per_item) {
      scan_.fail("header announces " + std::to_string(count) + " x " + std::to_string(per_item) +
                 " " + what + ", more than any file holds");
    }
    return count * per_item;
  }

  long long integer(const char* context) {
    const std::string_view token = value_token(context);
    return detail::parse_integer(token, "integer", 0, std::numeric_limits<long long>::max(), file(),
                                 scan_.line());
  }

  void points() {
    if (point_count_) scan_.fail("more than one POINTS section");
    const std::size_t n = count("POINTS");
    require_room(n, 3, "points");
    if (n > static_cast<std::size_t>(detail::kMaxVertices)) scan_.fail("too many points");
    scan_.expect_token("POINTS");  // data type: the values are read exactly whatever it says
    points_.points.reserve(detail::capped_reserve(n));
    points_.lines.reserve(detail::capped_reserve(n));
    for (std::size_t i = 0; i < n; ++i) {
      std::array<Rational, 3> point;
      for (int axis = 0; axis < 3; ++axis) {
        const std::string_view token = value_token("POINTS");
        point[axis] = detail::parse_number(token, "coordinate", file(), scan_.line());
        if (axis == 0) points_.lines.push_back(scan_.line());
      }
      points_.points.push_back(std::move(point));
    }
    point_count_ = n;
  }

  void cells() {
    if (has_cells_) scan_.fail("more than one CELLS section");
    has_cells_ = true;
    const std::size_t first = count("CELLS");
    const std::size_t second = count("CELLS");
    // Classic: `second` integers in all; VTK 5.x: `first` offsets and `second` ids. Either
    // way at least the larger count of integers follows.
    require_room(std::max(first, second), 1, first > second ? "cell offsets" : "cell integers");
    std::string_view next;
    if (scan_.peek_token(&next) && uppercase(next) == "OFFSETS") {
      cells_with_offsets(first, second);
      return;
    }
    // Classic layout: `first` cells, `second` integers in all (each cell: size, then ids).
    cells_.offsets.reserve(detail::capped_reserve(first) + 1);
    std::size_t integers = 0;
    for (std::size_t i = 0; i < first; ++i) {
      const auto size = static_cast<std::size_t>(integer("CELLS"));
      if (size >= second - integers) {
        scan_.fail("CELLS holds more than the " + std::to_string(second) +
                   " integers its header announces");
      }
      integers += 1 + size;
      for (std::size_t k = 0; k < size; ++k) connectivity_item();
      cells_.offsets.push_back(cells_.connectivity.size());
    }
    if (integers != second) {
      scan_.fail("CELLS holds " + std::to_string(integers) + " integers, its header says " +
                 std::to_string(second));
    }
  }

  // VTK 5.x: `CELLS offsets-count connectivity-size`, `OFFSETS type` ..., `CONNECTIVITY type`...
  void cells_with_offsets(std::size_t offset_count, std::size_t connectivity_size) {
    scan_.expect_token("CELLS");  // OFFSETS
    scan_.expect_token("CELLS");  // its data type
    if (offset_count == 0) scan_.fail("OFFSETS needs at least one entry");
    cells_.offsets.clear();
    cells_.offsets.reserve(detail::capped_reserve(offset_count));
    for (std::size_t i = 0; i < offset_count; ++i) {
      const auto offset = static_cast<std::size_t>(integer("OFFSETS"));
      if ((i == 0 && offset != 0) || (i > 0 && offset < cells_.offsets.back()) ||
          offset > connectivity_size) {
        scan_.fail("OFFSETS must start at 0 and increase up to the connectivity size");
      }
      cells_.offsets.push_back(offset);
    }
    if (cells_.offsets.back() != connectivity_size) {
      scan_.fail("the last offset must equal the connectivity size " +
                 std::to_string(connectivity_size));
    }
    if (uppercase(scan_.expect_token("CELLS")) != "CONNECTIVITY") {
      scan_.fail("expected CONNECTIVITY after OFFSETS");
    }
    scan_.expect_token("CONNECTIVITY");  // the data type
    for (std::size_t i = 0; i < connectivity_size; ++i) connectivity_item();
  }

  void connectivity_item() {
    cells_.connectivity.push_back(integer("CELLS"));
    cells_.connectivity_lines.push_back(scan_.line());
  }

  void cell_types() {
    if (cell_count_) scan_.fail("more than one CELL_TYPES section");
    const std::size_t n = count("CELL_TYPES");
    cells_.types_line = scan_.line();
    require_room(n, 1, "cell types");
    cells_.types.reserve(detail::capped_reserve(n));
    for (std::size_t i = 0; i < n; ++i) {
      cells_.types.push_back(integer("CELL_TYPES"));
      cells_.type_lines.push_back(scan_.line());
    }
    cell_count_ = n;
  }

  // POINT_DATA n / CELL_DATA n followed by attributes. The arrays named in `wanted` (one
  // component) go to *out; everything else is skipped.
  void attributes(std::optional<std::size_t>* expected, const char* section,
                  std::vector<std::string> wanted, std::optional<detail::VtkValues>* out) {
    const long line = scan_.line();
    const std::size_t n = count(section);
    if (!*expected) scan_.fail(std::string(section) + " before the geometry it describes");
    if (n != **expected) {
      throw InputError(file(), line,
                       std::string(section) + " has " + std::to_string(n) +
                           " values, the mesh has " + std::to_string(**expected));
    }
    std::string_view token;
    while (scan_.peek_token(&token)) {
      const std::string keyword = uppercase(token);
      if (keyword == "SCALARS") {
        scan_.next_token(&token);
        scalars(n, section, wanted, out);
      } else if (keyword == "FIELD") {
        scan_.next_token(&token);
        field(n, section, wanted, out);
      } else if (keyword == "VECTORS" || keyword == "NORMALS") {
        scan_.next_token(&token);
        skip_words(2, section);
        skip_values(product(n, 3, "values"), section);
      } else if (keyword == "TENSORS") {
        scan_.next_token(&token);
        skip_words(2, section);
        skip_values(product(n, 9, "values"), section);
      } else if (keyword == "TEXTURE_COORDINATES") {
        scan_.next_token(&token);
        skip_words(1, section);
        const std::size_t dim = count(section);
        skip_words(1, section);
        skip_values(product(dim, n, "values"), section);
      } else if (keyword == "COLOR_SCALARS") {
        scan_.next_token(&token);
        skip_words(1, section);
        skip_values(product(count(section), n, "values"), section);
      } else if (keyword == "LOOKUP_TABLE") {
        scan_.next_token(&token);
        skip_words(1, section);
        skip_values(product(count(section), 4, "values"), section);
      } else if (keyword == "GLOBAL_IDS" || keyword == "PEDIGREE_IDS") {
        scan_.next_token(&token);
        skip_words(2, section);
        skip_values(n, section);
      } else if (keyword == "METADATA") {
        scan_.next_token(&token);
        skip_metadata();
      } else {
        return;  // the next section
      }
    }
  }

  void skip_words(std::size_t words, const char* section) {
    for (std::size_t i = 0; i < words; ++i) scan_.expect_token(section);
  }

  void skip_values(std::size_t values, const char* section) {
    require_room(values, 1, "values");
    for (std::size_t i = 0; i < values; ++i) value_token(section);
  }

  // VTK 5.x METADATA blocks (INFORMATION ...) end with a blank line, which token reading
  // cannot see: skip until the next keyword instead.
  void skip_metadata() {
    std::string_view token;
    while (scan_.peek_token(&token) && !is_keyword(token)) scan_.next_token(&token);
  }

  bool is_wanted(const std::string& name, const std::vector<std::string>& wanted) {
    return std::find(wanted.begin(), wanted.end(), name) != wanted.end();
  }

  // SCALARS name type [components] / LOOKUP_TABLE table / values.
  void scalars(std::size_t n, const char* section, const std::vector<std::string>& wanted,
               std::optional<detail::VtkValues>* out) {
    const std::string name(scan_.expect_token(section));
    scan_.expect_token(section);  // data type
    std::size_t components = 1;
    std::string_view next;
    if (scan_.peek_token(&next) && uppercase(next) != "LOOKUP_TABLE") {
      components = count(section);
    }
    if (uppercase(scan_.expect_token(section)) != "LOOKUP_TABLE") {
      scan_.fail("expected LOOKUP_TABLE after SCALARS " + detail::quoted(name));
    }
    scan_.expect_token(section);  // table name
    read_array(name, n, components, section, wanted, out);
  }

  // FIELD name arrays / per array: name components tuples type / values.
  void field(std::size_t n, const char* section, const std::vector<std::string>& wanted,
             std::optional<detail::VtkValues>* out) {
    scan_.expect_token(section);
    const std::size_t arrays = count(section);
    require_room(arrays, 4, "arrays");  // name components tuples type
    for (std::size_t a = 0; a < arrays; ++a) {
      const std::string name(scan_.expect_token(section));
      if (uppercase(name) == "NULL_ARRAY") continue;
      const std::size_t components = count(section);
      const std::size_t tuples = count(section);
      scan_.expect_token(section);  // data type
      if (out != nullptr && is_wanted(name, wanted) && tuples != n) {
        scan_.fail("array " + detail::quoted(name) + " has " + std::to_string(tuples) +
                   " tuples, expected " + std::to_string(n));
      }
      read_array(name, tuples, components, section, wanted, out);
    }
  }

  void read_array(const std::string& name, std::size_t tuples, std::size_t components,
                  const char* section, const std::vector<std::string>& wanted,
                  std::optional<detail::VtkValues>* out) {
    if (out == nullptr || !is_wanted(name, wanted)) {
      skip_values(product(tuples, components, "values"), section);
      return;
    }
    if (components != 1) {
      scan_.fail("array " + detail::quoted(name) + " must have 1 component, not " +
                 std::to_string(components));
    }
    if (*out) scan_.fail("more than one array " + detail::quoted(name) + " in " + section);
    require_room(tuples, 1, "values");
    detail::VtkValues array;
    array.values.reserve(detail::capped_reserve(tuples));
    for (std::size_t i = 0; i < tuples; ++i) {
      const std::string_view token = value_token(section);
      array.values.push_back(detail::parse_number(token, name, file(), scan_.line()));
      array.lines.push_back(scan_.line());
    }
    *out = std::move(array);
  }

  SpaceTimeMeshData assemble() {
    if (!point_count_) scan_.fail("no POINTS section");
    if (!has_cells_) scan_.fail("no CELLS section");
    if (!cell_count_) scan_.fail("no CELL_TYPES section");
    if (*cell_count_ != cells_.size()) {
      scan_.fail("CELL_TYPES has " + std::to_string(*cell_count_) + " cells, CELLS has " +
                 std::to_string(cells_.size()));
    }
    SpaceTimeMeshData mesh;
    const auto kept = detail::assemble_vtk_mesh(std::move(points_), cells_, file(), &mesh);
    if (slopes_) mesh.slopes = detail::vtk_slopes(std::move(*slopes_), file());
    if (tents_) mesh.tents = detail::vtk_tents(*tents_, kept, file());
    return mesh;
  }

  TextScanner scan_;
  std::optional<std::size_t> point_count_;
  detail::VtkPoints points_;
  bool has_cells_ = false;
  detail::VtkCells cells_;
  std::optional<std::size_t> cell_count_;
  std::optional<detail::VtkValues> slopes_;
  std::optional<detail::VtkValues> tents_;
};

}  // namespace

SpaceTimeMeshData read_spacetime_vtk_legacy(std::istream& in, const std::string& name) {
  return VtkLegacyParser(in, name).parse();
}

}  // namespace tents
