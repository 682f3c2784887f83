// magfx hdl: writes the synthesizable Verilog of a pipeline spec (pipelined or word-serial) and
// its $readmemh testbench into a folder (docs/hdl.md).
#include <boost/json.hpp>
#include <cstdio>
#include <string>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/hdl/generator.hpp"
#include "magfx/ref/output_folder.hpp"
#include "options.hpp"

namespace magfx::app {

int cmd_hdl(int argc, char** argv) {
  std::string spec_name, arch_name, out, json;
  int small_bits = 0;
  command_options opts(
      "magfx hdl --spec SPEC --arch pipelined|serial --out DIR\n"
      "Generates magfx_requant.v, one file per module (top module magfx_heading in\n"
      "magfx_heading.v), their list magfx_sources.f, tb_magfx_heading.sv and, pipelined,\n"
      "tb_magfx_blocks.sv, and the place-and-route wrapper magfx_pnr_top.v with its\n"
      "iCE40 UP5K pins magfx_pnr_up5k.pcf (docs/hdl.md);\n"
      "prints latency and interval");
  opts.spec(&spec_name, "shipped spec name (default-16) or JSON file")
      .out(&out,
           "output folder: new or empty (created), or an earlier `magfx hdl` output with --force")
      .json(&json, "also write the design's facts (top, latency, interval, files) as JSON here");
  opts.add()("arch", po::value(&arch_name)->default_value("pipelined"), "pipelined or serial")(
      "force",
      "--out may hold an earlier design: the files its magfx_sources.f names and the\n"
      "testbenches and place-and-route files are replaced; other files are kept")(
      "small-atan2-bits", whole_number("small-atan2-bits", &small_bits, 0, 32),
      "pipelined (0: none): also put magfx_atan2_small (the heading CORDIC with inputs this wide) "
      "into\n"
      "tb_magfx_blocks.sv, for `magfx vectors --scenario exhaustive --bits N` sets");
  if (!opts.parse(argc, argv)) return 0;
  const fixed::pipeline_spec spec = analysis::load_spec(spec_name);
  hdl::options o;
  o.version = MAGFX_VERSION;
  o.command_line = "magfx hdl --spec " + spec_name + " --arch " + arch_name + " --out " + out;
  if (small_bits != 0) o.command_line += " --small-atan2-bits " + std::to_string(small_bits);
  o.small_atan2_bits = small_bits;
  const hdl::design d =
      hdl::generate(spec, hdl::parse_architecture(cli_value("arch", arch_name)), o);
  const std::vector<std::string> kept = ref::prepare_output_folder(
      out, opts.has("force"), {"magfx_sources.f", hdl::design_files_listed_in, true});
  for (const auto& k : kept)
    std::fprintf(stderr, "magfx hdl: note: kept %s/%s (not a file magfx hdl writes)\n", out.c_str(),
                 k.c_str());
  hdl::write_design(d, out);
  for (const auto& f : d.files) std::printf("wrote %s/%s\n", out.c_str(), f.name.c_str());
  std::printf("spec %s, architecture %s: latency %d clocks, one sample every %d clocks\n",
              spec.name.c_str(), hdl::name(d.arch), d.latency, d.interval);
  if (!json.empty()) {
    boost::json::array files, sources;
    for (const auto& f : d.files) files.emplace_back(f.name);
    for (const auto& f : d.sources) sources.emplace_back(f);
    const boost::json::object facts{{"spec", spec.name},      {"arch", hdl::name(d.arch)},
                                    {"top", d.top},           {"latency", d.latency},
                                    {"interval", d.interval}, {"out", out},
                                    {"files", files},         {"sources", sources}};
    analysis::write_text_file(json, boost::json::serialize(facts) + "\n");
  }
  return 0;
}

}  // namespace magfx::app
