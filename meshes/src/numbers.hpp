#pragma once
// Turning one token into an exact number or an integer, with short specific messages
// ("not a number: 'abc'", "NaN is not a coordinate"). Shared by all text readers.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "tents/meshes/spacetime_writer.hpp"  // NumberStyle
#include "tents/number/rational.hpp"

namespace tents::detail {

// The token quoted for a message, shortened and with unprintable characters escaped.
std::string quoted(std::string_view token);

// The exact value of `token`; `what` names the quantity for messages ("coordinate",
// "slope"). Besides parse_rational's integers, decimals and p/q it reads C99 hexadecimal
// floats as strtod does ([+-]0xH[.H][p[+-]D], the exponent optional), exactly: a hex float
// is a dyadic rational, however many digits it has. Throws InputError(file, line, ...).
Rational parse_number(std::string_view token, std::string_view what, const std::string& file,
                      long line);

// The exact value of a hexadecimal float token ("0x1.8p-3", "-0X1P+0"); nullopt when the
// token does not start with [+-]0x. Throws InputError for a malformed one or one outside
// the range of doubles (|x| >= 2^1024 or 0 < |x| < 2^-1074), as strtod would overflow or
// underflow.
std::optional<Rational> parse_hex_float(std::string_view token, const std::string& file, long line);

// Appends the exact text of the finite `value` in `style` to `out`. The hex style and short
// decimals do not allocate beyond `out`'s growth.
void append_exact(std::string& out, double value, NumberStyle style);

// True when the shortest round-trip decimal `text` (std::to_chars' output for `value`)
// denotes exactly `value`: 64-bit integer arithmetic (rationals only for integers of more
// than 19 digits).
bool shortest_is_exact(double value, std::string_view text);

// Appends a decimal integer.
void append_integer(std::string& out, long long value);

// An integer in [min, max]; `what` names it ("node tag", "vertex index").
long long parse_integer(std::string_view token, std::string_view what, long long min, long long max,
                        const std::string& file, long line);

// A count of items: an integer in [0, max_count].
std::size_t parse_count(std::string_view token, std::string_view what, const std::string& file,
                        long line);

// Counts come from headers and may lie: reserve at most this many items in advance and let
// the vectors grow as items actually arrive.
constexpr std::size_t kMaxReserve = std::size_t{1} << 20;
inline std::size_t capped_reserve(std::size_t count) {
  return count < kMaxReserve ? count : kMaxReserve;
}

// What the rest of a file can hold: a header's count is refused before anything is read or
// allocated for it when its items cannot fit in the bytes that follow, so that a lying
// header costs milliseconds and no memory. Each item needs at least `min_bytes` (a text item
// of k tokens: 2k, its tokens and their separators). Items taken from one budget share it
// (OFF vertices, then faces). Unknown sizes (pipes) check nothing.
class ByteBudget {
 public:
  // `text`: the last item needs no separator after it (binary data has no separators).
  explicit ByteBudget(std::optional<std::uintmax_t> bytes_left, bool text = true);
  // Throws InputError(file, line, "header announces COUNT WHAT, but ...") when the items do
  // not fit; otherwise takes their room from the budget.
  void take(std::uintmax_t count, std::uintmax_t min_bytes, std::string_view what,
            const std::string& file, long line);

 private:
  std::optional<std::uintmax_t> bytes_left_;
  // Room for the items: in text, one byte more than is left, since the last item needs no
  // separator after it.
  std::uintmax_t room_ = 0;
};

// Vertex ids are stored as int: larger meshes are rejected up front.
constexpr long long kMaxVertices = 2147483647;

// Slopes bound |grad t|: zero or negative values make no cone.
void require_positive_slope(const Rational& slope, const std::string& file, long line);

// Coordinates beyond the mesh dimension (z of a 2D mesh, ...) must be exactly zero.
// `axis` is the coordinate's name for the message ("z").
void require_zero_coordinate(const Rational& value, std::string_view axis,
                             std::string_view mesh_kind, const std::string& file, long line);

}  // namespace tents::detail
