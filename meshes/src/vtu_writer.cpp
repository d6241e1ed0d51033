// VTK XML unstructured grids for ParaView: points padded to 3 components ((x, t, 0) or
// (x, y, t)), triangles or tetrahedra, per-point "slope" and per-cell "tent", "level",
// "group" and "slope_ratio" (for display: see slope_ratio below).
// Offsets and cell types follow from the counts and are generated at the end. As in Gmsh
// files, per-point "speed" and "metric" (n(n+1)/2 components) hold the cones a slope alone
// cannot, written only when some vertex needs them. The arrays are ASCII text or VTK's
// inline binary (format="binary": base64 of a UInt64 byte count and the little-endian
// values), both exact.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <ostream>
#include <vector>

#include "base64.hpp"
#include "streaming_writer.hpp"
#include "tents/number/error.hpp"

namespace tents::detail {
namespace {

enum Part { kPoints, kConnectivity, kSlopes, kSpeeds, kMetrics, kTents, kLevels, kGroups, kRatios };

// What the slope ratio of a cell needs of each vertex, in doubles.
struct VertexCone {
  std::array<double, 3> point;   // space coordinates, then the time
  double bound;                  // slope / speed
  std::array<double, 3> metric;  // packed M (identity when isotropic)
};

// The largest slope ratio over the simplex's faces whose space projection is not degenerate
// (a face of a tent pole, vertical, has none: it is non-causal by definition and left
// out): over each such face's vertices v, sqrt(g^T M_v g) / (slope_v / speed_v), g the
// face's time gradient. In doubles: a colour for ParaView, not a decision (the certifier
// decides causality exactly). 0 when every face is vertical.
double slope_ratio(int n, std::span<const long> ids, const std::vector<VertexCone>& vertices) {
  double largest = 0.0;
  for (int skip = 0; skip < n + 2; ++skip) {
    std::array<const VertexCone*, 3> face{};
    int k = 0;
    for (int i = 0; i < n + 2; ++i) {
      if (i != skip)
        face[static_cast<std::size_t>(k++)] =
            &vertices[static_cast<std::size_t>(ids[static_cast<std::size_t>(i)])];
    }
    std::array<double, 2> g{};
    if (n == 1) {
      const double dx = face[1]->point[0] - face[0]->point[0];
      if (dx == 0.0) continue;
      g[0] = (face[1]->point[1] - face[0]->point[1]) / dx;
    } else {
      const double a = face[1]->point[0] - face[0]->point[0],
                   b = face[1]->point[1] - face[0]->point[1];
      const double c = face[2]->point[0] - face[0]->point[0],
                   d = face[2]->point[1] - face[0]->point[1];
      const double det = a * d - b * c;
      if (det == 0.0) continue;
      const double r = face[1]->point[2] - face[0]->point[2],
                   q = face[2]->point[2] - face[0]->point[2];
      g = {(d * r - b * q) / det, (a * q - c * r) / det};
    }
    for (int i = 0; i <= n; ++i) {
      const auto& m = face[static_cast<std::size_t>(i)]->metric;
      const double quadratic =
          n == 1 ? m[0] * g[0] * g[0]
                 : m[0] * g[0] * g[0] + 2 * m[1] * g[0] * g[1] + m[2] * g[1] * g[1];
      largest = std::max(
          largest, std::sqrt(std::max(quadratic, 0.0)) / face[static_cast<std::size_t>(i)]->bound);
    }
  }
  return std::isfinite(largest) ? largest : std::numeric_limits<double>::max();
}

std::uint64_t bits_of(double value) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

class VtuWriter final : public StreamingWriter {
 public:
  VtuWriter(const std::string& path, int space_dimension, NumberStyle style, VtuEncoding encoding)
      : StreamingWriter(path, space_dimension,
                        {"points", "connectivity", "slopes", "speeds", "metrics", "tents", "levels",
                         "groups", "ratios"}),
        style_(style),
        binary_(encoding == VtuEncoding::base64) {}

 private:
  void write_vertex(long, std::span<const double> space_and_time, double slope, double speed,
                    std::span<const double> metric) override {
    line_.clear();
    for (std::size_t i = 0; i < 3; ++i) number(i < space_and_time.size() ? space_and_time[i] : 0.0);
    end_line(kPoints);
    const ConeDoubles cone = cone_doubles(slope, speed);
    number(cone.slope);
    end_line(kSlopes);
    number(cone.speed);
    end_line(kSpeeds);
    const int n = space_dimension();
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i <= j; ++i) {
        number(metric.empty() ? (i == j ? 1.0 : 0.0)
                              : metric[static_cast<std::size_t>(j * (j + 1) / 2 + i)]);
      }
    }
    end_line(kMetrics);
    VertexCone kept{{0.0, 0.0, 0.0}, slope / speed, {1.0, 0.0, 1.0}};
    std::copy(space_and_time.begin(), space_and_time.end(), kept.point.begin());
    std::copy(metric.begin(), metric.end(), kept.metric.begin());
    cones_.push_back(kept);
    any_speed_ = any_speed_ || cone.speed != 1.0;
    any_metric_ = any_metric_ || !metric.empty();
  }

  void write_simplex(long, std::span<const long> vertex_ids, long tent, long level) override {
    line_.clear();
    for (const long id : vertex_ids) integer(id);
    end_line(kConnectivity);
    integer(tent);
    end_line(kTents);
    integer(level);
    end_line(kLevels);
    number(slope_ratio(space_dimension(), vertex_ids, cones_));
    end_line(kRatios);
  }

  void write_group(long, long group) override {
    line_.clear();
    integer(group);
    end_line(kGroups);
  }

  // A value of the current line: text separated by blanks, or 8 little-endian bytes.
  void number(double value) {
    if (binary_) return append_little_endian(line_, bits_of(value), 8);
    if (!line_.empty()) line_ += ' ';
    append_exact(line_, value, style_);
  }
  void integer(long long value) {
    if (binary_) return append_little_endian(line_, static_cast<std::uint64_t>(value), 8);
    if (!line_.empty()) line_ += ' ';
    append_integer(line_, value);
  }
  void end_line(Part values) {
    if (!binary_) line_ += '\n';
    put(values, line_);
    line_.clear();
  }

  void write_file(std::ostream& out) override {
    const long cells = simplex_count();
    const long corners = space_dimension() + 2;
    const int cell_type = space_dimension() == 1 ? 5 : 10;  // VTK_TRIANGLE, VTK_TETRA
    const auto points = static_cast<std::uint64_t>(vertex_count());
    out << "<?xml version=\"1.0\"?>\n";
    if (binary_) {
      // header_type (the integer type of the byte counts) needs file version 1.0.
      out << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
             "header_type=\"UInt64\">\n";
    } else {
      out << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n";
    }
    out << "<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << vertex_count() << "\" NumberOfCells=\"" << cells
        << "\">\n";
    out << "<PointData Scalars=\"slope\">\n";
    array(out, "Float64", "slope", kSlopes, points);
    if (any_speed_) array(out, "Float64", "speed", kSpeeds, points);
    if (any_metric_) {
      const int n = space_dimension();
      const int packed = n * (n + 1) / 2;
      array(out, "Float64", "metric", kMetrics, points * static_cast<std::uint64_t>(packed),
            packed);
    }
    out << "</PointData>\n<CellData Scalars=\"tent\">\n";
    array(out, "Int64", "tent", kTents, static_cast<std::uint64_t>(cells));
    array(out, "Int64", "level", kLevels, static_cast<std::uint64_t>(cells));
    array(out, "Int64", "group", kGroups, static_cast<std::uint64_t>(cells));
    array(out, "Float64", "slope_ratio", kRatios, static_cast<std::uint64_t>(cells));
    out << "</CellData>\n<Points>\n";
    array(out, "Float64", nullptr, kPoints, 3 * points, 3);
    out << "</Points>\n<Cells>\n";
    array(out, "Int64", "connectivity", kConnectivity, static_cast<std::uint64_t>(cells * corners));
    open_array(out, "Int64", "offsets");
    if (binary_) {
      Base64Encoder encoder(out);
      std::string bytes;
      append_little_endian(bytes, static_cast<std::uint64_t>(cells) * 8, 8);
      for (long i = 1; i <= cells; ++i) {
        append_little_endian(bytes, static_cast<std::uint64_t>(corners * i), 8);
        if (bytes.size() >= 1 << 16) flush(encoder, &bytes);
      }
      flush(encoder, &bytes);
      encoder.finish();
      out << '\n';
    } else {
      for (long i = 1; i <= cells; ++i) out << corners * i << '\n';
    }
    out << "</DataArray>\n";
    open_array(out, "UInt8", "types");
    if (binary_) {
      Base64Encoder encoder(out);
      std::string bytes;
      append_little_endian(bytes, static_cast<std::uint64_t>(cells), 8);
      for (long i = 0; i < cells; ++i) {
        bytes += static_cast<char>(cell_type);
        if (bytes.size() >= 1 << 16) flush(encoder, &bytes);
      }
      flush(encoder, &bytes);
      encoder.finish();
      out << '\n';
    } else {
      for (long i = 0; i < cells; ++i) out << cell_type << '\n';
    }
    out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  }

  static void flush(Base64Encoder& encoder, std::string* bytes) {
    encoder.write(reinterpret_cast<const unsigned char*>(bytes->data()), bytes->size());
    bytes->clear();
  }

  void open_array(std::ostream& out, const char* type, const char* name, int components = 1) const {
    out << "<DataArray type=\"" << type << "\"";
    if (name != nullptr) out << " Name=\"" << name << "\"";
    if (components != 1) out << " NumberOfComponents=\"" << components << "\"";
    out << (binary_ ? " format=\"binary\">\n" : " format=\"ascii\">\n");
  }

  // `values`: the number of 8-byte values in the part (for the binary byte count).
  void array(std::ostream& out, const char* type, const char* name, Part part, std::uint64_t values,
             int components = 1) {
    open_array(out, type, name, components);
    if (binary_) {
      encode_part(out, part, values * 8);
      out << '\n';
    } else {
      append_part(part, out);
    }
    out << "</DataArray>\n";
  }

  // The part's bytes after their UInt64 count, as one base64 stream (VTK's layout for
  // uncompressed inline data).
  void encode_part(std::ostream& out, Part part, std::uint64_t bytes) {
    Base64Encoder encoder(out);
    std::string header;
    append_little_endian(header, bytes, 8);
    encoder.write(reinterpret_cast<const unsigned char*>(header.data()), header.size());
    std::ifstream in(part_path(part), std::ios::binary);
    std::string buffer(std::size_t{1} << 16, '\0');
    std::uint64_t copied = 0;
    while (in) {
      in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
      const auto got = static_cast<std::size_t>(in.gcount());
      encoder.write(reinterpret_cast<const unsigned char*>(buffer.data()), got);
      copied += got;
    }
    if (copied != bytes) {
      throw InputError(part_path(part), 0, "cannot read back the temporary part of the output");
    }
    encoder.finish();
  }

  NumberStyle style_;
  bool binary_;
  std::string line_;  // reused: no allocation per number
  bool any_speed_ = false;
  bool any_metric_ = false;
  // Every vertex, for the slope ratios: 56 bytes a vertex in 2D x TIME, held until the file
  // is written (ParaView holds far more of the file in memory to show it).
  std::vector<VertexCone> cones_;
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_vtu_writer(const std::string& path, int space_dimension,
                                                 NumberStyle style, VtuEncoding encoding) {
  return std::make_unique<VtuWriter>(path, space_dimension, style, encoding);
}

}  // namespace tents::detail
