#pragma once
// Runtime space dimension to compile-time dimension: the hot loops are templates over Dim.

#include <stdexcept>
#include <type_traits>

namespace tents {

template <class Body>
decltype(auto) with_dimension(int dimension, Body&& body) {
  switch (dimension) {
    case 1:
      return body(std::integral_constant<int, 1>{});
    case 2:
      return body(std::integral_constant<int, 2>{});
    case 3:
      return body(std::integral_constant<int, 3>{});
    default:
      throw std::logic_error("space dimension must be 1, 2 or 3");
  }
}

}  // namespace tents
