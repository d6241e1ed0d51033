#pragma once
// Exact dyadic numbers (integer x 2^exponent) with a fixed inline capacity: the exact
// stage for predicates on double inputs. Every double is dyadic, and +, -, * keep numbers
// dyadic, so no rational (and no gcd, no allocation) is needed. A result that would not fit
// the capacity sets `overflow`; the predicate then falls back to Rational.

#include <gmp.h>

#include <cstdint>

namespace tents {

class Dyadic {
 public:
  // 1280 bits: a degree-8 polynomial of doubles within a factor 2^100 of each other fits;
  // wider inputs overflow to the Rational stage.
  static constexpr int kCapacity = 20;

  Dyadic() = default;
  Dyadic(double value);  // NOLINT: doubles are exact inputs

  int sign() const { return size_ == 0 ? 0 : (negative_ ? -1 : 1); }
  bool overflow() const { return overflow_; }

  friend Dyadic operator+(const Dyadic& a, const Dyadic& b) { return add(a, b, false); }
  friend Dyadic operator-(const Dyadic& a, const Dyadic& b) { return add(a, b, true); }
  friend Dyadic operator-(const Dyadic& a) {
    Dyadic r = a;
    r.negative_ = !r.negative_ && r.size_ != 0;
    return r;
  }
  friend Dyadic operator*(const Dyadic& a, const Dyadic& b);
  Dyadic& operator+=(const Dyadic& b) { return *this = *this + b; }
  Dyadic& operator-=(const Dyadic& b) { return *this = *this - b; }
  Dyadic& operator*=(const Dyadic& b) { return *this = *this * b; }

 private:
  static Dyadic add(const Dyadic& a, const Dyadic& b, bool subtract);
  static Dyadic overflowed() {
    Dyadic r;
    r.overflow_ = true;
    return r;
  }
  void trim() {
    while (size_ > 0 && limbs_[size_ - 1] == 0) --size_;
    if (size_ == 0) negative_ = false;
  }

  int size_ = 0;  // limbs in use; 0 is the number zero
  bool negative_ = false;
  bool overflow_ = false;
  std::int64_t exponent_ = 0;   // value = (-1)^negative * magnitude * 2^exponent
  mp_limb_t limbs_[kCapacity];  // only the first size_ are meaningful: left uninitialised
};

}  // namespace tents
