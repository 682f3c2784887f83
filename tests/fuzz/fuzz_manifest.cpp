// libFuzzer harness: a vector folder's manifest.json (vectors::read_manifest), as replay reads it.
#include "fuzz_input.hpp"
#include "magfx/vectors/manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& path = magfx::fuzz::scratch_file(magfx::fuzz::as_text(data, size));
  magfx::fuzz::expect_value_or_refusal([&] { (void)magfx::vectors::read_manifest(path); });
  return 0;
}
