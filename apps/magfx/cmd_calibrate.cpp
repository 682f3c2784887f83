// magfx calibrate: fit a calibration (eq. 7) to raw magnetometer samples; summary and JSON.
#include <cstdio>
#include <stdexcept>
#include <string>

#include "magfx/ref/calibration_json.hpp"
#include "magfx/ref/fit.hpp"
#include "magfx/ref/fit_stream.hpp"
#include "magfx/ref/output_file.hpp"
#include "magfx/ref/samples_io.hpp"
#include "options.hpp"

namespace magfx::app {

int cmd_calibrate(int argc, char** argv) {
  command_options opts(
      "magfx calibrate: fit offset, 3x3 matrix and field radius (eq. 7, M1 = MR (M - MR0)) to raw\n"
      "magnetometer samples (x y z per line, comma or blank separated, '#' comments, optional\n"
      "header; a header naming x, y, z selects those columns, e.g. t_s,x,y,z).\n"
      "The file is read once, in memory that does not grow with its length: up to 65536 samples\n"
      "the fit is the batch fit of them all; beyond, the algebraic fits (six, ellipsoid) use the\n"
      "moments of all samples, and the LM refinement and the quality figures a uniform seeded\n"
      "reservoir of 65536 (docs/calibration.md)");
  std::string in, out, method_name = "ellipsoid-lm";
  opts.add()("in", po::value(&in)->required(), "samples file")(
      "method", po::value(&method_name)->default_value(method_name),
      "six (the paper's eq. 10-19), ellipsoid (algebraic), ellipsoid-lm (refined)")(
      "allow-poor-coverage", "fit even if the samples lie nearly in a plane");
  opts.out(&out, "write the calibration JSON here", false);
  if (!opts.parse(argc, argv)) return 0;
  ref::refuse_output_over_input("out", out, {{"in", in}});

  const auto method = ref::parse_fit_method(cli_value("method", method_name));
  if (!method)
    throw std::invalid_argument("--method '" + method_name +
                                "': expected six, ellipsoid or ellipsoid-lm");
  ref::fit_options options;
  options.allow_poor_coverage = opts.has("allow-poor-coverage");
  ref::fit_stream samples;
  ref::for_each_sample(in, [&samples](const ref::vec3& m) { samples.add(m); });
  ref::fit_result r;
  try {
    r = samples.fit(*method, options);
  } catch (const ref::fit_error& e) {
    throw std::runtime_error(in + ": " + e.what());
  }

  const ref::sensor_calibration& c = r.calibration;
  std::printf("calibration of %s (%zu samples), method %s\n", in.c_str(), r.quality.samples,
              std::string(ref::to_string(r.method)).c_str());
  std::printf("  M1 = matrix * (raw - offset), |M1| = field_radius on the sphere\n");
  std::printf("  offset        [%.6g, %.6g, %.6g]\n", c.offset(0), c.offset(1), c.offset(2));
  for (int i = 0; i < 3; ++i)
    std::printf("  %s [%.6f, %.6f, %.6f]\n", i == 0 ? "matrix       " : "             ",
                c.matrix(i, 0), c.matrix(i, 1), c.matrix(i, 2));
  std::printf("  field_radius  %.6g\n", c.field_radius);
  std::printf(
      "  residual spread %.3f %%, fit error %.3f %%, coverage %.1f %% of %d cells, "
      "condition number %.3g",
      r.quality.residual_spread_pct, r.quality.fit_error_pct, 100 * r.quality.coverage,
      ref::coverage_cells, r.quality.condition_number);
  if (r.method == ref::fit_method::ellipsoid_lm) std::printf(", %d LM iterations", r.iterations);
  std::printf("\n");
  if (!out.empty()) {
    ref::write_calibration_json(r, out);
    std::printf("wrote %s\n", out.c_str());
  }
  return 0;
}

}  // namespace magfx::app
