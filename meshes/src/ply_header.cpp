#include "ply_header.hpp"

#include <fstream>
#include <limits>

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

bool is_floating(std::string_view type) {
  return type == "float" || type == "float32" || type == "double" || type == "float64";
}

bool is_signed(std::string_view type) {
  return type == "char" || type == "int8" || type == "short" || type == "int16" || type == "int" ||
         type == "int32";
}

std::string instance_name(const PlyElement& element, std::uintmax_t index) {
  return (element.name == "vertex" ? "vertex " : element.name + " ") + std::to_string(index);
}

// ASCII data: one token per scalar, a count and its items per list. A file that ends early
// is left for OpenMesh to report.
void check_ascii_lists(const PlyHeader& header, TextScanner& scan, const std::string& path) {
  std::string_view token;
  for (const PlyElement& element : header.elements) {
    for (std::uintmax_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.property_types) {
        if (!scan.next_token(&token)) return;  // a short file: OpenMesh's to report
        if (!property.list) {
          // OpenMesh would misread a hex float (as 0, then garbage) without a word.
          std::string_view number = token;
          if (!number.empty() && (number[0] == '+' || number[0] == '-')) number.remove_prefix(1);
          if (number.size() >= 2 && number[0] == '0' && (number[1] == 'x' || number[1] == 'X')) {
            throw InputError(path, scan.line(),
                             "hexadecimal float " + quoted(token) +
                                 " in a PLY file: PLY is read through OpenMesh, which takes "
                                 "decimals only");
          }
          continue;
        }
        const auto left = scan.bytes_left().value_or(0);
        const long long count = parse_integer(
            token, "list count", 0, std::numeric_limits<long long>::max(), path, scan.line());
        if (static_cast<std::uintmax_t>(count) > (left + 1) / 2) {
          throw InputError(path, scan.line(),
                           instance_name(element, i) + ": a list of " + std::to_string(count) +
                               " items, but the rest of the file (" + std::to_string(left) +
                               " bytes) holds at most " + std::to_string((left + 1) / 2));
        }
        for (long long k = 0; k < count; ++k) {
          if (!scan.next_token(&token)) return;
        }
      }
    }
  }
}

// Binary data: lists are read for their counts, everything else is skipped.
void check_binary_lists(const PlyHeader& header, std::istream& in, std::uintmax_t left,
                        const std::string& path) {
  for (const PlyElement& element : header.elements) {
    if (!element.has_list()) {
      // The budget has checked that count x min_bytes fits.
      in.ignore(static_cast<std::streamsize>(element.count * element.min_bytes));
      left -= element.count * element.min_bytes;
      continue;
    }
    for (std::uintmax_t i = 0; i < element.count; ++i) {
      for (const PlyProperty& property : element.property_types) {
        if (left < property.size) return;  // a short file: OpenMesh's to report
        unsigned char bytes[8] = {};
        in.read(reinterpret_cast<char*>(bytes), static_cast<std::streamsize>(property.size));
        if (!in) return;
        left -= property.size;
        if (!property.list) continue;
        std::uintmax_t count = 0;
        for (std::uintmax_t b = 0; b < property.size; ++b) {
          const std::uintmax_t at = header.big_endian ? b : property.size - 1 - b;
          count = (count << 8) | bytes[at];
        }
        const bool negative = property.count_signed && (count >> (8 * property.size - 1)) != 0;
        if (negative || count > left / property.item_size) {
          throw InputError(path, element.line,
                           instance_name(element, i) + ": a list of " +
                               (negative ? "negative length" : std::to_string(count) + " items") +
                               ", but the rest of the file (" + std::to_string(left) +
                               " bytes) holds at most " +
                               std::to_string(left / property.item_size));
        }
        in.ignore(static_cast<std::streamsize>(count * property.item_size));
        left -= count * property.item_size;
      }
    }
  }
}

}  // namespace

bool PlyElement::has_list() const {
  for (const PlyProperty& property : property_types) {
    if (property.list) return true;
  }
  return false;
}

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
        header.big_endian = tokens[1] == "binary_big_endian";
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
      if (list && is_floating(tokens[2])) scan.fail("a list count must have an integer type");
      PlyProperty property;
      property.list = list;
      property.size = size;
      if (list) {
        property.count_signed = is_signed(tokens[2]);
        property.item_size = scalar_size(tokens[3]);
      }
      element.property_types.push_back(property);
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
  bool lists = false;
  for (const PlyElement& element : header.elements) lists = lists || element.has_list();
  if (lists && scan.bytes_left()) {
    if (header.ascii) {
      check_ascii_lists(header, scan, path);
    } else {
      // The scanner has read up to the end of the header line and no further.
      in.clear();
      in.seekg(static_cast<std::streamoff>(scan.bytes_read()));
      check_binary_lists(header, in, *scan.bytes_left(), path);
    }
  }
  return header;
}

}  // namespace tents::detail
