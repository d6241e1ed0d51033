#pragma once
// Glue that lets one predicate formula run over doubles-as-input (filter, then exact) and
// over rationals-as-input (exact only).

#include <type_traits>

#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"
#include "tents/number/sign.hpp"
#include "tents/predicates/decide.hpp"
#include "tents/predicates/number_tag.hpp"

namespace tents {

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

// Runs `formula` (a generic callable taking a NumberTag and returning a number) through the
// decision ladder when the inputs are doubles (decide.hpp), and exactly when they are
// rationals. Returns the exact sign.
template <class Input, class Formula>
int decide_sign(const Formula& formula) {
  if constexpr (std::is_same_v<Input, double>) {
    return decide_formula_sign(formula);
  } else {
    return exact_sign(formula(NumberTag<Rational>{}));
  }
}

// The same with a filter of the predicate's own (on inputs scaled into range, say) in place
// of the formula's Filtered stage; rational inputs ignore it.
template <class Input, class Formula>
int decide_sign(const std::optional<int>& filter, const Formula& formula) {
  if constexpr (std::is_same_v<Input, double>) {
    return decide_formula_sign(filter, formula);
  } else {
    return exact_sign(formula(NumberTag<Rational>{}));
  }
}

}  // namespace tents
