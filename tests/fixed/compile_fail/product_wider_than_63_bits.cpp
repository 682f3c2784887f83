// A product whose full-precision width exceeds 63 bits is a compile error (static_assert).
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
#ifdef MAGFX_COMPILE_FAIL
  const mf::sq<32, 0> a(3.0);
#else
  const mf::sq<31, 0> a(3.0);
#endif
  const mf::sq<32, 0> b(5.0);
  return static_cast<int>((a * b).raw());
}
