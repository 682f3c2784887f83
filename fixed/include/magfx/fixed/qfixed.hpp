// Static Q-format type qfixed<W, I, S, R, O> (ac_fixed-like) with full-precision + - * results.
//
// The typed front end for datapaths whose formats are fixed at compile time: the format is in the
// type, results grow exactly, and a lossy conversion must be spelled out (narrowing does not
// compile). Every operation forwards to the runtime primitives (requantize, fit_to_width), so it
// gives the same bits as the qformat layer. heading_pipeline does not use it: its formats come
// from a spec read at run time, so it works on raw integers with qformat descriptors
// (docs/fixed-point-types.md).
#pragma once

#include <algorithm>
#include <compare>
#include <cstdint>
#include <ostream>
#include <string>
#include <type_traits>

#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/qformat.hpp"
#include "magfx/fixed/rounding.hpp"

namespace magfx::fixed {

/// Fixed-point number of W bits, I of them integer bits (including the sign bit when S), so
/// F = W - I fraction bits: raw r stands for r * 2^-F. R and O are applied only when a value is
/// converted into this type from a wider one or from double; arithmetic is exact.
///
/// Result types (as ac_fixed's; all results use trunc_to_neg_inf / wrap, which never act since
/// results are exact). With F = max(F1, F2) and e1 = (!S1 && S2), e2 = (!S2 && S1):
///  - a + b: S = S1 || S2, I = max(I1 + e1, I2 + e2) + 1, W = I + F
///  - a - b: S = true,     I = max(I1 + e1, I2 + e2) + 1, W = I + F
///  - a * b: S = S1 || S2, I = I1 + I2, W = W1 + W2
///  - -a:    S = true,     I = I1 + 1,  W = W1 + 1
/// Every result must fit 63 bits (static_assert).
template <int W, int I, bool S = true, rounding R = rounding::trunc_to_neg_inf,
          overflow O = overflow::wrap>
class qfixed {
  static_assert(W >= 1 && W <= 63, "qfixed: width W must be 1..63 (64-bit raw storage)");

 public:
  static constexpr int width = W;               ///< total bits
  static constexpr int int_bits = I;            ///< integer bits including sign
  static constexpr int frac_bits = W - I;       ///< fraction bits F
  static constexpr bool is_signed = S;          ///< two's complement?
  static constexpr rounding round_mode = R;     ///< rounding on conversion into this type
  static constexpr overflow overflow_mode = O;  ///< overflow handling on conversion into this type
  /// The equivalent runtime format.
  static constexpr qformat format{W, W - I, S, R, O};

  /// Zero.
  constexpr qfixed() noexcept = default;

  /// The value with raw integer `raw`, fitted into W bits by the type's overflow mode O.
  [[nodiscard]] static constexpr qfixed from_raw(std::int64_t raw) noexcept {
    qfixed q;
    q.raw_ = fit_to_width(raw, W, S, O);
    return q;
  }

  /// x quantised exactly with R and O (throws std::invalid_argument for NaN).
  explicit qfixed(double x) : raw_(from_double(x, format)) {}

  /// Conversion from another qfixed: implicit when lossless (every value of the source is
  /// representable), explicit otherwise (then R and O apply, as requantize<qfixed>(x)).
  template <int W2, int I2, bool S2, rounding R2, overflow O2>
  constexpr explicit(!(W - I >= W2 - I2 && (S ? I >= I2 + (S2 ? 0 : 1) : (!S2 && I >= I2))))
      qfixed(const qfixed<W2, I2, S2, R2, O2>& o) noexcept
      : raw_(requantize(static_cast<i128>(o.raw()), W2 - I2, format)) {}

  /// The raw integer (r such that value = r * 2^-F).
  [[nodiscard]] constexpr std::int64_t raw() const noexcept { return raw_; }
  /// The value as a double (exact for W <= 53).
  [[nodiscard]] double to_double() const noexcept { return fixed::to_double(raw_, format); }
  /// Smallest representable value.
  [[nodiscard]] static constexpr qfixed min() noexcept { return from_raw(format.min_raw()); }
  /// Largest representable value.
  [[nodiscard]] static constexpr qfixed max() noexcept { return from_raw(format.max_raw()); }
  /// One LSB, 2^-F (raw 1; for a 1-bit signed type, whose range is {-1, 0}, O applies).
  [[nodiscard]] static constexpr qfixed lsb() noexcept { return from_raw(1); }

 private:
  std::int64_t raw_ = 0;
};

/// Signed Q format with I integer bits (including sign) and F fraction bits.
template <int I, int F, rounding R = rounding::trunc_to_neg_inf, overflow O = overflow::wrap>
using sq = qfixed<I + F, I, true, R, O>;
/// Unsigned Q format with I integer bits and F fraction bits.
template <int I, int F, rounding R = rounding::trunc_to_neg_inf, overflow O = overflow::wrap>
using uq = qfixed<I + F, I, false, R, O>;

/// True for qfixed specialisations.
template <class T>
inline constexpr bool is_qfixed_v = false;
template <int W, int I, bool S, rounding R, overflow O>
inline constexpr bool is_qfixed_v<qfixed<W, I, S, R, O>> = true;

namespace detail {

template <class A, class B>
struct sum_rules {
  static constexpr int F = std::max(A::frac_bits, B::frac_bits);
  static constexpr int e1 = (!A::is_signed && B::is_signed) ? 1 : 0;
  static constexpr int e2 = (!B::is_signed && A::is_signed) ? 1 : 0;
  static constexpr int I = std::max(A::int_bits + e1, B::int_bits + e2) + 1;
  static constexpr int W = I + F;
  static_assert(W <= 63, "qfixed: sum result wider than 63 bits");
};

/// raw of `a` expressed with `f` fraction bits (f >= a's F; exact, the result fits 63 bits).
template <class A>
constexpr std::int64_t aligned_raw(const A& a, int f) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a.raw()) << (f - A::frac_bits));
}

}  // namespace detail

/// Result type of a + b.
template <class A, class B>
using sum_t =
    qfixed<detail::sum_rules<A, B>::W, detail::sum_rules<A, B>::I, A::is_signed || B::is_signed>;
/// Result type of a - b.
template <class A, class B>
using difference_t = qfixed<detail::sum_rules<A, B>::W, detail::sum_rules<A, B>::I, true>;
/// Result type of a * b.
template <class A, class B>
using product_t =
    qfixed<A::width + B::width, A::int_bits + B::int_bits, A::is_signed || B::is_signed>;
/// Result type of -a.
template <class A>
using negate_t = qfixed<A::width + 1, A::int_bits + 1, true>;

// The operators return `auto` so that their result types are formed only after the constraints
// hold (a spelled-out sum_t<A, B> would be instantiated for any argument types during deduction).

/// Exact sum, of type sum_t<A, B> (see the result-type rules on qfixed).
template <class A, class B>
requires(is_qfixed_v<A>&& is_qfixed_v<B>) constexpr auto operator+(const A& a,
                                                                   const B& b) noexcept {
  constexpr int f = detail::sum_rules<A, B>::F;
  return sum_t<A, B>::from_raw(detail::aligned_raw(a, f) + detail::aligned_raw(b, f));
}

/// Exact difference, of type difference_t<A, B>.
template <class A, class B>
requires(is_qfixed_v<A>&& is_qfixed_v<B>) constexpr auto operator-(const A& a,
                                                                   const B& b) noexcept {
  constexpr int f = detail::sum_rules<A, B>::F;
  return difference_t<A, B>::from_raw(detail::aligned_raw(a, f) - detail::aligned_raw(b, f));
}

/// Exact product, of type product_t<A, B> (W1 + W2 <= 63, so the int64 product cannot overflow).
template <class A, class B>
requires(is_qfixed_v<A>&& is_qfixed_v<B>) constexpr auto operator*(const A& a,
                                                                   const B& b) noexcept {
  static_assert(A::width + B::width <= 63, "qfixed: product wider than 63 bits");
  return product_t<A, B>::from_raw(a.raw() * b.raw());
}

/// Exact negation, of type negate_t<A> (one bit wider, so -min is representable).
template <class A>
requires is_qfixed_v<A>
constexpr auto operator-(const A& a) noexcept {
  static_assert(A::width + 1 <= 63, "qfixed: negation wider than 63 bits");
  return negate_t<A>::from_raw(-a.raw());
}

/// Exact comparison of values (any two qfixed types).
template <class A, class B>
requires(is_qfixed_v<A>&& is_qfixed_v<B>) constexpr std::strong_ordering operator<=>(
    const A& a, const B& b) noexcept {
  constexpr int f = std::max(A::frac_bits, B::frac_bits);
  const i128 x =
      static_cast<i128>(static_cast<u128>(static_cast<i128>(a.raw())) << (f - A::frac_bits));
  const i128 y =
      static_cast<i128>(static_cast<u128>(static_cast<i128>(b.raw())) << (f - B::frac_bits));
  return x <=> y;
}

/// Exact equality of values.
template <class A, class B>
requires(is_qfixed_v<A>&& is_qfixed_v<B>) constexpr bool operator==(const A& a,
                                                                    const B& b) noexcept {
  return (a <=> b) == std::strong_ordering::equal;
}

/// x converted to T with T's rounding and overflow; records into `site` if given.
template <class T, class A>
requires(is_qfixed_v<T>&& is_qfixed_v<A>) constexpr T
    requantize(const A& x, overflow_site* site = nullptr) noexcept {
  return T::from_raw(requantize(static_cast<i128>(x.raw()), A::frac_bits, T::format, site));
}

/// "value (0xRAW, Qi.f)", e.g. "-1.5 (0xE8, Q4.4)".
template <class A>
requires is_qfixed_v<A> std::string to_string(const A& x) {
  return to_string(x.raw(), A::format);
}

/// Prints to_string(x).
template <class A>
requires is_qfixed_v<A> std::ostream& operator<<(std::ostream& os, const A& x) {
  return os << to_string(x);
}

}  // namespace magfx::fixed
