// One stream of a vector set: a column of fixed-width two's-complement words (a $readmemh file).
#pragma once

#include <cstdint>
#include <string>

namespace magfx::vectors {

/// Whether the testbench drives the column or compares against it.
enum class direction : std::uint8_t { input, output };

/// A column's format and meaning. Raw value r stands for r * 2^-frac `units`.
struct column {
  std::string name;   ///< file stem: <name>.hex
  std::string stage;  ///< pipeline stage ("input", "centre", "calibrate", ..., "cycle")
  direction dir = direction::output;
  int width = 16;           ///< bits, 1..63
  int frac = 0;             ///< fraction bits
  bool is_signed = true;    ///< two's complement if true, else unsigned
  std::string units;        ///< e.g. "magnetometer counts", "binary angle, 2^16 = 360 degrees"
  std::string description;  ///< what the value is, with the formula or stage it comes from

  /// Hex digits per word: ceil(width / 4).
  [[nodiscard]] int hex_digits() const noexcept { return (width + 3) / 4; }
  /// The word written for raw value v: its low `width` bits (two's complement wrap).
  [[nodiscard]] std::uint64_t to_word(std::int64_t v) const noexcept {
    return static_cast<std::uint64_t>(v) & mask();
  }
  /// The raw value of a word (sign-extended when signed); the word must fit the width.
  [[nodiscard]] std::int64_t from_word(std::uint64_t w) const noexcept {
    if (is_signed && width < 64 && ((w >> (width - 1)) & 1U) != 0U)
      return static_cast<std::int64_t>(w | ~mask());
    return static_cast<std::int64_t>(w);
  }
  /// True if raw value v is representable in this column.
  [[nodiscard]] bool contains(std::int64_t v) const noexcept {
    if (is_signed) {
      const std::int64_t lim = std::int64_t{1} << (width - 1);
      return v >= -lim && v < lim;
    }
    return v >= 0 && static_cast<std::uint64_t>(v) <= mask();
  }
  /// Low-`width`-bit mask.
  [[nodiscard]] std::uint64_t mask() const noexcept {
    return width >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << width) - 1U;
  }
  /// "signed 16-bit, 0 fraction bits" style summary.
  [[nodiscard]] std::string format_text() const {
    return std::string(is_signed ? "signed" : "unsigned") + " " + std::to_string(width) + "-bit" +
           (is_signed ? " two's complement" : "") + ", " + std::to_string(frac) +
           " fraction bits, " + std::to_string(hex_digits()) + " hex digits per word";
  }
};

}  // namespace magfx::vectors
