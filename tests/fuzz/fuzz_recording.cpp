// libFuzzer harness: the recording readers of ref/samples_io.hpp (x y z samples, stamped samples,
// column tables) on arbitrary text. An accepted sample is finite (the readers' promise).
#include <cstdlib>
#include <sstream>
#include <string>

#include "fuzz_input.hpp"
#include "magfx/ref/samples_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(magfx::fuzz::as_text(data, size));
  magfx::fuzz::expect_value_or_refusal([&] {
    std::istringstream in(text);
    for (const auto& v : magfx::ref::parse_samples(in, "fuzz"))
      if (!v.allFinite()) std::abort();
  });
  magfx::fuzz::expect_value_or_refusal([&] {
    std::istringstream in(text);
    for (const auto& s : magfx::ref::parse_stamped_samples(in, "fuzz"))
      if (!s.value.allFinite()) std::abort();
  });
  magfx::fuzz::expect_value_or_refusal([&] {
    std::istringstream in(text);
    const auto table = magfx::ref::parse_column_table(in, "fuzz");
    if (table.rows.size() != table.lines.size()) std::abort();
    for (const auto& row : table.rows)
      if (row.size() != table.columns.size()) std::abort();
  });
  return 0;
}
