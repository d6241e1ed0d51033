// VTK XML unstructured grids (.vtu) with ASCII or inline binary (base64) data arrays as
// space-time meshes: Points, Cells (connectivity, offsets, types), optional PointData
// "slope" (with "speed" and "metric" where tents' writer needs them to hold a cone exactly)
// and CellData "tent". Binary values are read exactly (a Float64 is the double its bytes
// are). Appended and compressed data are rejected.

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "base64.hpp"
#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "vtk_cells.hpp"
#include "xml_scanner.hpp"

namespace tents {
namespace {

using detail::XmlScanner;
using detail::XmlTag;

class VtuParser {
 public:
  VtuParser(std::istream& in, const std::string& name) : scan_(in, name) {}

  SpaceTimeMeshData parse() {
    XmlTag tag;
    bool seen_file = false;
    while (scan_.next_tag(&tag)) {
      if (tag.closing) {
        if (open_.empty() || open_.back() != tag.name) {
          scan_.fail("unexpected </" + tag.name + ">");
        }
        open_.pop_back();
        continue;
      }
      if (tag.name == "VTKFile") {
        const std::string type = tag.attribute("type");
        if (type != "UnstructuredGrid") {
          scan_.fail("VTK XML type " + detail::quoted(type) +
                     " is not supported (expected UnstructuredGrid)");
        }
        seen_file = true;
        file_tag(tag);
      } else if (tag.name == "AppendedData") {
        scan_.fail("appended VTU data is not supported; write ASCII data arrays");
      } else if (tag.name == "Piece") {
        piece(tag);
      } else if (tag.name == "DataArray") {
        data_array(tag);
        continue;
      }
      if (!tag.self_closing) open_.push_back(tag.name);
    }
    if (!seen_file) scan_.fail("not a VTK XML file: no <VTKFile> element");
    if (!open_.empty()) scan_.fail("unexpected end of file in <" + open_.back() + ">");
    return assemble();
  }

 private:
  const std::string& file() const { return scan_.name(); }

  void file_tag(const XmlTag& tag) {
    const std::string header = tag.attribute("header_type", "UInt32");
    if (header == "UInt64") {
      header_bytes_ = 8;
    } else if (header != "UInt32") {
      scan_.fail("header_type " + detail::quoted(header) + " is not UInt32 or UInt64");
    }
    const std::string order = tag.attribute("byte_order", "LittleEndian");
    if (order != "LittleEndian" && order != "BigEndian") {
      scan_.fail("byte_order " + detail::quoted(order) + " is not LittleEndian or BigEndian");
    }
    big_endian_ = order == "BigEndian";
    if (!tag.attribute("compressor").empty()) {
      scan_.fail("compressed VTU data is not supported; write uncompressed binary or ASCII");
    }
  }

  // A binary DataArray's values, decoded: the base64 text up to the next tag, less its
  // byte-count header, and the size and kind of its type.
  struct BinaryValues {
    std::string bytes;
    std::size_t size = 8;  // bytes per value
    char kind = 'f';       // f(loat), i(nt), u(nsigned)
    long line = 0;
    std::size_t count() const { return bytes.size() / size; }
  };

  BinaryValues binary_values(const XmlTag& tag) {
    BinaryValues out;
    out.line = tag.line;
    const std::string type = tag.attribute("type");
    static const std::map<std::string, std::pair<std::size_t, char>> kTypes = {
        {"Float64", {8, 'f'}}, {"Float32", {4, 'f'}}, {"Int64", {8, 'i'}},  {"Int32", {4, 'i'}},
        {"Int16", {2, 'i'}},   {"Int8", {1, 'i'}},    {"UInt64", {8, 'u'}}, {"UInt32", {4, 'u'}},
        {"UInt16", {2, 'u'}},  {"UInt8", {1, 'u'}}};
    const auto found = kTypes.find(type);
    if (found == kTypes.end()) {
      throw InputError(file(), tag.line,
                       "binary DataArray type " + detail::quoted(type) + " is not supported");
    }
    out.size = found->second.first;
    out.kind = found->second.second;
    detail::Base64Decoder decoder;
    std::string chunk;
    while (scan_.next_text_chunk(&chunk, std::size_t{1} << 16)) {
      if (!decoder.decode(chunk, out.bytes)) {
        throw InputError(file(), tag.line, "binary DataArray: not base64 data");
      }
    }
    if (!decoder.complete()) {
      throw InputError(file(), tag.line,
                       "binary DataArray: the base64 data ends inside a group of four characters");
    }
    if (out.bytes.size() < header_bytes_) {
      throw InputError(file(), tag.line, "binary DataArray shorter than its byte count header");
    }
    const std::uint64_t announced = unsigned_at(out.bytes, 0, header_bytes_);
    const std::uint64_t held = out.bytes.size() - header_bytes_;
    if (announced != held || held % out.size != 0) {
      throw InputError(file(), tag.line,
                       "binary DataArray announces " + std::to_string(announced) +
                           " bytes but holds " + std::to_string(held) + " (values of " +
                           std::to_string(out.size) + " bytes each)");
    }
    out.bytes.erase(0, header_bytes_);
    return out;
  }

  std::uint64_t unsigned_at(const std::string& bytes, std::size_t at, std::size_t size) const {
    std::uint64_t value = 0;
    for (std::size_t k = 0; k < size; ++k) {
      const std::size_t byte = big_endian_ ? k : size - 1 - k;
      value = (value << 8) | static_cast<unsigned char>(bytes[at + byte]);
    }
    return value;
  }

  // Value i exactly; `what` names it for messages.
  Rational binary_number(const BinaryValues& values, std::size_t i, const std::string& what) {
    const std::uint64_t bits = unsigned_at(values.bytes, i * values.size, values.size);
    if (values.kind == 'u') return Rational(Integer(bits));
    if (values.kind == 'i') return Rational(signed_value(bits, values.size));
    double value = 0.0;
    if (values.size == 8) {
      std::memcpy(&value, &bits, sizeof value);
    } else {
      float single = 0.0f;
      const auto low = static_cast<std::uint32_t>(bits);
      std::memcpy(&single, &low, sizeof single);
      value = single;
    }
    if (std::isnan(value)) throw InputError(file(), values.line, "NaN is not a " + what);
    if (std::isinf(value)) throw InputError(file(), values.line, "infinity is not a " + what);
    return Rational(value);
  }

  static long long signed_value(std::uint64_t bits, std::size_t size) {
    if (size < 8 && (bits >> (8 * size - 1)) != 0) bits |= ~std::uint64_t{0} << (8 * size);
    return static_cast<long long>(bits);
  }

  // Value i of an integer array: a non-negative integer.
  long long binary_integer(const BinaryValues& values, std::size_t i) {
    if (values.kind == 'f') {
      throw InputError(file(), values.line, "binary Cells arrays must have an integer type");
    }
    const std::uint64_t bits = unsigned_at(values.bytes, i * values.size, values.size);
    const long long value =
        values.kind == 'i' ? signed_value(bits, values.size) : static_cast<long long>(bits);
    if (value < 0 || (values.kind == 'u' && bits > std::numeric_limits<long long>::max())) {
      throw InputError(file(), values.line,
                       "integer " + std::to_string(value) + " out of range in a Cells array");
    }
    return value;
  }

  void piece(const XmlTag& tag) {
    if (point_count_) scan_.fail("more than one Piece is not supported");
    point_count_ = count_attribute(tag, "NumberOfPoints");
    cell_count_ = count_attribute(tag, "NumberOfCells");
    piece_line_ = tag.line;
    // A point is 3 numbers; a cell at least an offset and a type.
    detail::ByteBudget budget(scan_.bytes_left());
    budget.take(*point_count_, 6, "points (NumberOfPoints)", file(), tag.line);
    budget.take(*cell_count_, 4, "cells (NumberOfCells)", file(), tag.line);
    if (*point_count_ > static_cast<std::size_t>(detail::kMaxVertices)) {
      scan_.fail("too many points");
    }
  }

  std::size_t count_attribute(const XmlTag& tag, const std::string& key) {
    const auto found = tag.attributes.find(key);
    if (found == tag.attributes.end()) scan_.fail("<" + tag.name + "> needs " + key);
    // parse_count would say "not an integer: ''": it quotes nothing and names no attribute.
    if (found->second.empty()) {
      throw InputError(file(), tag.line,
                       "<" + tag.name + "> " + key + " is empty, expected a count");
    }
    return detail::parse_count(found->second, key, file(), tag.line);
  }

  // Reads one DataArray according to where it sits; unknown arrays are skipped.
  void data_array(const XmlTag& tag) {
    const std::string format = tag.attribute("format", "ascii");
    if (format != "ascii" && format != "binary") {
      scan_.fail("DataArray format " + detail::quoted(format) +
                 " is not supported; write ASCII or inline binary (format=\"ascii\" or "
                 "\"binary\")");
    }
    binary_ = format == "binary";
    const std::string parent = open_.empty() ? "" : open_.back();
    const std::string name = tag.attribute("Name");
    if (!point_count_ && (parent == "Points" || parent == "Cells" || parent == "PointData" ||
                          parent == "CellData")) {
      scan_.fail("DataArray outside a <Piece>");
    }
    if (!tag.self_closing) {
      array_lines_[parent + "/" + name] = tag.line;
      if (parent == "Points") {
        points(tag);
      } else if (parent == "Cells" && name == "connectivity") {
        integers(tag, &cells_.connectivity, &cells_.connectivity_lines, &has_connectivity_);
      } else if (parent == "Cells" && name == "offsets") {
        integers(tag, &offsets_, nullptr, &has_offsets_);
      } else if (parent == "Cells" && name == "types") {
        integers(tag, &cells_.types, &cells_.type_lines, &has_types_);
      } else if (parent == "PointData" && name == "slope") {
        values(name, tag, &slopes_);
      } else if (parent == "PointData" && name == "speed") {
        values(name, tag, &speeds_);
      } else if (parent == "PointData" && name == "metric") {
        values(name, tag, &metrics_, true);
      } else if (parent == "CellData" && (name == "tent" || name == "tentnumber")) {
        values(name, tag, &tents_);
      }
      XmlTag end;
      if (!scan_.next_tag(&end) || !end.closing || end.name != "DataArray") {
        scan_.fail("expected </DataArray>");
      }
    } else if (parent == "Points" || parent == "Cells") {
      scan_.fail("empty DataArray in <" + parent + ">");
    }
  }

  void points(const XmlTag& tag) {
    if (!points_.points.empty()) scan_.fail("more than one Points array");
    if (tag.attribute("NumberOfComponents", "1") != "3") {
      scan_.fail("Points must have NumberOfComponents=\"3\"");
    }
    points_.points.reserve(detail::capped_reserve(*point_count_));
    std::array<Rational, 3> point;
    int axis = 0;
    const auto add = [&](Rational value, long line) {
      point[axis] = std::move(value);
      if (axis == 0) points_.lines.push_back(line);
      if (++axis == 3) {
        points_.points.push_back(std::move(point));
        axis = 0;
      }
    };
    if (binary_) {
      const BinaryValues values = binary_values(tag);
      for (std::size_t i = 0; i < values.count(); ++i) {
        add(binary_number(values, i, "coordinate"), values.line);
      }
    } else {
      std::string token;
      while (scan_.next_text_token(&token)) {
        add(detail::parse_number(token, "coordinate", file(), scan_.line()), scan_.line());
      }
    }
    if (axis != 0 || points_.points.size() != *point_count_) {
      scan_.fail("Points holds " + std::to_string(3 * points_.points.size() + axis) +
                 " numbers, expected " + std::to_string(3 * *point_count_));
    }
  }

  void integers(const XmlTag& tag, std::vector<long long>* out, std::vector<long>* lines,
                bool* seen) {
    if (*seen) scan_.fail("duplicate Cells array");
    *seen = true;
    if (binary_) {
      const BinaryValues values = binary_values(tag);
      out->reserve(values.count());
      for (std::size_t i = 0; i < values.count(); ++i) {
        out->push_back(binary_integer(values, i));
        if (lines != nullptr) lines->push_back(values.line);
      }
      return;
    }
    std::string token;
    while (scan_.next_text_token(&token)) {
      out->push_back(detail::parse_integer(
          token, "integer", 0, std::numeric_limits<long long>::max(), file(), scan_.line()));
      if (lines != nullptr) lines->push_back(scan_.line());
    }
  }

  // `several`: the array may have up to 6 components (a metric; checked against the
  // dimension in assemble()).
  void values(const std::string& name, const XmlTag& tag, std::optional<detail::VtkValues>* out,
              bool several = false) {
    if (*out) scan_.fail("more than one array " + detail::quoted(name));
    const std::string components = tag.attribute("NumberOfComponents", "1");
    if (!several && components != "1") {
      scan_.fail("array " + detail::quoted(name) + " must have 1 component");
    }
    if (several) {
      if (components.size() != 1 || components[0] < '1' || components[0] > '6') {
        scan_.fail("array " + detail::quoted(name) + " must have 1 to 6 components");
      }
      metric_components_ = static_cast<std::size_t>(components[0] - '0');
    }
    detail::VtkValues array;
    if (binary_) {
      const BinaryValues binary = binary_values(tag);
      for (std::size_t i = 0; i < binary.count(); ++i) {
        array.values.push_back(binary_number(binary, i, name));
        array.lines.push_back(binary.line);
      }
      *out = std::move(array);
      return;
    }
    std::string token;
    while (scan_.next_text_token(&token)) {
      array.values.push_back(detail::parse_number(token, name, file(), scan_.line()));
      array.lines.push_back(scan_.line());
    }
    *out = std::move(array);
  }

  // The line where the array `parent/name` starts (the Piece when there is none).
  long line_of(const std::string& array) const {
    const auto found = array_lines_.find(array);
    return found == array_lines_.end() ? piece_line_ : found->second;
  }

  void check_size(std::size_t got, std::size_t expected, const char* what, long line) {
    if (got != expected) {
      throw InputError(file(), line,
                       std::string(what) + " has " + std::to_string(got) + " values, expected " +
                           std::to_string(expected));
    }
  }

  SpaceTimeMeshData assemble() {
    if (!point_count_) scan_.fail("no <Piece> in the file");
    if (points_.points.empty() && *point_count_ > 0) scan_.fail("no Points array");
    if (!has_connectivity_ || !has_offsets_ || !has_types_) {
      scan_.fail("<Cells> needs connectivity, offsets and types arrays");
    }
    const long offsets_line = line_of("Cells/offsets");
    check_size(offsets_.size(), *cell_count_, "Cells offsets", offsets_line);
    check_size(cells_.types.size(), *cell_count_, "Cells types", line_of("Cells/types"));
    // VTU offsets are the cell ends; VtkCells wants the starts too.
    for (const long long end : offsets_) {
      const auto offset = static_cast<std::size_t>(end);
      if (offset < cells_.offsets.back() || offset > cells_.connectivity.size()) {
        throw InputError(file(), offsets_line,
                         "Cells offsets must increase up to the connectivity size");
      }
      cells_.offsets.push_back(offset);
    }
    if (cells_.offsets.back() != cells_.connectivity.size()) {
      throw InputError(file(), offsets_line, "the last offset must equal the connectivity size");
    }
    cells_.types_line = line_of("Cells/types");
    SpaceTimeMeshData mesh;
    const auto kept = detail::assemble_vtk_mesh(std::move(points_), cells_, file(), &mesh);
    if (slopes_) {
      check_size(slopes_->values.size(), *point_count_, "PointData \"slope\"",
                 line_of("PointData/slope"));
      mesh.slopes = detail::vtk_slopes(std::move(*slopes_), file());
    }
    if (speeds_) {
      // slope / speed exactly: a wave-speed slope 1/3 is stored as slope 1, speed 3.
      const long speed_line = line_of("PointData/speed");
      if (!mesh.slopes)
        throw InputError(file(), speed_line, "PointData \"speed\" without \"slope\"");
      check_size(speeds_->values.size(), *point_count_, "PointData \"speed\"", speed_line);
      for (std::size_t i = 0; i < speeds_->values.size(); ++i) {
        if (speeds_->values[i] <= 0) {
          throw InputError(file(), speeds_->lines[i], "speed must be positive");
        }
        (*mesh.slopes)[i] /= speeds_->values[i];
      }
    }
    if (metrics_) {
      const int n = mesh.space_dimension;
      const auto packed = static_cast<std::size_t>(n * (n + 1) / 2);
      const long metric_line = line_of("PointData/metric");
      if (!mesh.slopes) {
        throw InputError(file(), metric_line, "PointData \"metric\" without \"slope\"");
      }
      if (metric_components_ != packed) {
        throw InputError(file(), metric_line,
                         "PointData \"metric\" has " + std::to_string(metric_components_) +
                             " components; a " + std::to_string(n) + "D metric has " +
                             std::to_string(packed));
      }
      check_size(metrics_->values.size(), *point_count_ * packed, "PointData \"metric\"",
                 metric_line);
      mesh.metrics = std::move(metrics_->values);
    }
    if (tents_) {
      check_size(
          tents_->values.size(), *cell_count_, "CellData \"tent\"",
          line_of(array_lines_.count("CellData/tent") ? "CellData/tent" : "CellData/tentnumber"));
      mesh.tents = detail::vtk_tents(*tents_, kept, file());
    }
    return mesh;
  }

  XmlScanner scan_;
  std::size_t header_bytes_ = 4;  // binary byte counts: UInt32 unless header_type says UInt64
  bool big_endian_ = false;
  bool binary_ = false;            // the current DataArray is format="binary"
  std::vector<std::string> open_;  // the elements enclosing the current position
  std::optional<std::size_t> point_count_;
  std::optional<std::size_t> cell_count_;
  long piece_line_ = 0;
  std::map<std::string, long> array_lines_;  // "parent/Name" -> line of its <DataArray>
  detail::VtkPoints points_;
  detail::VtkCells cells_;
  std::vector<long long> offsets_;
  bool has_connectivity_ = false;
  bool has_offsets_ = false;
  bool has_types_ = false;
  std::optional<detail::VtkValues> slopes_;
  std::optional<detail::VtkValues> speeds_;
  std::optional<detail::VtkValues> metrics_;
  std::size_t metric_components_ = 1;
  std::optional<detail::VtkValues> tents_;
};

}  // namespace

SpaceTimeMeshData read_spacetime_vtu(std::istream& in, const std::string& name) {
  return VtuParser(in, name).parse();
}

}  // namespace tents
