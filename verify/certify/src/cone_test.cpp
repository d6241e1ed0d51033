// The certifier's cone test (cone_test.hpp): the face normal by cofactors, the division-free
// test at every cone, the --lipschitz test as sums of square roots decided by squaring, and
// the slope ratio rounded correctly by exact comparisons with doubles and their midpoints.

#include "cone_test.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <type_traits>

#include "fixed_point.hpp"
#include "instantiate.hpp"
#include "tents/number/dyadic.hpp"
#include "tents/number/sign.hpp"
#include "tents/predicates/linear_algebra.hpp"
#include "tents/predicates/number_traits.hpp"

namespace tents::verify::detail {
namespace {

constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kInf = std::numeric_limits<double>::infinity();

// The sign a stage is sure of: the filter when its bound allows, the dyadic stage unless it
// overflowed, rationals always.
std::optional<int> sure_sign(const Filtered& x) {
  return certain_sign(x);
}
std::optional<int> sure_sign(const Dyadic& x) {
  if (x.overflow()) return std::nullopt;
  return x.sign();
}
std::optional<int> sure_sign(const Rational& x) {
  return x.sign();
}

template <class Number>
Number lipschitz_as(const Lipschitz& l);
template <>
Filtered lipschitz_as<Filtered>(const Lipschitz& l) {
  return l.filtered;
}
template <>
Dyadic lipschitz_as<Dyadic>(const Lipschitz& l) {
  return Dyadic(l.nearest);  // only when l.is_double
}
template <>
Rational lipschitz_as<Rational>(const Lipschitz& l) {
  return l.exact;
}

// x = (m + c) 2^e with doubles m and c: a double (c = 0, e = 0), or the midpoint of two
// adjacent doubles (e = -1), which is not always a double. Every stage forms it exactly
// (the filter with its bound), so comparisons with midpoints need no rounding.
struct Abscissa {
  double m = 0.0;
  double c = 0.0;
  int e = 0;
};

template <class Number>
Number value_of(const Abscissa& x) {
  Number v = lift<Number>(x.m);
  if (x.c != 0.0) v = v + lift<Number>(x.c);
  if (x.e != 0) {
    const int e1 = x.e / 2;  // two factors, so that no power of two leaves the double range
    v = v * lift<Number>(std::ldexp(1.0, e1)) * lift<Number>(std::ldexp(1.0, x.e - e1));
  }
  return v;
}

template <class Input>
bool same_metric(const BasicCone<Input>& a, const BasicCone<Input>& b, int n) {
  if (a.isotropic || b.isotropic) return a.isotropic == b.isotropic;
  for (int k = 0; k < n * (n + 1) / 2; ++k) {
    if (!(a.metric[k] == b.metric[k])) return false;
  }
  return true;
}

// Equal cones give equal quantities and tests: each is computed and tested once, at the
// first vertex that has it (a constant field has one class of each kind).
template <int N, class Input>
struct Classes {
  std::array<int, N + 1> metric{};     // the first vertex with the same metric
  std::array<int, N + 1> bound{};      // the first vertex with the same slope and speed
  std::array<bool, N + 1> distinct{};  // no earlier vertex has the same metric and bound

  explicit Classes(const ConeFace<N, Input>& face) {
    for (int v = 0; v <= N; ++v) {
      const BasicCone<Input>& c = face.cones[v];
      metric[v] = v;
      bound[v] = v;
      for (int w = 0; w < v; ++w) {
        if (metric[w] == w && same_metric(face.cones[w], c, N)) {
          metric[v] = w;
          break;
        }
      }
      for (int w = 0; w < v; ++w) {
        if (bound[w] == w && face.cones[w].slope == c.slope && face.cones[w].speed == c.speed) {
          bound[v] = w;
          break;
        }
      }
      distinct[v] = true;
      for (int w = 0; w < v; ++w) {
        if (metric[w] == metric[v] && bound[w] == bound[v]) distinct[v] = false;
      }
    }
  }
};

constexpr int pair_count(int n) {
  return n * (n + 1) / 2;  // pairs of the n + 1 vertices
}

template <class Number, int N>
struct Quantities {
  std::array<Number, N + 1> normal;            // the cofactor normal; normal[N] = n_t
  std::array<Number, N + 1> quadratic;         // n_x^T M n_x at each metric class's vertex
  std::array<Number, pair_count(N)> distance;  // squared space distances (--lipschitz only)
};

template <class Number, int N, class Input>
Quantities<Number, N> quantities(const ConeFace<N, Input>& face, const Classes<N, Input>& classes,
                                 bool distances) {
  Quantities<Number, N> q;
  std::array<std::array<Number, N + 1>, N> edges;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= N; ++j) {
      edges[i][j] = as_number<Number>(face.points[i + 1][j]) - as_number<Number>(face.points[0][j]);
    }
  }
  for (int j = 0; j <= N; ++j) {
    Matrix<Number, N> minor;
    for (int i = 0; i < N; ++i) {
      for (int c = 0; c < N; ++c) minor[i][c] = edges[i][c < j ? c : c + 1];
    }
    const Number d = determinant<Number, N>(minor);
    q.normal[j] = (N + j) % 2 == 0 ? d : -d;
  }
  for (int v = 0; v <= N; ++v) {
    if (classes.metric[v] != v) continue;
    const BasicCone<Input>& cone = face.cones[v];
    const auto& n = q.normal;
    if (cone.isotropic) {
      Number s = n[0] * n[0];
      for (int j = 1; j < N; ++j) s += n[j] * n[j];
      q.quadratic[v] = s;
    } else {
      Number s = n[0] * n[0] * as_number<Number>(cone.metric[0]);
      for (int j = 1; j < N; ++j) {
        s += n[j] * n[j] * as_number<Number>(cone.metric[packed_index(j, j)]);
        for (int i = 0; i < j; ++i) {
          const Number cross = n[i] * n[j] * as_number<Number>(cone.metric[packed_index(i, j)]);
          s += cross + cross;
        }
      }
      q.quadratic[v] = s;
    }
  }
  if (distances) {
    int k = 0;
    for (int a = 0; a <= N; ++a) {
      for (int b = a + 1; b <= N; ++b) {
        Number s{};
        for (int j = 0; j < N; ++j) {
          const Number d =
              as_number<Number>(face.points[a][j]) - as_number<Number>(face.points[b][j]);
          if (j == 0) {
            s = d * d;
          } else {
            s += d * d;
          }
        }
        q.distance[k++] = s;
      }
    }
  }
  return q;
}

struct Verdict {
  bool causal = false;
  int time_sign = 0;  // sign of n_t
};

// The decision at one stage; nullopt when the stage is not sure of a sign it needs.
template <class Number, int N, class Input>
std::optional<Verdict> judge(const Quantities<Number, N>& q, const ConeFace<N, Input>& face,
                             const Classes<N, Input>& classes, const Lipschitz* lipschitz) {
  const Number& nt = q.normal[N];
  // Every outcome needs the sign of n_t: it says whether the ratio is finite, and which side
  // is above.
  const std::optional<int> time_sign = sure_sign(nt);
  if (!time_sign) return std::nullopt;
  if (*time_sign == 0) return Verdict{false, 0};
  bool unsure = false;
  // True when x is certainly negative (or certainly <= 0 when strict): the face fails
  // whatever the other signs are.
  const auto fails = [&](const Number& x, bool strict) {
    const std::optional<int> s = sure_sign(x);
    if (!s) {
      unsure = true;
      return false;
    }
    return strict ? *s <= 0 : *s < 0;
  };
  const Number nt2 = nt * nt;
  if (!lipschitz) {
    for (int v = 0; v <= N; ++v) {
      if (!classes.distinct[v]) continue;
      const Number slope = as_number<Number>(face.cones[v].slope);
      const Number speed = as_number<Number>(face.cones[v].speed);
      if (fails(slope * slope * nt2 - speed * speed * q.quadratic[classes.metric[v]], false)) {
        return Verdict{false, *time_sign};
      }
    }
  } else {
    const Number l = lipschitz_as<Number>(*lipschitz);
    const Number l2nt2 = l * l * nt2;
    for (int u = 0; u <= N; ++u) {
      if (classes.bound[u] != u) continue;
      const Number slope = as_number<Number>(face.cones[u].slope);
      const Number speed = as_number<Number>(face.cones[u].speed);
      const Number sp2 = speed * speed;
      const Number c = slope * slope * nt2;
      for (int k = 0; k < pair_count(N); ++k) {
        const Number b = l2nt2 * sp2 * q.distance[k];
        if (fails(c - b, true)) return Verdict{false, *time_sign};  // s_face <= 0
        for (int v = 0; v <= N; ++v) {
          if (classes.metric[v] != v) continue;
          const Number a = sp2 * q.quadratic[v];
          const Number e = c - a - b;
          if (fails(e, false)) return Verdict{false, *time_sign};
          const Number ab = a * b;
          const Number ab2 = ab + ab;
          if (fails(e * e - (ab2 + ab2), false)) return Verdict{false, *time_sign};
        }
      }
    }
  }
  if (unsure) return std::nullopt;
  return Verdict{true, *time_sign};
}

// sign(a 2^ea - b 2^eb) for a, b >= 0 whose shifted values stay below 2^511.
int compare_scaled(const WideInteger<8>& a, long ea, const WideInteger<8>& b, long eb) {
  if (a.is_zero() || b.is_zero()) return a.is_zero() ? (b.is_zero() ? 0 : -1) : 1;
  const long la = a.bit_length() + ea, lb = b.bit_length() + eb;
  if (la != lb) return la > lb ? 1 : -1;
  // Equal lengths: the one shifted has the other's length, below 2^511.
  const WideInteger<8> x = ea > eb ? a.shifted_left(static_cast<int>(ea - eb)) : a;
  const WideInteger<8> y = eb > ea ? b.shifted_left(static_cast<int>(eb - ea)) : b;
  return x < y ? -1 : (y < x ? 1 : 0);
}

// A positive double as m 2^e, m an integer below 2^53.
void split_double(double x, std::int64_t& m, long& e) {
  int exponent = 0;
  m = static_cast<std::int64_t>(std::ldexp(std::frexp(x, &exponent), 53));
  e = exponent - 53;
}

// The exact stage without allocation, for isotropic cones without --lipschitz on the
// fixed-point coordinates: the face's edges are integers below 2^62 (fixed_point.hpp), so
// its cofactor normal (N x N minors) is below 6 * 2^186 < 2^189 (WideInteger<4>), n_t^2 and
// |n_x|^2 below 3 * 2^378, and each side of slope^2 n_t^2 >= speed^2 |n_x|^2, with slope and
// speed written m 2^e (m < 2^53), is an integer below 2^487 times a power of two
// (WideInteger<8>). Both sides carry the same scale 2^(2 E N), which cancels. nullopt when
// it does not apply.
template <int N>
std::optional<Verdict> judge_fixed(const ConeFace<N, double>& face,
                                   const Classes<N, double>& classes) {
  for (int v = 0; v <= N; ++v) {
    if (face.fixed[v] == nullptr || !face.cones[v].isotropic) return std::nullopt;
    if (!(face.cones[v].slope > 0) || !(face.cones[v].speed > 0) ||
        !std::isfinite(face.cones[v].slope) || !std::isfinite(face.cones[v].speed))
      return std::nullopt;
  }
  std::array<std::array<std::int64_t, N + 1>, N> edges;
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j <= N; ++j) edges[i][j] = face.fixed[i + 1][j] - face.fixed[0][j];
  }
  std::array<WideInteger<4>, N + 1> normal;
  for (int j = 0; j <= N; ++j) {
    IntegerRows<N> minor;
    for (int i = 0; i < N; ++i) {
      for (int c = 0; c < N; ++c) minor[i][c] = edges[i][c < j ? c : c + 1];
    }
    const WideInteger<4> d = wide_minor<N>(minor, 0, 0);
    normal[j] = (N + j) % 2 == 0 ? d : -d;
  }
  const int time_sign = normal[N].sign();
  if (time_sign == 0) return Verdict{false, 0};
  const WideInteger<8> nt2 = multiply<8>(normal[N], normal[N]);
  WideInteger<8> quadratic;
  for (int j = 0; j < N; ++j) quadratic += multiply<8>(normal[j], normal[j]);
  for (int v = 0; v <= N; ++v) {
    if (!classes.distinct[v]) continue;
    std::int64_t ms = 0, mv = 0;
    long es = 0, ev = 0;
    split_double(face.cones[v].slope, ms, es);
    split_double(face.cones[v].speed, mv, ev);
    const WideInteger<8> left =
        multiply<8>(multiply<2>(WideInteger<1>::from(ms), WideInteger<1>::from(ms)), nt2);
    const WideInteger<8> right =
        multiply<8>(multiply<2>(WideInteger<1>::from(mv), WideInteger<1>::from(mv)), quadratic);
    if (compare_scaled(left, 2 * es, right, 2 * ev) < 0) return Verdict{false, time_sign};
  }
  return Verdict{true, time_sign};
}

// sign(ratio - x), or nullopt when the stage is not sure. Needs n_t != 0.
template <class Number, int N, class Input>
std::optional<int> compare_at(const Quantities<Number, N>& q, const ConeFace<N, Input>& face,
                              const Classes<N, Input>& classes, const Lipschitz* lipschitz,
                              const Abscissa& at) {
  const Number x = value_of<Number>(at);
  const Number x2 = x * x;
  const Number nt2 = q.normal[N] * q.normal[N];
  int result = -1;
  if (!lipschitz) {
    // ratio_v <= x iff speed^2 n_x^T M n_x <= x^2 slope^2 n_t^2.
    for (int v = 0; v <= N; ++v) {
      if (!classes.distinct[v]) continue;
      const Number slope = as_number<Number>(face.cones[v].slope);
      const Number speed = as_number<Number>(face.cones[v].speed);
      const std::optional<int> s =
          sure_sign(speed * speed * q.quadratic[classes.metric[v]] - x2 * slope * slope * nt2);
      if (!s) return std::nullopt;
      result = std::max(result, *s);
    }
    return result;
  }
  const Number l = lipschitz_as<Number>(*lipschitz);
  const Number l2nt2 = l * l * nt2;
  // s_face <= 0 for some slope and pair: the ratio is the largest double.
  bool positive = true;
  for (int u = 0; u <= N && positive; ++u) {
    if (classes.bound[u] != u) continue;
    const Number slope = as_number<Number>(face.cones[u].slope);
    const Number speed = as_number<Number>(face.cones[u].speed);
    const Number c = slope * slope * nt2;
    const Number bl = l2nt2 * speed * speed;
    for (int k = 0; k < pair_count(N) && positive; ++k) {
      const std::optional<int> s = sure_sign(c - bl * q.distance[k]);
      if (!s) return std::nullopt;
      positive = *s > 0;
    }
  }
  if (!positive) {
    const std::optional<int> s = sure_sign(lift<Number>(kMax) - x);
    if (!s) return std::nullopt;
    return *s;
  }
  // term = sqrt(g^T M_v g) / (sigma_u - L sqrt(D_k)) <= x iff
  // sqrt(A) + sqrt(x^2 B) <= sqrt(x^2 C) (cone_test.hpp), decided by squaring.
  for (int u = 0; u <= N; ++u) {
    if (classes.bound[u] != u) continue;
    const Number slope = as_number<Number>(face.cones[u].slope);
    const Number speed = as_number<Number>(face.cones[u].speed);
    const Number sp2 = speed * speed;
    const Number c = x2 * slope * slope * nt2;
    for (int k = 0; k < pair_count(N); ++k) {
      const Number b = x2 * l2nt2 * sp2 * q.distance[k];
      for (int v = 0; v <= N; ++v) {
        if (classes.metric[v] != v) continue;
        const Number a = sp2 * q.quadratic[v];
        const Number e = c - a - b;
        const std::optional<int> se = sure_sign(e);
        if (!se) return std::nullopt;
        int below = -1;  // sign(sqrt(C) - sqrt(A) - sqrt(B)) = sign(x - term)
        if (*se >= 0) {
          const Number ab = a * b;
          const Number ab2 = ab + ab;
          const std::optional<int> sf = sure_sign(e * e - (ab2 + ab2));
          if (!sf) return std::nullopt;
          below = *sf;
        }
        result = std::max(result, -below);
      }
    }
  }
  return result;
}

// ---- Bounds on the ratio in double interval arithmetic, rounded outwards: every IEEE
// operation is correctly rounded, so the exact result lies between the neighbours of the
// rounded one (underflow and overflow included).

struct Interval {
  double lo = 0.0;
  double hi = kInf;
};

// std::nextafter(x, +-infinity) without the library call (it runs several times per face):
// the next pattern away from or towards zero; NaN and the infinity in the direction stay.
double up(double x) {
  if (std::isnan(x) || x == kInf) return x;
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? bits + 1 : bits - 1);
}
double down(double x) {
  return -up(-x);
}

// NaN (0 x inf, inf - inf) widens to the whole line: the bounds stay rigorous.
Interval clean(Interval a) {
  if (std::isnan(a.lo)) a.lo = -kInf;
  if (std::isnan(a.hi)) a.hi = kInf;
  return a;
}

Interval interval_of(double x) {
  return {x, x};
}
Interval interval_of(const Filtered& x) {
  if (!std::isfinite(x.value) || !std::isfinite(x.error)) return {-kInf, kInf};
  return {down(x.value - x.error), up(x.value + x.error)};
}
Interval interval_of(const Rational& x) {
  const double d = nearest_double(x);
  return {down(d), up(d)};
}

Interval nonnegative(Interval a) {
  a = clean(a);
  return {std::max(a.lo, 0.0), std::max(a.hi, 0.0)};
}
Interval magnitude(Interval a) {
  if (a.lo >= 0) return a;
  if (a.hi <= 0) return {-a.hi, -a.lo};
  return {0.0, std::max(-a.lo, a.hi)};
}
Interval times(Interval a, Interval b) {  // a, b >= 0
  return nonnegative({a.lo == 0 || b.lo == 0 ? 0.0 : down(a.lo * b.lo), up(a.hi * b.hi)});
}
Interval over(Interval a, Interval b) {  // a, b >= 0
  return nonnegative({b.hi == kInf ? 0.0 : down(a.lo / b.hi), b.lo <= 0 ? kInf : up(a.hi / b.lo)});
}
Interval root(Interval a) {  // a >= 0
  return nonnegative({down(std::sqrt(a.lo)), up(std::sqrt(a.hi))});
}
Interval minus(Interval a, Interval b) {
  return clean({down(a.lo - b.hi), up(a.hi - b.lo)});
}

template <class Number, int N, class Input>
RatioBounds bounds_of(const Quantities<Number, N>& q, const ConeFace<N, Input>& face,
                      const Classes<N, Input>& classes, const Lipschitz* lipschitz) {
  const Interval nt = magnitude(interval_of(q.normal[N]));
  Interval ratio{0.0, 0.0};
  const auto widen = [&](Interval r) {
    ratio = {std::max(ratio.lo, r.lo), std::max(ratio.hi, r.hi)};
  };
  if (!lipschitz) {
    for (int v = 0; v <= N; ++v) {
      if (!classes.distinct[v]) continue;
      const Interval k = nonnegative(interval_of(q.quadratic[classes.metric[v]]));
      const Interval speed = nonnegative(interval_of(face.cones[v].speed));
      const Interval slope = nonnegative(interval_of(face.cones[v].slope));
      widen(over(times(speed, root(k)), times(slope, nt)));
    }
  } else {
    Interval gradient{0.0, 0.0};  // max_v sqrt(g^T M_v g)
    Interval sigma{kInf, kInf};   // min_u slope_u / speed_u
    Interval diameter{0.0, 0.0};
    for (int v = 0; v <= N; ++v) {
      if (classes.metric[v] == v) {
        const Interval g = over(root(nonnegative(interval_of(q.quadratic[v]))), nt);
        gradient = {std::max(gradient.lo, g.lo), std::max(gradient.hi, g.hi)};
      }
      if (classes.bound[v] == v) {
        const Interval s = over(nonnegative(interval_of(face.cones[v].slope)),
                                nonnegative(interval_of(face.cones[v].speed)));
        sigma = {std::min(sigma.lo, s.lo), std::min(sigma.hi, s.hi)};
      }
    }
    for (int k = 0; k < pair_count(N); ++k) {
      const Interval d = root(nonnegative(interval_of(q.distance[k])));
      diameter = {std::max(diameter.lo, d.lo), std::max(diameter.hi, d.hi)};
    }
    const Interval l = nonnegative(interval_of(lipschitz->filtered));
    const Interval bound = minus(sigma, times(l, diameter));
    if (bound.hi <= 0) {
      widen({kMax, kMax});
    } else {
      widen(over(gradient, nonnegative(bound)));
    }
  }
  return {std::min(ratio.lo, kMax), std::min(ratio.hi, kMax)};
}

// x as a long double: the nearest double of x / 2^k times 2^k.
long double approximate(const Rational& x) {
  if (x.is_zero()) return 0;
  const long shift =
      static_cast<long>(msb(abs(numerator(x)))) - static_cast<long>(msb(denominator(x)));
  Rational y = x;
  mpq_ptr p = y.backend().data();
  if (shift > 0) {
    mpq_div_2exp(p, p, static_cast<mp_bitcnt_t>(shift));
  } else {
    mpq_mul_2exp(p, p, static_cast<mp_bitcnt_t>(-shift));
  }
  return std::ldexp(static_cast<long double>(nearest_double(y)), static_cast<int>(shift));
}
long double approximate(double x) {
  return x;
}

// NaN and infinity are never decided: only the rational stage sees them, and it rejects
// them (std::domain_error), as the kernel's predicates do. A degenerate projection must not
// decide a face whose times are not numbers.
template <int N>
bool all_finite(const ConeFace<N, double>& face) {
  for (const auto& p : face.points) {
    for (const double x : p) {
      if (!std::isfinite(x)) return false;
    }
  }
  return true;
}

// Exact comparisons of one face's ratio with many abscissas: the quantities of each stage
// are computed once, when first needed.
template <int N, class Input>
class RatioComparer {
 public:
  RatioComparer(const ConeFace<N, Input>& face, const Lipschitz* lipschitz)
      : face_(face), classes_(face), lipschitz_(lipschitz) {}

  int operator()(const Abscissa& x) {
    const bool distances = lipschitz_ != nullptr;
    if constexpr (std::is_same_v<Input, double>) {
      if (!all_finite(face_))
        return *compare_at(quantities<Rational, N>(face_, classes_, distances), face_, classes_,
                           lipschitz_, x);
      if (!filtered_) filtered_ = quantities<Filtered, N>(face_, classes_, distances);
      if (const auto s = compare_at(*filtered_, face_, classes_, lipschitz_, x)) return *s;
      if (!lipschitz_ || lipschitz_->is_double) {
        if (!dyadic_) dyadic_ = quantities<Dyadic, N>(face_, classes_, distances);
        if (const auto s = compare_at(*dyadic_, face_, classes_, lipschitz_, x)) return *s;
      }
    }
    return *compare_at(exact(), face_, classes_, lipschitz_, x);
  }

  // A guess of the ratio from the exact quantities in long double (whose exponents reach far
  // beyond the doubles'), for faces whose filter bounds say little: it only saves bisection
  // steps, the comparisons decide.
  RatioBounds estimate() {
    const Quantities<Rational, N>& q = exact();
    const long double nt = std::fabs(approximate(q.normal[N]));
    long double ratio = 0;
    if (!lipschitz_) {
      for (int v = 0; v <= N; ++v) {
        const BasicCone<Input>& c = face_.cones[v];
        ratio = std::max(ratio, approximate(c.speed) *
                                    std::sqrt(approximate(q.quadratic[classes_.metric[v]])) /
                                    (approximate(c.slope) * nt));
      }
    } else {
      long double gradient = 0, sigma = HUGE_VALL, diameter = 0;
      for (int v = 0; v <= N; ++v) {
        if (classes_.metric[v] == v)
          gradient = std::max(gradient, std::sqrt(approximate(q.quadratic[v])) / nt);
        sigma =
            std::min(sigma, approximate(face_.cones[v].slope) / approximate(face_.cones[v].speed));
      }
      for (const Rational& d : q.distance) diameter = std::max(diameter, approximate(d));
      const long double bound = sigma - approximate(lipschitz_->exact) * std::sqrt(diameter);
      ratio = bound > 0 ? gradient / bound : static_cast<long double>(kMax);
    }
    if (!(ratio >= 0)) return {};  // NaN: no guess
    const double guess = static_cast<double>(std::min(ratio, static_cast<long double>(kMax)));
    return {guess * (1 - 0x1p-40), std::min(guess * (1 + 0x1p-40), kMax)};
  }

 private:
  const Quantities<Rational, N>& exact() {
    if (!exact_) exact_ = quantities<Rational, N>(face_, classes_, lipschitz_ != nullptr);
    return *exact_;
  }

  const ConeFace<N, Input>& face_;
  Classes<N, Input> classes_;
  const Lipschitz* lipschitz_;
  std::optional<Quantities<Filtered, N>> filtered_;
  std::optional<Quantities<Dyadic, N>> dyadic_;
  std::optional<Quantities<Rational, N>> exact_;
};

std::uint64_t bits_of(double x) {
  return std::bit_cast<std::uint64_t>(x);
}
double double_of(std::uint64_t bits) {
  return std::bit_cast<double>(bits);
}

}  // namespace

Lipschitz::Lipschitz(const Rational& value) : exact(value) {
  nearest = nearest_double(value);
  if (!std::isfinite(nearest)) {  // beyond the doubles: only the rational stage decides
    nearest = kMax;
    filtered = Filtered(kMax, kInf);
    return;
  }
  double d = 0.0;
  is_double = exactly_double(value, &d);
  const double error =
      is_double ? 0.0 : up(nearest_double(Rational(abs(value - to_rational(nearest)))));
  filtered = Filtered(nearest, error);
}

template <int N, class Input>
ConeTest test_face(const ConeFace<N, Input>& face, const Lipschitz* lipschitz) {
  const Classes<N, Input> classes(face);
  const bool distances = lipschitz != nullptr;
  ConeTest out;
  Verdict verdict;
  if constexpr (std::is_same_v<Input, double>) {
    if (!all_finite(face)) {
      (void)quantities<Rational, N>(face, classes, distances);  // throws std::domain_error
    }
    const Quantities<Filtered, N> quick = quantities<Filtered, N>(face, classes, distances);
    out.ratio = bounds_of(quick, face, classes, lipschitz);
    if (const auto v = judge(quick, face, classes, lipschitz)) {
      ++filter_stats().decided_by_filter;
      verdict = *v;
    } else {
      ++filter_stats().needed_exact;
      std::optional<Verdict> exact;
      if (!lipschitz) exact = judge_fixed<N>(face, classes);
      if (!exact && (!lipschitz || lipschitz->is_double)) {
        exact = judge(quantities<Dyadic, N>(face, classes, distances), face, classes, lipschitz);
      }
      if (!exact) {
        ++filter_stats().needed_rational;
        exact = judge(quantities<Rational, N>(face, classes, distances), face, classes, lipschitz);
      }
      verdict = *exact;
    }
  } else {
    const Quantities<Rational, N> q = quantities<Rational, N>(face, classes, distances);
    out.ratio = bounds_of(q, face, classes, lipschitz);
    verdict = *judge(q, face, classes, lipschitz);
  }
  out.causal = verdict.causal;
  out.up = verdict.causal ? verdict.time_sign : 0;
  out.vertical = verdict.time_sign == 0;
  // The verdict bounds the ratio too: at most 1 on a causal face; above 1 on another one
  // (some vertex's term exceeds its bound, or s_face <= 0 and the ratio is the largest double).
  if (!out.vertical) {
    RatioBounds& r = out.ratio;
    const double lo = verdict.causal ? 0.0 : 1.0, hi = verdict.causal ? 1.0 : kMax;
    r = {std::clamp(r.lo, lo, hi), std::clamp(r.hi, lo, hi)};
  }
  return out;
}

template <int N, class Input>
int compare_ratio(const ConeFace<N, Input>& face, const Lipschitz* lipschitz, double x) {
  RatioComparer<N, Input> compare(face, lipschitz);
  return compare(Abscissa{x});
}

template <int N, class Input>
double rounded_ratio(const ConeFace<N, Input>& face, const Lipschitz* lipschitz,
                     RatioBounds bounds) {
  RatioComparer<N, Input> compare(face, lipschitz);
  if (!(bounds.hi <= bounds.lo * (1 + 0x1p-30))) bounds = compare.estimate();
  // Bisection on the bit patterns of non-negative doubles (ordered like the doubles) for
  // the largest double a <= ratio, keeping double_of(lo) <= ratio < double_of(hi); hi = the
  // pattern of infinity stands for "above every double".
  const std::uint64_t infinity = bits_of(kInf);
  std::uint64_t lo = 0, hi = infinity;
  const double start = std::isfinite(bounds.lo) && bounds.lo > 0 ? bounds.lo : 0.0;
  int s = compare(Abscissa{start});
  if (s == 0) return start;
  if (s > 0) lo = bits_of(start);
  if (bounds.hi < kMax && bounds.hi >= start) {
    const double end = up(bounds.hi);
    s = compare(Abscissa{end});
    if (s == 0) return end;
    if (s < 0) hi = bits_of(end);
  }
  while (hi - lo > 1) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    s = compare(Abscissa{double_of(mid)});
    if (s == 0) return double_of(mid);
    (s > 0 ? lo : hi) = mid;
  }
  if (hi == infinity) return kMax;  // above the largest double: capped
  // Strictly between two adjacent doubles (or at lo = 0): the nearest, ties to even.
  const double a = double_of(lo), b = double_of(hi);
  s = compare(Abscissa{a, b, -1});
  if (s < 0) return a;
  if (s > 0) return b;
  return lo % 2 == 0 ? a : b;
}

#define TENTS_INSTANTIATE(N, T)                                                      \
  template ConeTest test_face<N, T>(const ConeFace<N, T>&, const Lipschitz*);        \
  template int compare_ratio<N, T>(const ConeFace<N, T>&, const Lipschitz*, double); \
  template double rounded_ratio<N, T>(const ConeFace<N, T>&, const Lipschitz*, RatioBounds);
TENTS_FOR_EACH_DIMENSION_AND_INPUT(TENTS_INSTANTIATE)
#undef TENTS_INSTANTIATE

}  // namespace tents::verify::detail
