// SPDX-License-Identifier: MIT
// sweepcircle: FixedInteger<Limbs>, a signed integer of at most 64 Limbs bits with its storage
// inline: the number type of the exact stage (exact_number.h sizes it for each predicate).
//
// Only what the determinants need: construction as m 2^shift, +, -, *, sign. Signed magnitude,
// little-endian 64-bit limbs, `size_` of them in use (0 for zero, the top one nonzero): every
// operation costs what its operands' actual sizes need, not the full width. Nothing allocates
// or throws. The caller guarantees that no value needs more than Limbs limbs (exact_integer's
// width bound); a debug assertion checks it.
//
// Not Boost's fixed-width cpp_int: in Boost 1.74 its multiplication above 40 limbs switches to
// Karatsuba on a heap buffer (an allocation in a noexcept predicate) and can leave an
// unnormalised result that a later subtraction mis-handles.
#pragma once

#include <cassert>
#include <cstdint>
#include <cstring>

namespace sweepcircle {

template <int Limbs>
class FixedInteger {
  static_assert(Limbs >= 2, "room for one shifted 64-bit value");
  __extension__ typedef unsigned __int128 wide;

 public:
  FixedInteger() noexcept : size_(0), negative_(false) {}
  /// m * 2^shift.
  FixedInteger(std::int64_t m, unsigned shift) noexcept : size_(0), negative_(m < 0) {
    if (m == 0) {
      negative_ = false;
      return;
    }
    const std::uint64_t mag = m < 0 ? 0 - static_cast<std::uint64_t>(m) : static_cast<std::uint64_t>(m);
    const unsigned q = shift / 64, r = shift % 64;
    assert(q + 2 <= static_cast<unsigned>(Limbs));
    for (unsigned i = 0; i < q; ++i) w_[i] = 0;
    w_[q] = mag << r;
    const std::uint64_t high = r == 0 ? 0 : mag >> (64 - r);
    w_[q + 1] = high;
    size_ = static_cast<int>(q) + (high != 0 ? 2 : 1);
  }
  FixedInteger(const FixedInteger& o) noexcept : size_(o.size_), negative_(o.negative_) {
    std::memcpy(w_, o.w_, sizeof(std::uint64_t) * static_cast<unsigned>(size_));
  }
  FixedInteger& operator=(const FixedInteger& o) noexcept {
    size_ = o.size_;
    negative_ = o.negative_;
    std::memmove(w_, o.w_, sizeof(std::uint64_t) * static_cast<unsigned>(size_));
    return *this;
  }

  int sign() const noexcept { return size_ == 0 ? 0 : (negative_ ? -1 : 1); }
  /// Limbs in use and the i-th of them, i < size() (for tests).
  int size() const noexcept { return size_; }
  std::uint64_t limb(int i) const noexcept { return w_[i]; }

  friend FixedInteger operator+(const FixedInteger& a, const FixedInteger& b) noexcept {
    return add(a, b, b.negative_);
  }
  friend FixedInteger operator-(const FixedInteger& a, const FixedInteger& b) noexcept {
    return add(a, b, !b.negative_);
  }
  friend FixedInteger operator*(const FixedInteger& a, const FixedInteger& b) noexcept {
    FixedInteger r;
    if (a.size_ == 0 || b.size_ == 0) return r;
    const int na = a.size_, nb = b.size_;
    assert(na + nb <= Limbs);
    for (int j = 0; j < nb; ++j) r.w_[j] = 0;
    for (int i = 0; i < na; ++i) {
      const std::uint64_t ai = a.w_[i];
      std::uint64_t carry = 0;
      if (ai != 0) {  // the scaled inputs have long runs of zero limbs
        for (int j = 0; j < nb; ++j) {
          const wide t = static_cast<wide>(ai) * b.w_[j] + r.w_[i + j] + carry;
          r.w_[i + j] = static_cast<std::uint64_t>(t);
          carry = static_cast<std::uint64_t>(t >> 64);
        }
      }
      r.w_[i + nb] = carry;
    }
    r.size_ = na + nb;
    if (r.w_[r.size_ - 1] == 0) --r.size_;  // the top two limbs of a product are not both zero
    r.negative_ = a.negative_ != b.negative_;
    return r;
  }

 private:
  /// a + (b with the sign `b_negative`).
  static FixedInteger add(const FixedInteger& a, const FixedInteger& b, bool b_negative) noexcept {
    FixedInteger r;
    if (a.negative_ == b_negative || a.size_ == 0 || b.size_ == 0) {
      const bool a_longer = a.size_ >= b.size_;
      const FixedInteger& l = a_longer ? a : b;
      const FixedInteger& s = a_longer ? b : a;
      add_magnitudes(l, s, r);
      r.negative_ = r.size_ != 0 && (a.size_ != 0 ? a.negative_ : b_negative);
      return r;
    }
    const int c = compare_magnitudes(a, b);
    if (c == 0) return r;
    if (c > 0) {
      subtract_magnitudes(a, b, r);
      r.negative_ = a.negative_;
    } else {
      subtract_magnitudes(b, a, r);
      r.negative_ = b_negative;
    }
    return r;
  }

  /// |r| = |l| + |s|, l.size_ >= s.size_.
  static void add_magnitudes(const FixedInteger& l, const FixedInteger& s, FixedInteger& r) noexcept {
    std::uint64_t carry = 0;
    int i = 0;
    for (; i < s.size_; ++i) {
      const wide t = static_cast<wide>(l.w_[i]) + s.w_[i] + carry;
      r.w_[i] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    for (; i < l.size_; ++i) {
      const wide t = static_cast<wide>(l.w_[i]) + carry;
      r.w_[i] = static_cast<std::uint64_t>(t);
      carry = static_cast<std::uint64_t>(t >> 64);
    }
    r.size_ = l.size_;
    if (carry != 0) {
      assert(r.size_ < Limbs);
      r.w_[r.size_++] = carry;
    }
  }

  /// |r| = |l| - |s|, |l| > |s|.
  static void subtract_magnitudes(const FixedInteger& l, const FixedInteger& s,
                                  FixedInteger& r) noexcept {
    std::uint64_t borrow = 0;
    int i = 0;
    for (; i < s.size_; ++i) {
      const std::uint64_t x = l.w_[i], y = s.w_[i];
      const std::uint64_t d = x - y - borrow;
      borrow = (x < y) || (x == y && borrow) ? 1 : 0;
      r.w_[i] = d;
    }
    for (; i < l.size_; ++i) {
      const std::uint64_t x = l.w_[i];
      r.w_[i] = x - borrow;
      borrow = x < borrow ? 1 : 0;
    }
    int n = l.size_;
    while (n > 0 && r.w_[n - 1] == 0) --n;
    r.size_ = n;
  }

  static int compare_magnitudes(const FixedInteger& a, const FixedInteger& b) noexcept {
    if (a.size_ != b.size_) return a.size_ > b.size_ ? 1 : -1;
    for (int i = a.size_ - 1; i >= 0; --i)
      if (a.w_[i] != b.w_[i]) return a.w_[i] > b.w_[i] ? 1 : -1;
    return 0;
  }

  std::uint64_t w_[Limbs];
  int size_;
  bool negative_;
};

}  // namespace sweepcircle
