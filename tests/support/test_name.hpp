// A parameterised test's name from a spec name: gtest takes only [A-Za-z0-9_], so '-' becomes '_'.
#pragma once

#include <string>

namespace magfx::test_support {

inline std::string gtest_name(std::string name) {
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

}  // namespace magfx::test_support
