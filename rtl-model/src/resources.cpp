// resource_report: merging operator groups and the table printed by `magfx rtl`.
#include "magfx/rtl_model/resources.hpp"

#include <algorithm>
#include <cstdio>
#include <tuple>

namespace magfx::rtl_model {

const char* name(op_kind k) noexcept {
  switch (k) {
    case op_kind::add_sub:
      return "add/sub";
    case op_kind::multiplier:
      return "multiplier";
    case op_kind::const_mult:
      return "const multiplier";
  }
  return "?";
}

void resource_report::add(op_kind k, int width_a, int width_b, long n, const std::string& where) {
  if (n <= 0) return;
  for (auto& g : operators) {
    if (g.kind == k && g.width_a == width_a && g.width_b == width_b) {
      g.count += n;
      if (g.where.find(where) == std::string::npos) g.where += ", " + where;
      return;
    }
  }
  operators.push_back({k, width_a, width_b, n, where});
  std::stable_sort(operators.begin(), operators.end(), [](const auto& a, const auto& b) {
    return std::tuple(a.kind, -a.width_a, -a.width_b) < std::tuple(b.kind, -b.width_a, -b.width_b);
  });
}

long resource_report::count(op_kind k) const noexcept {
  long n = 0;
  for (const auto& g : operators)
    if (g.kind == k) n += g.count;
  return n;
}

std::string resource_report::table() const {
  std::string out = "| operator | width | count | used by |\n|---|---|---|---|\n";
  char buf[160];
  for (const auto& g : operators) {
    if (g.kind == op_kind::add_sub)
      std::snprintf(buf, sizeof buf, "| %s | %d | %ld | ", name(g.kind), g.width_a, g.count);
    else
      std::snprintf(buf, sizeof buf, "| %s | %d x %d | %ld | ", name(g.kind), g.width_a, g.width_b,
                    g.count);
    out += buf + g.where + " |\n";
  }
  std::snprintf(buf, sizeof buf,
                "totals: %ld add/sub, %ld multipliers, %ld constant multipliers; %ld register "
                "bits, %ld ROM bits, %ld constant bits, %ld coefficient bits\n",
                count(op_kind::add_sub), count(op_kind::multiplier), count(op_kind::const_mult),
                register_bits, rom_bits, constant_bits, coefficient_bits);
  out += buf;
  return out;
}

}  // namespace magfx::rtl_model
