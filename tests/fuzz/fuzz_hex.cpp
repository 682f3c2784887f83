// libFuzzer harness: $readmemh vector files through the streaming reader replay uses
// (vectors::hex_reader, which read_hex_file wraps). Every word must fit the digit limit, and the
// source lines of the words must never go backwards.
#include <cstdint>
#include <cstdlib>

#include "fuzz_input.hpp"
#include "magfx/vectors/hex_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  // The first byte picks the digit limit (1..16), as a column's width does in replay.
  const int digits = 1 + data[0] % 16;
  const auto& path = magfx::fuzz::scratch_file(magfx::fuzz::as_text(data + 1, size - 1));
  const std::uint64_t limit =
      digits == 16 ? ~std::uint64_t{0} : (std::uint64_t{1} << (4 * digits)) - 1;
  magfx::fuzz::expect_value_or_refusal([&] {
    magfx::vectors::hex_reader reader(path, digits);
    reader.keep_comments(true);
    std::uint64_t word = 0, words = 0;
    std::uint32_t line = 0, last_line = 0;
    while (reader.next(word, line)) {
      if (word > limit || line < last_line || line == 0) std::abort();
      last_line = line;
      ++words;
    }
    if (reader.words() != words) std::abort();
  });
  return 0;
}
