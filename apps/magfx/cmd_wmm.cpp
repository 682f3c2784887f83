// magfx wmm: the World Magnetic Model field at a site and date (magfx/ref/wmm_site.hpp).
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "magfx/analysis/text_file.hpp"
#include "site_options.hpp"

namespace magfx::app {

int cmd_wmm(int argc, char** argv) {
  // `--json` alone was a flag (JSON instead of text on stdout); --json FILE is every other
  // command's form. The old form keeps working as --json - with a warning.
  std::vector<std::string> args(argv, argv + argc);
  for (std::size_t i = 1; i < args.size(); ++i)
    if (args[i] == "--json" && (i + 1 == args.size() || args[i + 1].starts_with("--"))) {
      std::fprintf(stderr,
                   "magfx wmm: warning: --json without a file is deprecated, write --json - "
                   "(standard output) or --json FILE\n");
      args[i] = "--json=-";
    }
  std::string json;
  command_options o(
      "magfx wmm: the main field of the World Magnetic Model (data/wmm, docs/wmm.md) at a site:\n"
      "X Y Z H F (nT), declination D and inclination I (degrees), compass zone. Options");
  add_site_options(o, "(required)");
  o.json(&json, "write the field as JSON to this file ('-': standard output, instead of the text)");
  if (!o.parse(args)) return 0;
  const auto f = site_field_of(o);
  if (!f) throw std::invalid_argument("--site LAT,LON[,ALT_KM] and --date YYYY-MM-DD are required");
  if (json == "-") {
    std::cout << ref::field_json(*f);
    return 0;
  }
  std::cout << ref::field_text(*f);
  if (!json.empty()) analysis::write_text_file(json, ref::field_json(*f));
  return 0;
}

}  // namespace magfx::app
