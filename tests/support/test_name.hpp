// A parameterised test's name from a spec name: gtest takes only [A-Za-z0-9_], so '-' and '/'
// become '_'.
#pragma once

#include <string>

namespace magfx::test_support {

inline std::string gtest_name(std::string name) {
  for (char& c : name)
    if (c == '-' || c == '/') c = '_';  // spec names: "default-16", "modes/m0"
  return name;
}

}  // namespace magfx::test_support
