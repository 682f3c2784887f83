// libFuzzer harness: calibration JSON (ref::parse_calibration_json). An accepted calibration is
// finite with a positive field radius (the reader's promise).
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"
#include "magfx/ref/calibration_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(magfx::fuzz::as_text(data, size));
  magfx::fuzz::expect_value_or_refusal([&] {
    const auto c = magfx::ref::parse_calibration_json(text, "fuzz");
    if (!c.offset.allFinite() || !c.matrix.allFinite() || !(c.field_radius > 0)) std::abort();
  });
  return 0;
}
