// Small helpers that print Verilog-2005 text: declarations, literals, requantiser instances,
// delay lines. Internal to the generator (hdl/gen/src).
#pragma once

#include <cstdint>
#include <sstream>
#include <string>

#include "magfx/fixed/overflow.hpp"
#include "magfx/fixed/qformat.hpp"
#include "magfx/fixed/rounding.hpp"

namespace magfx::hdl::detail {

/// "signed [w-1:0]"
// (strings are built by appending: GCC 12 warns falsely on literal + temporary, -Wrestrict)
inline std::string sw(int w) {
  return std::string("signed [").append(std::to_string(w - 1)).append(":0]");
}
/// "[w-1:0]"
inline std::string uw(int w) {
  return std::string("[").append(std::to_string(w - 1)).append(":0]");
}

/// prefix + decimal v + suffix, e.g. numbered("u", 2, "_") = "u2_". Built by appending, because
/// `"literal" + std::to_string(v)` trips GCC 12's false -Wrestrict (GCC PR105329).
inline std::string numbered(std::string prefix, long long v, const char* suffix = "") {
  return prefix.append(std::to_string(v)).append(suffix);
}

/// `x` (a signed vector of `from` bits, a name or a bit-select-able parameter) sign-extended to
/// `to` bits, written out so that no operand is widened implicitly (Verilator -Wall WIDTH).
inline std::string sext(const std::string& x, int from, int to) {
  if (to <= from) return x;
  return std::string("$signed({{")
      .append(std::to_string(to - from))
      .append("{")
      .append(x)
      .append("[")
      .append(std::to_string(from - 1))
      .append("]}}, ")
      .append(x)
      .append("})");
}
/// `x` (an unsigned vector of `from` bits) zero-extended to `to` bits, as a signed value.
inline std::string zext(const std::string& x, int from, int to) {
  if (to <= from) return std::string("$signed(").append(x).append(")");
  return std::string("$signed({")
      .append(std::to_string(to - from))
      .append("'d0, ")
      .append(x)
      .append("})");
}

/// A sized signed decimal literal of width w: 12'sd5 or -12'sd5.
inline std::string slit(int w, std::int64_t v) {
  const std::string mag =
      std::to_string(v < 0 ? -static_cast<std::uint64_t>(v) : static_cast<std::uint64_t>(v));
  return std::string(v < 0 ? "-" : "").append(std::to_string(w)).append("'sd").append(mag);
}
/// A sized unsigned decimal literal.
inline std::string ulit(int w, std::uint64_t v) {
  return std::to_string(w).append("'d").append(std::to_string(v));
}

/// Verilog encodings of the modes, as magfx_requant's RND and OVF parameters.
inline int code(fixed::rounding r) {
  return static_cast<int>(r);
}
inline int code(fixed::overflow o) {
  return static_cast<int>(o);
}

/// Text of a module body, with a counter for unique instance names.
class body {
 public:
  std::ostringstream out;
  /// `magfx_requant` instance: y (declared here, signed wo bits) = requant(v of wi bits, sh).
  /// `clip` (declared here when not empty) is its clipped flag, for the status word; without
  /// one the flag is left open (a site no status bit watches).
  void requant(const std::string& y, const std::string& v, int wi, int sh, int wo,
               fixed::rounding r, fixed::overflow o, const std::string& clip = "") {
    out << "  wire " << sw(wo) << " " << y << ";\n";
    if (clip.empty())
      out << "  /* verilator lint_off PINCONNECTEMPTY */\n";
    else
      out << "  wire " << clip << ";\n";
    out << "  magfx_requant #(.WI(" << wi << "), .SH(" << sh << "), .WO(" << wo << "), .RND("
        << code(r) << "), .OVF(" << code(o) << ")) u_rq" << n_++ << " (.v(" << v << "), .y(" << y
        << "), .clipped(" << clip << "));\n";
    if (clip.empty()) out << "  /* verilator lint_on PINCONNECTEMPTY */\n";
  }
  /// Requantise into a spec format (its rounding and overflow).
  void requant(const std::string& y, const std::string& v, int wi, int sh, const fixed::qformat& f,
               const std::string& clip = "") {
    requant(y, v, wi, sh, f.width, f.round, f.ovf, clip);
  }
  /// out = in delayed by `depth` clocks (depth 0: a wire). Declares `out`.
  void delay(const std::string& outn, const std::string& in, const std::string& type, int depth) {
    const std::string t = type.empty() ? "" : type + " ";  // type "" for one bit
    if (depth <= 0) {
      out << "  wire " << t << outn << " = " << in << ";\n";
      return;
    }
    for (int i = 0; i < depth; ++i) out << "  reg " << t << outn << "_d" << i << ";\n";
    out << "  always @(posedge clk) begin\n    " << outn << "_d0 <= " << in << ";\n";
    for (int i = 1; i < depth; ++i)
      out << "    " << outn << "_d" << i << " <= " << outn << "_d" << i - 1 << ";\n";
    out << "  end\n  wire " << t << outn << " = " << outn << "_d" << depth - 1 << ";\n";
  }
  /// A valid shift register of `depth` stages fed by `in`, reset by rst; declares reg [depth-1:0]
  /// `name` (bit k = stage k+1 valid).
  void valid_chain(const std::string& name, const std::string& in, int depth) {
    out << "  reg " << uw(depth) << " " << name << ";\n"
        << "  always @(posedge clk) begin\n"
        << "    if (rst) " << name << " <= " << ulit(depth, 0) << ";\n";
    if (depth == 1)
      out << "    else " << name << " <= " << in << ";\n";
    else
      out << "    else " << name << " <= {" << name << "[" << depth - 2 << ":0], " << in << "};\n";
    out << "  end\n";
  }

 private:
  int n_ = 0;
};

}  // namespace magfx::hdl::detail
