// The pipelined top's output buffer: output back-pressure without stalling the pipeline. A
// result leaves the pipeline (pipe_valid) and goes straight out when the buffer is empty and
// out_ready is high, else into a FIFO; in_ready counts credits (samples accepted and not yet
// taken) so the FIFO can never overflow. Same behaviour as rtl_model::pipelined_model.
#include <sstream>
#include <string>

#include "blocks.hpp"
#include "verilog_text.hpp"

namespace magfx::hdl::detail {

std::string output_buffer(int depth, int heading_bits, int corr_bits) {
  int aw = 1;  // FIFO address bits
  while ((1 << aw) < depth) ++aw;
  int cb = 1;  // counter bits: 0 .. depth
  while ((1 << cb) <= depth) ++cb;
  const int sb = fixed::status_word_bits, dw = heading_bits + corr_bits + sb;
  const std::string last = ulit(aw, static_cast<std::uint64_t>(depth - 1));
  auto ext = [cb](const std::string& bit) {  // a 1-bit signal zero-extended to the counter width
    return "{" + std::to_string(cb - 1) + "'d0, " + bit + "}";
  };
  std::ostringstream o;
  o << "  // Output buffer (" << depth
    << " entries): a result waits here while out_ready is low; in_ready is low in reset and\n"
       "  // while "
    << depth << " samples are accepted and not yet taken, so nothing is ever lost.\n"
    << "  reg " << uw(dw) << " ob_mem [0:" << depth - 1 << "];\n"
    << "  reg " << uw(aw) << " ob_rd, ob_wr;\n"
    << "  reg " << uw(cb) << " ob_count, ob_flight;  // entries held; samples inside the pipeline\n"
    << "  wire ob_empty = ob_count == " << ulit(cb, 0) << ";\n"
    << "  assign out_valid = pipe_valid || !ob_empty;\n"
    << "  assign heading = ob_empty ? pipe_heading : ob_mem[ob_rd][" << heading_bits - 1 << ":0];\n"
    << "  assign correction = ob_empty ? pipe_corr : ob_mem[ob_rd][" << dw - sb - 1 << ":"
    << heading_bits << "];\n"
    << "  assign status = ob_empty ? pipe_status : ob_mem[ob_rd][" << dw - 1 << ":" << dw - sb
    << "];\n"
    << "  wire ob_push = pipe_valid && !(ob_empty && out_ready);\n"
    << "  wire ob_pop = !ob_empty && out_ready;\n"
    << "  wire " << uw(cb + 1) << " ob_used = {1'b0, ob_flight} + {1'b0, ob_count};\n"
    << "  assign in_ready = !rst && ob_used < " << ulit(cb + 1, static_cast<std::uint64_t>(depth))
    << ";\n"
    << "  always @(posedge clk) if (ob_push) ob_mem[ob_wr] <= {pipe_status, pipe_corr, "
       "pipe_heading};\n"
    << "  always @(posedge clk) begin\n"
    << "    if (rst) begin\n"
    << "      ob_rd <= " << ulit(aw, 0) << "; ob_wr <= " << ulit(aw, 0)
    << "; ob_count <= " << ulit(cb, 0) << "; ob_flight <= " << ulit(cb, 0) << ";\n"
    << "    end else begin\n"
    << "      if (ob_push) ob_wr <= ob_wr == " << last << " ? " << ulit(aw, 0) << " : ob_wr + "
    << ulit(aw, 1) << ";\n"
    << "      if (ob_pop) ob_rd <= ob_rd == " << last << " ? " << ulit(aw, 0) << " : ob_rd + "
    << ulit(aw, 1) << ";\n"
    << "      ob_count <= ob_count + " << ext("ob_push") << " - " << ext("ob_pop") << ";\n"
    << "      ob_flight <= ob_flight + " << ext("accept") << " - " << ext("pipe_valid") << ";\n"
    << "    end\n  end\n";
  return o.str();
}

}  // namespace magfx::hdl::detail
