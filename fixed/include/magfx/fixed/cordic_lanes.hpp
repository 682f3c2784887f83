// The CORDIC micro-rotations over a block of lanes at once, for both modes: the one kernel behind
// cordic_atan2::batch, cordic_rotate::sincos_batch and heading_pipeline::run_batch. The same
// floor shifts, adds and sign masks as the scalar iterate() of each unit, so lane k equals the
// scalar unit bit for bit while every register fits T (the callers check the widths). The block
// width follows the instruction set of the calling path (simd_path.hpp).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "magfx/fixed/simd_path.hpp"

namespace magfx::fixed::detail {

/// The widest block of any path: callers size their per-block buffers with it.
inline constexpr int cordic_lanes_max = 64;

/// Lanes per block on path P for T: three registers' worth (x, y, z) that stay in vector registers
/// across all micro-rotations, with two or more independent vectors per register to hide latency.
/// SSE2: 16 lanes (4 xmm per register for int32; int64 has no SSE2 arithmetic shift and is
/// scalarised by GCC); AVX2: 32 int32 / 16 int64 (4 ymm); AVX-512: 64 int32 / 32 int64 (4 zmm).
template <simd_path P, class T>
inline constexpr int cordic_lanes = P == simd_path::sse2   ? 16
                                    : P == simd_path::avx2 ? static_cast<int>(128 / sizeof(T))
                                                           : static_cast<int>(256 / sizeof(T));

/// Bytes of one vector register of path P: 16 (xmm), 32 (ymm), 64 (zmm).
template <simd_path P>
inline constexpr std::size_t simd_register_bytes = P == simd_path::sse2   ? 16
                                                   : P == simd_path::avx2 ? 32
                                                                          : 64;

/// One micro-rotation of registers x, y, z (vectors, or scalars) by shift i (a scalar, or a vector
/// of one shift per lane) and table entry t (a scalar, or a vector of x's lane type). Vectoring
/// (atan2): the sign of y steers, y >= 0 rotates clockwise and adds t to z. Rotation: the sign of z
/// steers, z >= 0 rotates counter-clockwise and subtracts t. Branchless: with m the sign mask, (v ^
/// m) - m is v or -v.
template <bool Vectoring, class V, class I, class T>
[[gnu::always_inline]] inline void micro_rotate(V& x, V& y, V& z, const I& i, const T& t) noexcept {
  constexpr int sign_shift = [] {  // bits of one lane, less one
    if constexpr (std::is_arithmetic_v<V>)
      return static_cast<int>(sizeof(V) * 8 - 1);
    else
      return static_cast<int>(sizeof(V{}[0]) * 8 - 1);
  }();
  const V xs = x >> i, ys = y >> i;  // arithmetic shift = floor
  if constexpr (Vectoring) {
    const V m = y >> sign_shift;  // 0 when y >= 0, -1 when y < 0
    x += (ys ^ m) - m;
    y -= (xs ^ m) - m;
    z += (t ^ m) - m;
  } else {
    const V m = z >> sign_shift;  // 0 when z >= 0, -1 when z < 0
    x -= (ys ^ m) - m;
    y += (xs ^ m) - m;
    z -= (t ^ m) - m;
  }
}

/// Micro-rotations i = 0..n-1 (micro_rotate, shift i, table[i]) on lanes bx, by, bz
/// (cordic_lanes<P, T> each) with angle table `table`. Each register is an array of
/// vectors of exactly the path's register width: GCC splits a wider vector type through memory
/// (that made AVX2 slower than SSE2), and the auto-vectoriser does not take this loop nest
/// reliably. Always inlined, so the caller's instruction set (with_simd_path) decides the
/// registers.
template <bool Vectoring, simd_path P, class T>
[[gnu::always_inline]] inline void cordic_iterate_lanes(T* bx, T* by, T* bz, const T* table,
                                                        int n) noexcept {
  constexpr std::size_t lanes = cordic_lanes<P, T>;
  constexpr std::size_t width = simd_register_bytes<P> / sizeof(T);  // lanes per vector
  constexpr std::size_t count = lanes / width;                       // vectors per register
  using V [[gnu::vector_size(simd_register_bytes<P>)]] = T;
  V x[count], y[count], z[count];
  std::memcpy(&x, bx, sizeof x);
  std::memcpy(&y, by, sizeof y);
  std::memcpy(&z, bz, sizeof z);
  for (int i = 0; i < n; ++i) {
    const T t = table[i];
#pragma GCC unroll 8
    for (std::size_t j = 0; j < count; ++j) micro_rotate<Vectoring>(x[j], y[j], z[j], i, t);
  }
#ifdef MAGFX_TEST_BREAK_SIMD_PATH  // tests/fixed/unit_simd_paths_broken.cpp only
  if constexpr (P == simd_path::MAGFX_TEST_BREAK_SIMD_PATH) {  // a wrong angle and length
    for (std::size_t j = 0; j < count; ++j) {
      z[j] += 1024;
      x[j] += x[j] >> 3;
    }
  }
#endif
  std::memcpy(bx, &x, sizeof x);
  std::memcpy(by, &y, sizeof y);
  std::memcpy(bz, &z, sizeof z);
}

/// Lanes the caller of cordic_iterate_staggered must keep readable and writable past the n-th
/// (the widest path's int64 vector less one, rounded up).
inline constexpr int cordic_staggered_pad = 8;

/// Micro-rotations at staggered iterations, as the stages of an unrolled (pipelined) CORDIC hold
/// them: lane k < n takes micro-rotation shift[k] with table entry table[k] if enable[k] is -1
/// and keeps its registers if it is 0 (a stage without clock enable). Units register sets share
/// the lanes' enable, shifts and table (the two lanes of a sin/cos pair); set u's x, y, z start at
/// xyz[u], xyz[u] + stride and xyz[u] + 2 stride. The same micro_rotate as the batch lanes, so
/// every lane equals the unit's scalar iterate(). Lanes n .. n + cordic_staggered_pad - 1 of
/// every array are read and written back unchanged (shift them by a count in 0..63). (T is a
/// parameter only because GCC drops vector_size from an alias of a non-dependent type.)
template <bool Vectoring, simd_path P, std::size_t Units, class T = std::int64_t>
[[gnu::always_inline]] inline void cordic_iterate_staggered(const std::array<T*, Units>& xyz,
                                                            std::size_t stride, const T* enable,
                                                            const T* table, const T* shift,
                                                            int n) noexcept {
  static_assert(std::is_same_v<T, std::int64_t>);
  const auto count = static_cast<std::size_t>(n);
  if constexpr (P == simd_path::sse2) {  // no SSE2 variable or 64-bit arithmetic shift: scalars
    for (std::size_t k = 0; k < count; ++k) {
      if (enable[k] == 0) continue;
      for (T* const r : xyz) {
        T* const x = r + k;
        T vx = x[0], vy = x[stride], vz = x[2 * stride];
        micro_rotate<Vectoring>(vx, vy, vz, shift[k], table[k]);
        x[0] = vx;
        x[stride] = vy;
        x[2 * stride] = vz;
      }
    }
    return;
  }
  constexpr std::size_t width = simd_register_bytes<P> / sizeof(T);
  static_assert(width <= static_cast<std::size_t>(cordic_staggered_pad));
  using V [[gnu::vector_size(simd_register_bytes<P>)]] = T;
  V lane{};
  for (std::size_t k = 0; k < width; ++k) lane[k] = static_cast<T>(k);
  for (std::size_t j = 0; j < count; j += width) {
    V e, t, s;
    std::memcpy(&e, enable + j, sizeof e);
    std::memcpy(&t, table + j, sizeof t);
    std::memcpy(&s, shift + j, sizeof s);
    // Enabled and below n: -1; the others keep their registers.
    const V on = e & (lane < static_cast<T>(count - j));
    for (T* const r : xyz) {
      T* const x = r + j;
      V vx, vy, vz;
      std::memcpy(&vx, x, sizeof vx);
      std::memcpy(&vy, x + stride, sizeof vy);
      std::memcpy(&vz, x + 2 * stride, sizeof vz);
      V nx = vx, ny = vy, nz = vz;
      micro_rotate<Vectoring>(nx, ny, nz, s, t);
      vx = on ? nx : vx;
      vy = on ? ny : vy;
      vz = on ? nz : vz;
      std::memcpy(x, &vx, sizeof vx);
      std::memcpy(x + stride, &vy, sizeof vy);
      std::memcpy(x + 2 * stride, &vz, sizeof vz);
    }
  }
}

}  // namespace magfx::fixed::detail
