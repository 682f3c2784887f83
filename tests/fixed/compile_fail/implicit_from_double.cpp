// Construction from double quantises, so it is explicit.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
#ifdef MAGFX_COMPILE_FAIL
  const mf::sq<4, 4> x = 1.5;
#else
  const mf::sq<4, 4> x(1.5);
#endif
  return static_cast<int>(x.raw());
}
