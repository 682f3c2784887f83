// Passing a wider value where a narrower type is expected must not convert silently.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
static int take(mf::sq<2, 6> v) {
  return static_cast<int>(v.raw());
}
int main() {
  const mf::sq<2, 6> a(0.5);
  const auto p = a * a;  // qfixed<16, 4>: wider than sq<2, 6>
#ifdef MAGFX_COMPILE_FAIL
  return take(p);
#else
  return take(mf::requantize<mf::sq<2, 6> >(p));
#endif
}
