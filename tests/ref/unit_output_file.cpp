// Output files and folders: a file appears only when committed, a write error names the file,
// links are refused inside folders, and --force removes only what an earlier listing names.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "magfx/ref/output_file.hpp"
#include "magfx/ref/output_folder.hpp"
#include "support/scratch.hpp"

namespace {

using namespace magfx::test_support;
using namespace magfx::ref;
namespace fs = std::filesystem;

/// An empty folder of this suite's.
fs::path scratch(const std::string& name) {
  const fs::path p = scratch_path("output_file", name);
  fs::create_directories(p);
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> names_in(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

TEST(OutputFile, the_old_file_stays_until_commit_and_an_uncommitted_file_leaves_nothing) {
  const fs::path d = scratch("commit");
  std::ofstream(d / "a.txt") << "old";
  {
    output_file f((d / "a.txt").string());
    f.stream() << "new";
    f.close();
    EXPECT_EQ(file_bytes(d / "a.txt"), "old");
    f.commit();
  }
  EXPECT_EQ(file_bytes(d / "a.txt"), "new");
  {
    output_file g((d / "b.txt").string());
    g.write("half");
  }  // no commit: an error path
  EXPECT_EQ(names_in(d), std::vector<std::string>{"a.txt"});
}

TEST(OutputFile, a_full_device_is_an_error_naming_the_file) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  const std::string e = error_of([] {
    output_file f("/dev/full");
    for (int i = 0; i < 1000; ++i) f.stream() << "a line of text that fills the buffer\n";
    f.commit();
  });
  EXPECT_NE(e.find("/dev/full: write failed"), std::string::npos) << e;
  EXPECT_NE(e.find("No space"), std::string::npos) << e;
  // A short text, only written on commit, fails as well.
  EXPECT_NE(error_of([] { write_file("/dev/full", "x"); }).find("/dev/full"), std::string::npos);
}

TEST(OutputFile, a_link_is_refused_inside_folders_and_followed_for_a_named_file) {
  const fs::path d = scratch("link");
  std::ofstream(d / "target.txt") << "outside";
  fs::create_symlink(d / "target.txt", d / "link.txt");
  const std::string e =
      error_of([&] { write_file((d / "link.txt").string(), "x", link_rule::refuse); });
  EXPECT_NE(e.find("symbolic link"), std::string::npos) << e;
  EXPECT_EQ(file_bytes(d / "target.txt"), "outside");
  write_file((d / "link.txt").string(), "through", link_rule::follow);
  EXPECT_TRUE(fs::is_symlink(d / "link.txt"));
  EXPECT_EQ(file_bytes(d / "target.txt"), "through");
}

TEST(OutputFile, an_output_equal_to_an_input_is_refused_by_option_and_path) {
  const fs::path d = scratch("same");
  std::ofstream(d / "in.txt") << "1 2 3\n";
  fs::create_symlink(d / "in.txt", d / "alias.txt");
  const std::string via_link = (d / "alias.txt").string(), in = (d / "in.txt").string();
  const std::string e = error_of([&] { refuse_output_over_input("out", via_link, {{"in", in}}); });
  EXPECT_NE(e.find("--out " + via_link + " is the same file as --in " + in), std::string::npos)
      << e;
  EXPECT_NE(error_of([&] {
              refuse_output_over_input("out", (d / "." / "in.txt").string(), {{"calib", in}});
            }).find("--calib"),
            std::string::npos);
  EXPECT_EQ(error_of([&] {
              refuse_output_over_input("out", (d / "new.txt").string(), {{"in", in}, {"x", ""}});
            }),
            "");
  EXPECT_EQ(error_of([&] { refuse_output_over_input("out", "-", {{"in", "-"}}); }), "");
}

TEST(OutputFolder, plain_file_names_have_no_path_parts) {
  for (const char* ok : {"heading.hex", "manifest.json", "a..b", ".hidden"})
    EXPECT_TRUE(is_plain_file_name(ok)) << ok;
  for (const char* bad : {"", ".", "..", "../x", "/etc/passwd", "a/b", "a\\b"})
    EXPECT_FALSE(is_plain_file_name(bad)) << bad;
  EXPECT_FALSE(is_plain_file_name(std::string_view("a\0b", 3)));
}

output_listing listing_of(std::vector<std::string> names, bool keep) {
  return {"list.txt", [names](const std::string&) { return names; }, keep};
}

TEST(OutputFolder, new_and_empty_folders_are_used_and_a_full_one_needs_force) {
  const fs::path d = scratch("rules");
  EXPECT_TRUE(
      prepare_output_folder((d / "new/sub").string(), false, listing_of({}, false)).empty());
  EXPECT_TRUE(fs::is_directory(d / "new/sub"));
  EXPECT_TRUE(
      prepare_output_folder((d / "new/sub").string(), false, listing_of({}, false)).empty());
  std::ofstream(d / "new/sub/a.hex") << "1";
  const std::string e = error_of(
      [&] { prepare_output_folder((d / "new/sub").string(), false, listing_of({}, false)); });
  EXPECT_NE(e.find("not empty"), std::string::npos) << e;
  EXPECT_NE(e.find("--force"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(d / "new/sub/a.hex"));
  // --force without a listing: nothing is known to be ours.
  EXPECT_NE(error_of([&] {
              prepare_output_folder((d / "new/sub").string(), true, listing_of({"a.hex"}, false));
            }).find("no list.txt"),
            std::string::npos);
  std::ofstream(d / "file") << "x";
  EXPECT_NE(error_of([&] {
              prepare_output_folder((d / "file").string(), false, listing_of({}, false));
            }).find("not a folder"),
            std::string::npos);
}

TEST(OutputFolder, force_removes_only_listed_files_and_links_themselves) {
  const fs::path d = scratch("force");
  const fs::path out = d / "out";
  fs::create_directories(out);
  std::ofstream(d / "victim.txt") << "keep me";
  for (const char* n : {"list.txt", "a.hex", "b.hex"}) std::ofstream(out / n) << n;
  fs::create_symlink(d / "victim.txt", out / "c.hex");
  std::ofstream(out / "mine.txt") << "user file";
  // Unlisted files: refused (vectors) before anything is removed ...
  const std::string e = error_of([&] {
    prepare_output_folder(out.string(), true, listing_of({"a.hex", "b.hex", "c.hex"}, false));
  });
  EXPECT_NE(e.find("mine.txt not listed in list.txt"), std::string::npos) << e;
  EXPECT_EQ(names_in(out).size(), 5U);
  // ... or kept (hdl).
  const auto kept =
      prepare_output_folder(out.string(), true, listing_of({"a.hex", "b.hex", "c.hex"}, true));
  EXPECT_EQ(kept, std::vector<std::string>{"mine.txt"});
  EXPECT_EQ(names_in(out), std::vector<std::string>{"mine.txt"});
  EXPECT_EQ(file_bytes(d / "victim.txt"), "keep me");  // the link went, not what it named
}

TEST(OutputFolder, a_listing_naming_a_path_outside_the_folder_removes_nothing) {
  const fs::path d = scratch("escape");
  const fs::path out = d / "out";
  fs::create_directories(out);
  std::ofstream(out / "list.txt") << "x";
  std::ofstream(d / "outside.txt") << "x";
  const std::string e = error_of(
      [&] { prepare_output_folder(out.string(), true, listing_of({"../outside.txt"}, true)); });
  EXPECT_NE(e.find("'../outside.txt', not a plain file name"), std::string::npos) << e;
  EXPECT_TRUE(fs::exists(d / "outside.txt"));
  EXPECT_TRUE(fs::exists(out / "list.txt"));
}

}  // namespace
