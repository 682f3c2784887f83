// Named enums of magfx::fixed (rounding, overflow): one table of names, specialised next to the
// enum, gives name(), the list of every value and parsing, written once for all of them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <type_traits>

namespace magfx::fixed {

namespace detail {
/// Specialised next to an enum whose values are 0..N-1 in declaration order: `names`, the
/// values' names as spelled in the enum, in that order.
template <class E>
struct enum_names;
}  // namespace detail

/// An enum with a name table (detail::enum_names<E>).
template <class E>
concept named_enum = std::is_enum_v<E> && requires {
  detail::enum_names<E>::names;
};

/// Every value of E, in declaration order (for sweeps and parsing).
template <named_enum E>
inline constexpr auto all_values_of = [] {
  std::array<E, detail::enum_names<E>::names.size()> all{};
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<E>(i);
  return all;
}();

/// The value's name as spelled in the enum, e.g. "half_to_even"; "?" for any other value.
template <named_enum E>
constexpr std::string_view name(E e) noexcept {
  const auto i = static_cast<std::size_t>(e);
  const auto& names = detail::enum_names<E>::names;
  return i < names.size() ? names[i] : std::string_view("?");
}

/// Inverse of name(E); nullopt for an unknown name.
template <named_enum E>
constexpr std::optional<E> parse_enum(std::string_view text) noexcept {
  for (const E e : all_values_of<E>) {
    if (name(e) == text) return e;
  }
  return std::nullopt;
}

}  // namespace magfx::fixed
