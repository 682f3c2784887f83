// vcd_writer: header, identifier codes, value changes.
#include "magfx/rtl_model/vcd_writer.hpp"

#include <algorithm>

namespace magfx::rtl_model {

namespace {
// VCD identifiers: printable ASCII 33..126, shortest first ("!" is the clock).
std::string id_code(std::size_t n) {
  std::string s;
  do {
    s += static_cast<char>(33 + n % 94);
    n /= 94;
  } while (n != 0);
  return s;
}
}  // namespace

vcd_writer::vcd_writer(std::ostream& out, std::span<const register_info> regs,
                       const std::string& module, const std::string& comment)
    : out_(out) {
  out_ << "$date magfx rtl-model $end\n$version magfx rtl-model VCD writer $end\n";
  out_ << "$comment " << comment << " $end\n$timescale 1ns $end\n";
  out_ << "$scope module " << module << " $end\n$var wire 1 ! clk $end\n";
  std::string scope;
  bool open = false;
  for (std::size_t r = 0; r < regs.size(); ++r) {
    if (!open || regs[r].scope != scope) {
      if (open) out_ << "$upscope $end\n";
      scope = regs[r].scope;
      out_ << "$scope module " << scope << " $end\n";
      open = true;
    }
    ids_.push_back(id_code(r + 1));
    widths_.push_back(std::clamp(regs[r].width, 1, 64));
    out_ << "$var reg " << widths_.back() << ' ' << ids_.back() << ' ' << regs[r].name << " $end\n";
  }
  if (open) out_ << "$upscope $end\n";
  out_ << "$upscope $end\n$enddefinitions $end\n#0\n$dumpvars\n0!\n";
  last_.assign(regs.size(), 0);
  for (std::size_t r = 0; r < regs.size(); ++r) write_value(r, 0);
  out_ << "$end\n";
  changes_ = 0;
}

void vcd_writer::write_value(std::size_t r, std::uint64_t v) {
  const int w = widths_[r];
  if (w == 1) {
    out_ << (v & 1U ? '1' : '0') << ids_[r] << '\n';
  } else {
    char buf[70];
    int n = 0;
    int top = w - 1;
    while (top > 0 && ((v >> top) & 1U) == 0) --top;  // leading zeros may be dropped (18.2.3)
    for (int b = top; b >= 0; --b) buf[n++] = ((v >> b) & 1U) ? '1' : '0';
    out_ << 'b';
    out_.write(buf, n);
    out_ << ' ' << ids_[r] << '\n';
  }
  ++changes_;
}

void vcd_writer::observe(std::uint64_t cycle, const std::uint64_t* values, std::size_t count) {
  out_ << '#' << cycle * 10 << "\n1!\n";
  const std::size_t n = std::min(count, last_.size());
  for (std::size_t r = 0; r < n; ++r) {
    if (values[r] != last_[r]) {
      write_value(r, values[r]);
      last_[r] = values[r];
    }
  }
  out_ << '#' << cycle * 10 + 5 << "\n0!\n";
}

}  // namespace magfx::rtl_model
