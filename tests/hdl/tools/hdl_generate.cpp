// hdl_generate: the library call behind `magfx hdl`, as a small tool for the HDL tests (so they
// depend only on magfx::hdl and magfx::analysis).   hdl_generate SPEC ARCH OUTDIR
// [SMALL_ATAN2_BITS]
#include <cstdio>
#include <exception>
#include <string>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/hdl/generator.hpp"

int main(int argc, char** argv) try {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: hdl_generate SPEC pipelined|serial OUTDIR [SMALL_ATAN2_BITS]\n");
    return 2;
  }
  magfx::hdl::options o;
  o.command_line = std::string("hdl_generate ") + argv[1] + " " + argv[2] + " " + argv[3];
  if (argc == 5) {
    o.small_atan2_bits = std::stoi(argv[4]);
    o.command_line += std::string(" ") + argv[4];
  }
  const auto d = magfx::hdl::generate(magfx::analysis::load_spec(argv[1]),
                                      magfx::hdl::parse_architecture(argv[2]), o);
  magfx::hdl::write_design(d, argv[3]);
  std::printf("%d %d\n", d.latency, d.interval);
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "hdl_generate: error: %s\n", e.what());
  return 1;
}
