// Runtime choice of the vector instruction set for the CORDIC lanes (cordic_lanes.hpp): AVX-512,
// AVX2 or the x86-64 baseline SSE2, picked once from the CPU (or forced with MAGFX_SIMD), with
// every path compiled into the same binary (GCC/Clang `target` attributes, no -march). Every path
// computes the same integers; only the width of the vector registers differs.
//
//   magfx::fixed::active_simd_path();                     // the path in use, e.g.
//   simd_path::avx512 magfx::fixed::with_simd_path([&]<magfx::fixed::simd_path P>() {
//   kernel<P>(...); });
#pragma once

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

namespace magfx::fixed {

/// The instruction sets the lanes kernels are compiled for, narrowest first.
enum class simd_path : int { sse2, avx2, avx512 };

inline constexpr simd_path all_simd_paths[] = {simd_path::sse2, simd_path::avx2, simd_path::avx512};

/// "sse2", "avx2", "avx512": the spelling of MAGFX_SIMD and of the benchmark labels.
[[nodiscard]] constexpr const char* simd_path_name(simd_path p) noexcept {
  switch (p) {
    case simd_path::avx2:
      return "avx2";
    case simd_path::avx512:
      return "avx512";
    case simd_path::sse2:
      break;
  }
  return "sse2";
}

/// True if this CPU runs path p (sse2 always: it is the baseline the binary is built for; on a
/// non-x86 target sse2 names the portable generic-vector code and is the only path).
[[nodiscard]] inline bool simd_path_supported(simd_path p) noexcept {
#if defined(__x86_64__) || defined(__i386__)
  switch (p) {
    case simd_path::avx2:
      return __builtin_cpu_supports("avx2") != 0;
    case simd_path::avx512:
      return __builtin_cpu_supports("avx512f") != 0 && __builtin_cpu_supports("avx512vl") != 0 &&
             __builtin_cpu_supports("avx512bw") != 0 && __builtin_cpu_supports("avx512dq") != 0;
    case simd_path::sse2:
      break;
  }
  return true;
#else
  return p == simd_path::sse2;
#endif
}

/// The widest path this CPU runs.
[[nodiscard]] inline simd_path widest_simd_path() noexcept {
  if (simd_path_supported(simd_path::avx512)) return simd_path::avx512;
  if (simd_path_supported(simd_path::avx2)) return simd_path::avx2;
  return simd_path::sse2;
}

/// The path named by `text` (MAGFX_SIMD's value); std::invalid_argument naming the variable and
/// value if it is not a path name or this CPU lacks it.
[[nodiscard]] inline simd_path parse_simd_path(std::string_view text) {
  for (const simd_path p : all_simd_paths) {
    if (text != simd_path_name(p)) continue;
    if (!simd_path_supported(p))
      throw std::invalid_argument("MAGFX_SIMD = " + std::string(text) +
                                  ": this CPU does not support that instruction set");
    return p;
  }
  throw std::invalid_argument("MAGFX_SIMD = " + std::string(text) +
                              ": expected sse2, avx2 or avx512");
}

namespace detail {

/// The forced path (-1: none yet, read MAGFX_SIMD on first use).
inline std::atomic<int> simd_path_choice{-1};

}  // namespace detail

/// The path the lanes kernels use: set_simd_path's, else MAGFX_SIMD's (read once), else the
/// widest this CPU runs. Throws std::invalid_argument for a bad MAGFX_SIMD.
[[nodiscard]] inline simd_path active_simd_path() {
  const int c = detail::simd_path_choice.load(std::memory_order_relaxed);
  if (c >= 0) return static_cast<simd_path>(c);
  const char* env = std::getenv("MAGFX_SIMD");  // NOLINT(concurrency-mt-unsafe): read-only use
  const simd_path p = env != nullptr && *env != '\0' ? parse_simd_path(env) : widest_simd_path();
  detail::simd_path_choice.store(static_cast<int>(p), std::memory_order_relaxed);
  return p;
}

/// Forces path p for every later call in this process (tests and benchmarks compare paths);
/// std::invalid_argument if this CPU lacks it.
inline void set_simd_path(simd_path p) {
  if (!simd_path_supported(p))
    throw std::invalid_argument(std::string("set_simd_path: this CPU does not support ") +
                                simd_path_name(p));
  detail::simd_path_choice.store(static_cast<int>(p), std::memory_order_relaxed);
}

namespace detail {

// One wrapper per path: `flatten` inlines the whole kernel f<P>() into a function compiled for
// that instruction set, so GCC's vector types use its registers (xmm, ymm, zmm).
template <simd_path P, class F>
[[gnu::flatten]] inline void run_simd_sse2(F& f) {
  f.template operator()<P>();
}
#if defined(__x86_64__) || defined(__i386__)
template <simd_path P, class F>
[[gnu::flatten, gnu::target("avx2,bmi2")]] inline void run_simd_avx2(F& f) {
  f.template operator()<P>();
}
template <simd_path P, class F>
[[gnu::flatten, gnu::target("avx512f,avx512vl,avx512bw,avx512dq,avx2,bmi2")]] inline void
run_simd_avx512(F& f) {
  f.template operator()<P>();
}
#endif

}  // namespace detail

/// Calls f.template operator()<P>() with P = active_simd_path(), compiled for P's instruction set
/// (f is inlined whole into the per-path function, so keep it to a kernel).
template <class F>
inline void with_simd_path(F&& f) {
#if defined(__x86_64__) || defined(__i386__)
  switch (active_simd_path()) {
    case simd_path::avx512:
      return detail::run_simd_avx512<simd_path::avx512>(f);
    case simd_path::avx2:
      return detail::run_simd_avx2<simd_path::avx2>(f);
    case simd_path::sse2:
      break;
  }
#endif
  detail::run_simd_sse2<simd_path::sse2>(f);
}

}  // namespace magfx::fixed
