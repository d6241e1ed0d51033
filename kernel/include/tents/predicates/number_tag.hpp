#pragma once
// The tag by which one predicate formula, written once as a generic callable, is asked for
// its value in a given number type.

namespace tents {

template <class Number>
struct NumberTag {
  using type = Number;
};

}  // namespace tents
