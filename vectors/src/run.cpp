// The `magfx vectors` command as a library call (the command, the golden tests and the
// benchmark all go through it).
#include "magfx/vectors/run.hpp"

#include <cstdio>
#include <stdexcept>

#include "magfx/vectors/inputs_io.hpp"
#include "magfx/vectors/rtl_timing.hpp"

namespace magfx::vectors {

generate_result run_vectors(const vectors_args& a, std::string* report) {
  generate_options o = options_with_defaults(a);
  if (!a.calib.empty()) {
    o.constants = constants_from_files(o.spec, a.calib, a.deviation, a.declination.value_or(0.0));
    o.constants_source = a.calib + (a.deviation.empty() ? "" : " + " + a.deviation) +
                         (a.declination ? ", declination " + std::to_string(*a.declination) : "");
  } else if (!a.deviation.empty() || a.declination) {
    throw std::invalid_argument(
        "--deviation and --declination need --calib (the default "
        "constants have their own, docs/vectors.md)");
  }
  recording rec;
  if (a.scenario == "replay") {
    rec = load_recording(o.spec, a.in, a.accel);
    o.rec = &rec;
  } else if (!a.in.empty() || !a.accel.empty()) {
    throw std::invalid_argument("--in and --accel belong to --scenario replay");
  }
  std::string budget;
  const bool pipeline_set = block_kind_of(a.scenario) == "pipeline";
  if (pipeline_set) o.pipeline_bound = pipeline_error_bound(o.spec, o.constants, &budget);
  if (pipeline_set && !a.no_rtl) o.cycles = rtl_cycle_sources(o.spec, o.constants);
  o.threads = a.threads;
  o.progress = a.progress;
  const generate_result r = generate(o);
  if (report != nullptr) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "magfx vectors: %s, scenario %s: records %llu..%llu of %llu -> %s (%zu files + "
                  "manifest.json)\n",
                  o.spec.name.c_str(), a.scenario.c_str(), static_cast<unsigned long long>(r.first),
                  static_cast<unsigned long long>(r.first) + r.count,
                  static_cast<unsigned long long>(r.total), a.out.c_str(), r.files.size());
    *report = buf;
    if (r.bound.known) {
      std::snprintf(buf, sizeof buf,
                    "error bound against the reference: %.4g LSB of %s = %.4g degrees\n  (%s)\n",
                    r.bound.lsb, r.bound.output.c_str(), r.bound.degrees, r.bound.source.c_str());
      *report += buf;
    } else {
      *report += "error bound: not available (" + r.bound.note + ")\n";
    }
    if (!budget.empty()) *report += "error budget of " + o.spec.name + ":\n" + budget;
    if (!r.telemetry_text.empty()) *report += "overflow telemetry:\n" + r.telemetry_text;
  }
  return r;
}

}  // namespace magfx::vectors
