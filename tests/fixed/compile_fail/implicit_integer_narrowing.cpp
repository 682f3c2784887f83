// Copy-initialising a qfixed with fewer integer bits must not compile; the explicit form must.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
  const mf::sq<6, 4> wide(5.0);
#ifdef MAGFX_COMPILE_FAIL
  const mf::sq<3, 4> narrow = wide;
#else
  const auto narrow = static_cast<mf::sq<3, 4> >(wide);
#endif
  return static_cast<int>(narrow.raw());
}
