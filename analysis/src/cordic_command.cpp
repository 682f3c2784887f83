// `magfx cordic`'s runs: options to a configuration, the sweep with its report and JSON, the
// accuracy document to a file.
#include "magfx/analysis/cordic_command.hpp"

#include <algorithm>
#include <boost/json.hpp>
#include <cstdio>
#include <stdexcept>

#include "magfx/analysis/text_file.hpp"
#include "magfx/ref/output_file.hpp"

namespace magfx::analysis {

namespace mf = magfx::fixed;

namespace {

// Throws std::runtime_error naming `path` ("PATH: cannot open for writing: REASON") unless a file
// can be written there: called before a sweep or table of minutes, not after it. It opens the
// output's temporary file, which the probe removes again when it goes out of scope.
void refuse_unwritable(const std::string& path) {
  const ref::output_file probe(path);
}

}  // namespace

mf::cordic_atan2_config cordic_config(const cordic_sweep_request& q) {
  auto cfg = mf::cordic_atan2_config::sized(q.input_bits, q.angle_bits);
  cfg.iterations = q.iterations.value_or(cfg.iterations);
  cfg.xy_guard_bits = q.xy_guard_bits.value_or(cfg.xy_guard_bits);
  cfg.angle_guard_bits = q.angle_guard_bits.value_or(cfg.angle_guard_bits);
  std::string fixed_name = q.rounding;
  std::replace(fixed_name.begin(), fixed_name.end(), '-', '_');  // fixed/'s spelling
  const auto r = mf::parse_rounding(fixed_name);
  if (!r) throw std::invalid_argument("--rounding: unknown mode '" + q.rounding + "'");
  cfg.final_rounding = *r;
  try {
    cfg.validate();
  } catch (const std::invalid_argument& e) {  // name the option, not only the config field
    throw std::invalid_argument("--input-bits " + std::to_string(q.input_bits) + " --angle-bits " +
                                std::to_string(q.angle_bits) + " --iterations " +
                                std::to_string(cfg.iterations) + " --xy-guard-bits " +
                                std::to_string(cfg.xy_guard_bits) + " --angle-guard-bits " +
                                std::to_string(cfg.angle_guard_bits) + ": " + e.what());
  }
  return cfg;
}

bool run_cordic_sweep(const cordic_sweep_request& q,
                      const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  const mf::cordic_atan2_config cfg = cordic_config(q);
  if (!q.json.empty()) refuse_unwritable(q.json);
  std::printf("magfx cordic --sweep: every pair, %s, %u threads\n", describe(cfg).c_str(),
              q.threads);
  std::fflush(stdout);  // before the progress line on stderr
  const cordic_sweep_report rep = cordic_sweep(cfg, q.threads, progress);
  std::fputs(rep.text.c_str(), stdout);
  if (!q.json.empty()) {
    const boost::json::object c{{"input_bits", cfg.input_bits},
                                {"angle_bits", cfg.angle_bits},
                                {"iterations", cfg.iterations},
                                {"xy_guard_bits", cfg.xy_guard_bits},
                                {"angle_guard_bits", cfg.angle_guard_bits},
                                {"rounding", std::string(mf::name(cfg.final_rounding))}};
    const boost::json::object doc{{"config", c}, {"ok", rep.ok}, {"report", rep.text}};
    write_text_file(q.json, boost::json::serialize(doc) + "\n");
  }
  return rep.ok;
}

bool write_cordic_accuracy(const std::string& path, cordic_table_options o) {
  if (!o.log) o.log = [](const std::string& line) { std::fprintf(stderr, "  %s\n", line.c_str()); };
  if (path != "-") refuse_unwritable(path);
  const std::string doc = cordic_accuracy_document(o);
  if (path == "-") return std::fputs(doc.c_str(), stdout) >= 0;
  write_text_file(path, doc);
  std::fprintf(stderr, "wrote %s\n", path.c_str());
  return true;
}

}  // namespace magfx::analysis
