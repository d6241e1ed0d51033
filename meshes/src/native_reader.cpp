// The native formats of formats.md: `.sm` (space mesh) and `.stm` (space-time mesh). One
// record per line; '#' lines and blank lines are comments; every section starts with
// `KEYWORD COUNT`.

#include <limits>

#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents {
namespace {

using detail::TextScanner;

class NativeParser {
 public:
  NativeParser(std::istream& in, const std::string& name) : scan_(in, name, true) {}

  // `tents-space 1` / `tents-spacetime 1`.
  void header(const char* magic) {
    if (!scan_.next_line() || scan_.tokens().front() != magic) {
      scan_.fail(std::string("expected '") + magic + " 1' on the first line");
    }
    if (scan_.tokens().size() != 2 || scan_.tokens()[1] != "1") {
      scan_.fail(std::string("unsupported version: expected '") + magic + " 1'");
    }
  }

  int dimension() {
    const std::size_t value = keyword("dimension");
    if (value < 1 || value > 3) {
      scan_.fail("dimension must be 1, 2 or 3, not " + std::to_string(value));
    }
    return static_cast<int>(value);
  }

  // A `KEYWORD COUNT` line with the given keyword; returns COUNT.
  std::size_t keyword(const char* expected) {
    scan_.expect_line(std::string("the '") + expected + "' line");
    if (scan_.tokens().front() != expected) {
      scan_.fail("expected '" + std::string(expected) + " COUNT', got " +
                 detail::quoted(scan_.text()));
    }
    return count_after_keyword();
  }

  std::size_t count_after_keyword() {
    const auto& tokens = scan_.tokens();
    if (tokens.size() != 2) {
      scan_.fail("expected '" + std::string(tokens.front()) + " COUNT'");
    }
    return detail::parse_count(tokens[1], "count", scan_.name(), scan_.line());
  }

  // The line of one entry of a section. A section keyword there means the count announced
  // more lines than the section holds.
  void entry_line(const char* section) {
    scan_.expect_line(section);
    static const char* kKeywords[] = {"vertices", "simplices", "times",
                                      "slopes",   "metrics",   "tents"};
    for (const char* keyword : kKeywords) {
      if (scan_.tokens().front() == keyword) {
        scan_.fail("unexpected '" + std::string(keyword) + "' in section '" + section +
                   "': fewer lines than its count announces");
      }
    }
  }

  // Called on the section's keyword line: `count` lines of `per_line` tokens must fit in the
  // rest of the file before anything is reserved for them.
  void require_room(std::size_t count, std::size_t per_line, const char* section) {
    detail::ByteBudget(scan_.bytes_left())
        .take(count, 2 * per_line, section, scan_.name(), scan_.line());
  }

  // Reads `count` lines of `per_line` numbers each.
  void numbers(std::size_t count, std::size_t per_line, const char* what, const char* section,
               std::vector<Rational>* out, std::vector<long>* lines) {
    require_room(count, per_line, section);
    out->reserve(detail::capped_reserve(count) * per_line);
    if (lines != nullptr) lines->reserve(detail::capped_reserve(count));
    for (std::size_t i = 0; i < count; ++i) {
      entry_line(section);
      const auto& tokens = scan_.tokens();
      if (tokens.size() != per_line) {
        scan_.fail("expected " + std::to_string(per_line) + " " + what + "s, got " +
                   std::to_string(tokens.size()));
      }
      for (const auto token : tokens) {
        out->push_back(detail::parse_number(token, what, scan_.name(), scan_.line()));
      }
      if (lines != nullptr) lines->push_back(scan_.line());
    }
  }

  void vertices(std::size_t per_line, std::vector<Rational>* coordinates,
                std::vector<long>* lines) {
    const std::size_t count = keyword("vertices");
    require_room(count, per_line, "vertices");
    if (count > static_cast<std::size_t>(detail::kMaxVertices)) scan_.fail("too many vertices");
    numbers(count, per_line, "coordinate", "vertices", coordinates, lines);
  }

  // `at_least_one`: a space mesh without simplices has nothing to pitch on.
  void simplices(std::size_t per_line, std::size_t vertex_count, bool at_least_one,
                 std::vector<int>* ids, std::vector<long>* lines) {
    const std::size_t count = keyword("simplices");
    if (at_least_one && count == 0) scan_.fail("the mesh has no simplices");
    require_room(count, per_line, "simplices");
    ids->reserve(detail::capped_reserve(count) * per_line);
    lines->reserve(detail::capped_reserve(count));
    for (std::size_t i = 0; i < count; ++i) {
      entry_line("simplices");
      const auto& tokens = scan_.tokens();
      if (tokens.size() != per_line) {
        scan_.fail("expected " + std::to_string(per_line) + " vertex indices, got " +
                   std::to_string(tokens.size()));
      }
      for (const auto token : tokens) {
        const auto id = detail::parse_integer(token, "vertex index", 0,
                                              static_cast<long long>(vertex_count) - 1,
                                              scan_.name(), scan_.line());
        ids->push_back(static_cast<int>(id));
      }
      lines->push_back(scan_.line());
    }
  }

  // An optional section: its count must match the number of items it describes.
  void check_count(std::size_t count, std::size_t expected, const char* items) {
    if (count != expected) {
      scan_.fail("section '" + std::string(scan_.tokens().front()) + "' has count " +
                 std::to_string(count) + ", the mesh has " + std::to_string(expected) + " " +
                 items);
    }
  }

  std::vector<Rational> slopes(std::size_t vertex_count) {
    check_count(count_after_keyword(), vertex_count, "vertices");
    std::vector<Rational> values;
    std::vector<long> lines;
    numbers(vertex_count, 1, "slope", "slopes", &values, &lines);
    for (std::size_t i = 0; i < values.size(); ++i) {
      detail::require_positive_slope(values[i], scan_.name(), lines[i]);
    }
    return values;
  }

  std::vector<long> tents(std::size_t simplex_count) {
    check_count(count_after_keyword(), simplex_count, "simplices");
    require_room(simplex_count, 1, "tents");
    std::vector<long> ids;
    ids.reserve(detail::capped_reserve(simplex_count));
    for (std::size_t i = 0; i < simplex_count; ++i) {
      entry_line("tents");
      if (scan_.tokens().size() != 1) {
        scan_.fail("expected 1 tent id, got " + std::to_string(scan_.tokens().size()));
      }
      ids.push_back(static_cast<long>(detail::parse_integer(scan_.tokens()[0], "tent id", 0,
                                                            std::numeric_limits<long>::max(),
                                                            scan_.name(), scan_.line())));
    }
    return ids;
  }

  // The keyword of the next optional section, or false at the end of the file.
  bool next_section(std::string* keyword) {
    if (!scan_.next_line()) return false;
    *keyword = std::string(scan_.tokens().front());
    return true;
  }

  // Each optional section may appear once.
  template <typename T>
  void once(const std::optional<T>& section) {
    if (section) scan_.fail("section '" + std::string(scan_.tokens().front()) + "' appears twice");
  }

  long line() const { return scan_.line(); }

  [[noreturn]] void unknown_section(const std::string& keyword, const char* expected) {
    scan_.fail("unknown section " + detail::quoted(keyword) + " (expected " + expected + ")");
  }

 private:
  TextScanner scan_;
};

}  // namespace

SpaceMeshData read_space_native(std::istream& in, const std::string& name) {
  NativeParser parser(in, name);
  SpaceMeshData mesh;
  mesh.file = name;
  parser.header("tents-space");
  mesh.dimension = parser.dimension();
  const auto n = static_cast<std::size_t>(mesh.dimension);
  parser.vertices(n, &mesh.coordinates, &mesh.vertex_lines);
  parser.simplices(n + 1, mesh.vertex_count(), true, &mesh.simplices, &mesh.simplex_lines);
  std::string keyword;
  while (parser.next_section(&keyword)) {
    if (keyword == "times") {
      parser.once(mesh.times);
      mesh.times_line = parser.line();
      parser.check_count(parser.count_after_keyword(), mesh.vertex_count(), "vertices");
      std::vector<Rational> times;
      parser.numbers(mesh.vertex_count(), 1, "time", "times", &times, nullptr);
      mesh.times = std::move(times);
    } else if (keyword == "slopes") {
      parser.once(mesh.slopes);
      mesh.slopes = parser.slopes(mesh.vertex_count());
    } else {
      parser.unknown_section(keyword, "'times' or 'slopes'");
    }
  }
  return mesh;
}

SpaceTimeMeshData read_spacetime_native(std::istream& in, const std::string& name) {
  NativeParser parser(in, name);
  SpaceTimeMeshData mesh;
  mesh.file = name;
  parser.header("tents-spacetime");
  mesh.space_dimension = parser.dimension();
  const auto n = static_cast<std::size_t>(mesh.space_dimension);
  parser.vertices(n + 1, &mesh.coordinates, &mesh.vertex_lines);
  parser.simplices(n + 2, mesh.vertex_count(), false, &mesh.simplices, &mesh.simplex_lines);
  std::string keyword;
  while (parser.next_section(&keyword)) {
    if (keyword == "slopes") {
      parser.once(mesh.slopes);
      mesh.slopes = parser.slopes(mesh.vertex_count());
    } else if (keyword == "metrics") {
      parser.once(mesh.metrics);
      parser.check_count(parser.count_after_keyword(), mesh.vertex_count(), "vertices");
      std::vector<Rational> metrics;
      parser.numbers(mesh.vertex_count(), n * (n + 1) / 2, "metric coefficient", "metrics",
                     &metrics, nullptr);
      mesh.metrics = std::move(metrics);
    } else if (keyword == "tents") {
      parser.once(mesh.tents);
      mesh.tents = parser.tents(mesh.simplex_count());
    } else {
      parser.unknown_section(keyword, "'slopes', 'metrics' or 'tents'");
    }
  }
  return mesh;
}

}  // namespace tents
