// Native .stm space-time meshes (formats.md), any space dimension: vertices (x_1..x_n t),
// simplices (n + 2 ids), then the per-vertex slopes and the tent id of each simplex.
// Lines are formatted straight into the parts' buffers: a large slab writes millions of
// them, and the file costs little next to the pitch only if a line costs a few copies.

#include <bit>
#include <charconv>
#include <cstdint>
#include <ostream>

#include "exact_text_cache.hpp"
#include "streaming_writer.hpp"

namespace tents::detail {
namespace {

enum Part { kVertices, kSimplices, kSlopes, kMetrics, kTents };

// Room for one id and the separator after it: 19 digits, a sign, a space.
constexpr std::size_t kIdBytes = 21;

char* put_integer(char* at, long value) {
  return std::to_chars(at, at + kIdBytes, value).ptr;
}

class NativeWriter final : public StreamingWriter {
 public:
  NativeWriter(const std::string& path, int space_dimension, NumberStyle style)
      : StreamingWriter(path, space_dimension,
                        {"vertices", "simplices", "slopes", "metrics", "tents"}),
        style_(style),
        numbers_(style) {
    append_metric(identity_line_, space_dimension, {}, style_);
    identity_line_ += '\n';
  }

 private:
  void write_vertex(long id, std::span<const double> space_and_time, double slope, double speed,
                    std::span<const double> metric) override {
    FileOutput& vertices = part_bytes(kVertices);
    for (std::size_t i = 0; i < space_and_time.size(); ++i) {
      if (i > 0) vertices.put(' ');
      const std::string_view text = numbers_.text(space_and_time[i]);
      vertices.write(text.data(), text.size());
    }
    vertices.put('\n');
    write_slope(slope, speed);
    write_metric(id, metric);
  }

  // Slopes seldom change from one vertex to the next (a constant field has one).
  void write_slope(double slope, double speed) {
    const auto slope_bits = std::bit_cast<std::uint64_t>(slope);
    const auto speed_bits = std::bit_cast<std::uint64_t>(speed);
    if (slope_line_.empty() || slope_bits != slope_bits_ || speed_bits != speed_bits_) {
      slope_line_.clear();
      append_slope(slope_line_, slope, speed, style_);
      slope_line_ += '\n';
      slope_bits_ = slope_bits;
      speed_bits_ = speed_bits;
    }
    put(kSlopes, slope_line_);
  }

  // The metrics section exists only when some vertex is anisotropic, so its lines are
  // written from the first such vertex on, the isotropic vertices before it as identities.
  void write_metric(long id, std::span<const double> metric) {
    if (metric.empty() && !any_metric_) return;
    if (!any_metric_) {
      for (long v = 0; v < id; ++v) put(kMetrics, identity_line_);
      any_metric_ = true;
    }
    if (metric.empty()) return put(kMetrics, identity_line_);
    line_.clear();
    append_metric(line_, space_dimension(), metric, style_);
    line_ += '\n';
    put(kMetrics, line_);
  }

  void write_simplex(long, std::span<const long> vertex_ids, long tent, long) override {
    FileOutput& simplices = part_bytes(kSimplices);
    char* at = simplices.reserve(vertex_ids.size() * kIdBytes);
    for (std::size_t i = 0; i < vertex_ids.size(); ++i) {
      if (i > 0) *at++ = ' ';
      at = put_integer(at, vertex_ids[i]);
    }
    *at++ = '\n';
    simplices.commit(at);
    FileOutput& tents = part_bytes(kTents);
    at = put_integer(tents.reserve(kIdBytes), tent);
    *at++ = '\n';
    tents.commit(at);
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
  ExactTextCache numbers_;
  std::string line_;  // reused: no allocation per number
  std::string identity_line_;
  std::string slope_line_;  // the last vertex's, for (slope_bits_, speed_bits_)
  std::uint64_t slope_bits_ = 0;
  std::uint64_t speed_bits_ = 0;
  bool any_metric_ = false;
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_native_writer(const std::string& path, int space_dimension,
                                                    NumberStyle style) {
  return std::make_unique<NativeWriter>(path, space_dimension, style);
}

}  // namespace tents::detail
