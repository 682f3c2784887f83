// rtl-model timing streams and replay models (compiled in when magfx::rtl_model exists).
#include "magfx/vectors/rtl_timing.hpp"

#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"

#ifdef MAGFX_VECTORS_HAVE_RTL
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#endif

namespace magfx::vectors {

#ifdef MAGFX_VECTORS_HAVE_RTL
namespace {

/// Offers the records back to back from reset (each until accepted) and returns, per record, the
/// edge (0 = first edge after reset) after which out_valid carries its result, and its stages.
template <class Model>
std::vector<std::uint64_t> run_model(Model& m, std::span<const fixed::pipeline_input> in,
                                     std::vector<fixed::pipeline_stages>* stages) {
  m.reset();
  std::vector<std::uint64_t> cycles;
  cycles.reserve(in.size());
  std::size_t next = 0;
  const std::uint64_t limit =
      (in.size() + 4) * static_cast<std::uint64_t>(m.cycles_per_sample() + m.latency() + 4);
  for (std::uint64_t edge = 0; cycles.size() < in.size(); ++edge) {
    if (edge > limit)
      throw std::logic_error("rtl-model: outputs stopped after " + std::to_string(cycles.size()) +
                             " records");
    rtl_model::input_port port;
    if (next < in.size()) {
      port.valid = true;
      port.data = in[next];
    }
    if (m.step(port) && port.valid) ++next;
    if (m.output().valid) {
      cycles.push_back(edge);
      if (stages != nullptr) stages->push_back(*m.output().stages);
    }
  }
  return cycles;
}

template <class Model>
cycle_source make_source(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& k,
                         const char* arch) {
  auto model = std::make_shared<Model>(spec, k);
  cycle_source cs;
  cs.arch = arch;
  cs.cycles_per_sample = static_cast<std::uint64_t>(model->cycles_per_sample());
  cs.description = std::string(
                       "edge (0 = first clock edge after reset) after which out_valid carries "
                       "the record; records offered back to back with in_valid from "
                       "record 0 (latency ") +
                   std::to_string(model->latency()) + ", " +
                   std::to_string(model->cycles_per_sample()) + " clocks per sample)";
  const fixed::heading_pipeline ref_pipe(spec, k);
  cs.cycles = [model, ref_pipe, arch](std::span<const fixed::pipeline_input> in) {
    std::vector<fixed::pipeline_stages> st;
    st.reserve(in.size());
    std::vector<std::uint64_t> cyc = run_model(*model, in, &st);
    for (std::size_t i = 0; i < in.size(); ++i)
      if (!(st[i] == ref_pipe.run(in[i])))
        throw std::logic_error(std::string("rtl-model ") + arch + ": record " + std::to_string(i) +
                               " of the shard differs from fixed/");
    return cyc;
  };
  return cs;
}

template <class Model>
replay_model make_replay(const char* arch) {
  replay_model rm;
  rm.name = std::string("rtl-model ") + arch;
  rm.run = [arch](const manifest& m, const std::vector<std::vector<std::uint64_t>>& inputs,
                  std::vector<std::string>& names) {
    std::vector<std::vector<std::uint64_t>> words;
    names.clear();
    if (m.block != "pipeline") return words;
    const block_params bp{analysis::parse_spec(m.spec_json, "manifest spec"), m.constants, 8};
    const auto blk = make_block("pipeline", bp);
    std::vector<fixed::pipeline_input> in(m.count);
    std::vector<std::int64_t> row(blk->inputs().size());
    for (std::size_t k = 0; k < m.count; ++k) {
      for (std::size_t i = 0; i < row.size(); ++i)
        row[i] = blk->inputs()[i].from_word(inputs[i][k]);
      in[k] = pipeline_input_from_row(bp.spec, row.data());
    }
    Model model(bp.spec, bp.constants);
    std::vector<fixed::pipeline_stages> st;
    std::vector<std::uint64_t> cyc = run_model(model, in, &st);
    const auto& outs = blk->outputs();
    words.assign(outs.size() + 1, std::vector<std::uint64_t>(m.count));
    std::vector<std::int64_t> out(outs.size());
    for (std::size_t k = 0; k < m.count; ++k) {
      pipeline_outputs_from_stages(bp.spec, st[k], out.data());
      for (std::size_t c = 0; c < outs.size(); ++c) words[c][k] = outs[c].to_word(out[c]);
      words[outs.size()][k] =
          cyc[k] + m.first * static_cast<std::uint64_t>(model.cycles_per_sample());
    }
    for (const auto& c : outs) names.push_back(c.name);
    names.push_back(std::string("cycle_") + arch);
    return words;
  };
  return rm;
}

}  // namespace

std::vector<cycle_source> rtl_cycle_sources(const fixed::pipeline_spec& spec,
                                            const fixed::pipeline_constants& constants) {
  return {make_source<rtl_model::pipelined_model>(spec, constants, "pipelined"),
          make_source<rtl_model::serial_model>(spec, constants, "serial")};
}

std::vector<replay_model> rtl_replay_models() {
  return {make_replay<rtl_model::pipelined_model>("pipelined"),
          make_replay<rtl_model::serial_model>("serial")};
}

#else

std::vector<cycle_source> rtl_cycle_sources(const fixed::pipeline_spec&,
                                            const fixed::pipeline_constants&) {
  return {};
}
std::vector<replay_model> rtl_replay_models() {
  return {};
}

#endif

}  // namespace magfx::vectors
