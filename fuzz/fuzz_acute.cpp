// Differential target for is_acute (dims 2 and 3). Reference, over rationals: in 2D the
// angle at each vertex is acute iff the dot product of its two edges is positive; in 3D
// the barycentric gradients are the columns of E^-1 (Gauss-Jordan) and the dihedral angle
// between facets i and j is acute iff grad_i . grad_j < 0. Right angles (the boundary, not
// acute) are the interesting inputs, so most configurations start from lattice points.
#include "check.hpp"
#include "configurations.hpp"
#include "exact_reference.hpp"
#include "tents/predicates/acute.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;

template <int Dim>
bool reference_acute(const SimplexPoints<Dim, Rational>& p) {
  fuzz::RationalMatrix e(Dim, std::vector<Rational>(Dim));
  for (int i = 0; i < Dim; ++i) {
    for (int j = 0; j < Dim; ++j) e[i][j] = p[i + 1][j] - p[0][j];
  }
  fuzz::RationalMatrix inverse;
  if (!fuzz::reference_inverse(e, &inverse)) return false;  // degenerate
  if constexpr (Dim == 2) {
    for (int v = 0; v < 3; ++v) {
      const auto& a = p[(v + 1) % 3];
      const auto& b = p[(v + 2) % 3];
      const Rational dot =
          (a[0] - p[v][0]) * (b[0] - p[v][0]) + (a[1] - p[v][1]) * (b[1] - p[v][1]);
      if (dot <= 0) return false;
    }
    return true;
  } else {
    // grad(lambda_k), k >= 1, is column k - 1 of E^-1 (E has rows x_k - x_0).
    std::vector<std::vector<Rational>> grad(Dim + 1, std::vector<Rational>(Dim, Rational(0)));
    for (int k = 1; k <= Dim; ++k) {
      for (int j = 0; j < Dim; ++j) grad[k][j] = inverse[j][k - 1];
    }
    for (int j = 0; j < Dim; ++j) {
      for (int k = 1; k <= Dim; ++k) grad[0][j] -= grad[k][j];
    }
    for (int a = 0; a <= Dim; ++a) {
      for (int b = a + 1; b <= Dim; ++b) {
        Rational dot(0);
        for (int j = 0; j < Dim; ++j) dot += grad[a][j] * grad[b][j];
        if (dot >= 0) return false;
      }
    }
    return true;
  }
}

template <int Dim>
void run(fuzz::FuzzInput& in) {
  const std::vector<double> flat = fuzz::fuzz_points(in, Dim + 1, Dim);
  SimplexPoints<Dim, double> p{};
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) p[i][j] = flat[i * Dim + j];
  }
  if (!fuzz::all_finite(flat)) {
    for (const double v : flat) require(std::isfinite(v) || Dyadic(v).overflow(), "Dyadic(inf)");
    fuzz::require_rejected([&] { (void)is_acute<Dim, double>(p); },
                           "is_acute decides a non-finite input");
    return;
  }
  SimplexPoints<Dim, Rational> q{};
  for (int i = 0; i <= Dim; ++i) {
    for (int j = 0; j < Dim; ++j) q[i][j] = to_rational(p[i][j]);
  }
  const bool expected = reference_acute<Dim>(q);
  require(is_acute<Dim, double>(p) == expected, "is_acute (doubles) disagrees with the reference");
  require(is_acute<Dim, Rational>(q) == expected, "is_acute (rationals) disagrees");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  if (in.flag()) {
    run<2>(in);
  } else {
    run<3>(in);
  }
  return 0;
}
