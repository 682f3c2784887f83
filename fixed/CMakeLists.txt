# magfx::fixed: bit-exact fixed-point arithmetic (header-only, standard library only).
magfx_add_library(fixed INTERFACE)
