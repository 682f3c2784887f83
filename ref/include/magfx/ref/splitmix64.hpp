// splitmix64 (Steele, Lea, Flood 2014, "Fast splittable pseudorandom number generators"): the
// 64-bit mixer behind every seed derivation in magfx (the cross-check's chunk seeds, the vector
// scenarios' counter-based streams). Integers only, so results are the same on every compiler.
#pragma once

#include <cstdint>

namespace magfx::ref {

/// The generator's increment (2^64 / golden ratio, odd).
inline constexpr std::uint64_t splitmix64_gamma = 0x9E3779B97F4A7C15ULL;

/// The finaliser: a bijection of 64 bits with full avalanche.
constexpr std::uint64_t splitmix64_mix(std::uint64_t z) noexcept {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

/// One step of the generator from state `x`: the output for state x + gamma.
constexpr std::uint64_t splitmix64(std::uint64_t x) noexcept {
  return splitmix64_mix(x + splitmix64_gamma);
}

}  // namespace magfx::ref
