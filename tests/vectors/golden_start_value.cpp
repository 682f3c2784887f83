// Every committed golden set that runs a sin/cos CORDIC tells the documented start value
// x0 = shift_right(round(2^30/K_n) << (B-2+G), 30, half_to_even) from x0 + 1 and x0 - 1
// (docs/cordic.md): some record's words change under each. A set without such a record would
// pass an implementation that starts from round(2^(B-2+G)/K_n).
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/manifest.hpp"
#include "magfx/vectors/start_value.hpp"

namespace {

using namespace magfx::vectors;
namespace mf = magfx::fixed;

/// The folders of vectors/golden/sets.txt, vectors/golden/<spec>/<scenario>.
std::vector<std::string> golden_folders() {
  const std::string root = std::string(MAGFX_SOURCE_DIR) + "/vectors/golden/";
  std::ifstream in(root + "sets.txt");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    std::string spec, scenario;
    ss >> spec >> scenario;
    out.push_back(root + spec + "/" + scenario);
  }
  return out;
}

std::vector<std::uint64_t> words(const std::string& folder, const std::string& column) {
  return read_hex_file(folder + "/" + column + ".hex").words;
}

/// The rules a pipeline set exposes, from its pitch, roll and magnetic_heading columns.
unsigned pipeline_rules_seen(const std::string& folder, const mf::heading_pipeline& pipe) {
  const auto pitch = words(folder, "pitch"), roll = words(folder, "roll");
  const auto ck = words(folder, "magnetic_heading");
  unsigned seen = 0;
  for (std::size_t k = 0; k < ck.size(); ++k) {
    mf::pipeline_stages st;
    st.pitch = pitch[k];
    st.roll = roll[k];
    st.magnetic_heading = ck[k];
    seen |= start_value_rules_seen(pipe, st);
  }
  return seen;
}

}  // namespace

TEST(GoldenStartValue, every_sincos_set_tells_the_start_value_from_its_neighbours) {
  int checked = 0;
  for (const std::string& folder : golden_folders()) {
    const manifest m = read_manifest(folder + "/manifest.json");
    const mf::pipeline_spec spec = magfx::analysis::parse_spec(m.spec_json, folder);
    if (m.block == "pipeline") {
      const mf::heading_pipeline pipe(spec, m.constants);
      const unsigned all = start_value_rules(pipe);
      EXPECT_EQ(pipeline_rules_seen(folder, pipe), all)
          << folder << ": rules seen (bits: tilt +1, tilt -1, deviation +1, deviation -1)";
      checked += all != 0U ? 1 : 0;
    } else if (m.block == "cordic-sincos") {
      const mf::cordic_rotate unit(mf::elaborated_spec(spec).tilt_sincos);
      bool plus = false, minus = false;
      for (const std::uint64_t a : words(folder, "angle")) {
        plus = plus || start_value_visible(unit, a, 1);
        minus = minus || start_value_visible(unit, a, -1);
      }
      EXPECT_TRUE(plus) << folder << ": no record tells x0 + 1";
      EXPECT_TRUE(minus) << folder << ": no record tells x0 - 1";
      ++checked;
    }
  }
  EXPECT_GE(checked, 5) << "the golden sets with sin/cos units were not found";
}

TEST(GoldenStartValue, a_changed_start_value_is_visible_somewhere) {
  // The property the test above relies on: for a shipped unit x0 + 1 changes some word.
  const mf::pipeline_spec spec = magfx::analysis::load_spec("default-16");
  const mf::cordic_rotate unit(mf::elaborated_spec(spec).tilt_sincos);
  int changed = 0;
  for (std::uint64_t a = 0; a < (std::uint64_t{1} << spec.attitude_bits); a += 7)
    changed += start_value_visible(unit, a, 1) ? 1 : 0;
  EXPECT_GT(changed, 0);
  EXPECT_FALSE(start_value_visible(unit, 12345, 0)) << "delta 0 must change nothing";
}
