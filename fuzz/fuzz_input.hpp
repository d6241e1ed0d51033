#pragma once
// Turns the fuzzer's bytes into typed values. Reading past the end yields zeros, so every
// input decodes to something and short inputs are simply small cases. The double decoder
// spends its choices on the values where predicates break: exact small numbers, near
// repeats of earlier values (near-degenerate configurations), huge, tiny and subnormal
// magnitudes, and the non-finite values that must never be decided.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace tents::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  std::size_t remaining() const { return empty() ? 0 : size_ - pos_; }

  std::uint8_t byte() { return empty() ? 0 : data_[pos_++]; }
  // Operands of | are unsequenced: read the bytes in separate statements, so that g++ and
  // clang builds decode the same input the same way.
  std::uint16_t u16() {
    const unsigned low = byte();
    const unsigned high = byte();
    return static_cast<std::uint16_t>(low | (high << 8));
  }
  std::uint64_t u64() {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= std::uint64_t{byte()} << (8 * i);
    return v;
  }
  bool flag() { return (byte() & 1) != 0; }
  // An integer in [lo, hi] (hi - lo < 65536).
  int range(int lo, int hi) { return lo + static_cast<int>(u16() % (hi - lo + 1)); }

  // A double as the raw IEEE bits: every value, NaN payloads and subnormals included.
  double raw_double() { return std::bit_cast<double>(u64()); }

  // A double of any kind; `previous` lets a value repeat an earlier one up to a few ulps.
  double any_double(double previous = 0.0) {
    switch (byte() % 8) {
      case 0:  // small integers: exact and degenerate configurations
        return range(-8, 8);
      case 1:  // small dyadics k / 16
        return range(-64, 64) / 16.0;
      case 2: {  // the previous value moved by a few ulps: near-degeneracies
        double v = previous;
        const int steps = range(-4, 4);
        for (int i = 0; i < std::abs(steps); ++i) {
          v = std::nextafter(v, steps < 0 ? -HUGE_VAL : HUGE_VAL);
        }
        return v;
      }
      case 3:  // a small integer times any power of two: huge, tiny, subnormal
        return std::ldexp(static_cast<double>(range(-1024, 1024)), range(-1100, 1030));
      case 4:
        return special();
      case 5:
        return raw_double();
      default: {  // a number of ordinary size with random low bits
        const std::uint32_t high = u16();
        const std::uint32_t low = u16();
        return static_cast<double>(static_cast<std::int32_t>(high << 16 | low)) / 65536.0;
      }
    }
  }

  // A finite, moderate double in [lo, hi] with 16 bits of resolution.
  double unit_range(double lo, double hi) { return lo + (hi - lo) * (u16() / 65535.0); }

  std::string rest_as_string() {
    std::string out(reinterpret_cast<const char*>(data_) + (empty() ? size_ : pos_), remaining());
    pos_ = size_;
    return out;
  }

 private:
  double special() {
    constexpr double kSpecial[] = {0.0,
                                   -0.0,
                                   std::numeric_limits<double>::min(),
                                   std::numeric_limits<double>::denorm_min(),
                                   -std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(),
                                   -std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::epsilon(),
                                   1e-300,
                                   1e300,
                                   0x1p-537,
                                   0x1p511,
                                   std::numeric_limits<double>::quiet_NaN(),
                                   std::numeric_limits<double>::infinity(),
                                   -std::numeric_limits<double>::infinity(),
                                   1.0 / 3.0};
    return kSpecial[byte() % (sizeof kSpecial / sizeof kSpecial[0])];
  }

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace tents::fuzz
