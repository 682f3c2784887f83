// libFuzzer harness: pipeline spec JSON (analysis::parse_spec). Every accepted spec must survive
// the canonical round trip: parse -> spec_to_json -> parse gives the same canonical text.
#include <cstdlib>
#include <string>

#include "fuzz_input.hpp"
#include "magfx/analysis/spec_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = magfx::fuzz::as_text(data, size);
  std::string canonical;
  magfx::fuzz::expect_value_or_refusal([&] {
    canonical = magfx::analysis::spec_to_json(magfx::analysis::parse_spec(text, "fuzz"));
  });
  if (canonical.empty()) return 0;
  // The canonical text of an accepted spec must parse (no exception allowed here) to itself.
  const std::string again =
      magfx::analysis::spec_to_json(magfx::analysis::parse_spec(canonical, "canonical"));
  if (again != canonical) std::abort();
  return 0;
}
