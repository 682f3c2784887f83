// Uses every exported magfx target the way a verification team would: a shipped spec by name,
// the fixed and reference pipelines, the rtl-model, a Verilog design and a vector set that is
// then replayed. Usage: downstream OUT_DIR. Exit status 0 when everything agreed.
#include <cstdio>
#include <exception>
#include <string>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/hdl/generator.hpp"
#include "magfx/ref/share_dir.hpp"
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/vectors/reading_synthesis.hpp"
#include "magfx/vectors/replay.hpp"
#include "magfx/vectors/run.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: downstream OUT_DIR\n");
    return 2;
  }
  try {
    const std::string out = argv[1];
    std::printf("share dir: %s\n", magfx::ref::share_dir().c_str());
    const magfx::fixed::pipeline_spec spec = magfx::analysis::load_spec("default-16");
    const auto constants = magfx::vectors::default_constants(spec);
    const magfx::rtl_model::pipelined_model rtl(spec, constants);
    const auto design = magfx::hdl::generate(spec, magfx::hdl::architecture::pipelined, {});
    std::printf("spec %s: rtl-model latency %d, %zu Verilog files\n", spec.name.c_str(),
                rtl.latency(), design.files.size());

    magfx::vectors::vectors_args a;
    a.spec = "default-16";
    a.scenario = "replay";  // the shipped recording, from share/magfx/data
    a.count = 200;
    a.out = out + "/vectors";
    a.command_line = "downstream";
    const auto r = magfx::vectors::run_vectors(a, nullptr);
    std::printf("vectors: %llu records, %zu files\n", static_cast<unsigned long long>(r.count),
                r.files.size());

    magfx::vectors::replay_options o;
    o.vectors_dir = a.out;
    const auto rep = magfx::vectors::replay(o);
    std::fputs(rep.text().c_str(), stdout);
    return rep.ok() && r.count == 200 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "downstream: %s\n", e.what());
    return 1;
  }
}
