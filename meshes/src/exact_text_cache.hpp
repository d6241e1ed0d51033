#pragma once
// append_exact's text for the doubles a writer meets again and again: a space-time mesh
// repeats each space coordinate at every vertex above it, and the apex times of a front
// recur as the tents around them are pitched. Formatting a double exactly (the shortest
// decimal, the check that it is exact, then the hex form) costs hundreds of instructions;
// a hit here costs a hash and a short copy. The text is append_exact's own, computed on a
// miss, so the output is the same byte for byte.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "numbers.hpp"

namespace tents::detail {

class ExactTextCache {
 public:
  explicit ExactTextCache(NumberStyle style) : style_(style) {}

  // append_exact(value, style)'s text; valid until the next call.
  std::string_view text(double value);

 private:
  static constexpr int kBits = 10;
  // The longest text kept: every hex form and shortest decimal fits (at most 24
  // characters); longer exact decimals are formatted each time.
  static constexpr std::size_t kLongest = 31;
  struct Entry {
    std::uint64_t bits = 0;
    std::uint8_t size = 0;  // 0: empty (no text is empty)
    char text[kLongest];
  };

  NumberStyle style_;
  std::array<Entry, std::size_t{1} << kBits> entries_{};
  std::string scratch_;
};

}  // namespace tents::detail
