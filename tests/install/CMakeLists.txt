# The install tests (label install), modelled on fmt's find-package-test and add-subdirectory-test:
# tests/install/install_test.sh installs this build into a temporary prefix, moves the prefix,
# hides the source tree, builds tests/install/downstream against the prefix and runs it; and
# builds the same project with magfx as a subfolder.
foreach(mode find-package add-subdirectory)
  add_test(NAME install_${mode}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${mode} ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR})
  # 77: the source tree cannot be hidden here (no private mount namespace): skipped, not passed.
  set_tests_properties(install_${mode} PROPERTIES LABELS install TIMEOUT 900 SKIP_RETURN_CODE 77)
endforeach()
# add_subdirectory builds the libraries again from source (about 5 of CI's 45 minutes): run with
# `ctest --preset long`; the default run keeps the installed-package test.
set_tests_properties(install_add-subdirectory PROPERTIES LABELS "install;long")
