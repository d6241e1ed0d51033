// Gmsh 4.1 ASCII space-time meshes: one node entity block and one element block (triangles
// for 1D x TIME with nodes (x, t, 0), tetrahedra for 2D x TIME with (x, y, t)), then views
// "slope" per node and "tent" and "level" per element, so the certifier reads the cones
// back. Cones that a slope alone cannot hold exactly add node views "speed" (a wave-speed
// cone whose slope / speed is not a double) and "metric" (anisotropic: n(n+1)/2 components,
// packed as in .stm), each written only when some vertex needs it.

#include <ostream>

#include "streaming_writer.hpp"

namespace tents::detail {
namespace {

enum Part { kCoordinates, kElements, kSlopes, kSpeeds, kMetrics, kTents, kLevels };

class GmshWriter final : public StreamingWriter {
 public:
  GmshWriter(const std::string& path, int space_dimension, NumberStyle style)
      : StreamingWriter(
            path, space_dimension,
            {"coordinates", "elements", "slopes", "speeds", "metrics", "tents", "levels"}),
        style_(style) {}

 private:
  void write_vertex(long id, std::span<const double> space_and_time, double slope, double speed,
                    std::span<const double> metric) override {
    line_.clear();
    for (std::size_t i = 0; i < space_and_time.size(); ++i) {
      if (i > 0) line_ += ' ';
      append_exact(line_, space_and_time[i], style_);
    }
    if (space_and_time.size() < 3) line_ += " 0";  // (x, t) becomes (x, t, 0)
    line_ += '\n';
    put(kCoordinates, line_);
    const ConeDoubles cone = cone_doubles(slope, speed);
    node_line(id, cone.slope, kSlopes);
    node_line(id, cone.speed, kSpeeds);
    line_.clear();
    append_integer(line_, id + 1);
    line_ += ' ';
    append_metric(line_, space_dimension(), metric, style_);
    line_ += '\n';
    put(kMetrics, line_);
    any_speed_ = any_speed_ || cone.speed != 1.0;
    any_metric_ = any_metric_ || !metric.empty();
  }

  void write_simplex(long id, std::span<const long> vertex_ids, long tent, long level) override {
    std::ostream& out = part(kElements);
    out << id + 1;
    for (const long vertex : vertex_ids) out << ' ' << vertex + 1;
    out << '\n';
    part(kTents) << id + 1 << ' ' << tent << '\n';
    part(kLevels) << id + 1 << ' ' << level << '\n';
  }

  void write_file(std::ostream& out) override {
    const long nodes = vertex_count();
    const long elements = simplex_count();
    const int entity_dimension = space_dimension() + 1;
    const int element_type = space_dimension() == 1 ? 2 : 4;  // triangle, tetrahedron
    out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";

    out << "$Nodes\n";
    if (nodes == 0) {
      out << "0 0 0 0\n";
    } else {
      out << "1 " << nodes << " 1 " << nodes << '\n';
      out << entity_dimension << " 1 0 " << nodes << '\n';
      for (long tag = 1; tag <= nodes; ++tag) out << tag << '\n';
      append_part(kCoordinates, out);
    }
    out << "$EndNodes\n";

    out << "$Elements\n";
    if (elements == 0) {
      out << "0 0 0 0\n";
    } else {
      out << "1 " << elements << " 1 " << elements << '\n';
      out << entity_dimension << " 1 " << element_type << ' ' << elements << '\n';
      append_part(kElements, out);
    }
    out << "$EndElements\n";

    if (nodes > 0) write_view(out, "NodeData", "slope", nodes, kSlopes);
    if (nodes > 0 && any_speed_) write_view(out, "NodeData", "speed", nodes, kSpeeds);
    if (nodes > 0 && any_metric_) {
      const int n = space_dimension();
      write_view(out, "NodeData", "metric", nodes, kMetrics, n * (n + 1) / 2);
    }
    if (elements > 0) {
      write_view(out, "ElementData", "tent", elements, kTents);
      write_view(out, "ElementData", "level", elements, kLevels);
    }
  }

  // One string tag (the name), one real tag (time 0), three integer tags (time step 0, the
  // number of components, the number of entries).
  void write_view(std::ostream& out, const char* section, const char* name, long entries,
                  Part values, int components = 1) {
    out << '$' << section << "\n1\n\"" << name << "\"\n1\n0\n3\n0\n"
        << components << '\n'
        << entries << '\n';
    append_part(values, out);
    out << "$End" << section << '\n';
  }

  void node_line(long id, double value, Part values) {
    line_.clear();
    append_integer(line_, id + 1);
    line_ += ' ';
    append_exact(line_, value, style_);
    line_ += '\n';
    put(values, line_);
  }

  NumberStyle style_;
  std::string line_;  // reused: no allocation per number
  bool any_speed_ = false;
  bool any_metric_ = false;
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_gmsh_writer(const std::string& path, int space_dimension,
                                                  NumberStyle style) {
  return std::make_unique<GmshWriter>(path, space_dimension, style);
}

}  // namespace tents::detail
