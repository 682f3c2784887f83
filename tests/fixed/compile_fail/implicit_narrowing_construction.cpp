// Copy-initialising a narrower qfixed (fewer fraction bits) must not compile; direct
// initialisation, which is explicit, must.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
  const mf::sq<4, 4> wide(1.25);
#ifdef MAGFX_COMPILE_FAIL
  const mf::sq<4, 2> narrow = wide;
#else
  const mf::sq<4, 2> narrow(wide);
#endif
  return static_cast<int>(narrow.raw());
}
