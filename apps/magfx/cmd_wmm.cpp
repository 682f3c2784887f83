// magfx wmm: the World Magnetic Model field at a site and date (magfx/ref/wmm_site.hpp).
#include <iostream>
#include <stdexcept>

#include "site_options.hpp"

namespace magfx::app {

int cmd_wmm(int argc, char** argv) {
  command_options o(
      "magfx wmm: the main field of the World Magnetic Model (data/wmm, docs/wmm.md) at a site:\n"
      "X Y Z H F (nT), declination D and inclination I (degrees), compass zone. Options");
  add_site_options(o, "(required)");
  o.add()("json", "print JSON instead of text");
  if (!o.parse(argc, argv)) return 0;
  const auto f = site_field_of(o);
  if (!f) throw std::invalid_argument("--site LAT,LON[,ALT_KM] and --date YYYY-MM-DD are required");
  std::cout << (o.has("json") ? ref::field_json(*f) : ref::field_text(*f));
  return 0;
}

}  // namespace magfx::app
