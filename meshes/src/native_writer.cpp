// Native .stm space-time meshes (formats.md), any space dimension: vertices (x_1..x_n t),
// simplices (n + 2 ids), then the per-vertex slopes and the tent id of each simplex.

#include <ostream>

#include "streaming_writer.hpp"
#include "tents/number/format.hpp"

namespace tents::detail {
namespace {

enum Part { kVertices, kSimplices, kSlopes, kMetrics, kTents };

class NativeWriter final : public StreamingWriter {
 public:
  NativeWriter(const std::string& path, int space_dimension)
      : StreamingWriter(path, space_dimension,
                        {"vertices", "simplices", "slopes", "metrics", "tents"}) {}

 private:
  void write_vertex(long, std::span<const double> space_and_time, double slope, double speed,
                    std::span<const double> metric) override {
    std::ostream& out = part(kVertices);
    for (std::size_t i = 0; i < space_and_time.size(); ++i) {
      if (i > 0) out << ' ';
      out << exact_decimal(space_and_time[i]);
    }
    out << '\n';
    part(kSlopes) << slope_text(slope, speed) << '\n';
    // Isotropic vertices of a mesh that has anisotropic ones get the identity metric.
    part(kMetrics) << metric_text(space_dimension(), metric) << '\n';
    any_metric_ = any_metric_ || !metric.empty();
  }
  bool any_metric_ = false;

  void write_simplex(long, std::span<const long> vertex_ids, long tent, long) override {
    std::ostream& out = part(kSimplices);
    for (std::size_t i = 0; i < vertex_ids.size(); ++i) {
      if (i > 0) out << ' ';
      out << vertex_ids[i];
    }
    out << '\n';
    part(kTents) << tent << '\n';
  }

  void write_file(std::ostream& out) override {
    out << "tents-spacetime 1\ndimension " << space_dimension() << '\n';
    out << "vertices " << vertex_count() << '\n';
    append_part(kVertices, out);
    out << "simplices " << simplex_count() << '\n';
    append_part(kSimplices, out);
    out << "slopes " << vertex_count() << '\n';
    append_part(kSlopes, out);
    if (any_metric_) {
      out << "metrics " << vertex_count() << '\n';
      append_part(kMetrics, out);
    }
    out << "tents " << simplex_count() << '\n';
    append_part(kTents, out);
  }
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_native_writer(const std::string& path, int space_dimension) {
  return std::make_unique<NativeWriter>(path, space_dimension);
}

}  // namespace tents::detail
