// magfx replay, the streamed comparisons: models recomputing the outputs, results files, chunk by
// chunk through a window of the folder's words.
#include "replay_stream.hpp"

#include <algorithm>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <stdexcept>

#include "magfx/vectors/hex_io.hpp"
#include "replay_comparison.hpp"

namespace magfx::vectors::detail {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t chunk_records = 16384;

// The folder's block model, after checking that its inputs are the folder's input columns.
std::unique_ptr<block> checked_block(const replay_folder& f,
                                     const std::vector<std::size_t>& in_idx) {
  const manifest& m = f.m;
  std::unique_ptr<block> blk = folder_block(f);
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
  streamed(const replay_folder& folder_in, const replay_options& options)
      : f(folder_in), o(options) {}
  const replay_folder& f;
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
    s.blk = checked_block(s.f, s.in_idx);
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

void compare_streamed(const replay_folder& f, const replay_options& o, replay_report& rep) {
  streamed s(f, o);
  set_up_fixed(s, rep);
  if (!o.results.empty()) set_up_results(s);
  stream_comparisons(s);
  check_results_end(s);
  report_comparisons(s, rep);
}

}  // namespace magfx::vectors::detail
