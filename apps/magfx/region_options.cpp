// --region, --counts-per-ut, --world-map and --limit-lsb (region_options.hpp).
#include "region_options.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "magfx/ref/share_dir.hpp"

namespace magfx::app {

ref::calendar_date date_or_newest_epoch(const command_options& o,
                                        const std::vector<ref::wmm_model>& models) {
  if (o.has("date")) return ref::parse_date(o.get<std::string>("date"));
  return {static_cast<int>(std::floor(models.back().epoch)), 1, 1};
}

void add_region_options(command_options& o) {
  o.add()("region", po::value<std::string>(),
          "LAT0,LAT1,LON0,LON1: budget for the WMM field over this region (degrees; grid in "
          "docs/wmm.md; --date optional)")(
      "world-map", po::value<std::string>(),
      "write the world map of the spec's datapath bound (gnuplot heat map) to DIR (--date "
      "optional)")("limit-lsb", po::value<double>()->default_value(2.0),
                   "world map: mark and report where the bound stays within this many LSB")(
      "counts-per-ut", po::value<double>()->default_value(analysis::kDefaultCountsPerMicrotesla),
      "with --site, --region or --world-map: magnetometer counts per microtesla (default: "
      "HMC5883L, 1090 "
      "counts per gauss)");
}

std::optional<analysis::region_conditions> region_conditions_of(const command_options& o) {
  if (!o.has("region") && !o.has("site")) return std::nullopt;
  if (o.has("region") && o.has("site"))
    throw std::invalid_argument("--site and --region both give the field: use one");
  const std::vector<ref::wmm_model> models = ref::load_wmm_models(ref::shipped_path("data/wmm"));
  analysis::region_conditions rc;
  rc.counts_per_ut = o.get<double>("counts-per-ut");
  if (o.has("site")) {
    const auto f = site_field_of(o);  // refuses a --site without --date
    rc.field = analysis::sample_region(models, analysis::region_of(f->site), f->date);
    return rc;
  }
  rc.field = analysis::sample_region(models, analysis::parse_region(o.get<std::string>("region")),
                                     date_or_newest_epoch(o, models));
  return rc;
}

}  // namespace magfx::app
