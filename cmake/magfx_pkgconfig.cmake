# magfx.pc and magfx-fixed.pc, installed under <libdir>/pkgconfig. The prefix is written relative
# to the .pc file's folder (${pcfiledir}), so a moved prefix still resolves; Cflags name the
# installed share/magfx for the run-time search (MAGFX_SHARE_DIR_HINT, magfx/ref/share_dir.hpp).
set(magfx_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH magfx_pc_to_prefix /${magfx_pc_dir} /)
string(REGEX REPLACE "/$" "" magfx_pc_to_prefix "${magfx_pc_to_prefix}")

# Static libraries, users first (link order), and what they need from the system.
set(magfx_pc_libs "")
foreach(component vectors hdl rtl_model analysis ref)
  if(TARGET magfx_${component})
    string(APPEND magfx_pc_libs " -lmagfx_${component}")
  endif()
endforeach()
set(magfx_pc_requires "eigen3 >= 3.4")
set(magfx_pc_private_libs "-lboost_json")
if(TARGET magfx_vectors)
  string(APPEND magfx_pc_requires ", libcrypto")
  string(APPEND magfx_pc_private_libs " -pthread")
endif()

foreach(pc magfx magfx-fixed)
  configure_file(${CMAKE_CURRENT_LIST_DIR}/${pc}.pc.in ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc @ONLY)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${pc}.pc DESTINATION ${magfx_pc_dir})
endforeach()
