#pragma once
// Glue that lets one predicate formula run over doubles-as-input (filter, then exact) and
// over rationals-as-input (exact only).

#include <optional>
#include <type_traits>

#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"
#include "tents/number/sign.hpp"

namespace tents {

template <class Number>
struct NumberTag {
  using type = Number;
};

// Converts one input (double or Rational) into the evaluation number type.
template <class Number, class Input>
Number as_number(const Input& x) {
  if constexpr (std::is_same_v<Input, double>) {
    return lift<Number>(x);
  } else {
    static_assert(std::is_same_v<Number, Rational>, "rational inputs are evaluated exactly");
    return x;
  }
}

// The exact stages alone: Dyadic for double inputs (Rational when it overflows), Rational
// for rational inputs. For predicates that run a filter of their own first.
template <class Input, class Formula>
int decide_sign_exactly(const Formula& formula) {
  if constexpr (std::is_same_v<Input, double>) {
    const Dyadic exact = formula(NumberTag<Dyadic>{});
    if (!exact.overflow()) return exact.sign();
    ++filter_stats().needed_rational;
  }
  return exact_sign(formula(NumberTag<Rational>{}));
}

// Runs `formula` (a generic callable taking a NumberTag and returning a number) with the
// filter when the inputs are doubles, and exactly when the filter is unsure or the inputs
// are rationals. Returns the exact sign.
template <class Input, class Formula>
int decide_sign(const Formula& formula) {
  if constexpr (std::is_same_v<Input, double>) {
    const std::optional<int> quick = certain_sign(formula(NumberTag<Filtered>{}));
    if (quick) {
      ++filter_stats().decided_by_filter;
      return *quick;
    }
    ++filter_stats().needed_exact;
  }
  return decide_sign_exactly<Input>(formula);
}

}  // namespace tents
