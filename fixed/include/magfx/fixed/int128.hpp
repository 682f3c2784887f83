// 128-bit integer aliases used for full-precision intermediates, and helpers to print them.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

namespace magfx::fixed {

/// Signed 128-bit integer (GCC/Clang extension); intermediates of products and sums live here.
__extension__ using i128 = __int128;
/// Unsigned 128-bit integer; wrap-around arithmetic and bit masks go through this type.
__extension__ using u128 = unsigned __int128;

/// Decimal text of a signed 128-bit value (iostreams have no overload for __int128).
inline std::string to_string(i128 v) {
  // Work on the magnitude as unsigned so the most negative value needs no special case.
  const bool negative = v < 0;
  u128 mag = negative ? u128{0} - static_cast<u128>(v) : static_cast<u128>(v);
  char buf[48];
  int pos = static_cast<int>(sizeof buf);
  do {
    buf[--pos] = static_cast<char>('0' + static_cast<int>(mag % 10U));
    mag /= 10U;
  } while (mag != 0U);
  if (negative) buf[--pos] = '-';
  return std::string(buf + pos, buf + sizeof buf);
}

/// Hexadecimal text ("0x..", upper case) of the low `bits` bits of `v` (two's complement for
/// negative values), e.g. to_hex(-6, 8) == "0xFA". With `pad`, zero-padded to ceil(bits / 4)
/// digits (to_hex(5, 12, true) == "0x005"); otherwise no leading zeros.
inline std::string to_hex(i128 v, int bits = 128, bool pad = false) {
  u128 u = static_cast<u128>(v);
  if (bits > 0 && bits < 128) u &= (u128{1} << bits) - 1U;
  char buf[40];
  int pos = static_cast<int>(sizeof buf);
  do {
    buf[--pos] = "0123456789ABCDEF"[static_cast<int>(u & 0xFU)];
    u >>= 4;
  } while (u != 0U || (pad && pos > static_cast<int>(sizeof buf) - (bits + 3) / 4));
  return "0x" + std::string(buf + pos, buf + sizeof buf);
}

/// Stream wrapper: `os << print128{v}` writes v in decimal.
struct print128 {
  i128 value;  ///< the value to print
  friend std::ostream& operator<<(std::ostream& os, const print128& p) {
    return os << to_string(p.value);
  }
};

}  // namespace magfx::fixed
