#include "exact_text_cache.hpp"

#include <bit>
#include <cstring>

namespace tents::detail {

std::string_view ExactTextCache::text(double value) {
  // The bit pattern is the key: -0 and 0 are different texts.
  const auto bits = std::bit_cast<std::uint64_t>(value);
  Entry& entry = entries_[(bits * 0x9E3779B97F4A7C15ull) >> (64 - kBits)];
  if (entry.size != 0 && entry.bits == bits) return {entry.text, entry.size};
  scratch_.clear();
  append_exact(scratch_, value, style_);
  if (scratch_.size() <= kLongest) {
    entry.bits = bits;
    entry.size = static_cast<std::uint8_t>(scratch_.size());
    std::memcpy(entry.text, scratch_.data(), scratch_.size());
  }
  return scratch_;
}

}  // namespace tents::detail
