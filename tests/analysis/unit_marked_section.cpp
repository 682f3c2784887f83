// Generated document sections: replace_marked_section keeps the markers and everything outside
// them, marked_section reads back what it wrote, missing markers are named in the error.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "magfx/analysis/marked_section.hpp"

namespace {

using namespace magfx::analysis;

const std::string doc = "# Title\n\nintro\n<!-- t:begin -->\nold table\n<!-- t:end -->\n\nafter\n";

TEST(MarkedSection, replaces_only_between_the_markers) {
  EXPECT_EQ(replace_marked_section(doc, "t", "new\nrows\n", "doc"),
            "# Title\n\nintro\n<!-- t:begin -->\nnew\nrows\n<!-- t:end -->\n\nafter\n");
}

TEST(MarkedSection, reads_back_what_it_wrote) {
  EXPECT_EQ(marked_section(doc, "t", "doc"), "old table\n");
  const std::string again = replace_marked_section(doc, "t", "x\n", "doc");
  EXPECT_EQ(marked_section(again, "t", "doc"), "x\n");
  EXPECT_EQ(replace_marked_section(again, "t", "old table\n", "doc"), doc);
}

TEST(MarkedSection, missing_markers_name_the_file_and_the_markers) {
  try {
    (void)marked_section(doc, "other", "README.md");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "README.md: markers <!-- other:begin --> / <!-- other:end --> not found");
  }
}

}  // namespace
