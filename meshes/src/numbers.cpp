#include "numbers.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>

#include "tents/number/error.hpp"
#include "tents/number/parse.hpp"

namespace tents::detail {
namespace {

std::string lowercase(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

bool spells_nan(std::string_view token) {
  std::string lower = lowercase(token);
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower.rfind("nan", 0) == 0;  // nan, nan(...), -nan as printf writes them
}

bool spells_infinity(std::string_view token) {
  std::string lower = lowercase(token);
  if (!lower.empty() && (lower[0] == '+' || lower[0] == '-')) lower.erase(0, 1);
  return lower == "inf" || lower == "infinity" || lower == "1.#inf";
}

}  // namespace

std::string quoted(std::string_view token) {
  constexpr std::size_t kShown = 40;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(token[i]);
    if (std::isprint(c)) {
      out.push_back(static_cast<char>(c));
    } else {
      static const char* digits = "0123456789abcdef";
      out += "\\x";
      out.push_back(digits[c >> 4]);
      out.push_back(digits[c & 15]);
    }
  }
  if (token.size() > kShown) out += "...";
  return out + "'";
}

Rational parse_number(std::string_view token, std::string_view what, const std::string& file,
                      long line) {
  if (auto value = parse_rational(token)) return std::move(*value);
  if (spells_nan(token)) throw InputError(file, line, "NaN is not a " + std::string(what));
  if (spells_infinity(token)) {
    throw InputError(file, line, "infinity is not a " + std::string(what));
  }
  throw InputError(file, line, "not a number: " + quoted(token));
}

long long parse_integer(std::string_view token, std::string_view what, long long min, long long max,
                        const std::string& file, long line) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  const auto result = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (result.ec == std::errc::result_out_of_range) {
    throw InputError(file, line, std::string(what) + " " + quoted(token) + " is out of range");
  }
  if (result.ec != std::errc() || result.ptr != digits.data() + digits.size() || digits.empty() ||
      (digits.size() != token.size() && digits.front() == '-')) {
    throw InputError(file, line, "not an integer: " + quoted(token));
  }
  if (value < min || value > max) {
    throw InputError(file, line, std::string(what) + " " + std::to_string(value) + " out of range");
  }
  return value;
}

std::size_t parse_count(std::string_view token, std::string_view what, const std::string& file,
                        long line) {
  return static_cast<std::size_t>(
      parse_integer(token, what, 0, std::numeric_limits<long long>::max(), file, line));
}

ByteBudget::ByteBudget(std::optional<std::uintmax_t> bytes_left, bool text)
    : bytes_left_(bytes_left) {
  if (bytes_left_) {
    const bool spare = text && *bytes_left_ < std::numeric_limits<std::uintmax_t>::max();
    room_ = *bytes_left_ + (spare ? 1 : 0);
  }
}

void ByteBudget::take(std::uintmax_t count, std::uintmax_t min_bytes, std::string_view what,
                      const std::string& file, long line) {
  if (!bytes_left_ || min_bytes == 0) return;
  const std::uintmax_t fits = room_ / min_bytes;
  if (count > fits) {
    throw InputError(file, line,
                     "header announces " + std::to_string(count) + " " + std::string(what) +
                         ", but the rest of the file (" + std::to_string(*bytes_left_) +
                         " bytes) holds at most " + std::to_string(fits) + " (at least " +
                         std::to_string(min_bytes) + " bytes each)");
  }
  room_ -= count * min_bytes;
}

void require_positive_slope(const Rational& slope, const std::string& file, long line) {
  if (slope <= 0) throw InputError(file, line, "slope must be positive");
}

void require_zero_coordinate(const Rational& value, std::string_view axis,
                             std::string_view mesh_kind, const std::string& file, long line) {
  if (value != 0) {
    throw InputError(file, line,
                     std::string(axis) + " = " + exact_text(value) + " must be 0 in a " +
                         std::string(mesh_kind) + " mesh");
  }
}

}  // namespace tents::detail
