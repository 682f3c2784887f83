// Vector folders: same command -> same bytes, shards concatenate to the whole set, replay passes a
// fresh folder and names the record, stage and bit of a flipped bit or a wrong RTL result.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/manifest.hpp"
#include "magfx/vectors/replay.hpp"
#include "magfx/vectors/rtl_timing.hpp"
#include "support/scratch.hpp"
#include "vectors_options.hpp"

namespace {

using namespace magfx::test_support;
using namespace magfx::vectors;
namespace fs = std::filesystem;

generate_result gen(const std::vector<std::string>& args) {
  return run_vectors(*magfx::app::parse_vectors_args(args), nullptr);
}

replay_options opts(const fs::path& d) {
  replay_options o;
  o.vectors_dir = d.string();
  return o;
}

/// The file without its `//` lines.
std::string records_only(const fs::path& p) {
  std::istringstream in(file_bytes(p));
  std::string line, out;
  while (std::getline(in, line))
    if (line.rfind("//", 0) != 0) out += line + "\n";
  return out;
}

/// Flips bit `bit` of record `record` of a hex file in place.
void flip(const fs::path& p, std::size_t record, int bit) {
  std::istringstream in(file_bytes(p));
  std::string line, out;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    if (line.rfind("//", 0) != 0 && k++ == record) {
      std::uint64_t w = std::stoull(line, nullptr, 16) ^ (std::uint64_t{1} << bit);
      std::string s(line.size(), '0');
      for (std::size_t i = s.size(); i-- > 0; w >>= 4) s[i] = "0123456789abcdef"[w & 15U];
      line = s;
    }
    out += line + "\n";
  }
  std::ofstream(p, std::ios::binary) << out;
}

TEST(Vectors, same_command_writes_identical_bytes) {
  const fs::path a = scratch_path("vectors_test", "same"), b = a.string() + "_b";
  fs::remove_all(b);
  // Same --out string in two working directories so the recorded command lines agree.
  const fs::path cwd = fs::current_path();
  for (const fs::path& d : {a, b}) {
    fs::create_directories(d);
    fs::current_path(d);
    gen({"--spec", "default-16", "--scenario", "random", "--count", "200", "--seed", "7", "--out",
         "v"});
  }
  fs::current_path(cwd);
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(a / "v")) {
    EXPECT_EQ(file_bytes(e.path()), file_bytes(b / "v" / e.path().filename())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 20U);
}

TEST(Vectors, different_seeds_give_different_inputs) {
  const fs::path a = scratch_path("vectors_test", "seed1"),
                 b = scratch_path("vectors_test", "seed2");
  gen({"--spec", "default-16", "--scenario", "random", "--count", "50", "--seed", "1", "--out",
       a.string()});
  gen({"--spec", "default-16", "--scenario", "random", "--count", "50", "--seed", "2", "--out",
       b.string()});
  EXPECT_NE(records_only(a / "mag_x.hex"), records_only(b / "mag_x.hex"));
}

TEST(Vectors, shards_concatenate_to_the_unsharded_set) {
  for (const std::string scenario : {"random", "corners", "cordic-atan2"}) {
    const fs::path whole = scratch_path("vectors_test", "whole_" + scenario);
    std::vector<std::string> base{"--spec", "default-16", "--scenario", scenario, "--seed", "3"};
    if (scenario != "corners") base.insert(base.end(), {"--count", "301"});
    auto args = base;
    args.insert(args.end(), {"--out", whole.string()});
    const generate_result r = gen(args);
    std::vector<fs::path> parts;
    for (int i = 0; i < 3; ++i) {
      parts.push_back(scratch_path("vectors_test", "part" + std::to_string(i) + "_" + scenario));
      auto a = base;
      a.insert(a.end(), {"--shard", std::to_string(i) + "/3", "--out", parts.back().string()});
      gen(a);
      EXPECT_TRUE(replay(opts(parts.back())).ok()) << parts.back();
    }
    std::size_t files = 0;
    for (const auto& [name, hash] : r.files) {
      if (name.rfind("const_", 0) == 0) continue;  // constants: every shard carries its copy
      std::string cat;
      for (const auto& p : parts) cat += records_only(p / name);
      EXPECT_EQ(cat, records_only(whole / name)) << scenario << " " << name;
      ++files;
    }
    EXPECT_GT(files, 3U) << scenario;
  }
}

TEST(Vectors, replay_passes_a_fresh_folder_and_checks_every_model) {
  const fs::path d = scratch_path("vectors_test", "fresh");
  gen({"--spec", "low-power-12", "--scenario", "corners", "--out", d.string()});
  replay_options o = opts(d);
  o.extra_models = rtl_replay_models();
  const replay_report r = replay(o);
  EXPECT_TRUE(r.ok()) << r.text();
  EXPECT_GE(r.checked.size(), 2U + o.extra_models.size()) << r.text();
}

TEST(Vectors, replay_detects_one_flipped_bit_in_an_output_and_names_it) {
  const fs::path d = scratch_path("vectors_test", "flip_out");
  gen({"--spec", "default-16", "--scenario", "random", "--count", "100", "--out", d.string()});
  flip(d / "level_y.hex", 42, 3);
  const replay_report r = replay(opts(d));
  ASSERT_FALSE(r.ok());
  ASSERT_TRUE(r.first_model_mismatch.has_value()) << r.text();
  EXPECT_EQ(r.first_model_mismatch->record, 42U);
  EXPECT_EQ(r.first_model_mismatch->column, "level_y");
  EXPECT_EQ(r.first_model_mismatch->stage, "tilt");
  EXPECT_EQ(r.first_model_mismatch->expected ^ r.first_model_mismatch->found, 8U);
  EXPECT_NE(r.text().find("SHA-256"), std::string::npos) << r.text();
}

TEST(Vectors, replay_detects_one_flipped_bit_in_an_input_by_hash_and_by_model) {
  const fs::path d = scratch_path("vectors_test", "flip_in");
  gen({"--spec", "default-16", "--scenario", "cordic-atan2", "--count", "100", "--out",
       d.string()});
  flip(d / "x.hex", 90, 0);
  const replay_report r = replay(opts(d));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.problems.at(0).find("x.hex: SHA-256"), std::string::npos) << r.text();
  ASSERT_TRUE(r.first_model_mismatch.has_value()) << r.text();
  EXPECT_EQ(r.first_model_mismatch->record, 90U);
}

TEST(Vectors, results_file_mismatch_names_record_stage_and_bit) {
  const fs::path d = scratch_path("vectors_test", "results"),
                 res = scratch_path("vectors_test", "results_rtl");
  gen({"--spec", "default-16", "--scenario", "sweep", "--count", "90", "--out", d.string()});
  fs::create_directories(res);
  fs::copy_file(d / "heading.hex", res / "heading.hex");
  fs::copy_file(d / "level_x.hex", res / "level_x.hex");
  replay_options o = opts(d);
  o.results = res.string();
  o.models = false;
  EXPECT_TRUE(replay(o).ok());
  flip(res / "heading.hex", 61, 15);
  flip(res / "level_x.hex", 70, 1);
  const replay_report r = replay(o);
  ASSERT_TRUE(r.first_results_mismatch.has_value()) << r.text();
  const mismatch& m = *r.first_results_mismatch;
  EXPECT_EQ(m.record, 61U);  // the earliest record wins over the earlier stage
  EXPECT_EQ(m.column, "heading");
  EXPECT_EQ(m.stage, "output");
  EXPECT_EQ(m.expected ^ m.found, 1U << 15);
  EXPECT_EQ(m.mismatched_records, 2U);
  EXPECT_NE(m.text().find("bit 15 differs"), std::string::npos) << m.text();
}

TEST(Vectors, manifest_records_provenance_formats_and_hashes) {
  const fs::path d = scratch_path("vectors_test", "manifest");
  gen({"--spec", "default-16", "--scenario", "random", "--count", "10", "--seed", "5", "--out",
       d.string()});
  const manifest m = read_manifest((d / "manifest.json").string());
  EXPECT_EQ(m.seed, 5U);
  EXPECT_EQ(m.count, 10U);
  EXPECT_EQ(m.command.rfind("magfx vectors --spec default-16", 0), 0U);
  EXPECT_TRUE(m.bound.known);
  EXPECT_GT(m.bound.lsb, 0.0);
  EXPECT_FALSE(m.git_revision.empty());
  for (const column& c : m.columns) {
    ASSERT_TRUE(m.files.count(c.name + ".hex")) << c.name;
    EXPECT_EQ(m.files.at(c.name + ".hex"), sha256_file((d / (c.name + ".hex")).string()));
  }
}

TEST(Vectors, bad_options_are_refused_by_name) {
  auto msg = [](const std::vector<std::string>& a) {
    try {
      gen(a);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string out = scratch_path("vectors_test", "bad").string();
  EXPECT_NE(msg({"--spec", "default-16", "--scenario", "random", "--out", out}).find("--count"),
            std::string::npos);
  EXPECT_NE(msg({"--spec", "default-16", "--scenario", "nope", "--count", "3", "--out", out})
                .find("nope"),
            std::string::npos);
  EXPECT_NE(msg({"--spec", "default-16", "--scenario", "random", "--count", "3", "--shard", "3/2",
                 "--out", out})
                .find("--shard"),
            std::string::npos);
  EXPECT_NE(
      msg({"--spec", "default-16", "--scenario", "exhaustive", "--count", "70000", "--out", out})
          .find("only 65536"),
      std::string::npos);
}

std::string generate_error(const std::vector<std::string>& a) {
  try {
    gen(a);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "accepted";
}

bool has(const replay_report& r, const std::string& words) {
  return std::any_of(r.problems.begin(), r.problems.end(),
                     [&](const std::string& p) { return p.find(words) != std::string::npos; });
}

TEST(VectorFolders, a_second_run_needs_force_and_leaves_no_stale_files) {
  const fs::path d = scratch_path("vectors_test", "second");
  gen({"--spec", "default-16", "--scenario", "random", "--count", "20", "--out", d.string()});
  const auto first = std::distance(fs::directory_iterator(d), fs::directory_iterator());
  EXPECT_NE(generate_error({"--spec", "default-16", "--scenario", "random", "--count", "20",
                            "--out", d.string()})
                .find("not empty"),
            std::string::npos);
  // A smaller set (no rtl cycle files) replaces it: the earlier cycle files go.
  gen({"--spec", "default-16", "--scenario", "random", "--count", "20", "--no-rtl", "--force",
       "--out", d.string()});
  const auto second = std::distance(fs::directory_iterator(d), fs::directory_iterator());
  EXPECT_EQ(second + 2, first);
  EXPECT_FALSE(fs::exists(d / "cycle_serial.hex"));
  EXPECT_TRUE(replay(opts(d)).ok()) << replay(opts(d)).text();
  // --force is how, not what: it is not recorded.
  EXPECT_EQ(read_manifest((d / "manifest.json").string()).command.find("--force"),
            std::string::npos);
}

TEST(VectorFolders, replay_refuses_links_devices_and_files_the_manifest_does_not_list) {
  const fs::path d = scratch_path("vectors_test", "links");
  gen({"--spec", "default-16", "--scenario", "corners", "--no-rtl", "--out", d.string()});
  fs::remove(d / "heading.hex");
  fs::create_symlink("/dev/zero", d / "heading.hex");
  std::ofstream(d / "stale.hex") << "0\n";
  const replay_report r = replay(opts(d));  // finishes: /dev/zero is never read
  EXPECT_TRUE(has(r, "heading.hex: a symbolic link")) << r.text();
  EXPECT_TRUE(has(r, "stale.hex: in the folder but not listed")) << r.text();
}

TEST(VectorFolders, replay_refuses_a_file_larger_than_its_records_unread) {
  const fs::path d = scratch_path("vectors_test", "large");
  gen({"--spec", "default-16", "--scenario", "corners", "--no-rtl", "--out", d.string()});
  fs::resize_file(d / "heading.hex", std::uintmax_t{64} << 20);  // sparse: no disk used
  const replay_report r = replay(opts(d));
  EXPECT_TRUE(has(r, "heading.hex: 67108864 bytes, more than")) << r.text();
}

/// Rewrites the folder's manifest through `edit`.
void edit_manifest(const fs::path& d, const std::function<void(manifest&)>& edit) {
  manifest m = read_manifest((d / "manifest.json").string());
  edit(m);
  fs::remove(d / "manifest.json");
  write_manifest(m, (d / "manifest.json").string());
}

TEST(VectorFolders, replay_refuses_a_column_set_other_than_the_blocks) {
  const fs::path d = scratch_path("vectors_test", "columns");
  gen({"--spec", "default-16", "--scenario", "corners", "--no-rtl", "--out", d.string()});
  edit_manifest(d, [](manifest& m) {
    m.columns.erase(std::find_if(m.columns.begin(), m.columns.end(),
                                 [](const column& c) { return c.name == "heading"; }));
    m.files.erase("heading.hex");
  });
  fs::remove(d / "heading.hex");
  EXPECT_TRUE(has(replay(opts(d)), "block pipeline has column(s) heading that the manifest does"))
      << replay(opts(d)).text();
  edit_manifest(d, [](manifest& m) { m.columns.back().name = "renamed"; });
  EXPECT_FALSE(replay(opts(d)).ok());
}

TEST(VectorFolders, a_manifest_naming_files_outside_the_folder_is_refused_by_name) {
  const fs::path d = scratch_path("vectors_test", "outside");
  gen({"--spec", "default-16", "--scenario", "corners", "--no-rtl", "--out", d.string()});
  for (const std::string bad : {"../../../../etc/passwd", "/etc/hostname"}) {
    edit_manifest(d, [&](manifest& m) { m.files[bad] = "00"; });
    try {
      (void)replay(opts(d));
      ADD_FAILURE() << bad << " accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("'" + bad + "' is not a plain file name"),
                std::string::npos)
          << e.what();
    }
    fs::remove_all(d);
    gen({"--spec", "default-16", "--scenario", "corners", "--no-rtl", "--out", d.string()});
  }
}

/// A 30-record sweep set NAME_set, an empty results folder NAME_files, and the options that
/// compare only the results (no models).
struct results_case {
  fs::path set, results;
  replay_options options;
};
results_case results_case_of(const std::string& name) {
  results_case c{scratch_path("vectors_test", name + "_set"),
                 scratch_path("vectors_test", name + "_files"),
                 {}};
  gen({"--spec", "default-16", "--scenario", "sweep", "--count", "30", "--no-rtl", "--out",
       c.set.string()});
  fs::create_directories(c.results);
  c.options = opts(c.set);
  c.options.models = false;
  c.options.results = c.results.string();
  return c;
}

TEST(VectorFolders, results_with_extra_records_or_nothing_to_compare_fail) {
  const results_case c = results_case_of("res");
  const fs::path &d = c.set, &res = c.results;
  const replay_options& o = c.options;
  EXPECT_TRUE(has(replay(o), "holds no .hex file: nothing compared"));
  std::ofstream(res / "notes.hex") << "0\n";
  EXPECT_TRUE(has(replay(o), "does not name a column"));
  fs::remove(res / "notes.hex");
  fs::copy_file(d / "heading.hex", res / "heading.hex");
  EXPECT_TRUE(replay(o).ok()) << replay(o).text();
  std::ofstream(res / "heading.hex", std::ios::app) << "0000\n0000\n0000\n";
  EXPECT_TRUE(has(replay(o), "heading.hex: 3 record(s) more than the folder's 30"))
      << replay(o).text();
}

TEST(VectorFolders, a_results_word_wider_than_its_column_is_named_so) {
  const results_case c = results_case_of("wide");
  const fs::path &d = c.set, &res = c.results;
  const hex_file h = read_hex_file((d / "heading.hex").string());
  std::ofstream out(res / "heading.hex");
  for (std::size_t i = 0; i < h.words.size(); ++i)
    out << std::hex << (h.words[i] | (i == 4 ? 0x10000U : 0U)) << "\n";
  out.close();
  const replay_report r = replay(c.options);
  ASSERT_TRUE(r.first_results_mismatch.has_value()) << r.text();
  EXPECT_EQ(r.first_results_mismatch->record, 4U);
  EXPECT_NE(r.text().find("wider than the column's 16 bits"), std::string::npos) << r.text();
}

TEST(VectorFolders, a_set_larger_than_the_free_space_is_refused_before_writing) {
  const fs::path d = scratch_path("vectors_test", "huge");
  const std::string e = generate_error({"--spec", "default-16", "--scenario", "random", "--count",
                                        "1000000000000", "--out", d.string()});
  EXPECT_NE(e.find("--count 1000000000000: the files need about"), std::string::npos) << e;
  EXPECT_FALSE(fs::exists(d));
}

}  // namespace
