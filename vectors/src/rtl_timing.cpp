// rtl-model timing streams and replay models (compiled in when magfx::rtl_model exists).
#include "magfx/vectors/rtl_timing.hpp"

#include <deque>
#include <memory>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"

#ifdef MAGFX_VECTORS_HAVE_RTL
#include "magfx/rtl_model/pipelined.hpp"
#include "magfx/rtl_model/serial.hpp"
#endif

namespace magfx::vectors {

#ifdef MAGFX_VECTORS_HAVE_RTL
namespace {

/// A model run from reset fed in chunks: records offered back to back (each until accepted),
/// and per record the edge (0 = first edge after reset) after which out_valid carries its
/// result, with its stages.
template <class Model>
class model_run {
 public:
  explicit model_run(Model& m) : m_(m) { m_.reset(); }
  /// Offers `in` after the earlier calls' records; appends the records that came out meanwhile
  /// (with `last`: until every record is out).
  void feed(std::span<const fixed::pipeline_input> in, bool last,
            std::vector<std::uint64_t>& cycles, std::vector<fixed::pipeline_stages>& stages) {
    const std::uint64_t stall_limit = static_cast<std::uint64_t>(m_.cycles_per_sample()) +
                                      static_cast<std::uint64_t>(m_.latency()) + 4U;
    std::size_t next = 0;
    offered_ += in.size();
    while (next < in.size() || (last && out_ < offered_)) {
      rtl_model::input_port port;
      if (next < in.size()) {
        port.valid = true;
        port.data = in[next];
      }
      if (m_.step(port) && port.valid) {
        ++next;
        progress_edge_ = edge_;
      }
      if (m_.output().valid) {
        cycles.push_back(edge_);
        stages.push_back(*m_.output().stages);
        ++out_;
        progress_edge_ = edge_;
      }
      if (++edge_ - progress_edge_ > stall_limit)
        throw std::logic_error("rtl-model: outputs stopped after " + std::to_string(out_) +
                               " records");
    }
  }

 private:
  Model& m_;
  std::uint64_t edge_ = 0, progress_edge_ = 0, offered_ = 0, out_ = 0;
};

/// What one generation run keeps: the model, its run and the records not yet out (to check
/// them against fixed/ when they come out).
template <class Model>
struct cycle_run_state {
  cycle_run_state(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& k)
      : model(spec, k), run(model), ref_pipe(spec, k) {}
  Model model;
  model_run<Model> run;
  fixed::heading_pipeline ref_pipe;
  std::deque<fixed::pipeline_input> pending;
  std::uint64_t checked = 0;
};

template <class Model>
cycle_source make_source(const fixed::pipeline_spec& spec, const fixed::pipeline_constants& k,
                         const char* arch) {
  const Model probe(spec, k);
  cycle_source cs;
  cs.arch = arch;
  cs.cycles_per_sample = static_cast<std::uint64_t>(probe.cycles_per_sample());
  cs.description = std::string(
                       "edge (0 = first clock edge after reset) after which out_valid carries "
                       "the record; records offered back to back with in_valid from "
                       "record 0 (latency ") +
                   std::to_string(probe.latency()) + ", " +
                   std::to_string(probe.cycles_per_sample()) + " clocks per sample)";
  cs.start = [spec, k, arch]() -> cycle_source::run {
    auto st = std::make_shared<cycle_run_state<Model>>(spec, k);
    return [st, arch](std::span<const fixed::pipeline_input> in, bool last) {
      std::vector<std::uint64_t> cyc;
      std::vector<fixed::pipeline_stages> stages;
      st->pending.insert(st->pending.end(), in.begin(), in.end());
      st->run.feed(in, last, cyc, stages);
      for (const fixed::pipeline_stages& s : stages) {
        if (!(s == st->ref_pipe.run(st->pending.front())))
          throw std::logic_error(std::string("rtl-model ") + arch + ": record " +
                                 std::to_string(st->checked) + " of the shard differs from fixed/");
        st->pending.pop_front();
        ++st->checked;
      }
      return cyc;
    };
  };
  return cs;
}

/// What one replay run keeps: the folder's block (column formats), the model and its run.
template <class Model>
struct replay_state {
  replay_state(const block_params& p, std::uint64_t first_record)
      : bp(p),
        blk(make_block("pipeline", p)),
        model(p.spec, p.constants),
        run(model),
        first(first_record) {}
  block_params bp;
  std::unique_ptr<block> blk;
  Model model;
  model_run<Model> run;
  std::uint64_t first;
};

template <class Model>
replay_model make_replay(const char* arch) {
  replay_model rm;
  rm.name = std::string("rtl-model ") + arch;
  rm.start = [arch](const manifest& m, std::vector<std::string>& names) -> replay_run {
    names.clear();
    if (m.block != "pipeline") return {};
    const block_params bp{analysis::parse_spec(m.spec_json, "manifest spec"), m.constants, 8};
    auto st = std::make_shared<replay_state<Model>>(bp, m.first);
    for (const auto& c : st->blk->outputs()) names.push_back(c.name);
    names.push_back(std::string("cycle_") + arch);
    return [st](const std::int64_t* rows, std::size_t n, std::size_t stride, bool last,
                std::vector<std::uint64_t>& out) {
      std::vector<fixed::pipeline_input> in(n);
      for (std::size_t k = 0; k < n; ++k)
        in[k] = pipeline_input_from_row(st->bp.spec, rows + k * stride);
      std::vector<std::uint64_t> cyc;
      std::vector<fixed::pipeline_stages> stages;
      st->run.feed(in, last, cyc, stages);
      const auto& outs = st->blk->outputs();
      std::vector<std::int64_t> o(outs.size());
      const auto cps = static_cast<std::uint64_t>(st->model.cycles_per_sample());
      for (std::size_t k = 0; k < stages.size(); ++k) {
        pipeline_outputs_from_stages(st->bp.spec, stages[k], o.data());
        for (std::size_t c = 0; c < outs.size(); ++c) out.push_back(outs[c].to_word(o[c]));
        out.push_back(cyc[k] + st->first * cps);
      }
    };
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
