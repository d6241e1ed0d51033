#pragma once
// Causality of a space-time face: Dim+1 vertices (y_i in R^Dim, time t_i).
//
// With Dm the Dim x Dim matrix of rows (y_i - y_0) and b_i = t_i - t_0, the face's time
// function has gradient g = adj(Dm) b / det(Dm). For a cone {speed, slope, M} define
//
//     margin = slope^2 * det(Dm)^2 - speed^2 * w^T M w,   w = adj(Dm) b.
//
// Sign convention: the face is causal at that cone iff det(Dm) != 0 and margin >= 0
// (margin == 0: exactly on the cone). A face is causal when it is causal at the cone of
// EVERY one of its vertices. No division, no square root: every decision is exact.

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <span>

#include "tents/predicates/cone.hpp"
#include "tents/predicates/linear_algebra.hpp"
#include "tents/predicates/number_traits.hpp"

namespace tents {

template <int Dim, class Input>
struct FaceCoordinates {
  std::array<std::array<Input, Dim>, Dim + 1> space;  // projected vertices y_i
  std::array<Input, Dim + 1> time;                    // t_i
};

template <class Number, int Dim>
struct FaceGradient {
  Number det;                 // det(Dm): zero iff the projection is degenerate
  std::array<Number, Dim> w;  // adj(Dm) b = det(Dm) * g
};

template <class Number, int Dim, class Input>
FaceGradient<Number, Dim> face_gradient(const FaceCoordinates<Dim, Input>& face) {
  Matrix<Number, Dim> rows{};
  std::array<Number, Dim> rise{};
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = as_number<Number>(face.space[i + 1][j]) - as_number<Number>(face.space[0][j]);
    }
    rise[i] = as_number<Number>(face.time[i + 1]) - as_number<Number>(face.time[0]);
  }
  FaceGradient<Number, Dim> out{determinant<Number, Dim>(rows), {}};
  const Matrix<Number, Dim> adj = adjugate<Number, Dim>(rows);
  for (int i = 0; i < Dim; ++i) {
    Number sum = adj[i][0] * rise[0];
    for (int j = 1; j < Dim; ++j) sum += adj[i][j] * rise[j];
    out.w[i] = sum;
  }
  return out;
}

template <class Number, int Dim, class Scalar>
Number cone_margin(const FaceGradient<Number, Dim>& gradient, const BasicCone<Scalar>& cone) {
  Number quadratic = gradient.w[0] * gradient.w[0];
  if (cone.isotropic) {
    for (int i = 1; i < Dim; ++i) quadratic += gradient.w[i] * gradient.w[i];
  } else {
    quadratic = quadratic * as_number<Number>(cone.metric[0]);
    for (int j = 1; j < Dim; ++j) {
      quadratic +=
          gradient.w[j] * gradient.w[j] * as_number<Number>(cone.metric[packed_index(j, j)]);
      for (int i = 0; i < j; ++i) {
        const Number cross =
            gradient.w[i] * gradient.w[j] * as_number<Number>(cone.metric[packed_index(i, j)]);
        quadratic += cross + cross;
      }
    }
  }
  const Number speed = as_number<Number>(cone.speed);
  const Number slope = as_number<Number>(cone.slope);
  return slope * slope * gradient.det * gradient.det - speed * speed * quadratic;
}

namespace causal_face_detail {

// The conjunction of count margins' signs, each certain or not (sign_of(k)): false at a
// certain negative one, unknown when some sign is unsure and none is negative, else true.
template <class SignOf>
std::optional<bool> all_non_negative(std::size_t count, const SignOf& sign_of) {
  bool unsure = false;
  for (std::size_t k = 0; k < count; ++k) {
    const std::optional<int> s = sign_of(k);
    if (!s) {
      unsure = true;
    } else if (*s < 0) {
      return false;
    }
  }
  if (unsure) return std::nullopt;
  return true;
}

inline double approximate(const Filtered& x) {
  return x.value;
}
inline double approximate(const DoubleWord& x) {
  return x.hi;
}

// The certain sign of slope^2 det'^2 2^(2 shift) - speed^2 w'^T M w' (see below), or nullopt.
template <class Number, int Dim>
std::optional<int> scaled_margin_sign(const Number& det, const std::array<Number, Dim>& w,
                                      long shift, const Cone& cone) {
  if (!(std::isfinite(cone.slope) && std::isfinite(cone.speed)) || cone.slope == 0.0 ||
      cone.speed == 0.0) {
    return std::nullopt;  // never a valid cone: left to the exact stages
  }
  Number quadratic = w[0] * w[0];
  long metric_exponent = 0;
  if (cone.isotropic) {
    for (int i = 1; i < Dim; ++i) quadratic += w[i] * w[i];
  } else {
    constexpr int kEntries = Dim * (Dim + 1) / 2;
    double largest = 0.0;
    for (int k = 0; k < kEntries; ++k) {
      if (!std::isfinite(cone.metric[k])) return std::nullopt;
      largest = std::max(largest, std::fabs(cone.metric[k]));
    }
    std::array<Number, kEntries> m{};
    if (largest != 0.0) {
      const int em = scale_exponent(largest);
      metric_exponent = em;
      for (int k = 0; k < kEntries; ++k) m[k] = scaled(Number(cone.metric[k]), power_of_two(-em));
    }
    quadratic = quadratic * m[0];
    for (int j = 1; j < Dim; ++j) {
      quadratic += w[j] * w[j] * m[packed_index(j, j)];
      for (int i = 0; i < j; ++i) {
        const Number cross = w[i] * w[j] * m[packed_index(i, j)];
        quadratic += cross + cross;
      }
    }
  }
  const PowerOfTwoSplit slope = split_power_of_two(cone.slope);
  const PowerOfTwoSplit speed = split_power_of_two(cone.speed);
  const Number root = Number(slope.mantissa) * det;
  const Number speed_mantissa(speed.mantissa);
  return certain_sign_of_difference(root * root, 2L * slope.exponent + 2L * shift,
                                    speed_mantissa * speed_mantissa * quadratic,
                                    2L * speed.exponent + metric_exponent);
}

// True when the largest space and time differences are within 2^+-64 and so are the
// slopes, speeds and metric entries (or zero): the margin, a polynomial of degree at most
// 2 Dim + 2 <= 8 in them, then stays far inside the normal range, and the filter can run
// on the inputs as they are.
template <class Cones>
bool moderate(int ks, int kt, const Cones& cones) {
  constexpr int kLimit = 64;
  auto near_one = [](double x) {
    const double m = std::fabs(x);
    return m >= 0x1p-64 && m <= 0x1p64;
  };
  if (ks < -kLimit || ks > kLimit || kt < -kLimit || kt > kLimit) return false;
  for (const Cone& cone : cones) {
    if (!near_one(cone.slope) || !near_one(cone.speed)) return false;
    if (!cone.isotropic) {
      for (double m : cone.metric) {
        if (m != 0.0 && !near_one(m)) return false;
      }
    }
  }
  return true;
}

}  // namespace causal_face_detail

// The filter of face_is_causal on double inputs (Number = Filtered; DoubleWord for the
// second stage, the same argument with its own bounds): the certain answer, or nullopt. It works
// at any scale because the margin is homogeneous. Only differences enter (translation is
// free), and with the space differences scaled by 2^-ks and the time differences by 2^-kt
// (exact powers of two bringing the largest of each to [1, 2)), det = det' 2^(Dim ks) and
// w = w' 2^((Dim-1) ks + kt); divided by the positive 2^(2 (Dim-1) ks + 2 kt) the margin is
//
//     slope^2 det'^2 2^(2 ks - 2 kt) - speed^2 w'^T M w'.
//
// slope, speed and M are split into mantissas near 1 and exponents the same way, and the two
// sides are compared with their exponents apart (certain_sign_of_difference): no product of
// the filter overflows or underflows whatever the magnitudes of the coordinates, the times
// and the cone. Soundness: the differences are rounded once (Filtered's subtraction bounds
// that), the scalings are exact but below the normal range (scaled() bounds that), and the
// rest is Filtered arithmetic; so each certain sign is the sign of the exact margin.
template <class Number, int Dim>
std::optional<bool> face_causality_by_bound(const FaceCoordinates<Dim, double>& face,
                                            std::span<const Cone> cones) {
  using causal_face_detail::approximate;
  Matrix<Number, Dim> rows{};
  std::array<Number, Dim> rise{};
  double largest_space = 0.0;
  double largest_time = 0.0;
  bool finite = true;
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) {
      rows[i][j] = Number(face.space[i + 1][j]) - Number(face.space[0][j]);
      finite = finite && std::isfinite(approximate(rows[i][j]));
      largest_space = std::max(largest_space, std::fabs(approximate(rows[i][j])));
    }
    rise[i] = Number(face.time[i + 1]) - Number(face.time[0]);
    finite = finite && std::isfinite(approximate(rise[i]));
    largest_time = std::max(largest_time, std::fabs(approximate(rise[i])));
  }
  // A NaN or infinite input (or a difference that overflows) goes to the exact stages, which
  // decide overflow correctly and reject NaN and infinity (std::domain_error) instead of
  // letting a degenerate projection decide the face without its times.
  if (!finite) return std::nullopt;
  if (largest_space == 0.0) return false;  // every y_i the same: det is exactly 0
  const int ks = scale_exponent(largest_space);
  const int kt = largest_time == 0.0 ? 0 : scale_exponent(largest_time);
  if (causal_face_detail::moderate(ks, kt, cones)) {
    // Near 1 nothing can overflow or underflow: the unscaled margin, which costs less.
    const FaceGradient<Number, Dim> quick = face_gradient<Number, Dim>(face);
    const std::optional<int> det_sign = certain_sign(quick.det);
    if (!det_sign) return std::nullopt;
    if (*det_sign == 0) return false;
    return causal_face_detail::all_non_negative(
        cones.size(), [&](std::size_t k) { return certain_sign(cone_margin(quick, cones[k])); });
  }
  const double space_factor = power_of_two(-ks);
  const double time_factor = power_of_two(-kt);
  for (auto& row : rows) {
    for (Number& x : row) x = scaled(x, space_factor);
  }
  for (Number& r : rise) r = scaled(r, time_factor);

  const Number det = determinant<Number, Dim>(rows);
  const std::optional<int> det_sign = certain_sign(det);
  if (!det_sign) return std::nullopt;
  if (*det_sign == 0) return false;
  const Matrix<Number, Dim> adj = adjugate<Number, Dim>(rows);
  std::array<Number, Dim> w{};
  for (int i = 0; i < Dim; ++i) {
    w[i] = adj[i][0] * rise[0];
    for (int j = 1; j < Dim; ++j) w[i] += adj[i][j] * rise[j];
  }

  return causal_face_detail::all_non_negative(cones.size(), [&](std::size_t k) {
    return causal_face_detail::scaled_margin_sign<Number, Dim>(det, w, ks - kt, cones[k]);
  });
}

template <int Dim>
std::optional<bool> face_causality_by_filter(const FaceCoordinates<Dim, double>& face,
                                             std::span<const Cone> cones) {
  return face_causality_by_bound<Filtered, Dim>(face, cones);
}

// The second stage of face_is_causal on double inputs: the same evaluation in double-word
// arithmetic with its running error bound (double_word.hpp), whose differences of inputs are
// exact. It decides the probes next to a root of the margin, a last-bit distance from it,
// which are out of the filter's reach.
template <int Dim>
std::optional<bool> face_causality_by_double_word(const FaceCoordinates<Dim, double>& face,
                                                  std::span<const Cone> cones) {
  return face_causality_by_bound<DoubleWord, Dim>(face, cones);
}

namespace causal_face_detail {

// The face's causality from a gradient in a number type whose signs may be unsure: the
// certain answer, or nullopt. A certain negative margin at any cone decides alone.
template <class Number, int Dim, class Cones>
std::optional<bool> causality_from_gradient(const FaceGradient<Number, Dim>& gradient,
                                            const Cones& cones) {
  const std::optional<int> det_sign = certain_sign(gradient.det);
  if (!det_sign) return std::nullopt;
  if (*det_sign == 0) return false;
  return all_non_negative(
      cones.size(), [&](std::size_t k) { return certain_sign(cone_margin(gradient, cones[k])); });
}

}  // namespace causal_face_detail

// The Dyadic stage: exact unless a number outgrows Dyadic's limbs (then nullopt). A NaN or
// infinite input is an overflowed Dyadic: w is checked too, so that a degenerate projection
// does not decide a face whose times are not finite (Rational rejects those).
template <int Dim>
std::optional<bool> face_causality_by_dyadic(const FaceCoordinates<Dim, double>& face,
                                             std::span<const Cone> cones) {
  const FaceGradient<Dyadic, Dim> gradient = face_gradient<Dyadic, Dim>(face);
  bool overflow = gradient.det.overflow();
  for (const Dyadic& wi : gradient.w) overflow = overflow || wi.overflow();
  if (overflow) return std::nullopt;
  return causal_face_detail::causality_from_gradient(gradient, cones);
}

// True iff the face is causal at every cone in `cones` (and its projection is not
// degenerate), through the decision ladder (decide.hpp) for double inputs.
// NaN or infinite coordinates throw std::domain_error; they are never decided.
template <int Dim, class Input, class Scalar>
bool face_is_causal(const FaceCoordinates<Dim, Input>& face,
                    std::span<const BasicCone<Scalar>> cones) {
  auto exactly = [&] {
    const FaceGradient<Rational, Dim> exact = face_gradient<Rational, Dim>(face);
    if (exact.det.is_zero()) return false;
    for (const auto& cone : cones) {
      if (exact_sign(cone_margin(exact, cone)) < 0) return false;
    }
    return true;
  };
  if constexpr (std::is_same_v<Input, double> && std::is_same_v<Scalar, double>) {
    return decide_signs<bool>([&](auto tag) -> std::optional<bool> {
      using Number = typename decltype(tag)::type;
      if constexpr (std::is_same_v<Number, Filtered>) {
        return face_causality_by_filter<Dim>(face, cones);
      } else if constexpr (std::is_same_v<Number, DoubleWord>) {
        return face_causality_by_double_word<Dim>(face, cones);
      } else if constexpr (std::is_same_v<Number, Dyadic>) {
        return face_causality_by_dyadic<Dim>(face, cones);
      } else {
        return exactly();
      }
    });
  } else {
    return exactly();
  }
}

}  // namespace tents
