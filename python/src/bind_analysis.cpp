// The analysis entry points in Python: the analytic error budget of a spec and the cross-check
// of the bit-exact pipeline against the reference, each returned as the dict of its JSON form
// (the same keys as `magfx budget --json`).
#include <pybind11/stl.h>

#include <array>
#include <boost/json.hpp>
#include <string>
#include <utility>

#include "binders.hpp"
#include "magfx/analysis/cross_check.hpp"
#include "magfx/analysis/cross_check_json.hpp"

namespace magfx::python {

namespace {

using analysis::envelope;

/// The numeric fields of an envelope, by their C++ names.
const std::array<std::pair<const char*, double envelope::*>, 12> envelope_fields = {{
    {"max_pitch_deg", &envelope::max_pitch_deg},
    {"max_roll_deg", &envelope::max_roll_deg},
    {"max_inclination_deg", &envelope::max_inclination_deg},
    {"min_field_counts", &envelope::min_field_counts},
    {"max_field_counts", &envelope::max_field_counts},
    {"corner_fraction", &envelope::corner_fraction},
    {"noise_counts", &envelope::noise_counts},
    {"max_offset_frac", &envelope::max_offset_frac},
    {"max_soft_offdiag", &envelope::max_soft_offdiag},
    {"max_scale_dev", &envelope::max_scale_dev},
    {"max_misalignment_deg", &envelope::max_misalignment_deg},
    {"declination_deg", &envelope::declination_deg},
}};

/// analysis::default_envelope(spec) with the fields named in `overrides` replaced (deviation as
/// a 5-tuple A..E in degrees); KeyError naming an unknown field.
envelope envelope_for(const fixed::pipeline_spec& spec, const py::object& overrides) {
  envelope e = analysis::default_envelope(spec);
  if (overrides.is_none()) return e;
  for (const auto& [key, value] : overrides.cast<py::dict>()) {
    const auto k = key.cast<std::string>();
    if (k == "deviation") {
      const auto d = value.cast<std::array<double, 5>>();
      e.deviation = {d[0], d[1], d[2], d[3], d[4]};
      continue;
    }
    bool known = false;
    for (const auto& [name, field] : envelope_fields)
      if (k == name) {
        e.*field = value.cast<double>();
        known = true;
      }
    if (!known) {
      std::string names = " deviation";
      for (const auto& f : envelope_fields) names += std::string(" ") + f.first;
      throw py::key_error("unknown envelope field '" + k + "' (fields:" + names + ")");
    }
  }
  return e;
}

py::object to_python(const boost::json::object& o) {
  return py::module_::import("json").attr("loads")(boost::json::serialize(o));
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def(
      "budget",
      [](const fixed::pipeline_spec& spec, const py::object& env) {
        return to_python(analysis::to_json(
            analysis::analyse(spec, analysis::conditions_for(envelope_for(spec, env)))));
      },
      py::arg("spec"), py::arg("envelope") = py::none(),
      "the analytic error budget (docs/error-budget.md) at the spec's default envelope, with "
      "optional envelope overrides");
  m.def(
      "cross_check",
      [](const fixed::pipeline_spec& spec, std::uint64_t samples, std::uint64_t seed, int threads,
         const py::object& env) {
        analysis::cross_check_options o;
        o.samples = samples;
        o.seed = seed;
        o.threads = threads;
        const envelope e = envelope_for(spec, env);
        analysis::cross_check_result r;
        {
          py::gil_scoped_release unlocked;  // pure C++ on its own threads
          r = analysis::run_cross_check(spec, e, o);
        }
        return to_python(analysis::to_json(r));
      },
      py::arg("spec"), py::arg("samples") = 200000, py::arg("seed") = 1, py::arg("threads") = 2,
      py::arg("envelope") = py::none(),
      "the cross-check of fixed against ref over a seeded simulated envelope, stage by stage");
}

}  // namespace magfx::python
