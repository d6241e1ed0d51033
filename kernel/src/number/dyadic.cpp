#include "tents/number/dyadic.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace tents {

Dyadic::Dyadic(double value) {
  if (value == 0.0) return;
  if (!std::isfinite(value)) {
    overflow_ = true;  // not a number we decide on; the caller falls back and rejects it
    return;
  }
  // IEEE binary64: 52 stored mantissa bits, biased exponent; subnormals have no hidden bit.
  const auto bits = std::bit_cast<std::uint64_t>(value);
  const auto biased = static_cast<std::int64_t>((bits >> 52) & 0x7ff);
  std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased != 0) mantissa |= std::uint64_t{1} << 52;
  exponent_ = (biased == 0 ? 1 : biased) - 1075;
  const int zeros = __builtin_ctzll(mantissa);
  mantissa >>= zeros;
  exponent_ += zeros;
  limbs_[0] = static_cast<mp_limb_t>(mantissa);
  size_ = 1;
  negative_ = (bits >> 63) != 0;
}

namespace {

// r = magnitude of x shifted left by `bits`; returns the size or -1 if it does not fit.
int shifted(const mp_limb_t* x, int n, std::int64_t bits, mp_limb_t* r, int capacity) {
  const std::int64_t whole = bits / GMP_NUMB_BITS;
  const unsigned part = static_cast<unsigned>(bits % GMP_NUMB_BITS);
  if (whole + n + 1 > capacity) return -1;
  std::fill(r, r + whole, mp_limb_t{0});
  if (part == 0) {
    std::copy(x, x + n, r + whole);
    return static_cast<int>(whole + n);
  }
  r[whole + n] = mpn_lshift(r + whole, x, n, part);
  return static_cast<int>(whole + n + 1);
}

}  // namespace

Dyadic Dyadic::add(const Dyadic& a, const Dyadic& b, bool subtract) {
  if (a.overflow_ || b.overflow_) return overflowed();
  if (b.size_ == 0) return a;
  if (a.size_ == 0) return subtract ? -b : b;
  const bool b_negative = subtract ? !b.negative_ : b.negative_;
  // Bring both to the smaller exponent: only the operand with the larger one is shifted.
  mp_limb_t shift_buffer[kCapacity];
  const std::int64_t exponent = std::min(a.exponent_, b.exponent_);
  const mp_limb_t* left = a.limbs_;
  const mp_limb_t* right = b.limbs_;
  int na = a.size_, nb = b.size_;
  if (a.exponent_ > exponent) {
    na = shifted(a.limbs_, a.size_, a.exponent_ - exponent, shift_buffer, kCapacity);
    left = shift_buffer;
  } else if (b.exponent_ > exponent) {
    nb = shifted(b.limbs_, b.size_, b.exponent_ - exponent, shift_buffer, kCapacity);
    right = shift_buffer;
  }
  if (na < 0 || nb < 0) return overflowed();
  Dyadic r;
  r.exponent_ = exponent;
  const mp_limb_t* big = left;
  const mp_limb_t* small = right;
  int nbig = na, nsmall = nb;
  bool big_negative = a.negative_;
  bool small_negative = b_negative;
  auto trimmed = [](const mp_limb_t* x, int n) {
    while (n > 0 && x[n - 1] == 0) --n;
    return n;
  };
  nbig = trimmed(big, nbig);
  nsmall = trimmed(small, nsmall);
  const bool swap = nsmall > nbig || (nsmall == nbig && mpn_cmp(small, big, nbig) > 0);
  if (swap) {
    std::swap(big, small);
    std::swap(nbig, nsmall);
    std::swap(big_negative, small_negative);
  }
  if (nsmall == 0) {
    std::copy(big, big + nbig, r.limbs_);
    r.size_ = nbig;
    r.negative_ = big_negative;
    r.trim();
    return r;
  }
  if (big_negative == small_negative) {
    if (nbig + 1 > kCapacity) return overflowed();
    r.limbs_[nbig] = mpn_add(r.limbs_, big, nbig, small, nsmall);
    r.size_ = nbig + 1;
  } else {
    mpn_sub(r.limbs_, big, nbig, small, nsmall);
    r.size_ = nbig;
  }
  r.negative_ = big_negative;
  r.trim();
  return r;
}

Dyadic operator*(const Dyadic& a, const Dyadic& b) {
  if (a.overflow_ || b.overflow_) return Dyadic::overflowed();
  if (a.size_ == 0 || b.size_ == 0) return Dyadic();
  if (a.size_ + b.size_ > Dyadic::kCapacity) return Dyadic::overflowed();
  Dyadic r;
  if (a.size_ >= b.size_) {
    mpn_mul(r.limbs_, a.limbs_, a.size_, b.limbs_, b.size_);
  } else {
    mpn_mul(r.limbs_, b.limbs_, b.size_, a.limbs_, a.size_);
  }
  r.size_ = a.size_ + b.size_;
  r.exponent_ = a.exponent_ + b.exponent_;
  r.negative_ = a.negative_ != b.negative_;
  r.trim();
  return r;
}

}  // namespace tents
