// Q-format matrix x vector and matrix x matrix: one dot-product kernel, runtime and typed APIs.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

#include "magfx/fixed/int128.hpp"
#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/qfixed.hpp"
#include "magfx/fixed/qformat.hpp"
#include "magfx/fixed/telemetry.hpp"

namespace magfx::fixed {

/// How the products of a dot product are accumulated (docs/fixed-point-types.md).
///
/// With p_k = a_k * b_k exact (frac fa + fb, width wa + wb):
///  - round_products: p_k := requantize(p_k, fa + fb, product) (product.round, product.ovf),
///    and the accumulator's frac is product.frac; otherwise it is fa + fb.
///  - acc_width == 0: full precision, s = sum p_k exactly (the sum needs at most
///    product width + ceil(log2 N) bits, held in 128 bits).
///    acc_width > 0: s_0 = 0, s_k = fit_to_width(s_{k-1} + p_k, acc_width, signed, acc_ovf), a
///    narrower hardware accumulator that wraps or saturates at every addition.
///  - y = requantize(s, accumulator frac, out): the single rounding at the output.
struct accumulation {
  bool round_products = false;        ///< round each product to `product` before summing
  qformat product{};                  ///< product format (only when round_products)
  int acc_width = 0;                  ///< accumulator width in bits, 0 = full precision
  overflow acc_ovf = overflow::wrap;  ///< accumulator overflow mode (only when acc_width > 0)

  /// Full precision, exact products (the default).
  static constexpr accumulation full() noexcept { return {}; }
  /// Products rounded to `p` before a full-precision sum.
  static constexpr accumulation rounded_products(const qformat& p) noexcept {
    return {true, p, 0, overflow::wrap};
  }
};

/// Formats of a matrix product's operands, output and accumulation.
struct mac_config {
  qformat a;           ///< format of the left operand's entries
  qformat b;           ///< format of the right operand's entries
  qformat out;         ///< output format: its rounding and overflow are the output's
  accumulation acc{};  ///< accumulation rule

  /// Fraction bits of the accumulator.
  [[nodiscard]] constexpr int acc_frac() const noexcept {
    return acc.round_products ? acc.product.frac : a.frac + b.frac;
  }
  /// Bits a full-precision sum of n products needs: product width + ceil(log2 n).
  [[nodiscard]] constexpr int full_acc_width(int n) const noexcept {
    int lg = 0;
    while ((1LL << lg) < n) ++lg;
    const int pw = acc.round_products ? acc.product.width : a.width + b.width;
    return pw + lg;
  }
  /// True if a std::int64_t accumulator gives the same sums for dot products of length n: the
  /// products are exact and summed at full precision, and that sum fits 63 bits.
  [[nodiscard]] constexpr bool exact_in_int64(int n) const noexcept {
    return !acc.round_products && acc.acc_width == 0 && full_acc_width(n) <= 63;
  }
  /// Empty if usable for dot products of length n, else a message naming the problem.
  [[nodiscard]] std::string validate(int n) const {
    if (auto e = a.validate(); !e.empty()) return "a: " + e;
    if (auto e = b.validate(); !e.empty()) return "b: " + e;
    if (auto e = out.validate(); !e.empty()) return "out: " + e;
    if (acc.round_products) {
      if (auto e = acc.product.validate(); !e.empty()) return "product: " + e;
    }
    if (n < 1) return "length " + std::to_string(n) + " must be >= 1";
    if (acc.acc_width < 0 || acc.acc_width > 63) {
      return "acc_width " + std::to_string(acc.acc_width) + " out of range 0..63";
    }
    if (acc.acc_width == 0 && full_acc_width(n) > 127) {
      return "full-precision accumulator needs " + std::to_string(full_acc_width(n)) +
             " bits, more than 127";
    }
    return {};
  }
};

// The multiply-accumulate rule, written once for an accumulator type Acc: i128 (any
// mac_config), or std::int64_t where c.exact_in_int64(n) holds, whose instances leave out the
// steps that configuration turns off (so no test on c runs in the 64-bit inner loops).

/// True if Acc is the 64-bit accumulator (exact accumulation only).
template <class Acc>
inline constexpr bool is_int64_accumulator = std::is_same_v<Acc, std::int64_t>;

/// One product of a dot product as the accumulator receives it: exact (fa + fb fraction bits),
/// or rounded to c.acc.product when round_products (a multiply-accumulate unit's first step).
template <class Acc = i128>
[[gnu::always_inline]] constexpr Acc mac_product(std::int64_t a, std::int64_t b,
                                                 const mac_config& c,
                                                 bool* clipped = nullptr) noexcept {
  Acc p = static_cast<Acc>(a) * static_cast<Acc>(b);  // exact: <= 126 bits (i128)
  if constexpr (!is_int64_accumulator<Acc>) {
    if (c.acc.round_products)
      p = requantize(p, c.a.frac + c.b.frac, c.acc.product, nullptr, clipped);
  }
  return p;
}

/// Accumulator update s + p: full precision, or fitted to acc_width by acc_ovf at every addition.
template <class Acc = i128>
[[gnu::always_inline]] constexpr Acc mac_accumulate(std::type_identity_t<Acc> s,
                                                    std::type_identity_t<Acc> p,
                                                    const mac_config& c,
                                                    bool* clipped = nullptr) noexcept {
  s += p;  // full precision: |s| < 2^126 by validate() (i128), < 2^63 by exact_in_int64
  if constexpr (!is_int64_accumulator<Acc>) {
    if (c.acc.acc_width > 0) {
      const Acc fitted = fit_to_width(s, c.acc.acc_width, true, c.acc.acc_ovf);
      if (clipped != nullptr) *clipped |= fitted != s;
      s = fitted;
    }
  }
  return s;
}

/// The single output rounding of an accumulated sum into c.out (`clipped` as requantize's).
constexpr std::int64_t mac_result(i128 s, const mac_config& c, overflow_site* site = nullptr,
                                  bool* clipped = nullptr) noexcept {
  return requantize(s, c.acc_frac(), c.out, site, clipped);
}

namespace detail {

/// sum_k a_k b_k for k < n (get_a(k), get_b(k) return raw entries) by the rule of c, in Acc.
template <class Acc, class GetA, class GetB>
[[gnu::always_inline]] constexpr Acc dot_sum(int n, GetA get_a, GetB get_b,
                                             const mac_config& c) noexcept {
  Acc s = 0;
  for (int k = 0; k < n; ++k)
    s = mac_accumulate<Acc>(s, mac_product<Acc>(get_a(k), get_b(k), c), c);
  return s;
}

/// The one dot-product kernel: the sum in 64 bits where that is exact (only faster), then the
/// output rounding.
template <class GetA, class GetB>
constexpr std::int64_t dot_kernel(int n, GetA get_a, GetB get_b, const mac_config& c,
                                  overflow_site* site) noexcept {
  if (c.exact_in_int64(n)) return mac_result(dot_sum<std::int64_t>(n, get_a, get_b, c), c, site);
  return mac_result(dot_sum<i128>(n, get_a, get_b, c), c, site);
}

}  // namespace detail

/// sum_k a[k * a_stride] * b[k * b_stride] for k < n, by the rule of `c`.
constexpr std::int64_t dot(const std::int64_t* a, std::ptrdiff_t a_stride, const std::int64_t* b,
                           std::ptrdiff_t b_stride, int n, const mac_config& c,
                           overflow_site* site = nullptr) noexcept {
  return detail::dot_kernel(
      n, [&](int k) { return a[k * a_stride]; }, [&](int k) { return b[k * b_stride]; }, c, site);
}

/// y = M x with M rows x cols, row-major.
constexpr void matvec(const std::int64_t* m, const std::int64_t* x, std::int64_t* y, int rows,
                      int cols, const mac_config& c, overflow_site* site = nullptr) noexcept {
  for (int i = 0; i < rows; ++i)
    y[i] = dot(m + static_cast<std::ptrdiff_t>(i) * cols, 1, x, 1, cols, c, site);
}

/// C = A B with A n x k, B k x m, C n x m, all row-major.
constexpr void matmul(const std::int64_t* a, const std::int64_t* b, std::int64_t* out, int n, int k,
                      int m, const mac_config& c, overflow_site* site = nullptr) noexcept {
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      out[static_cast<std::ptrdiff_t>(i) * m + j] =
          dot(a + static_cast<std::ptrdiff_t>(i) * k, 1, b + j, m, k, c, site);
    }
  }
}

/// y = M x for a fixed-size row-major M (R x C) held as raw values.
template <std::size_t R, std::size_t C>
constexpr std::array<std::int64_t, R> matvec(const std::array<std::int64_t, R * C>& m,
                                             const std::array<std::int64_t, C>& x,
                                             const mac_config& c,
                                             overflow_site* site = nullptr) noexcept {
  std::array<std::int64_t, R> y{};
  matvec(m.data(), x.data(), y.data(), static_cast<int>(R), static_cast<int>(C), c, site);
  return y;
}

/// Typed y = M x: entries of M are TA, of x TB, the result TOut (its rounding and overflow
/// apply once at the output). Same kernel as the runtime functions.
template <class TOut, class TA, class TB, std::size_t R, std::size_t C>
requires(is_qfixed_v<TOut>&& is_qfixed_v<TA>&& is_qfixed_v<TB>) constexpr std::array<
    TOut, R> matvec(const std::array<std::array<TA, C>, R>& m, const std::array<TB, C>& x,
                    accumulation acc = {}, overflow_site* site = nullptr) noexcept {
  const mac_config c{TA::format, TB::format, TOut::format, acc};
  std::array<TOut, R> y{};
  for (std::size_t i = 0; i < R; ++i) {
    y[i] = TOut::from_raw(detail::dot_kernel(
        static_cast<int>(C), [&](int k) { return m[i][static_cast<std::size_t>(k)].raw(); },
        [&](int k) { return x[static_cast<std::size_t>(k)].raw(); }, c, site));
  }
  return y;
}

/// Typed C = A B (A is N x K of TA, B is K x M of TB, C is N x M of TOut).
template <class TOut, class TA, class TB, std::size_t N, std::size_t K, std::size_t M>
requires(is_qfixed_v<TOut>&& is_qfixed_v<TA>&& is_qfixed_v<TB>) constexpr std::array<
    std::array<TOut, M>, N> matmul(const std::array<std::array<TA, K>, N>& a,
                                   const std::array<std::array<TB, M>, K>& b, accumulation acc = {},
                                   overflow_site* site = nullptr) noexcept {
  const mac_config c{TA::format, TB::format, TOut::format, acc};
  std::array<std::array<TOut, M>, N> out{};
  for (std::size_t i = 0; i < N; ++i) {
    for (std::size_t j = 0; j < M; ++j) {
      out[i][j] = TOut::from_raw(detail::dot_kernel(
          static_cast<int>(K), [&](int k) { return a[i][static_cast<std::size_t>(k)].raw(); },
          [&](int k) { return b[static_cast<std::size_t>(k)][j].raw(); }, c, site));
    }
  }
  return out;
}

}  // namespace magfx::fixed
