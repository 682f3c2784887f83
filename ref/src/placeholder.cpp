// Placeholder until the first real source lands.
#include "magfx/ref/types.hpp"
