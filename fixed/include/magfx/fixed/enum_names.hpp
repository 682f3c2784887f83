// Name tables of the small enums of magfx::fixed: one array of names, in the enum's declaration
// order, serves both name() and parse_*() of an enum (rounding, overflow).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace magfx::fixed::detail {

/// names[e] for an enum whose values are 0..N-1 in declaration order; "?" for any other value.
template <class E, std::size_t N>
constexpr std::string_view name_in(const std::array<std::string_view, N>& names, E e) noexcept {
  const auto i = static_cast<std::size_t>(e);
  return i < N ? names[i] : std::string_view("?");
}

/// The value of E whose name in `names` is `text`; nullopt for an unknown name.
template <class E, std::size_t N>
constexpr std::optional<E> parse_in(const std::array<std::string_view, N>& names,
                                    std::string_view text) noexcept {
  for (std::size_t i = 0; i < N; ++i) {
    if (names[i] == text) return static_cast<E>(i);
  }
  return std::nullopt;
}

}  // namespace magfx::fixed::detail
