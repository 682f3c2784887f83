// mismatch::text(): a comparison's first difference as one line naming record, column and bits.
// bits.
#include <sstream>

#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/replay.hpp"

namespace magfx::vectors {

std::string mismatch::text() const {
  std::ostringstream os;
  os << what << ": record " << record << " (" << file;
  if (line != 0) os << " line " << line;
  os << "), column " << column << ", stage " << stage << ": expected "
     << word_text(expected, hex_digits);
  if (found == ~std::uint64_t{0}) {
    os << ", found no word (file ends early)";
  } else if (width < 64 && (found >> width) != 0) {
    int digits = hex_digits;
    while (digits < 16 && (found >> (4 * digits)) != 0) ++digits;
    os << ", found " << word_text(found, digits) << ", wider than the column's " << width
       << " bits";
  } else {
    os << ", found " << word_text(found, hex_digits) << "; bit";
    const std::uint64_t x = expected ^ found;
    int nbits = 0;
    std::string list;
    for (int b = 0; b < 64; ++b)
      if ((x >> b) & 1U) {
        list += (nbits++ ? ", " : " ") + std::to_string(b);
      }
    os << (nbits > 1 ? "s" : "") << list << (nbits > 1 ? " differ" : " differs");
  }
  os << " (" << mismatched_records << " record" << (mismatched_records == 1 ? "" : "s")
     << " differ in all)";
  return os.str();
}

}  // namespace magfx::vectors
