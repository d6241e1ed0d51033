#include "ply_header.hpp"

#include <fstream>

#include "numbers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents::detail {
namespace {

// The size in bytes of a PLY scalar type, 0 when the name is not one.
std::uintmax_t scalar_size(std::string_view type) {
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
      type == "float32") {
    return 4;
  }
  if (type == "double" || type == "float64") return 8;
  return 0;
}

}  // namespace

const PlyElement* PlyHeader::find(const std::string& name) const {
  for (const PlyElement& element : elements) {
    if (element.name == name) return &element;
  }
  return nullptr;
}

PlyHeader read_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open file");
  TextScanner scan(in, path, false);
  if (!scan.next_raw_line() || scan.tokens().size() != 1 || scan.tokens()[0] != "ply") {
    scan.fail("not a PLY file: expected 'ply' on the first line");
  }
  PlyHeader header;
  bool has_format = false;
  for (;;) {
    scan.expect_line("the PLY header");
    const auto& tokens = scan.tokens();
    const std::string_view keyword = tokens.front();
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      if (has_format || tokens.size() != 3) scan.fail("expected one 'format TYPE 1.0' line");
      has_format = true;
      if (tokens[1] == "ascii") {
        header.ascii = true;
      } else if (tokens[1] == "binary_little_endian" || tokens[1] == "binary_big_endian") {
        header.ascii = false;
      } else {
        scan.fail("unknown PLY format " + detail::quoted(tokens[1]));
      }
    } else if (keyword == "element") {
      if (tokens.size() != 3) scan.fail("expected 'element NAME COUNT'");
      PlyElement element;
      element.name = std::string(tokens[1]);
      element.count = parse_count(tokens[2], "element count", path, scan.line());
      element.line = scan.line();
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) scan.fail("a property before any element");
      PlyElement& element = header.elements.back();
      const bool list = tokens.size() >= 2 && tokens[1] == "list";
      if (tokens.size() != (list ? 5u : 3u)) {
        scan.fail(list ? "expected 'property list COUNT-TYPE ITEM-TYPE NAME'"
                       : "expected 'property TYPE NAME'");
      }
      // A list takes at least its count (the items may be none).
      const std::uintmax_t size = scalar_size(tokens[list ? 2 : 1]);
      if (size == 0 || (list && scalar_size(tokens[3]) == 0)) {
        scan.fail("unknown PLY property type in " + detail::quoted(scan.text()));
      }
      ++element.properties;
      element.min_bytes += size;
    } else {
      scan.fail("unexpected line in the PLY header: " + detail::quoted(scan.text()));
    }
  }
  header.end_line = scan.line();
  if (!has_format) scan.fail("the PLY header has no 'format' line");
  ByteBudget budget(scan.bytes_left(), header.ascii);
  for (PlyElement& element : header.elements) {
    // A text instance is at least one token and a separator per property.
    if (header.ascii) element.min_bytes = 2 * element.properties;
    if (element.count > 0 && element.properties == 0) {
      throw InputError(path, element.line,
                       "element " + detail::quoted(element.name) + " has no properties");
    }
    const std::string what = element.name == "vertex" ? "vertices"
                             : element.name == "face" ? "faces"
                                                      : detail::quoted(element.name) + " elements";
    budget.take(element.count, element.min_bytes, what, path, element.line);
  }
  return header;
}

}  // namespace tents::detail
