// Gmsh ASCII meshes, versions 2.2 and 4.1, as space meshes (line / triangle / tetrahedron
// elements) and as space-time meshes (triangles for 1D x TIME, tetrahedra for 2D x TIME).
// The file is first read into a neutral form (all nodes with 3 coordinates, simplices of
// every dimension, node and element views); the dimension is known only once every element
// has been seen, and node tags are resolved at the end so that section order does not
// matter.

#include <algorithm>
#include <array>
#include <initializer_list>
#include <optional>
#include <unordered_map>

#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents {
namespace {

using detail::capped_reserve;
using detail::TextScanner;

struct ElementType {
  int dimension;
  int nodes;
  const char* name;
};

// Gmsh element types 1..31 (the complete first-to-fifth order families). Only types 1, 2
// and 4 are simplices we can use; the others are known so that lines can be checked and
// messages can name them.
std::optional<ElementType> element_type(long long type) {
  static const ElementType kTypes[] = {
      {1, 2, "line"},
      {2, 3, "triangle"},
      {2, 4, "quadrangle"},
      {3, 4, "tetrahedron"},
      {3, 8, "hexahedron"},
      {3, 6, "prism"},
      {3, 5, "pyramid"},
      {1, 3, "second-order line"},
      {2, 6, "second-order triangle"},
      {2, 9, "second-order quadrangle"},
      {3, 10, "second-order tetrahedron"},
      {3, 27, "second-order hexahedron"},
      {3, 18, "second-order prism"},
      {3, 14, "second-order pyramid"},
      {0, 1, "point"},
      {2, 8, "8-node quadrangle"},
      {3, 20, "20-node hexahedron"},
      {3, 15, "15-node prism"},
      {3, 13, "13-node pyramid"},
      {2, 9, "9-node triangle"},
      {2, 10, "third-order triangle"},
      {2, 12, "12-node triangle"},
      {2, 15, "fourth-order triangle"},
      {2, 15, "15-node triangle"},
      {2, 21, "fifth-order triangle"},
      {1, 4, "third-order line"},
      {1, 5, "fourth-order line"},
      {1, 6, "fifth-order line"},
      {3, 20, "third-order tetrahedron"},
      {3, 35, "fourth-order tetrahedron"},
      {3, 56, "fifth-order tetrahedron"},
  };
  if (type < 1 || type > static_cast<long long>(std::size(kTypes))) return std::nullopt;
  return kTypes[type - 1];
}

bool is_simplex_type(long long type) {
  return type == 1 || type == 2 || type == 4;
}

// Simplices of one dimension, with node tags still unresolved.
struct RawSimplices {
  std::vector<long long> node_tags;
  std::vector<long long> element_tags;
  std::vector<long> lines;
};

// The first element of some dimension that is not a simplex, for the error message.
struct NonSimplex {
  long long type = 0;
  long line = 0;
};

// A $NodeData or $ElementData view: `components` values per tag.
struct View {
  std::string name;
  long line = 0;
  std::size_t components = 1;
  std::vector<long long> tags;
  std::vector<Rational> values;  // components per tag
  std::vector<long> lines;       // one per tag
};

struct GmshContent {
  std::vector<std::array<Rational, 3>> points;
  std::vector<long> node_lines;
  std::unordered_map<long long, int> node_index;
  std::array<RawSimplices, 4> simplices;  // by dimension 1..3
  std::array<std::optional<NonSimplex>, 4> non_simplices;
  int top_dimension = 0;
  bool has_nodes = false;
  bool has_elements = false;
  long elements_line = 0;  // the $Elements line
  std::vector<View> node_views;
  std::vector<View> element_views;
};

enum class Version { v2, v41 };

class GmshParser {
 public:
  GmshParser(std::istream& in, const std::string& name) : scan_(in, name, false) {}

  GmshContent parse() {
    if (!scan_.next_line() || scan_.tokens().front() != "$MeshFormat") {
      scan_.fail("not a Gmsh file: expected $MeshFormat");
    }
    parse_format();
    while (scan_.next_line()) {
      const std::string section(scan_.tokens().front());
      if (section.empty() || section.front() != '$' || scan_.tokens().size() != 1) {
        scan_.fail("expected a section such as $Nodes, got " + detail::quoted(scan_.text()));
      }
      if (section == "$Nodes") {
        if (content_.has_nodes) scan_.fail("more than one $Nodes section");
        content_.has_nodes = true;
        version_ == Version::v2 ? parse_nodes_v2() : parse_nodes_v41();
      } else if (section == "$Elements") {
        if (content_.has_elements) scan_.fail("more than one $Elements section");
        content_.has_elements = true;
        content_.elements_line = scan_.line();
        version_ == Version::v2 ? parse_elements_v2() : parse_elements_v41();
      } else if (section == "$NodeData") {
        // "speed" and "metric" complete the cone where a slope alone cannot hold it exactly
        // (tents' own writer adds them; see gmsh_writer.cpp).
        parse_view("$NodeData", {"slope", "speed", "metric"}, &content_.node_views);
      } else if (section == "$ElementData") {
        parse_view("$ElementData", {"tent"}, &content_.element_views);
      } else {
        skip_section(section);
      }
    }
    if (!content_.has_nodes) scan_.fail("no $Nodes section");
    if (!content_.has_elements) scan_.fail("no $Elements section");
    return std::move(content_);
  }

 private:
  const std::string& file() const { return scan_.name(); }

  void parse_format() {
    scan_.expect_line("$MeshFormat");
    const auto& tokens = scan_.tokens();
    if (tokens.size() != 3) scan_.fail("expected 'version file-type data-size' in $MeshFormat");
    const std::string version(tokens[0]);
    if (tokens[1] != "0") scan_.fail("binary Gmsh files are not supported; save as ASCII");
    if (version == "4.1") {
      version_ = Version::v41;
    } else if (version == "2" || version.rfind("2.", 0) == 0) {
      version_ = Version::v2;
    } else {
      scan_.fail("Gmsh format version " + detail::quoted(version) +
                 " is not supported (expected 2.2 or 4.1)");
    }
    expect_end("$MeshFormat");
  }

  void expect_end(const std::string& section) {
    const std::string end = "$End" + section.substr(1);
    scan_.expect_line(section);
    if (scan_.tokens().front() != end) {
      scan_.fail("expected " + end + ", got " + detail::quoted(scan_.text()));
    }
  }

  void skip_section(const std::string& section) {
    const std::string end = "$End" + section.substr(1);
    do {
      scan_.expect_line(section);
    } while (scan_.tokens().front() != end);
  }

  // The line of one entry of a section. A section marker there means the header announced
  // more entries than the section holds.
  void entry_line(const char* section) {
    scan_.expect_line(section);
    const std::string_view first = scan_.tokens().front();
    if (!first.empty() && first.front() == '$') {
      scan_.fail("unexpected " + std::string(first) + " in " + section +
                 ": fewer entries than its header announces");
    }
  }

  // One line with exactly `count` tokens.
  void expect_tokens(std::size_t count, const char* what, const char* section) {
    scan_.expect_line(section);
    if (scan_.tokens().size() != count) {
      scan_.fail("expected " + std::string(what) + " (" + std::to_string(count) +
                 " numbers), got " + std::to_string(scan_.tokens().size()));
    }
  }

  std::size_t count(std::string_view token, const char* what) {
    return detail::parse_count(token, what, file(), scan_.line());
  }

  // On a header line: `count` entries of at least `min_bytes` each must fit in the rest of
  // the file before any is read (a lying header costs nothing).
  void require_room(std::size_t count, std::size_t min_bytes, const char* what) {
    detail::ByteBudget(scan_.bytes_left()).take(count, min_bytes, what, file(), scan_.line());
  }

  long long tag(std::string_view token, const char* what) {
    return detail::parse_integer(token, what, 1, std::numeric_limits<long long>::max(), file(),
                                 scan_.line());
  }

  void add_node(long long node_tag, std::size_t first_coordinate) {
    const auto& tokens = scan_.tokens();
    std::array<Rational, 3> point;
    for (int axis = 0; axis < 3; ++axis) {
      point[axis] =
          detail::parse_number(tokens[first_coordinate + axis], "coordinate", file(), scan_.line());
    }
    if (content_.points.size() >= static_cast<std::size_t>(detail::kMaxVertices)) {
      scan_.fail("too many nodes");
    }
    const auto [it, inserted] =
        content_.node_index.emplace(node_tag, static_cast<int>(content_.points.size()));
    if (!inserted) scan_.fail("duplicate node tag " + std::to_string(node_tag));
    content_.points.push_back(std::move(point));
    content_.node_lines.push_back(scan_.line());
  }

  void check_coordinate_count(std::size_t got, std::size_t expected) {
    if (got != expected) {
      scan_.fail("expected " + std::to_string(expected) + " coordinates, got " +
                 std::to_string(got));
    }
  }

  void parse_nodes_v2() {
    expect_tokens(1, "the number of nodes", "$Nodes");
    const std::size_t n = count(scan_.tokens()[0], "number of nodes");
    require_room(n, 8, "nodes");  // tag x y z
    reserve_nodes(n);
    for (std::size_t i = 0; i < n; ++i) {
      entry_line("$Nodes");
      const auto& tokens = scan_.tokens();
      const long long node_tag = tag(tokens[0], "node tag");
      check_coordinate_count(tokens.size() - 1, 3);
      add_node(node_tag, 1);
    }
    expect_end("$Nodes");
  }

  void parse_nodes_v41() {
    expect_tokens(4, "'numEntityBlocks numNodes minNodeTag maxNodeTag'", "$Nodes");
    const std::size_t blocks = count(scan_.tokens()[0], "number of entity blocks");
    const std::size_t total = count(scan_.tokens()[1], "number of nodes");
    // A block header has 4 numbers; a node a tag line and a line of 3 coordinates.
    detail::ByteBudget budget(scan_.bytes_left());
    budget.take(blocks, 8, "node blocks", file(), scan_.line());
    budget.take(total, 8, "nodes", file(), scan_.line());
    reserve_nodes(total);
    std::vector<long long> block_tags;
    for (std::size_t block = 0; block < blocks; ++block) {
      expect_tokens(4, "'entityDim entityTag parametric numNodesInBlock'", "$Nodes");
      const auto& header = scan_.tokens();
      const auto entity_dim =
          detail::parse_integer(header[0], "entity dimension", 0, 3, file(), scan_.line());
      const auto parametric =
          detail::parse_integer(header[2], "parametric flag", 0, 1, file(), scan_.line());
      const std::size_t in_block = count(header[3], "number of nodes in block");
      require_room(in_block, 8, "nodes");
      const std::size_t coordinates = 3 + (parametric ? static_cast<std::size_t>(entity_dim) : 0);
      block_tags.clear();
      block_tags.reserve(capped_reserve(in_block));
      for (std::size_t i = 0; i < in_block; ++i) {
        entry_line("$Nodes");
        if (scan_.tokens().size() != 1) {
          scan_.fail("expected one node tag, got " + std::to_string(scan_.tokens().size()) +
                     " numbers");
        }
        block_tags.push_back(tag(scan_.tokens()[0], "node tag"));
      }
      for (const long long node_tag : block_tags) {
        entry_line("$Nodes");
        check_coordinate_count(scan_.tokens().size(), coordinates);
        add_node(node_tag, 0);
      }
    }
    if (content_.points.size() != total) {
      scan_.fail("the node blocks hold " + std::to_string(content_.points.size()) +
                 " nodes, the $Nodes header says " + std::to_string(total));
    }
    expect_end("$Nodes");
  }

  void reserve_nodes(std::size_t n) {
    content_.points.reserve(capped_reserve(n));
    content_.node_lines.reserve(capped_reserve(n));
  }

  // Records one element whose node tags are tokens [first, end) of the current line.
  void add_element(long long element_tag, long long type, std::size_t first) {
    const auto& tokens = scan_.tokens();
    const auto known = element_type(type);
    if (!known) scan_.fail("unknown element type " + std::to_string(type));
    const std::size_t nodes = tokens.size() - first;
    if (nodes != static_cast<std::size_t>(known->nodes)) {
      scan_.fail("element type " + std::to_string(type) + " (" + known->name + ") needs " +
                 std::to_string(known->nodes) + " nodes, got " + std::to_string(nodes));
    }
    if (known->dimension == 0) return;
    content_.top_dimension = std::max(content_.top_dimension, known->dimension);
    if (!is_simplex_type(type)) {
      auto& first_seen = content_.non_simplices[known->dimension];
      if (!first_seen) first_seen = NonSimplex{type, scan_.line()};
      return;
    }
    RawSimplices& simplices = content_.simplices[known->dimension];
    for (std::size_t i = first; i < tokens.size(); ++i) {
      simplices.node_tags.push_back(tag(tokens[i], "node tag"));
    }
    simplices.element_tags.push_back(element_tag);
    simplices.lines.push_back(scan_.line());
  }

  void parse_elements_v2() {
    expect_tokens(1, "the number of elements", "$Elements");
    const std::size_t n = count(scan_.tokens()[0], "number of elements");
    require_room(n, 6, "elements");  // tag type numTags at least
    for (std::size_t i = 0; i < n; ++i) {
      entry_line("$Elements");
      const auto& tokens = scan_.tokens();
      if (tokens.size() < 3) scan_.fail("expected 'tag type numTags tags... nodes...'");
      const long long element_tag = tag(tokens[0], "element tag");
      const long long type =
          detail::parse_integer(tokens[1], "element type", 1, 1000000, file(), scan_.line());
      const auto tag_count =
          detail::parse_integer(tokens[2], "number of tags", 0,
                                static_cast<long long>(tokens.size()) - 3, file(), scan_.line());
      add_element(element_tag, type, 3 + static_cast<std::size_t>(tag_count));
    }
    expect_end("$Elements");
  }

  void parse_elements_v41() {
    expect_tokens(4, "'numEntityBlocks numElements minElementTag maxElementTag'", "$Elements");
    const std::size_t blocks = count(scan_.tokens()[0], "number of entity blocks");
    const std::size_t total = count(scan_.tokens()[1], "number of elements");
    // A block header has 4 numbers, an element a tag and at least one node.
    detail::ByteBudget budget(scan_.bytes_left());
    budget.take(blocks, 8, "element blocks", file(), scan_.line());
    budget.take(total, 4, "elements", file(), scan_.line());
    std::size_t seen = 0;
    for (std::size_t block = 0; block < blocks; ++block) {
      expect_tokens(4, "'entityDim entityTag elementType numElementsInBlock'", "$Elements");
      const auto& header = scan_.tokens();
      const long long type =
          detail::parse_integer(header[2], "element type", 1, 1000000, file(), scan_.line());
      const std::size_t in_block = count(header[3], "number of elements in block");
      require_room(in_block, 4, "elements");
      for (std::size_t i = 0; i < in_block; ++i) {
        entry_line("$Elements");
        add_element(tag(scan_.tokens()[0], "element tag"), type, 1);
        ++seen;
      }
    }
    if (seen != total) {
      scan_.fail("the element blocks hold " + std::to_string(seen) +
                 " elements, the $Elements header says " + std::to_string(total));
    }
    expect_end("$Elements");
  }

  // $NodeData / $ElementData: string tags (the first is the view name), real tags, integer
  // tags (time step, number of components, number of entities, ...), then one line per
  // entity. Only views named in `wanted` are kept; others are skipped. A "metric" has up to
  // 6 components (checked against the dimension once it is known), every other view 1.
  void parse_view(const char* section, std::initializer_list<std::string_view> wanted,
                  std::vector<View>* views) {
    View view;
    view.line = scan_.line();
    expect_tokens(1, "the number of string tags", section);
    const std::size_t strings = count(scan_.tokens()[0], "number of string tags");
    require_room(strings, 2, "string tags");
    for (std::size_t i = 0; i < strings; ++i) {
      scan_.expect_line(section);
      if (i == 0) {
        std::string_view text = scan_.text();
        if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
          text = text.substr(1, text.size() - 2);
        }
        view.name = std::string(text);
      }
    }
    if (std::find(wanted.begin(), wanted.end(), view.name) == wanted.end()) {
      skip_section(section);
      return;
    }
    expect_tokens(1, "the number of real tags", section);
    const std::size_t reals = count(scan_.tokens()[0], "number of real tags");
    require_room(reals, 2, "real tags");
    for (std::size_t i = 0; i < reals; ++i) scan_.expect_line(section);
    expect_tokens(1, "the number of integer tags", section);
    const std::size_t integers = count(scan_.tokens()[0], "number of integer tags");
    require_room(integers, 2, "integer tags");
    if (integers < 3) scan_.fail("expected at least 3 integer tags in " + std::string(section));
    std::size_t components = 0;
    std::size_t entries = 0;
    for (std::size_t i = 0; i < integers; ++i) {
      expect_tokens(1, "an integer tag", section);
      if (i == 1) components = count(scan_.tokens()[0], "number of components");
      if (i == 2) entries = count(scan_.tokens()[0], "number of entries");
    }
    const bool metric = view.name == "metric";
    if (metric ? components < 1 || components > 6 : components != 1) {
      scan_.fail(std::string(section) + " \"" + view.name + "\" must have " +
                 (metric ? "1 to 6 components" : "1 component") + ", not " +
                 std::to_string(components));
    }
    view.components = components;
    require_room(entries, 2 * (components + 1), "entries");
    for (std::size_t i = 0; i < entries; ++i) {
      entry_line(section);
      if (scan_.tokens().size() != components + 1) {
        scan_.fail(components == 1
                       ? "expected 'tag value'"
                       : "expected a tag and " + std::to_string(components) + " values");
      }
      view.tags.push_back(tag(scan_.tokens()[0], "tag"));
      for (std::size_t c = 1; c <= components; ++c) {
        view.values.push_back(
            detail::parse_number(scan_.tokens()[c], view.name.c_str(), file(), scan_.line()));
      }
      view.lines.push_back(scan_.line());
    }
    expect_end(section);
    views->push_back(std::move(view));
  }

  TextScanner scan_;
  Version version_ = Version::v2;
  GmshContent content_;
};

// The single view of `kind` called `name`, or nothing.
const View* single_view(const std::vector<View>& views, const std::string& name,
                        const std::string& file, const char* kind) {
  const View* found = nullptr;
  for (const View& view : views) {
    if (view.name != name) continue;
    if (found != nullptr) {
      throw InputError(file, view.line, "more than one " + std::string(kind) + " \"" + name + "\"");
    }
    found = &view;
  }
  return found;
}

// Spreads a view's values over items looked up by tag; every item needs exactly one value.
// `index_of` returns -1 for tags that do not name an item (they are ignored).
template <typename IndexOf>
std::vector<Rational> spread_view(const View& view, std::size_t item_count, IndexOf index_of,
                                  const std::string& file, const char* section, const char* items) {
  const std::size_t width = view.components;
  std::vector<Rational> values(item_count * width);
  std::vector<bool> seen(item_count, false);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < view.tags.size(); ++i) {
    const long long index = index_of(view.tags[i]);
    if (index < 0) continue;
    if (seen[index]) {
      throw InputError(file, view.lines[i],
                       "tag " + std::to_string(view.tags[i]) + " appears twice in " + section);
    }
    seen[index] = true;
    for (std::size_t c = 0; c < width; ++c) {
      values[static_cast<std::size_t>(index) * width + c] = view.values[i * width + c];
    }
    ++covered;
  }
  if (covered != item_count) {
    throw InputError(file, view.line,
                     std::string(section) + " \"" + view.name + "\" has " +
                         std::to_string(covered) + " values, the mesh has " +
                         std::to_string(item_count) + " " + items);
  }
  return values;
}

// Resolves node tags of the simplices of `dimension` into 0-based vertex ids.
void resolve_simplices(const GmshContent& content, int dimension, const std::string& file,
                       std::vector<int>* simplices, std::vector<long>* lines) {
  const RawSimplices& raw = content.simplices[dimension];
  const std::size_t per_simplex = static_cast<std::size_t>(dimension) + 1;
  simplices->reserve(raw.node_tags.size());
  for (std::size_t i = 0; i < raw.node_tags.size(); ++i) {
    const auto found = content.node_index.find(raw.node_tags[i]);
    if (found == content.node_index.end()) {
      throw InputError(
          file, raw.lines[i / per_simplex],
          "node tag " + std::to_string(raw.node_tags[i]) + " out of range (no such node)");
    }
    simplices->push_back(found->second);
  }
  *lines = raw.lines;
}

void check_top_dimension(const GmshContent& content, const std::string& file,
                         const std::string& mesh_kind) {
  const auto& non_simplex = content.non_simplices[content.top_dimension];
  if (non_simplex) {
    throw InputError(file, non_simplex->line,
                     "element type " + std::to_string(non_simplex->type) + " (" +
                         element_type(non_simplex->type)->name + ") is not supported for a " +
                         mesh_kind + " mesh");
  }
}

// A node view's values in node order (`components` per node); every node needs a value.
std::vector<Rational> spread_node_view(const GmshContent& content, const View& view,
                                       const std::string& file) {
  return spread_view(
      view, content.points.size(),
      [&](long long tag) -> long long {
        const auto found = content.node_index.find(tag);
        if (found == content.node_index.end()) {
          throw InputError(file, view.line,
                           "node tag " + std::to_string(tag) + " out of range (no such node)");
        }
        return found->second;
      },
      file, "$NodeData", "nodes");
}

// The per-node slope of the cone: the "slope" view, divided by the "speed" view when there
// is one (exactly: a wave-speed slope 1/3 is stored as slope 1, speed 3).
std::optional<std::vector<Rational>> node_slopes(const GmshContent& content,
                                                 const std::string& file) {
  const View* view = single_view(content.node_views, "slope", file, "$NodeData");
  const View* speed = single_view(content.node_views, "speed", file, "$NodeData");
  if (view == nullptr) {
    if (speed != nullptr) {
      throw InputError(file, speed->line, "$NodeData \"speed\" without a \"slope\" view");
    }
    return std::nullopt;
  }
  for (std::size_t i = 0; i < view->values.size(); ++i) {
    detail::require_positive_slope(view->values[i], file, view->lines[i]);
  }
  auto slopes = spread_node_view(content, *view, file);
  if (speed != nullptr) {
    for (std::size_t i = 0; i < speed->values.size(); ++i) {
      if (speed->values[i] <= 0) throw InputError(file, speed->lines[i], "speed must be positive");
    }
    const auto speeds = spread_node_view(content, *speed, file);
    for (std::size_t i = 0; i < slopes.size(); ++i) slopes[i] /= speeds[i];
  }
  return slopes;
}

// The per-node metrics of anisotropic cones: n(n+1)/2 packed entries per node.
std::optional<std::vector<Rational>> node_metrics(const GmshContent& content, int n,
                                                  const std::string& file) {
  const View* view = single_view(content.node_views, "metric", file, "$NodeData");
  if (view == nullptr) return std::nullopt;
  const auto packed = static_cast<std::size_t>(n * (n + 1) / 2);
  if (view->components != packed) {
    throw InputError(file, view->line,
                     "$NodeData \"metric\" has " + std::to_string(view->components) +
                         " components; a " + std::to_string(n) + "D metric has " +
                         std::to_string(packed));
  }
  return spread_node_view(content, *view, file);
}

}  // namespace

SpaceMeshData read_space_gmsh(std::istream& in, const std::string& name) {
  GmshContent content = GmshParser(in, name).parse();
  SpaceMeshData mesh;
  mesh.file = name;
  const int dimension = content.top_dimension;
  if (dimension == 0) {
    throw InputError(name, content.elements_line, "no line, triangle or tetrahedron elements");
  }
  check_top_dimension(content, name, std::to_string(dimension) + "D space");
  mesh.dimension = dimension;
  const std::string kind = std::to_string(dimension) + "D";
  static const char* kAxes[] = {"x", "y", "z"};
  mesh.coordinates.reserve(content.points.size() * static_cast<std::size_t>(dimension));
  for (std::size_t i = 0; i < content.points.size(); ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      if (axis < dimension) {
        mesh.coordinates.push_back(std::move(content.points[i][axis]));
      } else {
        detail::require_zero_coordinate(content.points[i][axis], kAxes[axis], kind, name,
                                        content.node_lines[i]);
      }
    }
  }
  resolve_simplices(content, dimension, name, &mesh.simplices, &mesh.simplex_lines);
  mesh.slopes = node_slopes(content, name);
  mesh.vertex_lines = std::move(content.node_lines);
  return mesh;
}

SpaceTimeMeshData read_spacetime_gmsh(std::istream& in, const std::string& name) {
  GmshContent content = GmshParser(in, name).parse();
  SpaceTimeMeshData mesh;
  mesh.file = name;
  const int top = content.top_dimension;
  if (top < 2) {
    throw InputError(name, content.elements_line,
                     "no triangles (1D x TIME) or tetrahedra (2D x TIME) in this space-time mesh");
  }
  const int n = top - 1;
  check_top_dimension(content, name, std::to_string(n) + "D x TIME space-time");
  mesh.space_dimension = n;
  mesh.coordinates.reserve(content.points.size() * static_cast<std::size_t>(n + 1));
  for (std::size_t i = 0; i < content.points.size(); ++i) {
    auto& point = content.points[i];
    if (n == 1) {
      // (x, t, 0)
      detail::require_zero_coordinate(point[2], "z", "1D x TIME", name, content.node_lines[i]);
      mesh.coordinates.push_back(std::move(point[0]));
      mesh.coordinates.push_back(std::move(point[1]));
    } else {
      for (auto& value : point) mesh.coordinates.push_back(std::move(value));
    }
  }
  resolve_simplices(content, top, name, &mesh.simplices, &mesh.simplex_lines);
  mesh.slopes = node_slopes(content, name);
  mesh.metrics = node_metrics(content, n, name);
  if (mesh.metrics && !mesh.slopes) {
    const View* metric = single_view(content.node_views, "metric", name, "$NodeData");
    throw InputError(name, metric->line, "$NodeData \"metric\" without a \"slope\" view");
  }

  if (const View* view = single_view(content.element_views, "tent", name, "$ElementData")) {
    const RawSimplices& raw = content.simplices[top];
    std::unordered_map<long long, long long> simplex_of_tag;
    for (std::size_t i = 0; i < raw.element_tags.size(); ++i) {
      simplex_of_tag.emplace(raw.element_tags[i], static_cast<long long>(i));
    }
    const auto values = spread_view(
        *view, raw.element_tags.size(),
        [&](long long tag) -> long long {
          const auto found = simplex_of_tag.find(tag);
          return found == simplex_of_tag.end() ? -1 : found->second;
        },
        name, "$ElementData", "simplices");
    std::vector<long> tents;
    tents.reserve(values.size());
    for (const Rational& value : values) {
      if (denominator(value) != 1 || value < 0 || value > std::numeric_limits<long>::max()) {
        throw InputError(name, view->line,
                         "tent id " + exact_text(value) + " is not a non-negative integer");
      }
      tents.push_back(static_cast<long>(numerator(value)));
    }
    mesh.tents = std::move(tents);
  }
  mesh.vertex_lines = std::move(content.node_lines);
  return mesh;
}

}  // namespace tents
