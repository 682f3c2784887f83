// Golden check: the worked tables in docs/rounding-and-overflow.md equal the tables generated
// here from the implementation. Regenerate the doc section with
//   MAGFX_REGENERATE_DOCS=1 <build>/tests/fixed_golden_rounding_table
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "magfx/analysis/marked_section.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/rounding.hpp"

namespace mf = magfx::fixed;
namespace analysis = magfx::analysis;

namespace {

// The section between <!-- rounding-table:begin --> and <!-- rounding-table:end -->.
const std::string section = "rounding-table";
const std::string doc_path = std::string(MAGFX_SOURCE_DIR) + "/docs/rounding-and-overflow.md";

// Value of raw r with 2 fraction bits, as a decimal ("-2.25").
std::string quarter(std::int64_t r) {
  std::string s = r < 0 ? "-" : "";
  const std::int64_t a = r < 0 ? -r : r;
  s += std::to_string(a / 4);
  static const char* const frac[] = {"", ".25", ".5", ".75"};
  s += frac[a % 4];
  return s;
}

std::string generate() {
  std::ostringstream os;
  os << "Rounding: an 8-bit signed input with 2 fraction bits (Q6.2) rounded to an integer,\n"
        "`shift_right(v, 2, mode)`. Ties are .5; -32 is the most negative input.\n\n";
  os << "| input (raw) |";
  for (const auto r : mf::all_roundings) os << " `" << mf::name(r) << "` |";
  os << "\n|---|";
  for (std::size_t i = 0; i < mf::all_roundings.size(); ++i) os << "---|";
  os << '\n';
  for (const std::int64_t v : {10, -10, 14, -14, 2, -2, 9, -9, 11, -11, 127, -127, -128}) {
    os << "| " << quarter(v) << " (" << v << ") |";
    for (const auto r : mf::all_roundings) os << ' ' << mf::shift_right(v, 2, r) << " |";
    os << '\n';
  }
  os << "\nOverflow: a value fitted into 8 bits, `fit_to_width(v, 8, signed, mode)`; signed range\n"
        "[-128, 127], unsigned [0, 255].\n\n";
  os << "| v | signedness |";
  for (const auto o : mf::all_overflows) os << " `" << mf::name(o) << "` |";
  os << "\n|---|---|";
  for (std::size_t i = 0; i < mf::all_overflows.size(); ++i) os << "---|";
  os << '\n';
  const auto row = [&](std::int64_t v, bool is_signed) {
    os << "| " << v << " | " << (is_signed ? "signed" : "unsigned") << " |";
    for (const auto o : mf::all_overflows)
      os << ' ' << mf::fit_to_width(v, 8, is_signed, o) << " |";
    os << '\n';
  };
  for (const std::int64_t v : {127, 128, 200, 300, -127, -128, -129, -200}) row(v, true);
  for (const std::int64_t v : {255, 256, 300, -1, -200}) row(v, false);
  return os.str();
}

}  // namespace

TEST(GoldenRoundingTable, doc_tables_match_the_implementation) {
  const std::string doc = analysis::read_text_file(doc_path);
  const std::string generated = generate();
  if (const char* regen = std::getenv("MAGFX_REGENERATE_DOCS"); regen != nullptr && *regen == '1') {
    analysis::update_marked_section(doc_path, section, generated);
    std::cout << "regenerated " << doc_path << '\n';
    return;
  }
  EXPECT_EQ(analysis::marked_section(doc, section, doc_path), generated)
      << doc_path << " is stale; regenerate with MAGFX_REGENERATE_DOCS=1 and this test binary";
}

TEST(GoldenRoundingTable, generated_table_shows_ties_of_both_signs) {
  const std::string t = generate();
  EXPECT_NE(t.find("| 2.5 (10) |"), std::string::npos);
  EXPECT_NE(t.find("| -2.5 (-10) |"), std::string::npos);
  EXPECT_NE(t.find("| -32 (-128) |"), std::string::npos);
}
