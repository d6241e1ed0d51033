// Native .stm space-time meshes (formats.md), any space dimension: vertices (x_1..x_n t),
// simplices (n + 2 ids), then the per-vertex slopes and the tent id of each simplex.
// Lines are formatted straight into the parts' buffers: a large slab writes millions of
// them, and the file costs little next to the pitch only if a line costs a few copies.

#include <array>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <ostream>

#include "exact_text_cache.hpp"
#include "streaming_writer.hpp"

namespace tents::detail {
namespace {

enum Part { kVertices, kSimplices, kSlopes, kMetrics, kTents };

// The decimal text of recently written ids: a tent's simplices share their apex and most of
// their front vertices, and neighbouring tents share the rest, so most ids of a simplex
// line were written a moment ago; the tent id is the same for all of a tent's simplices.
class IdTexts {
 public:
  // Room a put needs at `at` (a fixed-size copy), more than the 20 characters of any long.
  static constexpr std::size_t kRoom = 24;

  char* put(char* at, long id) {
    Entry& entry = entries_[static_cast<std::size_t>(id) & (kEntries - 1)];
    if (entry.id != id) {
      entry.size = static_cast<std::uint8_t>(
          std::to_chars(entry.text, entry.text + sizeof entry.text, id).ptr - entry.text);
      entry.id = id;
    }
    std::memcpy(at, entry.text, kRoom);
    return at + entry.size;
  }

 private:
  static constexpr std::size_t kEntries = 1024;
  struct Entry {
    long id = -1;  // no entry: ids are never negative
    std::uint8_t size = 0;
    char text[kRoom] = {};
  };
  std::array<Entry, kEntries> entries_{};
};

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
    char* at = simplices.reserve(vertex_ids.size() * (IdTexts::kRoom + 1));
    for (std::size_t i = 0; i < vertex_ids.size(); ++i) {
      if (i > 0) *at++ = ' ';
      at = ids_.put(at, vertex_ids[i]);
    }
    *at++ = '\n';
    simplices.commit(at);
    if (tent != last_tent_) {
      tent_line_.clear();
      append_integer(tent_line_, tent);
      tent_line_ += '\n';
      last_tent_ = tent;
    }
    put(kTents, tent_line_);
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
  IdTexts ids_;
  long last_tent_ = -1;    // tent ids are never negative
  std::string tent_line_;  // last_tent_'s
  bool any_metric_ = false;
};

}  // namespace

std::unique_ptr<SpaceTimeWriter> make_native_writer(const std::string& path, int space_dimension,
                                                    NumberStyle style) {
  return std::make_unique<NativeWriter>(path, space_dimension, style);
}

}  // namespace tents::detail
