// magfx replay, the folder checks: entries, file kinds and sizes, SHA-256, widths, column set.
#include "replay_folder.hpp"

#include <algorithm>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/architecture.hpp"
#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/sha256.hpp"

namespace magfx::vectors::detail {

namespace fs = std::filesystem;

namespace {

/// Room for a file's `//` header (the command line and the descriptions) beyond its records.
constexpr std::uintmax_t header_bytes = std::uintmax_t{1} << 20;

/// The most bytes file `name` of the folder may have: its records' lines and a header.
std::uintmax_t size_limit(const replay_folder& f, const std::string& name) {
  for (const column& c : f.m.columns)
    if (c.name + ".hex" == name) {
      const auto line = static_cast<std::uintmax_t>(c.hex_digits()) + 1;
      if (f.m.count > (~std::uintmax_t{0} - header_bytes) / line) return ~std::uintmax_t{0};
      return header_bytes + f.m.count * line;
    }
  return header_bytes;  // a constants file: a few words
}

/// Why file `name` of the folder must not be read ("": it may): only a plain file inside the
/// folder (no link: it could name /dev/zero or a file elsewhere), no larger than its records.
std::string plain_file_problem(const replay_folder& f, const std::string& name) {
  const fs::path p = f.dir / name;
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(p, ec);
  if (!fs::exists(st)) return p.string() + ": cannot open (no such file)";
  if (fs::is_symlink(st))
    return p.string() + ": a symbolic link; replay reads only plain files inside the folder";
  if (!fs::is_regular_file(st)) return p.string() + ": not a plain file; refused";
  const std::uintmax_t size = fs::file_size(p, ec), limit = size_limit(f, name);
  if (ec) return p.string() + ": cannot read its size: " + ec.message();
  if (size > limit)
    return p.string() + ": " + std::to_string(size) + " bytes, more than " + std::to_string(limit) +
           " for the manifest's " + std::to_string(f.m.count) + " records; refused unread";
  return "";
}

/// The columns a folder of `blk` has: its inputs and outputs, then cycle_<architecture> columns.
std::string column_set_problem(const manifest& m, const block& blk) {
  std::vector<column> want = blk.inputs();
  want.insert(want.end(), blk.outputs().begin(), blk.outputs().end());
  std::string missing;
  for (const column& w : want)
    if (std::none_of(m.columns.begin(), m.columns.end(),
                     [&](const column& c) { return c.name == w.name; }))
      missing += (missing.empty() ? "" : ", ") + w.name;
  if (!missing.empty())
    return "columns: block " + m.block + " has column(s) " + missing +
           " that the manifest does not list";
  for (std::size_t i = 0; i < m.columns.size(); ++i) {
    const column& c = m.columns[i];
    if (i < want.size()) {
      const column& w = want[i];
      if (c.name != w.name)
        return "columns: column " + std::to_string(i) + " is '" + c.name + "', block " + m.block +
               " has '" + w.name + "' there";
      if (c.dir != w.dir || c.width != w.width || c.frac != w.frac || c.is_signed != w.is_signed)
        return "columns: " + c.name + " is " + c.format_text() + ", block " + m.block + " has " +
               w.format_text();
      continue;
    }
    const bool cycle = c.name.starts_with("cycle_") && m.block == "pipeline" &&
                       fixed::parse_architecture(c.name.substr(6)).has_value();
    if (!cycle)
      return "columns: '" + c.name + "' is not a column of block " + m.block +
             " (its inputs, outputs and, for the pipeline, cycle_pipelined and cycle_serial)";
  }
  return "";
}

/// The problem with one column's file (record count, a word wider than the column), or "".
std::string column_problem(const replay_folder& f, std::size_t c) {
  const column& col = f.m.columns[c];
  hex_reader r((f.dir / f.files[c]).string(), col.hex_digits());
  std::uint64_t w = 0;
  std::uint32_t line = 0;
  std::string bad;
  while (r.next(w, line))
    if (bad.empty() && (w & ~col.mask()) != 0U)
      bad = f.files[c] + ":" + std::to_string(line) + ": record " +
            std::to_string(f.m.first + r.words() - 1) + ": word " + word_text(w, col.hex_digits()) +
            " exceeds " + std::to_string(col.width) + " bits";
  if (r.words() != f.m.count)
    return f.files[c] + ": " + std::to_string(r.words()) + " records, the manifest says " +
           std::to_string(f.m.count);
  return bad;
}

}  // namespace

std::unique_ptr<block> folder_block(const replay_folder& f) {
  const block_params bp{
      analysis::parse_spec(f.m.spec_json, (f.dir / "manifest.json").string() + ": spec"),
      f.m.constants, f.m.exhaustive_bits};
  return make_block(f.m.block, bp);
}

// 0. The folder holds only the manifest and the files it lists: anything else is left over
// from an earlier run (or put there), and would be taken for part of the set.
void check_entries(const replay_folder& f, replay_report& rep) {
  std::vector<std::string> extra;
  for (const auto& e : fs::directory_iterator(f.dir)) {
    const std::string n = e.path().filename().string();
    if (n != "manifest.json" && !f.m.files.count(n)) extra.push_back(n);
  }
  std::sort(extra.begin(), extra.end());
  for (const std::string& n : extra) {
    const std::string p = (f.dir / n).string() +
                          ": in the folder but not listed in the manifest (left from an earlier "
                          "run?); a vector folder holds only its manifest's files";
    rep.problems.push_back(p);
    rep.cases.push_back({"folder", n, p, std::nullopt});
  }
}

// 1. Hashes of every file the manifest lists.
void check_hashes(const replay_folder& f, replay_report& rep) {
  std::size_t hashed = 0;
  for (const auto& [name, hash] : f.m.files) {
    const std::string path = (f.dir / name).string();
    std::string failure = plain_file_problem(f, name);
    if (failure.empty()) try {
        const std::string h = sha256_file(path);
        if (h != hash) failure = name + ": SHA-256 " + h + " differs from the manifest's " + hash;
      } catch (const std::exception& e) {
        failure = e.what();
      }
    if (failure.empty())
      ++hashed;
    else
      rep.problems.push_back(failure);
    rep.cases.push_back({"SHA-256", name, failure, std::nullopt});
  }
  rep.checked.push_back("SHA-256 of " + std::to_string(hashed) + " of " +
                        std::to_string(f.m.files.size()) + " files");
}

// 2. Every column's file read through once: the record count and each word against the width.
void check_columns(replay_folder& f, replay_report& rep) {
  const manifest& m = f.m;
  f.ok.assign(m.columns.size(), false);
  for (std::size_t c = 0; c < m.columns.size(); ++c) {
    f.files.push_back(m.columns[c].name + ".hex");
    const std::string& file = f.files.back();
    std::string failure;
    if (!m.files.count(file))
      failure = file + ": column listed but has no SHA-256 in the manifest";
    else
      failure = plain_file_problem(f, file);
    if (!failure.empty()) {  // never read
      rep.problems.push_back(failure);
      rep.cases.push_back({"format", file, failure, std::nullopt});
      continue;
    }
    try {
      const std::string p = column_problem(f, c);
      if (!p.empty()) rep.problems.push_back(p);
      f.ok[c] = p.empty();
      if (failure.empty()) failure = p;
    } catch (const std::exception& e) {
      rep.problems.push_back(e.what());
      if (failure.empty()) failure = e.what();
    }
    rep.cases.push_back({"format", file, failure, std::nullopt});
  }
}

// 3. The column set against the block's (a dropped, renamed or foreign column is refused).
void check_column_set(const replay_folder& f, replay_report& rep) {
  std::string failure;
  try {
    failure = column_set_problem(f.m, *folder_block(f));
  } catch (const std::exception& e) {
    failure = std::string("columns: ") + e.what();
  }
  if (failure.empty())
    rep.checked.push_back("columns: the " + std::to_string(f.m.columns.size()) +
                          " columns of block " + f.m.block);
  else
    rep.problems.push_back(failure);
  rep.cases.push_back({"columns", "manifest.json", failure, std::nullopt});
}

}  // namespace magfx::vectors::detail
