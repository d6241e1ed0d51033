// VTK XML unstructured grids with ASCII data, for ParaView: points padded to 3 components
// ((x, t, 0) or (x, y, t)), triangles or tetrahedra, per-point "slope" and per-cell "tent"
// and "level". Offsets and cell types follow from the counts and are generated at the end.
// As in Gmsh files, per-point "speed" and "metric" (n(n+1)/2 components) hold the cones a
// slope alone cannot, written only when some vertex needs them.

#include <ostream>

#include "streaming_writer.hpp"
#include "tents/number/format.hpp"

namespace tents::detail {
namespace {

enum Part { kPoints, kConnectivity, kSlopes, kSpeeds, kMetrics, kTents, kLevels };

class VtuWriter final : public StreamingWriter {
 public:
  VtuWriter(const std::string& path, int space_dimension)
      : StreamingWriter(
            path, space_dimension,
            {"points", "connectivity", "slopes", "speeds", "metrics", "tents", "levels"}) {}

 private:
  void write_vertex(long, std::span<const double> space_and_time, double slope, double speed,
                    std::span<const double> metric) override {
    std::ostream& out = part(kPoints);
    for (std::size_t i = 0; i < space_and_time.size(); ++i) {
      if (i > 0) out << ' ';
      out << exact_decimal(space_and_time[i]);
    }
    if (space_and_time.size() < 3) out << " 0";
    out << '\n';
    const ConeText cone = cone_text(slope, speed);
    part(kSlopes) << cone.slope << '\n';
    part(kSpeeds) << cone.speed << '\n';
    part(kMetrics) << metric_text(space_dimension(), metric) << '\n';
    any_speed_ = any_speed_ || cone.speed != "1";
    any_metric_ = any_metric_ || !metric.empty();
  }

  void write_simplex(long, std::span<const long> vertex_ids, long tent, long level) override {
    std::ostream& out = part(kConnectivity);
    for (std::size_t i = 0; i < vertex_ids.size(); ++i) {
      if (i > 0) out << ' ';
      out << vertex_ids[i];
    }
    out << '\n';
    part(kTents) << tent << '\n';
    part(kLevels) << level << '\n';
  }

  void write_file(std::ostream& out) override {
    const long cells = simplex_count();
    const long corners = space_dimension() + 2;
    const int cell_type = space_dimension() == 1 ? 5 : 10;  // VTK_TRIANGLE, VTK_TETRA
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<UnstructuredGrid>\n"
        << "<Piece NumberOfPoints=\"" << vertex_count() << "\" NumberOfCells=\"" << cells
        << "\">\n";
    out << "<PointData Scalars=\"slope\">\n";
    array(out, "Float64", "slope", kSlopes);
    if (any_speed_) array(out, "Float64", "speed", kSpeeds);
    if (any_metric_) {
      const int n = space_dimension();
      array(out, "Float64", "metric", kMetrics, n * (n + 1) / 2);
    }
    out << "</PointData>\n<CellData Scalars=\"tent\">\n";
    array(out, "Int64", "tent", kTents);
    array(out, "Int64", "level", kLevels);
    out << "</CellData>\n<Points>\n"
        << "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
    append_part(kPoints, out);
    out << "</DataArray>\n</Points>\n<Cells>\n";
    array(out, "Int64", "connectivity", kConnectivity);
    open_array(out, "Int64", "offsets");
    for (long i = 1; i <= cells; ++i) out << corners * i << '\n';
    out << "</DataArray>\n";
    open_array(out, "UInt8", "types");
    for (long i = 0; i < cells; ++i) out << cell_type << '\n';
    out << "</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  }

  static void open_array(std::ostream& out, const char* type, const char* name,
                         int components = 1) {
    out << "<DataArray type=\"" << type << "\" Name=\"" << name << "\"";
    if (components != 1) out << " NumberOfComponents=\"" << components << "\"";
    out << " format=\"ascii\">\n";
  }

  void array(std::ostream& out, const char* type, const char* name, Part values,
             int components = 1) {
    open_array(out, type, name, components);
    append_part(values, out);
    out << "</DataArray>\n";
  }

  bool any_speed_ = false;
  bool any_metric_ = false;
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_vtu_writer(const std::string& path, int space_dimension) {
  return std::make_unique<VtuWriter>(path, space_dimension);
}

}  // namespace tents::detail
