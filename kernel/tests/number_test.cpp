#include <gtest/gtest.h>

#include <cfloat>
#include <clocale>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "tents/number/dyadic.hpp"
#include "tents/number/error.hpp"
#include "tents/number/filtered.hpp"
#include "tents/number/format.hpp"
#include "tents/number/parse.hpp"
#include "tents/number/rational.hpp"

namespace tents {
namespace {

TEST(ParseRational, DecimalIsTheRationalItSpells) {
  EXPECT_EQ(*parse_rational("0.1"), Rational(1, 10));
  EXPECT_EQ(*parse_rational("-2.5e-3"), Rational(-1, 400));
  EXPECT_EQ(*parse_rational("12E2"), Rational(1200));
  EXPECT_EQ(*parse_rational(".5"), Rational(1, 2));
  EXPECT_EQ(*parse_rational("3/6"), Rational(1, 2));
  EXPECT_EQ(*parse_rational("-7/3"), Rational(-7, 3));
}

TEST(ParseRational, RejectsGarbageNanInfinityAndZeroDenominator) {
  for (const char* bad : {"", "nan", "inf", "-inf", "1e", "1.2.3", "0x10", "1/0", "/2", "1/",
                          "1/-2", "+", "e5", "1 ", " 1", "1e999999"}) {
    EXPECT_FALSE(parse_rational(bad).has_value()) << bad;
  }
}

TEST(ParseDouble, NearestDoubleAndOverflowRejected) {
  EXPECT_EQ(*parse_double("0.1"), 0.1);
  EXPECT_EQ(*parse_double("1/3"), 1.0 / 3.0);
  EXPECT_FALSE(parse_double("1e400").has_value());
  EXPECT_EQ(*parse_double("4.9406564584124654e-324"), std::nextafter(0.0, 1.0));
}

TEST(ParseDouble, WholeTextOrNothing) {
  for (const char* bad : {"1.5x", "1,5", "1.5 ", " 1.5", "1.5e", "0x1p3", "inf", "nan", "1e5x",
                          "--1", "+-1", "1.5\n", ""}) {
    EXPECT_FALSE(parse_double(bad).has_value()) << bad;
  }
  EXPECT_EQ(*parse_double("+1.5"), 1.5);
  EXPECT_EQ(*parse_double("-.5"), -0.5);
  EXPECT_EQ(*parse_double("5."), 5.0);
  EXPECT_TRUE(std::signbit(*parse_double("-0")));
  // Below the doubles: the nearest double (0 or a subnormal), not a rejection.
  EXPECT_EQ(*parse_double("1e-400"), 0.0);
  EXPECT_EQ(*parse_double("-1e-400"), 0.0);
  EXPECT_EQ(*parse_double("3e-324"), std::nextafter(0.0, 1.0));
  EXPECT_FALSE(parse_double("-1e400").has_value());
}

// Sets LC_NUMERIC to a locale whose decimal point is a comma for the scope, if there is one
// (kernel/tests/CMakeLists.txt compiles de_DE.UTF-8 into the build tree when it can).
class CommaLocale {
 public:
  CommaLocale() : saved_(std::setlocale(LC_NUMERIC, nullptr)) {
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8"}) {
      if (std::setlocale(LC_NUMERIC, name) != nullptr &&
          std::string(std::localeconv()->decimal_point) == ",") {
        active_ = true;
        return;
      }
    }
    std::setlocale(LC_NUMERIC, saved_.c_str());
  }
  ~CommaLocale() { std::setlocale(LC_NUMERIC, saved_.c_str()); }
  CommaLocale(const CommaLocale&) = delete;
  CommaLocale& operator=(const CommaLocale&) = delete;
  bool active() const { return active_; }

 private:
  std::string saved_;
  bool active_ = false;
};

TEST(ParseDouble, IndependentOfTheLocale) {
  const CommaLocale comma;
  if (!comma.active()) GTEST_SKIP() << "no locale with a decimal comma is installed";
  EXPECT_EQ(std::strtod("1.5", nullptr), 1.0);  // what the locale does to strtod
  EXPECT_EQ(*parse_double("1.5"), 1.5);
  EXPECT_EQ(*parse_double("-2.5e-3"), -0.0025);
  EXPECT_EQ(*parse_double("0.1"), 0.1);
  EXPECT_FALSE(parse_double("1,5").has_value());
}

TEST(NearestDouble, RoundsToNearestWithTiesToEven) {
  // 1 + 2^-53 is exactly halfway between 1 and 1 + 2^-52: ties go to the even mantissa, 1.
  const Rational half_ulp = Rational(1) + Rational(1) / Rational(Integer(1) << 53);
  EXPECT_EQ(nearest_double(half_ulp), 1.0);
  const Rational three_halves_ulp = Rational(1) + Rational(3) / Rational(Integer(1) << 53);
  EXPECT_EQ(nearest_double(three_halves_ulp), 1.0 + 0x1p-51);
  EXPECT_EQ(nearest_double(Rational(1, 3)), 1.0 / 3.0);
  EXPECT_EQ(nearest_double(Rational(-2, 3)), -2.0 / 3.0);
}

// m * 2^e written as an exact decimal string, for strtod (glibc rounds correctly however
// long the string is): m * 5^-e followed by e-E when e < 0.
std::string dyadic_decimal(const Integer& m, long e) {
  if (e >= 0) return Integer(m << static_cast<unsigned>(e)).str();
  Integer five(1);
  mpz_ui_pow_ui(five.backend().data(), 5, static_cast<unsigned long>(-e));
  return Integer(m * five).str() + "e" + std::to_string(e);
}

Rational dyadic(const Integer& m, long e) {
  if (e >= 0) return Rational(Integer(m << static_cast<unsigned>(e)));
  return Rational(m, Integer(Integer(1) << static_cast<unsigned>(-e)));
}

double strtod_of(const std::string& text) {
  return std::strtod(text.c_str(), nullptr);
}

TEST(NearestDouble, SubnormalTiesGoToTheEvenSubnormal) {
  const double tiny = std::nextafter(0.0, 1.0);  // 2^-1074
  // (2m + 1) * 2^-1075 is halfway between m and m + 1 times 2^-1074.
  EXPECT_EQ(nearest_double(dyadic(1, -1075)), 0.0);
  EXPECT_EQ(nearest_double(dyadic(3, -1075)), 2 * tiny);
  EXPECT_EQ(nearest_double(dyadic(5, -1075)), 2 * tiny);
  EXPECT_EQ(nearest_double(dyadic(7, -1075)), 4 * tiny);
  EXPECT_EQ(nearest_double(-dyadic(3, -1075)), -2 * tiny);
  EXPECT_EQ(nearest_double(dyadic(1, -1076)), 0.0);
  EXPECT_EQ(nearest_double(dyadic(3, -1076)), tiny);
  // Halfway between the largest subnormal (2^52 - 1) 2^-1074 and the smallest normal 2^-1022.
  const Integer two52 = Integer(1) << 52;
  EXPECT_EQ(nearest_double(dyadic(2 * two52 - 1, -1075)), DBL_MIN);
  // ... and between (2^52 - 2) 2^-1074 and (2^52 - 1) 2^-1074: the even one is below.
  EXPECT_EQ(nearest_double(dyadic(2 * two52 - 3, -1075)), DBL_MIN - 2 * tiny);
  for (long m :
       {0L, 1L, 2L, 3L, 1000L, 12345L, (1L << 51) - 1, 1L << 51, (1L << 52) - 2, (1L << 52) - 1}) {
    const Integer odd = Integer(2) * m + 1;
    EXPECT_EQ(nearest_double(dyadic(odd, -1075)), strtod_of(dyadic_decimal(odd, -1075))) << m;
  }
}

TEST(NearestDouble, OverflowAtTheTopFollowsIeee) {
  // DBL_MAX = (2^53 - 1) 2^971; halfway above it, (2^54 - 1) 2^970, rounds to infinity.
  const Integer two54 = Integer(1) << 54;
  EXPECT_EQ(nearest_double(dyadic(two54 - 1, 970)), HUGE_VAL);
  EXPECT_EQ(nearest_double(-dyadic(two54 - 1, 970)), -HUGE_VAL);
  const Rational below_half = dyadic(two54 - 1, 970) - Rational(1);
  EXPECT_EQ(nearest_double(below_half), DBL_MAX);
  EXPECT_EQ(nearest_double(Rational(DBL_MAX)), DBL_MAX);
  EXPECT_EQ(strtod_of(dyadic_decimal(two54 - 1, 970)), HUGE_VAL);
  EXPECT_EQ(nearest_double(dyadic(1, 1024)), HUGE_VAL);
  EXPECT_EQ(nearest_double(dyadic(1, 5000)), HUGE_VAL);
  EXPECT_EQ(nearest_double(dyadic(1, -5000)), 0.0);
}

TEST(NearestDouble, AgreesWithStrtodOnRandomDyadicsAndTies) {
  std::uint64_t state = 0x9e3779b97f4a7c15ull;
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  for (int i = 0; i < 4000; ++i) {
    // Up to 64 + 32 bits of mantissa, exponents from below the subnormals to past DBL_MAX.
    Integer m = Integer(next()) << 32 | Integer(next() >> 32);
    m >>= static_cast<unsigned>(next() % 90);
    if (m.is_zero()) m = 1;
    const long e = static_cast<long>(next() % 2200) - 1170;
    const bool negative = next() % 2 == 0;
    const std::string text = (negative ? "-" : "") + dyadic_decimal(m, e);
    const Rational value = negative ? Rational(-dyadic(m, e)) : dyadic(m, e);
    EXPECT_EQ(nearest_double(value), strtod_of(text)) << text;
    // The exact midpoint between a random double and the next one up: a tie.
    const double d = std::ldexp(static_cast<double>(next() >> 11), static_cast<int>(e));
    const double up = std::nextafter(d, HUGE_VAL);
    if (!std::isfinite(up)) continue;
    const Rational tie = (to_rational(d) + to_rational(up)) / 2;
    const Integer den = denominator(tie);
    const long k = static_cast<long>(msb(den));
    const std::string tie_text = dyadic_decimal(numerator(tie), -k);
    EXPECT_EQ(nearest_double(tie), strtod_of(tie_text)) << tie_text;
  }
}

TEST(ExactDecimal, ShortestWhenExactOtherwiseFullExpansion) {
  EXPECT_EQ(exact_decimal(0.5), "0.5");
  EXPECT_EQ(exact_decimal(3.0), "3");
  EXPECT_EQ(exact_decimal(0.375), "0.375");
  EXPECT_EQ(exact_decimal(0.1), "0.1000000000000000055511151231257827021181583404541015625");
  for (double v : {0.1, 1.0 / 3.0, -2.0 / 7.0, 1e-300, 1e300, 4.9406564584124654e-324, 123.456}) {
    EXPECT_EQ(*parse_rational(exact_decimal(v)), to_rational(v)) << v;
  }
}

TEST(Filtered, ErrorBoundContainsTheExactValue) {
  // (0.1 + 0.2) - 0.3 in doubles is 5.55e-17, not 0: the bound must cover the exact value
  // of the double expression, which here is 2^-54 - ... ; check containment exactly.
  const Filtered a(0.1), b(0.2), c(0.3);
  const Filtered r = (a + b) * (a - c) - c * c;
  const Rational exact =
      (to_rational(0.1) + to_rational(0.2)) * (to_rational(0.1) - to_rational(0.3)) -
      to_rational(0.3) * to_rational(0.3);
  EXPECT_LE(abs(exact - to_rational(r.value)), to_rational(r.error));
}

}  // namespace
}  // namespace tents

namespace tents {
namespace {

// The dyadic stage against rationals on random expressions of doubles of mixed magnitude.
TEST(Dyadic, AgreesWithRationalsOnRandomExpressions) {
  std::uint64_t state = 88172645463325252ull;
  auto next = [&] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  auto random_double = [&] {
    const double mantissa = static_cast<double>(next() >> 11) * 0x1p-53;
    const int exponent = static_cast<int>(next() % 200) - 100;
    return ((next() & 1) ? -1.0 : 1.0) * std::ldexp(mantissa, exponent);
  };
  for (int trial = 0; trial < 2000; ++trial) {
    const double a = random_double(), b = random_double(), c = random_double(), d = random_double();
    const Dyadic dy =
        (Dyadic(a) * Dyadic(b) - Dyadic(c)) * (Dyadic(d) + Dyadic(a)) - Dyadic(b) * Dyadic(c);
    const Rational q =
        (to_rational(a) * to_rational(b) - to_rational(c)) * (to_rational(d) + to_rational(a)) -
        to_rational(b) * to_rational(c);
    ASSERT_FALSE(dy.overflow());
    EXPECT_EQ(dy.sign(), q.sign()) << a << " " << b << " " << c << " " << d;
    // Cancellation to exactly zero is decided as zero.
    const Dyadic zero = Dyadic(a) * Dyadic(b) - Dyadic(b) * Dyadic(a);
    EXPECT_EQ(zero.sign(), 0);
  }
}

TEST(Dyadic, OverflowsInsteadOfGuessing) {
  const Dyadic spread = Dyadic(0x1p1000) + Dyadic(0x1p-1000);  // 2000 bits
  EXPECT_TRUE(spread.overflow() || (spread * spread).overflow());
  EXPECT_FALSE((Dyadic(0x1p100) + Dyadic(0x1p-100)).overflow());
  EXPECT_TRUE(Dyadic(NAN).overflow());
}

}  // namespace
}  // namespace tents

namespace tents {
namespace {

TEST(ApproximateDecimal, RoundsToTheGivenDigits) {
  EXPECT_EQ(approximate_decimal(Rational(1, 3), 5), "0.33333");
  EXPECT_EQ(approximate_decimal(Rational(2, 3), 5), "0.66667");
  EXPECT_EQ(approximate_decimal(Rational(-22, 7), 4), "-3.143");
  EXPECT_EQ(approximate_decimal(Rational(12345), 20), "12345");
  EXPECT_EQ(approximate_decimal(Rational(1, 1000000), 3), "1e-6");
  EXPECT_EQ(approximate_decimal(Rational(99999, 100000), 3), "1");
  EXPECT_EQ(approximate_decimal(Rational(Integer(10) * Integer("100000000000000000000000000")), 3),
            "1e27");
  EXPECT_EQ(approximate_decimal(Rational(0), 3), "0");
}

}  // namespace
TEST(NonFiniteInput, ConversionsRejectNaNAndInfinity) {
  for (const double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    EXPECT_THROW(to_rational(bad), std::domain_error);  // GMP would raise SIGFPE on NaN
    EXPECT_THROW(exact_decimal(bad), std::domain_error);
    EXPECT_TRUE(Dyadic(bad).overflow());
    // An exact zero times a non-finite factor is not "exactly zero".
    EXPECT_FALSE(certain_sign(Filtered(0.0) * Filtered(bad)).has_value());
  }
  // An exact zero times a finite factor is exactly zero.
  EXPECT_EQ(certain_sign(Filtered(0.0) * Filtered(1e300)), 0);
}

// Found by fuzz_gmsh_space (regression long-escaped-message): escaping can push a message
// past its bound by up to three characters; the bound holds exactly.
TEST(InputErrorMessage, PrintableAndBounded) {
  const InputError bytes("f", 1, "unknown section '$" + std::string(1000, '\xff') + "'");
  EXPECT_LE(std::string(bytes.what()).size(), 403u);
  EXPECT_EQ(std::string(bytes.what()).substr(std::string(bytes.what()).size() - 3), "...");
  for (const char c : std::string(bytes.what())) EXPECT_TRUE(c >= 0x20 && c < 0x7f);
  EXPECT_STREQ(InputError("f", 1, "tab\there\x1b[31m").what(), "tab\\x09here\\x1b[31m");
  EXPECT_STREQ(InputError("f", 1, std::string(400, 'a')).what(), std::string(400, 'a').c_str());
}

}  // namespace tents
