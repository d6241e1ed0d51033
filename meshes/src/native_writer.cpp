// Native .stm space-time meshes (formats.md), any space dimension: vertices (x_1..x_n t),
// simplices (n + 2 ids), then the per-vertex slopes and the tent id of each simplex.

#include <ostream>

#include "streaming_writer.hpp"

namespace tents::detail {
namespace {

enum Part { kVertices, kSimplices, kSlopes, kMetrics, kTents };

class NativeWriter final : public StreamingWriter {
 public:
  NativeWriter(const std::string& path, int space_dimension, NumberStyle style)
      : StreamingWriter(path, space_dimension,
                        {"vertices", "simplices", "slopes", "metrics", "tents"}),
        style_(style) {}

 private:
  void write_vertex(long, std::span<const double> space_and_time, double slope, double speed,
                    std::span<const double> metric) override {
    line_.clear();
    for (std::size_t i = 0; i < space_and_time.size(); ++i) {
      if (i > 0) line_ += ' ';
      append_exact(line_, space_and_time[i], style_);
    }
    line_ += '\n';
    put(kVertices, line_);
    line_.clear();
    append_slope(line_, slope, speed, style_);
    line_ += '\n';
    put(kSlopes, line_);
    // Isotropic vertices of a mesh that has anisotropic ones get the identity metric.
    line_.clear();
    append_metric(line_, space_dimension(), metric, style_);
    line_ += '\n';
    put(kMetrics, line_);
    any_metric_ = any_metric_ || !metric.empty();
  }

  void write_simplex(long, std::span<const long> vertex_ids, long tent, long) override {
    line_.clear();
    for (std::size_t i = 0; i < vertex_ids.size(); ++i) {
      if (i > 0) line_ += ' ';
      append_integer(line_, vertex_ids[i]);
    }
    line_ += '\n';
    put(kSimplices, line_);
    line_.clear();
    append_integer(line_, tent);
    line_ += '\n';
    put(kTents, line_);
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

  NumberStyle style_;
  std::string line_;  // reused: no allocation per number
  bool any_metric_ = false;
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_native_writer(const std::string& path, int space_dimension,
                                                    NumberStyle style) {
  return std::make_unique<NativeWriter>(path, space_dimension, style);
}

}  // namespace tents::detail
