// The CORDIC micro-rotations over a block of lanes at once, for both modes: the one kernel behind
// cordic_atan2::batch, cordic_rotate::sincos_batch and heading_pipeline::run_batch. The same
// floor shifts, adds and sign masks as the scalar iterate() of each unit, so lane k equals the
// scalar unit bit for bit while every register fits T (the callers check the widths). The block
// width follows the instruction set of the calling path (simd_path.hpp).
#pragma once

#include <cstddef>
#include <cstring>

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

/// Micro-rotations i = 0..n-1 on lanes bx, by, bz (cordic_lanes<P, T> each) with angle table
/// `table`. Vectoring (atan2): the sign of y steers, y >= 0 rotates clockwise and adds t_i to z.
/// Rotation: the sign of z steers, z >= 0 rotates counter-clockwise and subtracts t_i.
/// Branchless: with m the sign mask, (v ^ m) - m is v or -v. Each register is an array of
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
  constexpr int sign_shift = static_cast<int>(sizeof(T) * 8 - 1);
  V x[count], y[count], z[count];
  std::memcpy(&x, bx, sizeof x);
  std::memcpy(&y, by, sizeof y);
  std::memcpy(&z, bz, sizeof z);
  for (int i = 0; i < n; ++i) {
    const T t = table[i];
#pragma GCC unroll 8
    for (std::size_t j = 0; j < count; ++j) {
      const V xs = x[j] >> i, ys = y[j] >> i;  // arithmetic shift = floor
      if constexpr (Vectoring) {
        const V m = y[j] >> sign_shift;  // 0 when y >= 0, -1 when y < 0
        x[j] += (ys ^ m) - m;
        y[j] -= (xs ^ m) - m;
        z[j] += (t ^ m) - m;
      } else {
        const V m = z[j] >> sign_shift;  // 0 when z >= 0, -1 when z < 0
        x[j] -= (ys ^ m) - m;
        y[j] += (xs ^ m) - m;
        z[j] -= (t ^ m) - m;
      }
    }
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

}  // namespace magfx::fixed::detail
