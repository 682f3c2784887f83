// uq<4, 4> -> sq<4, 4> loses the top value range, so it is explicit; sq<5, 4> is lossless.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
  const mf::uq<4, 4> u(15.5);
#ifdef MAGFX_COMPILE_FAIL
  const mf::sq<4, 4> s = u;
#else
  const mf::sq<5, 4> s = u;
#endif
  return static_cast<int>(s.raw());
}
