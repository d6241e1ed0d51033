// Differential target for orientation_sign (dims 1..4): every stage against a Rational
// Gaussian elimination. The filter must never claim a wrong sign and its error bound must
// hold; the dyadic stage, when it does not overflow, must give the exact sign; the public
// predicate and the Rational instantiation of the template must agree with the reference.
// Non-finite inputs are not decided by contract (readers reject them first): the dyadic
// stage must refuse them and the public predicate must throw std::domain_error.
#include "check.hpp"
#include "configurations.hpp"
#include "exact_reference.hpp"
#include "tents/predicates/orientation.hpp"

namespace {

using namespace tents;
using tents::fuzz::require;

template <int D>
void run(fuzz::FuzzInput& in) {
  const std::vector<double> flat = fuzz::fuzz_points(in, D + 1, D);
  SimplexPoints<D, double> p{};
  for (int i = 0; i <= D; ++i) {
    for (int j = 0; j < D; ++j) p[i][j] = flat[i * D + j];
  }
  if (!fuzz::all_finite(flat)) {
    for (const double v : flat) require(std::isfinite(v) || Dyadic(v).overflow(), "Dyadic(inf)");
    fuzz::require_rejected([&] { (void)orientation_sign<D>(p); },
                           "orientation_sign decides a non-finite input");
    return;
  }
  fuzz::RationalMatrix rows(D, std::vector<Rational>(D));
  for (int i = 0; i < D; ++i) {
    for (int j = 0; j < D; ++j) rows[i][j] = to_rational(p[i + 1][j]) - to_rational(p[0][j]);
  }
  const Rational exact = fuzz::reference_determinant(rows);
  const int expected = fuzz::sign_of(exact);

  fuzz::check_filter_bound(orientation_determinant<Filtered, D>(p), exact);
  const Dyadic dyadic = orientation_determinant<Dyadic, D>(p);
  require(dyadic.overflow() || dyadic.sign() == expected, "dyadic stage gives a wrong sign");
  require(orientation_determinant<Rational, D>(p) == exact, "cofactor determinant is wrong");
  require(orientation_sign<D>(p) == expected, "orientation_sign is wrong");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::FuzzInput in(data, size);
  switch (in.byte() % 4) {
    case 0:
      run<1>(in);
      break;
    case 1:
      run<2>(in);
      break;
    case 2:
      run<3>(in);
      break;
    default:
      run<4>(in);
  }
  return 0;
}
