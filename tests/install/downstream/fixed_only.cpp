// magfx::fixed alone: a CORDIC heading with nothing but the standard library.
#include <cstdio>

#include "magfx/fixed/cordic_atan2.hpp"

int main() {
  magfx::fixed::cordic_atan2_config c;
  const magfx::fixed::cordic_atan2 unit(c);
  const auto r = unit(1000, 1000);  // 45 degrees
  std::printf("fixed_only: atan2(1000, 1000) = %llu of 2^%d\n",
              static_cast<unsigned long long>(r.angle), c.angle_bits);
  return r.angle == 0 ? 1 : 0;
}
