#pragma once
// Fixed-width signed integers (L 64-bit limbs, two's complement) for the volume stage's
// exact determinants: no allocation, a few dozen word multiplications per simplex.
//
// Every operation is arithmetic modulo 2^(64 L), a ring homomorphism from the integers:
// a sum of products computed this way equals the true value modulo 2^(64 L) whatever the
// intermediate values, so the result is exact as soon as the true final value lies in
// [-2^(64 L - 1), 2^(64 L - 1)). The caller proves that bound (volumes.cpp).

#include <gmp.h>

#include <array>
#include <cstdint>

#include "tents/number/rational.hpp"

namespace tents::verify::detail {

__extension__ typedef unsigned __int128 UnsignedWord2;

template <int L>
struct WideInteger {
  std::array<std::uint64_t, L> limb{};  // least significant first

  static WideInteger from(std::int64_t x) {
    WideInteger out;
    out.limb[0] = static_cast<std::uint64_t>(x);
    for (int i = 1; i < L; ++i) out.limb[i] = x < 0 ? ~std::uint64_t{0} : 0;
    return out;
  }
  bool negative() const { return (limb[L - 1] >> 63) != 0; }
  bool is_zero() const {
    for (const std::uint64_t w : limb) {
      if (w != 0) return false;
    }
    return true;
  }
  int sign() const { return negative() ? -1 : (is_zero() ? 0 : 1); }

  WideInteger operator-() const {
    WideInteger out;
    std::uint64_t carry = 1;
    for (int i = 0; i < L; ++i) {
      out.limb[i] = ~limb[i] + carry;
      carry = carry && out.limb[i] == 0 ? 1 : 0;
    }
    return out;
  }
  WideInteger& operator+=(const WideInteger& b) {
    std::uint64_t carry = 0;
    for (int i = 0; i < L; ++i) {
      const UnsignedWord2 s = static_cast<UnsignedWord2>(limb[i]) + b.limb[i] + carry;
      limb[i] = static_cast<std::uint64_t>(s);
      carry = static_cast<std::uint64_t>(s >> 64);
    }
    return *this;
  }
  WideInteger& operator-=(const WideInteger& b) { return *this += -b; }
  // this * x, modulo 2^(64 L).
  WideInteger times(std::int64_t x) const {
    const std::uint64_t magnitude =
        x < 0 ? ~static_cast<std::uint64_t>(x) + 1 : static_cast<std::uint64_t>(x);
    WideInteger out;
    std::uint64_t carry = 0;
    for (int i = 0; i < L; ++i) {
      const UnsignedWord2 p = static_cast<UnsignedWord2>(limb[i]) * magnitude + carry;
      out.limb[i] = static_cast<std::uint64_t>(p);
      carry = static_cast<std::uint64_t>(p >> 64);
    }
    return x < 0 ? -out : out;
  }
  // The same value in more limbs (sign-extended).
  template <int M>
  WideInteger<M> widen() const {
    static_assert(M >= L);
    WideInteger<M> out;
    for (int i = 0; i < M; ++i)
      out.limb[i] = i < L ? limb[i] : (negative() ? ~std::uint64_t{0} : 0);
    return out;
  }
  friend bool operator<(const WideInteger& a, const WideInteger& b) {
    if (a.negative() != b.negative()) return a.negative();
    for (int i = L - 1; i >= 0; --i) {
      if (a.limb[i] != b.limb[i]) return a.limb[i] < b.limb[i];
    }
    return false;
  }

  // The number of bits of a non-negative value (0 for zero).
  int bit_length() const {
    for (int i = L - 1; i >= 0; --i) {
      if (limb[i] != 0) return 64 * i + 64 - __builtin_clzll(limb[i]);
    }
    return 0;
  }
  // this * 2^bits, modulo 2^(64 L).
  WideInteger shifted_left(int bits) const {
    WideInteger out;
    const int words = bits / 64, rest = bits % 64;
    for (int i = L - 1; i >= words; --i) {
      out.limb[i] = limb[i - words] << rest;
      if (rest != 0 && i - words - 1 >= 0) out.limb[i] |= limb[i - words - 1] >> (64 - rest);
    }
    return out;
  }

  Integer to_integer() const {
    const WideInteger magnitude = negative() ? -*this : *this;
    Integer out;
    mpz_import(out.backend().data(), L, -1, sizeof(std::uint64_t), 0, 0, magnitude.limb.data());
    return negative() ? Integer(-out) : out;
  }
};

// a * b modulo 2^(64 M): exact when |a b| < 2^(64 M - 1) (and neither is -2^(64 L - 1)).
template <int M, int A, int B>
WideInteger<M> multiply(const WideInteger<A>& a, const WideInteger<B>& b) {
  const WideInteger<A> x = a.negative() ? -a : a;
  const WideInteger<B> y = b.negative() ? -b : b;
  WideInteger<M> out;
  for (int i = 0; i < A && i < M; ++i) {
    std::uint64_t carry = 0;
    for (int j = 0; j < B && i + j < M; ++j) {
      const UnsignedWord2 p =
          static_cast<UnsignedWord2>(x.limb[i]) * y.limb[j] + out.limb[i + j] + carry;
      out.limb[i + j] = static_cast<std::uint64_t>(p);
      carry = static_cast<std::uint64_t>(p >> 64);
    }
    if (i + B < M) out.limb[i + B] = carry;  // not written yet by an earlier row
  }
  return a.negative() != b.negative() ? -out : out;
}

}  // namespace tents::verify::detail
