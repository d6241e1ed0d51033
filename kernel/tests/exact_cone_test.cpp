// The field layer's exact cones and the one rounding to the kernel's double cone
// (tents/field/exact_cone.hpp): never looser, exact where doubles can say it; fields read
// from decimals that are not doubles (issue 17: "one number, one cone", "fields evaluated
// exactly").

#include "tents/field/exact_cone.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cfloat>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "tents/field/cone_field.hpp"
#include "tents/number/parse.hpp"

namespace tents {
namespace {

Rational q(const std::string& text) {
  const auto v = parse_rational(text);
  EXPECT_TRUE(v.has_value()) << text;
  return v.value_or(Rational(0));
}

Rational r(double d) {
  return to_rational(d);
}

// The 3x3 matrix of a packed metric.
using Matrix = std::array<std::array<Rational, 3>, 3>;
Matrix unpack(const std::array<Rational, 6>& m) {
  Matrix a;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) a[i][j] = m[static_cast<std::size_t>(packed_index(i, j))];
  }
  return a;
}

// Positive semi-definite iff every principal minor is >= 0.
bool positive_semidefinite(const Matrix& a) {
  for (int i = 0; i < 3; ++i) {
    if (a[i][i] < 0) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (a[i][i] * a[j][j] - a[i][j] * a[j][i] < 0) return false;
    }
  }
  const Rational det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                       a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                       a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  return det >= 0;
}

ExactCone exact_of(const Cone& c) {
  ExactCone e;
  e.speed = r(c.speed);
  e.slope = r(c.slope);
  e.isotropic = c.isotropic;
  for (std::size_t i = 0; i < 6; ++i) e.metric[i] = r(c.metric[i]);
  return e;
}

// Every gradient the double cone admits, the exact one admits: (speed'/slope')^2 M' -
// (speed/slope)^2 M is positive semi-definite (the identity for isotropic cones).
bool never_looser(const Cone& rounded, const ExactCone& exact) {
  const ExactCone d = exact_of(rounded);
  const Rational a = (d.speed / d.slope) * (d.speed / d.slope);
  const Rational b = (exact.speed / exact.slope) * (exact.speed / exact.slope);
  const Matrix identity = unpack(ExactCone().metric);
  const Matrix m1 = d.isotropic ? identity : unpack(d.metric);
  const Matrix m2 = exact.isotropic ? identity : unpack(exact.metric);
  Matrix diff;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) diff[i][j] = a * m1[i][j] - b * m2[i][j];
  }
  return positive_semidefinite(diff);
}

Rational ratio(const Cone& c) {
  return r(c.slope) / r(c.speed);
}

TEST(KernelCone, DecimalsThatAreNotDoublesAreExactAsSpeedAndSlope) {
  const Cone tenth = kernel_cone(ExactCone::from_slope(q("0.1")));
  EXPECT_EQ(tenth.speed, 10.0);
  EXPECT_EQ(tenth.slope, 1.0);
  const Cone wave = kernel_cone(ExactCone::from_wave_speed(q("0.3")));  // slope 10/3
  EXPECT_EQ(wave.speed, 3.0);
  EXPECT_EQ(wave.slope, 10.0);
  const Cone third = kernel_cone(ExactCone::from_slope(q("1/3")));
  EXPECT_EQ(third.speed, 3.0);
  EXPECT_EQ(third.slope, 1.0);
  // A ratio that is a double is the slope alone.
  const Cone half = kernel_cone(ExactCone::from_wave_speed(q("2")));
  EXPECT_EQ(half.speed, 1.0);
  EXPECT_EQ(half.slope, 0.5);
  EXPECT_TRUE(half.isotropic);
  // The constant fields hand the kernel these cones.
  const double x[1] = {0.5};
  const Cone field = constant_slope_field(q("0.1"))->at(0, x, 0.0);
  EXPECT_EQ(field.speed, 10.0);
  EXPECT_EQ(field.slope, 1.0);
  const Cone wave_field = wave_speed_field(q("0.3"))->at(0, x, 0.0);
  EXPECT_EQ(wave_field.speed, 3.0);
  EXPECT_EQ(wave_field.slope, 10.0);
}

TEST(KernelCone, OtherwiseTheLargestDoubleBelow) {
  for (const char* text : {"1e300", "1e-300", "1e-310", "5e-324", "0.1e-5", "123456789e-30",
                           "3.14159265358979323846264338327950288", "1/1e0"}) {
    const auto exact = parse_rational(text);
    if (!exact) continue;  // "1/1e0" is not p/q
    const Cone c = kernel_cone(ExactCone::from_slope(*exact));
    EXPECT_LE(ratio(c), *exact) << text;
    if (c.speed == 1.0) {
      EXPECT_GT(r(std::nextafter(c.slope, HUGE_VAL)), *exact) << text;  // the largest
    }
  }
  // 1e300 and 1e-300: numerator or denominator not a double; slope rounded down.
  const Cone big = kernel_cone(ExactCone::from_slope(q("1e300")));
  EXPECT_EQ(big.speed, 1.0);
  EXPECT_LT(r(big.slope), q("1e300"));
  const Cone small = kernel_cone(ExactCone::from_slope(q("1e-300")));
  EXPECT_EQ(small.speed, 1.0);
  EXPECT_LT(r(small.slope), q("1e-300"));
}

TEST(KernelCone, BeyondTheDoublesStricterOrAClearError) {
  EXPECT_EQ(kernel_cone(ExactCone::from_slope(q("1e400"))).slope, DBL_MAX);
  EXPECT_EQ(kernel_cone(ExactCone::from_wave_speed(q("1e-400"))).slope, DBL_MAX);
  EXPECT_EQ(kernel_cone(ExactCone::from_slope(q("5e-324"))).slope, std::ldexp(1.0, -1074));
  EXPECT_THROW(kernel_cone(ExactCone::from_slope(q("2e-324"))), FieldError);
  EXPECT_THROW(kernel_cone(ExactCone::from_slope(q("1e-330"))), FieldError);
  EXPECT_THROW(kernel_cone(ExactCone::from_wave_speed(q("1e330"))), FieldError);
  EXPECT_THROW(kernel_cone(ExactCone::from_slope(q("0"))), FieldError);
  EXPECT_THROW(kernel_cone(ExactCone::from_wave_speed(q("-1"))), FieldError);
  try {
    (void)constant_slope_field(q("1e-330"));
    FAIL() << "no FieldError";
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("below the smallest positive double"), std::string::npos)
        << e.what();
  }
}

// Decimals with 1 to 40 digits and exponents across the double range, and p/q with large p
// and q: the rounded cone is never looser, and exact whenever p and q are doubles.
TEST(KernelCone, NeverLooserAndExactWhereRepresentable) {
  std::mt19937_64 random(17);
  int exact_cases = 0;
  for (int i = 0; i < 4000; ++i) {
    std::string text;
    const int digits = 1 + static_cast<int>(random() % 40);
    for (int d = 0; d < digits; ++d)
      text += static_cast<char>('0' + (d == 0 ? 1 + random() % 9 : random() % 10));
    if (i % 2 == 0) {
      text += "e" + std::to_string(static_cast<int>(random() % 640) - 340);
    } else {
      std::string den;
      const int den_digits = 1 + static_cast<int>(random() % 25);
      for (int d = 0; d < den_digits; ++d) den += static_cast<char>('1' + random() % 9);
      text += "/" + den;
    }
    const Rational value = q(text);
    const bool wave = i % 3 == 0;
    const ExactCone exact =
        wave ? ExactCone::from_wave_speed(1 / value) : ExactCone::from_slope(value);
    Cone c;
    try {
      c = kernel_cone(exact);
    } catch (const FieldError&) {
      EXPECT_LT(value, r(std::ldexp(1.0, -1074))) << text;  // only below the smallest double
      continue;
    }
    ASSERT_TRUE(never_looser(c, exact)) << text;
    EXPECT_LE(ratio(c), value) << text;
    double p = 0, qd = 0;
    if (exactly_double(Rational(numerator(value)), &p) &&
        exactly_double(Rational(denominator(value)), &qd)) {
      EXPECT_EQ(ratio(c), value) << text;
      ++exact_cases;
    } else if (value <= r(DBL_MAX)) {
      EXPECT_EQ(c.speed, 1.0) << text;
      EXPECT_GT(r(std::nextafter(c.slope, HUGE_VAL)), value) << text;
    } else {
      EXPECT_EQ(c.slope, DBL_MAX) << text;
    }
  }
  EXPECT_GT(exact_cases, 200);
}

// Metrics whose entries are not doubles: M' - M positive semi-definite, entries that are
// doubles kept.
TEST(KernelCone, MetricRoundedToTheStricterSide) {
  std::mt19937_64 random(3);
  for (int i = 0; i < 500; ++i) {
    ExactCone exact = ExactCone::from_slope(q("7/10"));
    exact.isotropic = false;
    // M = B^T B + I / 10 with B of small rationals: positive definite.
    std::array<std::array<Rational, 3>, 3> b;
    for (auto& row : b) {
      for (auto& v : row) {
        v = Rational(static_cast<long>(random() % 2001) - 1000,
                     1 + static_cast<long>(random() % 97));
      }
    }
    const int scale = static_cast<int>(random() % 5) - 2;  // 10^(+-300) and beyond
    const Rational factor = scale == 0 ? Rational(1) : q("1e" + std::to_string(scale * 300));
    for (int j = 0; j < 3; ++j) {
      for (int k = j; k < 3; ++k) {
        Rational s = j == k ? Rational(1, 10) : Rational(0);
        for (int l = 0; l < 3; ++l) s += b[l][j] * b[l][k];
        exact.metric[static_cast<std::size_t>(packed_index(j, k))] = s * factor;
      }
    }
    const Cone c = kernel_cone(exact);
    EXPECT_FALSE(c.isotropic);
    for (double m : c.metric) ASSERT_TRUE(std::isfinite(m)) << i;
    ASSERT_TRUE(never_looser(c, exact)) << i;
    EXPECT_NO_THROW(validate_cone(c, 3)) << i;
  }
  ExactCone doubles = ExactCone::from_slope(q("2"));
  doubles.isotropic = false;
  doubles.metric = {r(1.5), r(-0.25), r(3.0), r(0.0), r(0.125), r(1.0)};
  const Cone kept = kernel_cone(doubles);
  EXPECT_EQ(kept.metric, (std::array<double, 6>{1.5, -0.25, 3.0, 0.0, 0.125, 1.0}));
  EXPECT_EQ(kept.slope, 2.0);
  EXPECT_EQ(kept.speed, 1.0);
}

// ---- Named fields from decimals that are not doubles.

double at_x(const ConeField& field, double x, double t = 0.0) {
  const double point[1] = {x};
  const Cone c = field.at(0, point, t);
  return c.slope / c.speed;
}

TEST(NamedFieldExact, LayeredTinySlopeIsNotWidened) {
  const auto field = named_field("layered:1,1e-16,0.3,0.1");
  const double point[1] = {1.0};
  const Cone right = field->at(0, point, 0.0);
  EXPECT_LE(ratio(right), q("1e-16"));  // not the 1.11e-16 of S1 + (S2 - S1) in doubles
  EXPECT_GT(ratio(right), q("1e-16") * (1 - q("1e-15")));
  EXPECT_EQ(at_x(*field, 0.0), 1.0);
}

TEST(NamedFieldExact, LayeredBelowDoubleCancellationIsAField) {
  const auto field = named_field("layered:1,1e-17,0.3,0.1");
  const double point[1] = {1.0};
  const Cone right = field->at(0, point, 0.0);
  EXPECT_GT(right.slope, 0.0);
  EXPECT_LE(ratio(right), q("1e-17"));
  // Exact in between: s = 1/2 at x = X0 gives (S1 + S2) / 2.
  const FieldSpec spec = parse_field_spec("layered:1,1e-17,0.3,0.1");
  const Rational x[1] = {q("0.3")};
  EXPECT_EQ(exact_cone(spec, x, Rational(0), 0).slope, (1 + q("1e-17")) / 2);
}

TEST(NamedFieldExact, ThinAnisoIsPositiveDefinite) {
  for (const char* spec :
       {"aniso:1,1e-9,0.7", "aniso:0.1,1e-200,0", "aniso:1,1e200,1.5", "aniso:3,1e-150,-2.5"}) {
    std::unique_ptr<ConeField> field;
    ASSERT_NO_THROW(field = named_field(spec)) << spec;
    const double point[2] = {0.25, 0.5};
    const Cone c = field->at(0, point, 0.0);
    EXPECT_FALSE(c.isotropic);
    EXPECT_NO_THROW(validate_cone(c, 2)) << spec;
    EXPECT_NO_THROW(validate_cone(c, 3)) << spec;
    // The kernel's cone is the certifier's (the exact cone is already doubles).
    const ExactCone exact = exact_cone(parse_field_spec(spec), {}, Rational(0), 0);
    EXPECT_TRUE(never_looser(c, exact)) << spec;
  }
  // The slope stays exact: 1/10 as speed 10, slope 1.
  const double point[2] = {0, 0};
  const Cone tenth = named_field("aniso:0.1,0.5,0")->at(0, point, 0.0);
  EXPECT_EQ(tenth.speed, 10.0);
  EXPECT_EQ(tenth.slope, 1.0);
  EXPECT_EQ(tenth.metric[0], 1.0);
  EXPECT_EQ(tenth.metric[2], 4.0);
}

TEST(NamedFieldExact, RampIsExactAndRefusesWhereNotPositive) {
  const auto field = named_field("ramp:0.1,0.3");
  const double point[1] = {0.5};
  EXPECT_EQ(ratio(field->at(0, point, 0.0)), q("0.25"));  // 1/10 + 3/20
  const Cone c = field->at(0, point, 0.0);
  EXPECT_EQ(c.slope, 0.25);
  const auto falling = named_field("ramp:1,-1");
  const double two[1] = {2.0};
  try {
    (void)falling->at(3, two, 0.0);
    FAIL() << "no FieldError";
  } catch (const FieldError& e) {
    EXPECT_NE(std::string(e.what()).find("gives slope -1 at vertex 3"), std::string::npos)
        << e.what();
  }
}

TEST(NamedFieldExact, RefusesOnlyWhatIsInvalid) {
  EXPECT_THROW(parse_field_spec("layered:1,0,0.3,0.1"), FieldError);
  EXPECT_THROW(parse_field_spec("layered:1,1,0.3,0"), FieldError);
  EXPECT_THROW(parse_field_spec("sine:1,1,1"), FieldError);
  EXPECT_THROW(parse_field_spec("pulse:1,-1,1"), FieldError);
  EXPECT_THROW(parse_field_spec("aniso:1,0,0.3"), FieldError);
  EXPECT_THROW(parse_field_spec("aniso:-1,1,0.3"), FieldError);
  EXPECT_THROW(parse_field_spec("ramp:0,1"), FieldError);
  EXPECT_THROW(parse_field_spec("ramp:1"), FieldError);
  EXPECT_THROW(parse_field_spec("ramp:1,x"), FieldError);
  EXPECT_THROW(parse_field_spec("wave:1"), FieldError);
  EXPECT_NO_THROW(parse_field_spec("sine:1,0.999999999999999999999,1"));
  EXPECT_NO_THROW(parse_field_spec("pulse:1e-300,-0.9999999999999999999,1e300"));
  EXPECT_NO_THROW(parse_field_spec("layered:1e-300,1e300,-1/3,1e-300"));
  const FieldSpec spec = parse_field_spec("sine:0.8,1/3,2");
  EXPECT_EQ(spec.parameters[0], q("4/5"));
  EXPECT_EQ(spec.parameters[1], q("1/3"));
}

// ---- loosest_cone.

TEST(LoosestCone, TimeIndependentFieldsGiveTheirCone) {
  const double point[2] = {0.3, 0.7};
  std::vector<std::unique_ptr<ConeField>> fields;
  fields.push_back(constant_slope_field(q("0.1")));
  fields.push_back(wave_speed_field(q("0.3")));
  fields.push_back(per_vertex_slope_field(std::vector<Rational>{q("0.1"), q("1/3")}));
  fields.push_back(named_field("ramp:1,0.5"));
  fields.push_back(named_field("layered:1,0.1,0.5,0.1"));
  fields.push_back(named_field("sine:0.8,0.3,1"));
  fields.push_back(named_field("aniso:1,0.5,0.3"));
  for (const auto& field : fields) {
    const auto loose = field->loosest_cone(1, point, 0.0, 5.0);
    ASSERT_TRUE(loose.has_value()) << field->description();
    const Cone at = field->at(1, point, 0.0);
    EXPECT_EQ(loose->slope, at.slope) << field->description();
    EXPECT_EQ(loose->speed, at.speed) << field->description();
    EXPECT_EQ(loose->metric, at.metric) << field->description();
  }
}

// pulse: the bound is at least every at(t) of the interval (sampled densely, ends included),
// and on short intervals within O(h^2) of their largest.
TEST(LoosestCone, PulseBoundsEveryTimeOfTheInterval) {
  std::mt19937_64 random(5);
  for (const char* spec : {"pulse:1,0.9,20", "pulse:0.3,-0.7,3", "pulse:1e-300,0.5,1e10"}) {
    const auto field = named_field(spec);
    for (int i = 0; i < 60; ++i) {
      const double t0 = std::ldexp(static_cast<double>(random() % 4096), -10) - 2.0;
      const double h = std::ldexp(1.0, -static_cast<int>(random() % 30));
      const double point[1] = {0.0};
      const auto loose = field->loosest_cone(0, point, t0, t0 + h);
      ASSERT_TRUE(loose.has_value());
      const Rational bound = ratio(*loose);
      Rational largest(0);
      for (int k = 0; k <= 64; ++k) {
        const double t = t0 + h * k / 64.0;
        const Rational s = ratio(field->at(0, point, t));
        ASSERT_LE(s, bound) << spec << " t = " << t << " in [" << t0 << ", " << t0 + h << "]";
        largest = std::max(largest, s);
      }
      if (h < 1e-3 && std::string(spec) == "pulse:1,0.9,20") {
        // |d/dt| <= 18, |d2/dt2| <= 360: the bound is within 18 h + 180 h^2 of the samples'
        // largest (h / 64 apart) plus the roundings.
        EXPECT_LE(bound - largest, r(18 * h + 180 * h * h + 1e-14)) << t0 << " " << h;
      }
    }
    const double point[1] = {0.0};
    const auto everywhere = field->loosest_cone(0, point, -HUGE_VAL, HUGE_VAL);
    ASSERT_TRUE(everywhere.has_value());
    const FieldSpec p = parse_field_spec(spec);
    EXPECT_GE(ratio(*everywhere), p.parameters[0] * (1 + abs(p.parameters[1]))) << spec;
  }
}

TEST(LoosestCone, PulseBoundIsTightOnShortIntervals) {
  const auto field = named_field("pulse:1,0.9,20");
  const double point[1] = {0.0};
  // Near a maximum of sin(20 t) (t = pi / 40) the bound of [t, t + 2^-20] is within
  // 1e-9 of the value there.
  const double t = 0.0785398;
  const auto loose = field->loosest_cone(0, point, t, t + std::ldexp(1.0, -20));
  ASSERT_TRUE(loose.has_value());
  EXPECT_LT(ratio(*loose) - ratio(field->at(0, point, t)), q("1e-9"));
}

}  // namespace
}  // namespace tents
