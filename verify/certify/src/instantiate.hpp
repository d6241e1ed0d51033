#pragma once
// The certifier's decisions are templates over the space dimension N (1..3) and the input
// number type (double on the fast path, Rational otherwise); each .cpp instantiates its own
// for the six combinations with TENTS_FOR_EACH_DIMENSION_AND_INPUT(ITS_MACRO).

#define TENTS_FOR_EACH_DIMENSION_AND_INPUT(M) \
  M(1, double)                                \
  M(2, double)                                \
  M(3, double)                                \
  M(1, Rational)                              \
  M(2, Rational)                              \
  M(3, Rational)
