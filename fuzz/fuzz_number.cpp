// The exact number parser and its double companions (tents/number/parse.hpp, format.hpp,
// rational.hpp). The bytes are the text; the first 8 bytes are also read as a raw double.
// Cross-checks, each an abort when it fails:
//  - parse_double succeeds iff parse_rational does and the value is within the double
//    range, and then it is nearest_double of the exact value (strtod and our rounding
//    must agree on every decimal, ties and subnormals included);
//  - exact_decimal(d) denotes exactly d, for the parsed double and for the raw double;
//  - exactly_double and nearest_double agree with the exact value.
#include <cmath>
#include <cstring>
#include <string_view>

#include "check.hpp"
#include "tents/number/format.hpp"
#include "tents/number/parse.hpp"
#include "tents/number/rational.hpp"

namespace {

using tents::fuzz::require;

void check_double_round_trip(double d) {
  if (!std::isfinite(d)) {  // no decimal denotes NaN or infinity: rejected, never invented
    tents::fuzz::require_rejected([&] { (void)tents::exact_decimal(d); }, "exact_decimal(non-finite)");
    tents::fuzz::require_rejected([&] { (void)tents::to_rational(d); }, "to_rational(non-finite)");
    return;
  }
  const std::string text = tents::exact_decimal(d);
  const auto back = tents::parse_rational(text);
  require(back && *back == tents::to_rational(d), "exact_decimal does not denote the double");
  const auto again = tents::parse_double(text);
  require(again && *again == d, "parse_double(exact_decimal(d)) != d");
  double out = 0;
  require(tents::exactly_double(*back, &out) && out == d, "exactly_double rejects a double");
  require(tents::nearest_double(*back) == d, "nearest_double of a double is not itself");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto exact = tents::parse_rational(text);
  const auto rounded = tents::parse_double(text);
  require(exact || !rounded, "parse_double accepts what parse_rational rejects");
  if (exact) {
    const double nearest = tents::nearest_double(*exact);
    if (rounded) {
      // strtod (decimals) and nearest_double (p/q) must give the same double.
      require(*rounded == nearest, "parse_double differs from nearest_double(parse_rational)");
      check_double_round_trip(*rounded);
    } else {
      require(!std::isfinite(nearest), "parse_double rejects a value within the double range");
    }
    double out = 0;
    if (tents::exactly_double(*exact, &out)) {
      require(tents::to_rational(out) == *exact && out == nearest, "exactly_double is wrong");
    } else {
      require(!std::isfinite(nearest) || tents::to_rational(nearest) != *exact,
              "exactly_double rejects a double value");
    }
  }
  if (size >= 8) {
    double raw = 0;
    std::memcpy(&raw, data, sizeof raw);
    check_double_round_trip(raw);
  }
  return 0;
}
