// The fast `.stm` reader behind `tents certify` (readers.hpp): the file in large blocks,
// every section's entry lines gathered per block and parsed in parallel straight into the
// compact form (fast_numbers.hpp: no Rational for a number that is exactly a double).
//
// It takes a strict subset of what read_spacetime_native accepts and gives the same exact
// numbers on it. On anything else (a malformed or unusual line, a bad number, a count that
// does not fit), it stops and the file is read again by read_spacetime_native, whose result
// (made compact) or InputError is the answer: the messages are that reader's, byte for byte.

#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#ifdef TENTS_MESHES_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include "fast_numbers.hpp"
#include "numbers.hpp"
#include "tents/meshes/readers.hpp"
#include "tents/number/error.hpp"
#include "text_scanner.hpp"

namespace tents {
namespace {

// The fast path does not take this input: read it again with read_spacetime_native.
struct NotFast {};

bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f';
}

// One line of the current block.
struct Line {
  const char* begin;
  const char* end;
  long number;
};

// Splits [begin, end) into at most `max` tokens; returns how many there are (max + 1 when
// there are more).
std::size_t split(const char* p, const char* end, std::string_view* tokens, std::size_t max) {
  std::size_t count = 0;
  while (true) {
    while (p < end && is_blank(*p)) ++p;
    if (p == end) return count;
    const char* start = p;
    while (p < end && !is_blank(*p)) ++p;
    if (count == max) return max + 1;
    tokens[count++] = std::string_view(start, static_cast<std::size_t>(p - start));
  }
}

// Runs body(i) for i in [0, count), in parallel when oneTBB is there.
template <class Body>
void for_each_index(std::size_t count, const Body& body) {
#ifdef TENTS_MESHES_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 2048),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t i = range.begin(); i != range.end(); ++i) body(i);
                    });
#else
  for (std::size_t i = 0; i < count; ++i) body(i);
#endif
}

class FastNativeReader {
 public:
  FastNativeReader(std::istream& in, const std::string& name, std::uintmax_t size)
      : in_(in), name_(name), size_(size) {
    buffer_.resize(kBlock);
  }

  SpaceTimeMeshData read() {
    SpaceTimeMeshData mesh;
    mesh.file = name_;
    mesh.compact = true;
    std::string_view t[3];
    if (!next_line() || split(line_.begin, line_.end, t, 2) != 2 || t[0] != "tents-spacetime" ||
        t[1] != "1") {
      throw NotFast{};
    }
    const std::size_t dimension = keyword("dimension");
    if (dimension < 1 || dimension > 3) throw NotFast{};
    mesh.space_dimension = static_cast<int>(dimension);
    const std::size_t n = dimension;
    const std::size_t vertices = keyword("vertices");
    if (vertices > static_cast<std::size_t>(detail::kMaxVertices)) throw NotFast{};
    numbers(vertices, n + 1, &mesh.compact_coordinates, &mesh.compact_vertex_lines);
    const std::size_t simplices = keyword("simplices");
    indices(simplices, n + 2, vertices, &mesh.simplices, &mesh.compact_simplex_lines);
    bool tents = false;
    while (next_line()) {
      const std::size_t count = section_count();
      if (section_ == "slopes" && !mesh.compact_slopes && count == vertices) {
        CompactNumbers slopes;
        LineIndex lines;
        numbers(vertices, 1, &slopes, &lines);
        for (std::size_t v = 0; v < vertices; ++v) {
          if (!(slopes.values[v] > 0) && !(std::isnan(slopes.values[v]) && slopes.exact(v) > 0)) {
            throw NotFast{};
          }
        }
        mesh.compact_slopes = std::move(slopes);
      } else if (section_ == "metrics" && !mesh.compact_metrics && count == vertices) {
        CompactNumbers metrics;
        numbers(vertices, n * (n + 1) / 2, &metrics, nullptr);
        mesh.compact_metrics = std::move(metrics);
      } else if (section_ == "tents" && !tents && count == simplices) {
        tents = true;
        indices(simplices, 1, std::numeric_limits<std::uint64_t>::max(), nullptr, nullptr);
      } else {
        throw NotFast{};
      }
    }
    return mesh;
  }

 private:
  static constexpr std::size_t kBlock = std::size_t{8} << 20;
  static constexpr std::size_t kMaxPerLine = 6;  // metrics in 3D

  // `KEYWORD COUNT` with this keyword; returns COUNT.
  std::size_t keyword(const char* expected) {
    if (!next_line()) throw NotFast{};
    const std::size_t count = section_count();
    if (section_ != expected) throw NotFast{};
    return count;
  }

  // The current line as `KEYWORD COUNT`: sets section_, returns COUNT.
  std::size_t section_count() {
    std::string_view t[2];
    std::uint64_t count = 0;
    if (split(line_.begin, line_.end, t, 2) != 2 ||
        !detail::fast_unsigned(t[1].data(), t[1].data() + t[1].size(), &count)) {
      throw NotFast{};
    }
    section_ = std::string(t[0]);
    return static_cast<std::size_t>(count);
  }

  // read_spacetime_native's check on a section's keyword line: `count` entries of
  // `per_line` tokens must fit in the rest of the file (throws its InputError otherwise).
  void require_room(std::size_t count, std::size_t per_line) {
    if (line_end_offset() > size_) throw NotFast{};  // the file grew or shrank meanwhile
    detail::ByteBudget(size_ - line_end_offset())
        .take(count, 2 * per_line, section_, name_, line_.number);
  }

  // Bytes from the start to the end of the current line, its newline included.
  std::uintmax_t line_end_offset() const {
    const auto in_block = static_cast<std::uintmax_t>(line_.end - buffer_.data());
    const bool newline = line_.end < buffer_.data() + end_;
    return block_start_ + in_block + (newline ? 1 : 0);
  }

  // `count` lines of `per_line` numbers.
  void numbers(std::size_t count, std::size_t per_line, CompactNumbers* out, LineIndex* lines) {
    require_room(count, per_line);
    out->values.assign(count * per_line, 0.0);
    double* values = out->values.data();
    entries(count, lines, [&](std::size_t first, const std::vector<Line>& batch) {
      std::atomic<bool> exact_needed{false};
      std::atomic<bool> bad{false};
      for_each_index(batch.size(), [&](std::size_t i) {
        std::string_view t[kMaxPerLine];
        const Line& line = batch[i];
        if (split(line.begin, line.end, t, per_line) != per_line) {
          bad.store(true, std::memory_order_relaxed);
          return;
        }
        double* slot = values + (first + i) * per_line;
        for (std::size_t j = 0; j < per_line; ++j) {
          if (!detail::fast_double(t[j].data(), t[j].data() + t[j].size(), slot + j)) {
            slot[j] = std::numeric_limits<double>::quiet_NaN();
            exact_needed.store(true, std::memory_order_relaxed);
          }
        }
      });
      if (bad) throw NotFast{};
      if (!exact_needed) return;
      // The exact route, in order, so that the exceptions stay sorted by index.
      for (std::size_t i = 0; i < batch.size(); ++i) {
        double* slot = values + (first + i) * per_line;
        std::string_view t[kMaxPerLine];
        split(batch[i].begin, batch[i].end, t, per_line);
        for (std::size_t j = 0; j < per_line; ++j) {
          if (!std::isnan(slot[j])) continue;
          const Rational exact = detail::parse_number(t[j], "number", name_, batch[i].number);
          double d = 0.0;
          if (exactly_double(exact, &d)) {
            slot[j] = d == 0.0 ? 0.0 : d;
          } else {
            out->exceptions.emplace_back((first + i) * per_line + j, exact);
          }
        }
      }
    });
  }

  // `count` lines of `per_line` integers in [0, limit); kept in *out when it is given.
  void indices(std::size_t count, std::size_t per_line, std::uint64_t limit, std::vector<int>* out,
               LineIndex* lines) {
    require_room(count, per_line);
    if (out != nullptr) out->assign(count * per_line, 0);
    entries(count, lines, [&](std::size_t first, const std::vector<Line>& batch) {
      std::atomic<bool> bad{false};
      for_each_index(batch.size(), [&](std::size_t i) {
        std::string_view t[kMaxPerLine];
        if (split(batch[i].begin, batch[i].end, t, per_line) != per_line) {
          bad.store(true, std::memory_order_relaxed);
          return;
        }
        for (std::size_t j = 0; j < per_line; ++j) {
          std::uint64_t id = 0;
          if (!detail::fast_unsigned(t[j].data(), t[j].data() + t[j].size(), &id) || id >= limit) {
            // "+5" and friends, or out of range: the exact reader decides.
            bad.store(true, std::memory_order_relaxed);
            return;
          }
          if (out != nullptr) (*out)[(first + i) * per_line + j] = static_cast<int>(id);
        }
      });
      if (bad) throw NotFast{};
    });
  }

  // Gathers the next `count` entry lines block by block and hands each batch, with the
  // index of its first entry, to parse(first, batch) while the block holds the lines.
  template <class Parse>
  void entries(std::size_t count, LineIndex* lines, const Parse& parse) {
    std::size_t done = 0;
    batch_.clear();
    flush_ = [&] {
      if (batch_.empty()) return;
      parse(done, batch_);
      done += batch_.size();
      batch_.clear();
    };
    for (std::size_t i = 0; i < count; ++i) {
      if (!next_line()) throw NotFast{};
      // An entry starts with a digit, a sign or a point: never a section keyword.
      const char c = *first_non_blank_;
      if (!((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')) throw NotFast{};
      batch_.push_back(line_);
      if (lines != nullptr) lines->push(line_.number);
    }
    flush_();
    flush_ = nullptr;
  }

  // The next line that is neither blank nor a comment; false at the end of the file.
  bool next_line() {
    while (raw_line()) {
      const char* p = line_.begin;
      while (p < line_.end && is_blank(*p)) ++p;
      if (p == line_.end || *p == '#') continue;
      first_non_blank_ = p;
      return true;
    }
    return false;
  }

  bool raw_line() {
    while (true) {
      const char* start = buffer_.data() + next_;
      const char* stop = buffer_.data() + end_;
      if (start < stop) {
        const void* newline = std::memchr(start, '\n', static_cast<std::size_t>(stop - start));
        if (newline != nullptr || eof_) {
          const char* line_end = newline ? static_cast<const char*>(newline) : stop;
          line_ = {start, line_end, ++line_number_};
          next_ = static_cast<std::size_t>(line_end - buffer_.data()) + (newline ? 1 : 0);
          return true;
        }
      } else if (eof_) {
        return false;
      }
      refill();
    }
  }

  // Moves the unread tail to the front and reads more. The pending batch is parsed first:
  // its lines live in the buffer.
  void refill() {
    if (flush_) flush_();
    const std::size_t tail = end_ - next_;
    if (tail == buffer_.size()) throw NotFast{};  // a line longer than a block
    std::memmove(buffer_.data(), buffer_.data() + next_, tail);
    block_start_ += next_;
    next_ = 0;
    end_ = tail;
    in_.read(buffer_.data() + end_, static_cast<std::streamsize>(buffer_.size() - end_));
    const auto got = static_cast<std::size_t>(in_.gcount());
    end_ += got;
    if (got == 0 || in_.eof()) eof_ = true;
    if (in_.bad()) throw NotFast{};
  }

  std::istream& in_;
  const std::string& name_;
  std::uintmax_t size_;
  std::vector<char> buffer_;
  std::size_t next_ = 0, end_ = 0;  // unread bytes: buffer_[next_, end_)
  std::uintmax_t block_start_ = 0;  // file offset of buffer_[0]
  bool eof_ = false;
  long line_number_ = 0;
  Line line_{nullptr, nullptr, 0};
  const char* first_non_blank_ = nullptr;
  std::string section_;
  std::vector<Line> batch_;
  std::function<void()> flush_;
};

}  // namespace

SpaceTimeMeshData read_spacetime_native_compact(std::istream& in, const std::string& name) {
  const auto size = detail::stream_size(in);
  if (!size) return make_compact(read_spacetime_native(in, name));  // a pipe: one pass only
  const auto start = in.tellg();
  try {
    FastNativeReader reader(in, name, *size);
    return reader.read();
  } catch (const NotFast&) {
  } catch (const InputError&) {
  }
  in.clear();
  in.seekg(start);
  return make_compact(read_spacetime_native(in, name));
}

}  // namespace tents
