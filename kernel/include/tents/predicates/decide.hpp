#pragma once
// The one decision ladder of the exact predicates on double inputs, as a filtered predicate
// owns its stages: Filtered (53 bits, running error), DoubleWord (106 bits, running error),
// Dyadic (exact while it fits its limbs), Rational (exact). A predicate supplies what each
// stage computes; the ladder owns the order, the fall-through and the statistics, so that
// every predicate counts its decisions the same way: a decision of either filter counts in
// decided_by_filter (the second's in decided_by_double_word too), one of Dyadic or Rational in
// needed_exact, as before the second filter existed.

#include <optional>
#include <type_traits>

#include "tents/number/double_word.hpp"
#include "tents/number/dyadic.hpp"
#include "tents/number/filtered.hpp"
#include "tents/number/rational.hpp"
#include "tents/number/sign.hpp"
#include "tents/predicates/number_tag.hpp"

namespace tents {

// The certain sign of an exact stage's number: Dyadic is unsure only when it overflowed.
inline std::optional<int> certain_sign(const Dyadic& x) {
  if (x.overflow()) return std::nullopt;
  return x.sign();
}
inline std::optional<int> certain_sign(const Rational& x) {
  return exact_sign(x);
}

namespace decide_detail {
template <class T>
struct Unwrap {
  static const T& get(const T& x) { return x; }
};
template <class T>
struct Unwrap<std::optional<T>> {
  // The Rational stage decides every input it accepts (it throws on NaN and infinity).
  static const T& get(const std::optional<T>& x) { return x.value(); }
};
}  // namespace decide_detail

// stage(NumberTag<N>{}) for N = Filtered, DoubleWord, Dyadic returns std::optional<Result>:
// the certain answer at that stage, or nullopt to go on; for N = Rational it returns the
// answer (a Result, or an optional that is never empty). The inputs are doubles.
template <class Result, class Stage>
Result decide_signs(const Stage& stage) {
  FilterStats& stats = filter_stats();
  if (const std::optional<Result> quick = stage(NumberTag<Filtered>{})) {
    ++stats.decided_by_filter;
    return *quick;
  }
  if (const std::optional<Result> second = stage(NumberTag<DoubleWord>{})) {
    ++stats.decided_by_filter;
    ++stats.decided_by_double_word;
    return *second;
  }
  ++stats.needed_exact;
  if (const std::optional<Result> dyadic = stage(NumberTag<Dyadic>{})) return *dyadic;
  ++stats.needed_rational;
  const auto exact = stage(NumberTag<Rational>{});
  return decide_detail::Unwrap<std::remove_cvref_t<decltype(exact)>>::get(exact);
}

// The sign of one formula (a generic callable taking a NumberTag and returning a number of
// that type), every stage running the same formula.
//
// The formula runs on the inputs as they are, so its second stage (DoubleWord) is skipped: it
// would decide at scale 1 what it cannot at 2^+-1000, and a predicate's decisions should not
// depend on the scale of its inputs. A predicate that scales its inputs into range for the
// second stage too (face_is_causal) calls decide_signs itself.
template <class Formula>
int decide_formula_sign(const Formula& formula) {
  return decide_signs<int>([&](auto tag) -> std::optional<int> {
    using Number = typename decltype(tag)::type;
    if constexpr (std::is_same_v<Number, DoubleWord>) {
      return std::nullopt;
    } else {
      return certain_sign(formula(tag));
    }
  });
}

// The same, with a filter of the predicate's own (an std::optional<int>, computed on inputs
// scaled into range, say) in place of the formula's Filtered stage.
template <class Formula>
int decide_formula_sign(const std::optional<int>& filter, const Formula& formula) {
  return decide_signs<int>([&](auto tag) -> std::optional<int> {
    using Number = typename decltype(tag)::type;
    if constexpr (std::is_same_v<Number, Filtered>) {
      return filter;
    } else if constexpr (std::is_same_v<Number, DoubleWord>) {
      return std::nullopt;
    } else {
      return certain_sign(formula(tag));
    }
  });
}

}  // namespace tents
