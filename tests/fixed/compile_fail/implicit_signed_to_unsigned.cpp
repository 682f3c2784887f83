// A signed value cannot convert implicitly to an unsigned type, however wide.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
  const mf::sq<4, 4> s(-1.5);
#ifdef MAGFX_COMPILE_FAIL
  const mf::uq<8, 8> u = s;
#else
  const mf::uq<8, 8> u(s);
#endif
  return static_cast<int>(u.raw());
}
