// magfx replay: hashes, widths, model recomputation and results comparison.
#include "magfx/vectors/replay.hpp"

#include <algorithm>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/fixed/architecture.hpp"
#include "magfx/fixed/int128.hpp"
#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/sha256.hpp"

namespace magfx::vectors {

namespace fs = std::filesystem;

namespace {

std::string word_hex(std::uint64_t w, int digits) {
  std::string s(static_cast<std::size_t>(digits), '0');
  for (int i = digits - 1; i >= 0; --i, w >>= 4)
    s[static_cast<std::size_t>(i)] = "0123456789abcdef"[w & 15U];
  return "0x" + s;
}

}  // namespace

std::string mismatch::text() const {
  std::ostringstream os;
  os << what << ": record " << record << " (" << file;
  if (line != 0) os << " line " << line;
  os << "), column " << column << ", stage " << stage << ": expected "
     << word_hex(expected, hex_digits);
  if (found == ~std::uint64_t{0}) {
    os << ", found no word (file ends early)";
  } else if (width < 64 && (found >> width) != 0) {
    int digits = hex_digits;
    while (digits < 16 && (found >> (4 * digits)) != 0) ++digits;
    os << ", found " << word_hex(found, digits) << ", wider than the column's " << width << " bits";
  } else {
    os << ", found " << word_hex(found, hex_digits) << "; bit";
    const std::uint64_t x = expected ^ found;
    int nbits = 0;
    std::string list;
    for (int b = 0; b < 64; ++b)
      if ((x >> b) & 1U) {
        list += (nbits++ ? ", " : " ") + std::to_string(b);
      }
    os << (nbits > 1 ? "s" : "") << list << (nbits > 1 ? " differ" : " differs");
  }
  os << " (" << mismatched_records << " record" << (mismatched_records == 1 ? "" : "s")
     << " differ in all)";
  return os.str();
}

std::string replay_report::text() const {
  std::string s;
  for (const auto& c : checked) s += "ok: " + c + "\n";
  for (const auto& p : problems) s += "FAIL: " + p + "\n";
  s += problems.empty() ? "replay: all checks passed\n"
                        : "replay: " + std::to_string(problems.size()) + " problem(s)\n";
  return s;
}

namespace {

/// A vector folder: its manifest and, per manifest column, its file and whether it loaded
/// (right record count, every word within the width).
struct folder {
  fs::path dir;
  manifest m;
  std::vector<std::string> files;  // <name>.hex
  std::vector<bool> ok;
};

constexpr std::size_t chunk_records = 16384;

/// Room for a file's `//` header (the command line and the descriptions) beyond its records.
constexpr std::uintmax_t header_bytes = std::uintmax_t{1} << 20;

/// The most bytes file `name` of the folder may have: its records' lines and a header.
std::uintmax_t size_limit(const folder& f, const std::string& name) {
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
std::string plain_file_problem(const folder& f, const std::string& name) {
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

// 0. The folder holds only the manifest and the files it lists: anything else is left over
// from an earlier run (or put there), and would be taken for part of the set.
void check_entries(const folder& f, replay_report& rep) {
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

// 1. Hashes of every file the manifest lists.
void check_hashes(const folder& f, replay_report& rep) {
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

/// The problem with one column's file (record count, a word wider than the column), or "".
std::string column_problem(const folder& f, std::size_t c) {
  const column& col = f.m.columns[c];
  hex_reader r((f.dir / f.files[c]).string(), col.hex_digits());
  std::uint64_t w = 0;
  std::uint32_t line = 0;
  std::string bad;
  while (r.next(w, line))
    if (bad.empty() && (w & ~col.mask()) != 0U)
      bad = f.files[c] + ":" + std::to_string(line) + ": record " +
            std::to_string(f.m.first + r.words() - 1) + ": word " + word_hex(w, col.hex_digits()) +
            " exceeds " + std::to_string(col.width) + " bits";
  if (r.words() != f.m.count)
    return f.files[c] + ": " + std::to_string(r.words()) + " records, the manifest says " +
           std::to_string(f.m.count);
  return bad;
}

// 2. Every column's file read through once: the record count and each word against the width.
void check_columns(folder& f, replay_report& rep) {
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
void check_column_set(const folder& f, replay_report& rep) {
  std::string failure;
  try {
    const block_params bp{
        analysis::parse_spec(f.m.spec_json, (f.dir / "manifest.json").string() + ": spec"),
        f.m.constants, f.m.exhaustive_bits};
    failure = column_set_problem(f.m, *make_block(f.m.block, bp));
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

/// One comparison (a model, or the results) over some columns, fed record by record: the first
/// mismatch overall (by record, then column) and per column, and the records that differ.
class comparison {
 public:
  comparison(std::string what, std::uint64_t first) : what_(std::move(what)), offset_(first) {}
  /// Adds a compared column; returns its slot.
  std::size_t add(const column& c, std::string file) {
    cols_.push_back({c, std::move(file), std::nullopt, 0});
    return cols_.size() - 1;
  }
  [[nodiscard]] std::size_t size() const noexcept { return cols_.size(); }
  /// Compares one word of record k (0-based in the folder); found == nullopt: the file ended.
  void word(std::size_t slot, std::uint64_t k, std::uint64_t expected,
            std::optional<std::uint64_t> found, std::uint32_t line) {
    if (found && *found == expected) return;
    slot_state& s = cols_[slot];
    ++s.bad;
    row_bad_ = true;
    if (s.first) return;
    mismatch mm;
    mm.what = what_;
    mm.file = s.file;
    mm.record = offset_ + k;
    mm.line = found ? line : 0;
    mm.column = s.col.name;
    mm.stage = s.col.stage;
    mm.expected = expected;
    mm.found = found.value_or(~std::uint64_t{0});
    mm.hex_digits = s.col.hex_digits();
    mm.width = s.col.width;
    s.first = mm;
    if (!first_) first_ = mm;
  }
  /// Ends a record.
  void end_record() {
    bad_records_ += row_bad_ ? 1U : 0U;
    row_bad_ = false;
  }
  /// The first mismatch with the count of differing records, if any.
  [[nodiscard]] std::optional<mismatch> first() const {
    std::optional<mismatch> m = first_;
    if (m) m->mismatched_records = bad_records_;
    return m;
  }
  /// One case per column.
  void add_cases(const std::string& check, std::vector<replay_case>& cases) const {
    for (const slot_state& s : cols_) {
      std::optional<mismatch> m = s.first;
      if (m) m->mismatched_records = s.bad;
      cases.push_back({check, s.col.name, m ? m->text() : "", m});
    }
  }

 private:
  struct slot_state {
    column col;
    std::string file;
    std::optional<mismatch> first;
    std::uint64_t bad;
  };
  std::string what_;
  std::uint64_t offset_;
  std::vector<slot_state> cols_;
  std::optional<mismatch> first_;
  bool row_bad_ = false;
  std::uint64_t bad_records_ = 0;
};

}  // namespace

namespace {

// The folder's block model, after checking that its inputs are the folder's input columns.
std::unique_ptr<block> folder_block(const folder& f, const std::vector<std::size_t>& in_idx) {
  const manifest& m = f.m;
  block_params bp{analysis::parse_spec(m.spec_json, (f.dir / "manifest.json").string() + ": spec"),
                  m.constants, m.exhaustive_bits};
  std::unique_ptr<block> blk = make_block(m.block, bp);
  const auto& bin = blk->inputs();
  if (bin.size() != in_idx.size())
    throw std::runtime_error("manifest has " + std::to_string(in_idx.size()) +
                             " input columns, block " + m.block + " takes " +
                             std::to_string(bin.size()));
  for (std::size_t i = 0; i < bin.size(); ++i) {
    const column& mc = m.columns[in_idx[i]];
    if (mc.name != bin[i].name || mc.width != bin[i].width || mc.is_signed != bin[i].is_signed)
      throw std::runtime_error("input column " + mc.name + " does not match the model's " +
                               bin[i].name + " (" + bin[i].format_text() + ")");
  }
  return blk;
}

constexpr std::size_t no_slot = ~std::size_t{0};

/// The words (and lines) of the loaded columns of the records not yet compared by every check.
struct window {
  std::uint64_t first = 0;  ///< folder record of the front words
  std::vector<std::deque<std::uint64_t>> words;
  std::vector<std::deque<std::uint32_t>> lines;
  [[nodiscard]] std::uint64_t word(std::size_t c, std::uint64_t k) const {
    return words[c][static_cast<std::size_t>(k - first)];
  }
  [[nodiscard]] std::uint32_t line(std::size_t c, std::uint64_t k) const {
    return lines[c][static_cast<std::size_t>(k - first)];
  }
  void drop_before(std::uint64_t k) {
    const auto n = static_cast<std::size_t>(k - first);
    for (auto& w : words)
      w.erase(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(std::min(n, w.size())));
    for (auto& l : lines)
      l.erase(l.begin(), l.begin() + static_cast<std::ptrdiff_t>(std::min(n, l.size())));
    first = k;
  }
};

/// An extra model's run and what it is compared on.
struct model_check {
  std::string name;
  replay_run run;
  std::vector<std::size_t> col_of;  ///< manifest column of each output word (no_slot: none)
  std::vector<std::size_t> slot_of;
  comparison cmp;
  std::uint64_t done = 0;  ///< records compared
  std::vector<std::uint64_t> out;
  std::string error;
};

/// A user's results file matched to a column.
struct results_file {
  std::size_t col = 0, slot = 0;
  std::unique_ptr<hex_reader> reader;
  bool ended = false;
  std::string path;
};

/// Every streamed comparison of one replay.
struct streamed {
  streamed(const folder& folder_in, const replay_options& options) : f(folder_in), o(options) {}
  const folder& f;
  const replay_options& o;
  std::vector<std::size_t> in_idx;
  bool inputs_ok = true;
  std::unique_ptr<block> blk;
  std::vector<int> out_of;  ///< block output of each manifest column, or -1
  std::vector<std::size_t> fixed_slot;
  comparison fixed{"fixed model", 0};
  std::vector<model_check> extras;
  std::vector<results_file> results;
  comparison res{"results", 0};
  std::vector<std::string> results_problems;
  window win;
};

void set_up_fixed(streamed& s, replay_report& rep) {
  const manifest& m = s.f.m;
  for (std::size_t c = 0; c < m.columns.size(); ++c)
    if (m.columns[c].dir == direction::input) {
      s.in_idx.push_back(c);
      s.inputs_ok = s.inputs_ok && s.f.ok[c];
    }
  if (!s.o.models || !s.inputs_ok) return;
  try {
    s.blk = folder_block(s.f, s.in_idx);
  } catch (const std::exception& e) {
    rep.problems.push_back(std::string("fixed model: ") + e.what());
    return;
  }
  s.fixed = comparison("fixed model", m.first);
  s.out_of.assign(m.columns.size(), -1);
  s.fixed_slot.assign(m.columns.size(), no_slot);
  for (std::size_t c = 0; c < m.columns.size(); ++c)
    if (m.columns[c].dir == direction::output) {
      s.out_of[c] = s.blk->output_index(m.columns[c].name);
      if (s.out_of[c] >= 0 && s.f.ok[c]) s.fixed_slot[c] = s.fixed.add(m.columns[c], s.f.files[c]);
    }
  for (const replay_model& xm : s.o.extra_models) {
    model_check mc{xm.name, {}, {}, {}, comparison(xm.name, m.first), 0, {}, {}};
    std::vector<std::string> names;
    try {
      mc.run = xm.start(m, names);
    } catch (const std::exception& e) {
      rep.problems.push_back(xm.name + ": " + e.what());
      continue;
    }
    if (names.empty()) continue;
    for (const std::string& n : names) {
      std::size_t c = 0;
      while (c < m.columns.size() && m.columns[c].name != n) ++c;
      const bool used = c < m.columns.size() && s.f.ok[c];
      mc.col_of.push_back(used ? c : no_slot);
      mc.slot_of.push_back(used ? mc.cmp.add(m.columns[c], s.f.files[c]) : no_slot);
    }
    s.extras.push_back(std::move(mc));
  }
}

void set_up_results(streamed& s) {
  const manifest& m = s.f.m;
  std::vector<std::string> paths;
  if (fs::is_directory(s.o.results)) {
    for (const auto& e : fs::directory_iterator(s.o.results))
      if (e.path().extension() == ".hex") paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
    if (paths.empty())
      s.results_problems.push_back(s.o.results +
                                   ": the results folder holds no .hex file: nothing compared");
  } else if (!fs::exists(s.o.results)) {
    s.results_problems.push_back(s.o.results + ": no such results file or folder");
  } else {
    paths.push_back(s.o.results);
  }
  s.res = comparison("results", m.first);
  std::vector<std::pair<std::size_t, std::string>> matched;
  for (const std::string& p : paths) {
    const std::string stem = fs::path(p).stem().string();
    std::size_t c = 0;
    while (c < m.columns.size() && m.columns[c].name != stem) ++c;
    if (c == m.columns.size()) {
      s.results_problems.push_back(p + ": file name does not name a column of the folder (" + stem +
                                   ")");
      continue;
    }
    if (!fs::is_regular_file(p)) {  // a device or pipe could be endless
      s.results_problems.push_back(p + ": not a plain file; refused");
      continue;
    }
    try {  // read through once, so that a format error is a problem before any comparison
      hex_reader r(p, 16);
      std::uint64_t w = 0;
      std::uint32_t line = 0;
      while (r.next(w, line)) {
      }
      if (s.f.ok[c]) matched.emplace_back(c, p);
    } catch (const std::exception& e) {
      s.results_problems.push_back(e.what());
    }
  }
  if (!paths.empty() && matched.empty() && s.results_problems.empty())
    s.results_problems.push_back(
        s.o.results + ": no results file matches a loaded column: " + "nothing compared");
  std::sort(matched.begin(), matched.end());  // compared in column order, as the folder's
  for (const auto& [c, p] : matched)
    s.results.push_back(
        {c, s.res.add(m.columns[c], p), std::make_unique<hex_reader>(p, 16), false, p});
}

/// Computes one chunk with every model (on threads of their own when asked).
void compute_chunk(streamed& s, std::uint64_t k0, std::size_t n, bool last,
                   std::vector<std::int64_t>& fixed_rows) {
  const manifest& m = s.f.m;
  const std::size_t nin = s.in_idx.size();
  std::vector<std::int64_t> in_rows(n * nin);
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t i = 0; i < nin; ++i)
      in_rows[r * nin + i] = m.columns[s.in_idx[i]].from_word(s.win.word(s.in_idx[i], k0 + r));
  std::vector<std::function<void()>> jobs;
  if (s.blk) {
    const std::size_t width = nin + s.blk->outputs().size();
    jobs.emplace_back([&, width] {
      fixed_rows.assign(n * width, 0);
      for (std::size_t r = 0; r < n; ++r)
        std::copy_n(in_rows.data() + r * nin, nin, fixed_rows.data() + r * width);
      s.blk->compute_rows(fixed_rows.data(), n, width);
    });
  }
  for (model_check& x : s.extras)
    jobs.emplace_back([&x, &in_rows, n, nin, last] {
      x.out.clear();
      try {
        if (x.error.empty()) x.run(in_rows.data(), n, nin, last, x.out);
      } catch (const std::exception& e) {
        x.error = e.what();
      }
    });
  if (s.o.threads > 1 && jobs.size() > 1) {
    std::vector<std::future<void>> running;
    for (auto& j : jobs) running.push_back(std::async(std::launch::async, j));
    for (auto& r : running) r.get();
  } else {
    for (auto& j : jobs) j();
  }
}

/// Compares one computed chunk (records k0 .. k0 + n) and the results files' words.
void compare_chunk(streamed& s, std::uint64_t k0, std::size_t n,
                   const std::vector<std::int64_t>& fixed_rows) {
  const manifest& m = s.f.m;
  if (s.blk) {
    const std::size_t nin = s.in_idx.size(), width = nin + s.blk->outputs().size();
    for (std::size_t r = 0; r < n; ++r) {
      for (std::size_t c = 0; c < m.columns.size(); ++c)
        if (s.fixed_slot[c] != no_slot) {
          const auto oi = static_cast<std::size_t>(s.out_of[c]);
          const std::uint64_t e = s.blk->outputs()[oi].to_word(fixed_rows[r * width + nin + oi]);
          s.fixed.word(s.fixed_slot[c], k0 + r, e, s.win.word(c, k0 + r), s.win.line(c, k0 + r));
        }
      s.fixed.end_record();
    }
  }
  for (model_check& x : s.extras) {
    const std::size_t w = x.col_of.size();
    for (std::size_t r = 0; r + w <= x.out.size() && w > 0; r += w, ++x.done) {
      for (std::size_t i = 0; i < w; ++i)
        if (x.slot_of[i] != no_slot)
          x.cmp.word(x.slot_of[i], x.done, x.out[r + i], s.win.word(x.col_of[i], x.done),
                     s.win.line(x.col_of[i], x.done));
      x.cmp.end_record();
    }
  }
  for (std::size_t r = 0; r < n; ++r) {
    for (results_file& rf : s.results) {
      std::uint64_t w = 0;
      std::uint32_t line = 0;
      rf.ended = rf.ended || !rf.reader->next(w, line);
      s.res.word(rf.slot, k0 + r, s.win.word(rf.col, k0 + r),
                 rf.ended ? std::nullopt : std::optional<std::uint64_t>(w), line);
    }
    s.res.end_record();
  }
}

/// A results file with words after the folder's last record is wrong too.
void check_results_end(streamed& s) {
  for (results_file& rf : s.results) {
    std::uint64_t w = 0;
    std::uint32_t line = 0;
    if (rf.ended || !rf.reader->next(w, line)) continue;
    std::uint64_t extra = 1;
    while (rf.reader->next(w, line)) ++extra;
    s.results_problems.push_back(rf.path + ": " + std::to_string(extra) +
                                 " record(s) more than the folder's " +
                                 std::to_string(s.f.m.count));
  }
}

/// Reads the folder once more, chunk by chunk, through every comparison.
void stream_comparisons(streamed& s) {
  const manifest& m = s.f.m;
  std::vector<std::unique_ptr<hex_reader>> readers(m.columns.size());
  for (std::size_t c = 0; c < m.columns.size(); ++c)
    if (s.f.ok[c])
      readers[c] = std::make_unique<hex_reader>((s.f.dir / s.f.files[c]).string(),
                                                m.columns[c].hex_digits());
  s.win.words.resize(m.columns.size());
  s.win.lines.resize(m.columns.size());
  std::vector<std::int64_t> fixed_rows;
  for (std::uint64_t k0 = 0; k0 < m.count; k0 += chunk_records) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(chunk_records, m.count - k0));
    for (std::size_t c = 0; c < m.columns.size(); ++c)
      for (std::size_t r = 0; r < n && readers[c]; ++r) {
        std::uint64_t w = 0;
        std::uint32_t line = 0;
        if (!readers[c]->next(w, line))
          throw std::logic_error(s.f.files[c] + ": changed while read");
        s.win.words[c].push_back(w);
        s.win.lines[c].push_back(line);
      }
    if (s.inputs_ok) compute_chunk(s, k0, n, k0 + n == m.count, fixed_rows);
    compare_chunk(s, k0, n, fixed_rows);
    std::uint64_t keep = k0 + n;
    for (const model_check& x : s.extras) keep = std::min(keep, x.done);
    s.win.drop_before(keep);
    if (s.o.progress) s.o.progress(k0 + n, m.count);
  }
}

/// The comparisons' outcomes into the report, in the order checks are listed.
void report_comparisons(streamed& s, replay_report& rep) {
  const manifest& m = s.f.m;
  if (s.blk) {
    if (auto mm = s.fixed.first()) {
      rep.problems.push_back(mm->text());
      rep.first_model_mismatch = mm;
    } else {
      rep.checked.push_back("fixed model (" + m.block + ") reproduces " +
                            std::to_string(s.fixed.size()) + " output columns of " +
                            std::to_string(m.count) + " records");
    }
    s.fixed.add_cases("fixed model", rep.cases);
  }
  for (model_check& x : s.extras) {
    if (x.error.empty() && x.done != m.count)
      x.error =
          "outputs of " + std::to_string(x.done) + " of " + std::to_string(m.count) + " records";
    if (!x.error.empty())
      rep.problems.push_back(x.name + ": " + x.error);
    else if (auto mm = x.cmp.first())
      rep.problems.push_back(mm->text());
    else
      rep.checked.push_back(x.name + " reproduces " + std::to_string(x.cmp.size()) + " columns");
    x.cmp.add_cases(x.name, rep.cases);
    if (!x.error.empty()) rep.cases.push_back({x.name, "run", x.error, std::nullopt});
  }
  for (const std::string& p : s.results_problems) {
    rep.problems.push_back(p);
    rep.cases.push_back({"results", "files", p, std::nullopt});
  }
  if (auto mm = s.res.first()) {
    rep.problems.push_back(mm->text());
    rep.first_results_mismatch = mm;
  } else if (s.res.size() > 0) {
    rep.checked.push_back("results: " + std::to_string(s.res.size()) +
                          " file(s) equal the expected words");
  }
  s.res.add_cases("results", rep.cases);
}

}  // namespace

replay_report replay(const replay_options& o) {
  replay_report rep;
  folder f;
  f.dir = fs::path(o.vectors_dir);
  f.m = read_manifest((f.dir / "manifest.json").string());
  rep.vectors_dir = o.vectors_dir;
  rep.records = f.m.count;
  check_entries(f, rep);
  check_hashes(f, rep);
  check_columns(f, rep);
  check_column_set(f, rep);
  streamed s(f, o);
  set_up_fixed(s, rep);
  if (!o.results.empty()) set_up_results(s);
  stream_comparisons(s);
  check_results_end(s);
  report_comparisons(s, rep);
  return rep;
}

}  // namespace magfx::vectors
