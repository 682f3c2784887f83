// Assigning a wider qfixed to a narrower one must not compile; the explicit form must.
#include "magfx/fixed/qfixed.hpp"
namespace mf = magfx::fixed;
int main() {
  const mf::sq<4, 4> wide(1.25);
  mf::sq<4, 2> narrow;
#ifdef MAGFX_COMPILE_FAIL
  narrow = wide;
#else
  narrow = mf::requantize<mf::sq<4, 2> >(wide);
#endif
  return static_cast<int>(narrow.raw());
}
