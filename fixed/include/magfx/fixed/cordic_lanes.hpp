// The CORDIC micro-rotations over 16 lanes at once, for both modes: the one kernel behind
// cordic_atan2::batch, cordic_rotate::sincos_batch and heading_pipeline::run_batch. The same
// floor shifts, adds and sign masks as the scalar iterate() of each unit, so lane k equals the
// scalar unit bit for bit while every register fits T (the callers check the widths).
#pragma once

#include <cstring>

namespace magfx::fixed::detail {

/// Lanes per block: the x, y, z registers of a block stay in vector registers across all
/// micro-rotations.
inline constexpr int cordic_lanes = 16;

/// Micro-rotations i = 0..n-1 on lanes bx, by, bz (cordic_lanes each) with angle table `table`.
/// Vectoring (atan2): the sign of y steers, y >= 0 rotates clockwise and adds t_i to z.
/// Rotation: the sign of z steers, z >= 0 rotates counter-clockwise and subtracts t_i.
/// Branchless: with m the sign mask, (v ^ m) - m is v or -v. GCC vector types (the
/// auto-vectoriser does not take this loop nest reliably): SSE2 for int32, scalar pieces for int64.
template <bool Vectoring, class T>
inline void cordic_iterate_lanes(T* bx, T* by, T* bz, const T* table, int n) noexcept {
  using V [[gnu::vector_size(cordic_lanes * sizeof(T))]] = T;
  constexpr int sign_shift = static_cast<int>(sizeof(T) * 8 - 1);
  V x, y, z;
  std::memcpy(&x, bx, sizeof x);
  std::memcpy(&y, by, sizeof y);
  std::memcpy(&z, bz, sizeof z);
  for (int i = 0; i < n; ++i) {
    const T t = table[i];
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
  std::memcpy(bx, &x, sizeof x);
  std::memcpy(by, &y, sizeof y);
  std::memcpy(bz, &z, sizeof z);
}

}  // namespace magfx::fixed::detail
