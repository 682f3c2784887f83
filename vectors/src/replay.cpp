// magfx replay: hashes, widths, model recomputation and results comparison.
#include "magfx/vectors/replay.hpp"

#include <filesystem>
#include <set>
#include <sstream>
#include <stdexcept>

#include "magfx/analysis/spec_json.hpp"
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

/// Words of one column as loaded, with their lines.
struct loaded {
  std::vector<std::uint64_t> words;
  std::vector<std::uint32_t> lines;
  bool ok = false;
};

/// First mismatch of `found` against `expected` over columns, by record then column order.
std::optional<mismatch> compare(const std::string& what, const std::vector<column>& cols,
                                const std::vector<const std::vector<std::uint64_t>*>& expected,
                                const std::vector<const loaded*>& found,
                                const std::vector<std::string>& files, std::uint64_t first) {
  std::optional<mismatch> m;
  std::uint64_t bad = 0;
  std::size_t n = 0;
  for (const auto* e : expected)
    if (e != nullptr) n = std::max(n, e->size());
  for (std::size_t k = 0; k < n; ++k) {
    bool row_bad = false;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (expected[c] == nullptr || found[c] == nullptr) continue;
      const auto& fw = found[c]->words;
      const std::uint64_t ew = (*expected[c])[k];
      if (k < fw.size() && fw[k] == ew) continue;
      row_bad = true;
      if (!m) {
        m = mismatch{};
        m->what = what;
        m->file = files[c];
        m->record = first + k;
        m->line = k < fw.size() ? found[c]->lines[k] : 0;
        m->column = cols[c].name;
        m->stage = cols[c].stage;
        m->expected = ew;
        m->found = k < fw.size() ? fw[k] : ~std::uint64_t{0};
        m->hex_digits = cols[c].hex_digits();
      }
    }
    bad += row_bad ? 1U : 0U;
  }
  if (m) m->mismatched_records = bad;
  return m;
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

/// A vector folder as loaded: its manifest and every column's words.
struct folder {
  fs::path dir;
  manifest m;
  std::vector<loaded> data;        // per manifest column
  std::vector<std::string> files;  // per manifest column: <name>.hex
};

// 1. Hashes of every file the manifest lists.
void check_hashes(const folder& f, replay_report& rep) {
  std::size_t hashed = 0;
  for (const auto& [name, hash] : f.m.files) {
    const std::string path = (f.dir / name).string();
    try {
      const std::string h = sha256_file(path);
      if (h != hash)
        rep.problems.push_back(name + ": SHA-256 " + h + " differs from the manifest's " + hash);
      else
        ++hashed;
    } catch (const std::exception& e) {
      rep.problems.push_back(e.what());
    }
  }
  rep.checked.push_back("SHA-256 of " + std::to_string(hashed) + " of " +
                        std::to_string(f.m.files.size()) + " files");
}

// 2. Load every column, checking the record count and each word against the width.
void load_columns(folder& f, replay_report& rep) {
  const manifest& m = f.m;
  f.data.resize(m.columns.size());
  for (std::size_t c = 0; c < m.columns.size(); ++c) {
    const column& col = m.columns[c];
    f.files.push_back(col.name + ".hex");
    const std::string& file = f.files.back();
    if (!m.files.count(file))
      rep.problems.push_back(file + ": column listed but has no SHA-256 in the manifest");
    try {
      hex_file h = read_hex_file((f.dir / file).string(), col.hex_digits());
      if (h.words.size() != m.count) {
        rep.problems.push_back(file + ": " + std::to_string(h.words.size()) +
                               " records, the manifest says " + std::to_string(m.count));
        continue;
      }
      bool ok = true;
      for (std::size_t k = 0; k < h.words.size() && ok; ++k)
        if ((h.words[k] & ~col.mask()) != 0U) {
          rep.problems.push_back(file + ":" + std::to_string(h.lines[k]) + ": record " +
                                 std::to_string(m.first + k) + ": word " +
                                 word_hex(h.words[k], col.hex_digits()) + " exceeds " +
                                 std::to_string(col.width) + " bits");
          ok = false;
        }
      f.data[c] = {std::move(h.words), std::move(h.lines), ok};
    } catch (const std::exception& e) {
      rep.problems.push_back(e.what());
    }
  }
}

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

// 3a. The fixed model's output words, per manifest column (empty for columns it does not
// compute; out_of[c]: the block output of column c, or -1).
std::vector<std::vector<std::uint64_t>> fixed_model_outputs(
    const folder& f, block& blk, const std::vector<std::vector<std::uint64_t>>& inputs,
    std::vector<int>& out_of) {
  const manifest& m = f.m;
  const auto& bin = blk.inputs();
  const auto& bout = blk.outputs();
  std::vector<std::vector<std::uint64_t>> expected(m.columns.size());
  out_of.assign(m.columns.size(), -1);
  for (std::size_t c = 0; c < m.columns.size(); ++c)
    if (m.columns[c].dir == direction::output) {
      out_of[c] = blk.output_index(m.columns[c].name);
      if (out_of[c] >= 0) expected[c].resize(m.count);
    }
  std::vector<std::int64_t> row(bin.size() + bout.size());
  for (std::size_t k = 0; k < m.count; ++k) {
    for (std::size_t i = 0; i < bin.size(); ++i) row[i] = bin[i].from_word(inputs[i][k]);
    blk.compute(row.data(), row.data() + bin.size());
    for (std::size_t c = 0; c < m.columns.size(); ++c)
      if (out_of[c] >= 0) {
        const auto oi = static_cast<std::size_t>(out_of[c]);
        expected[c][k] = bout[oi].to_word(row[bin.size() + oi]);
      }
  }
  return expected;
}

// 3b. An extra model (rtl-model architecture) on the same inputs.
void check_extra_model(const folder& f, const replay_model& xm,
                       const std::vector<std::vector<std::uint64_t>>& inputs, replay_report& rep) {
  const manifest& m = f.m;
  std::vector<std::string> names;
  const auto words = xm.run(m, inputs, names);
  std::vector<column> cols;
  std::vector<const std::vector<std::uint64_t>*> xe;
  std::vector<const loaded*> xf;
  std::vector<std::string> xfiles;
  for (std::size_t i = 0; i < names.size(); ++i)
    for (std::size_t c = 0; c < m.columns.size(); ++c)
      if (m.columns[c].name == names[i] && f.data[c].ok) {
        cols.push_back(m.columns[c]);
        xe.push_back(&words[i]);
        xf.push_back(&f.data[c]);
        xfiles.push_back(f.files[c]);
      }
  if (auto mm = compare(xm.name, cols, xe, xf, xfiles, m.first))
    rep.problems.push_back(mm->text());
  else
    rep.checked.push_back(xm.name + " reproduces " + std::to_string(cols.size()) + " columns");
}

// 3. Recompute the outputs with the fixed model (and the extra models) from the input files.
void check_models(const folder& f, const replay_options& o, replay_report& rep) {
  const manifest& m = f.m;
  std::vector<std::vector<std::uint64_t>> inputs;
  std::vector<std::size_t> in_idx;
  bool inputs_ok = true;
  for (std::size_t c = 0; c < m.columns.size(); ++c)
    if (m.columns[c].dir == direction::input) {
      in_idx.push_back(c);
      inputs_ok = inputs_ok && f.data[c].ok;
      inputs.push_back(f.data[c].words);
    }
  if (!o.models || !inputs_ok) return;
  try {
    const std::unique_ptr<block> blk = folder_block(f, in_idx);
    std::vector<int> out_of;
    const auto expected = fixed_model_outputs(f, *blk, inputs, out_of);
    std::vector<const std::vector<std::uint64_t>*> ep(m.columns.size(), nullptr);
    std::vector<const loaded*> fp(m.columns.size(), nullptr);
    std::size_t compared = 0;
    for (std::size_t c = 0; c < m.columns.size(); ++c)
      if (out_of[c] >= 0 && f.data[c].ok) {
        ep[c] = &expected[c];
        fp[c] = &f.data[c];
        ++compared;
      }
    if (auto mm = compare("fixed model", m.columns, ep, fp, f.files, m.first)) {
      rep.problems.push_back(mm->text());
      rep.first_model_mismatch = mm;
    } else {
      rep.checked.push_back("fixed model (" + m.block + ") reproduces " + std::to_string(compared) +
                            " output columns of " + std::to_string(m.count) + " records");
    }
    for (const replay_model& xm : o.extra_models) check_extra_model(f, xm, inputs, rep);
  } catch (const std::exception& e) {
    rep.problems.push_back(std::string("fixed model: ") + e.what());
  }
}

// 4. A user's results against the folder's expected words.
void check_results(const folder& f, const std::string& results, replay_report& rep) {
  const manifest& m = f.m;
  std::vector<std::string> paths;
  if (fs::is_directory(results)) {
    for (const auto& e : fs::directory_iterator(results))
      if (e.path().extension() == ".hex") paths.push_back(e.path().string());
    std::sort(paths.begin(), paths.end());
  } else {
    paths.push_back(results);
  }
  std::vector<const std::vector<std::uint64_t>*> ep(m.columns.size(), nullptr);
  std::vector<loaded> res(m.columns.size());
  std::vector<const loaded*> fp(m.columns.size(), nullptr);
  std::vector<std::string> rfiles = f.files;
  std::size_t used = 0;
  for (const std::string& p : paths) {
    const std::string stem = fs::path(p).stem().string();
    std::size_t c = 0;
    while (c < m.columns.size() && m.columns[c].name != stem) ++c;
    if (c == m.columns.size()) {
      rep.problems.push_back(p + ": file name does not name a column of the folder (" + stem + ")");
      continue;
    }
    try {
      hex_file h = read_hex_file(p, 16);
      res[c] = {std::move(h.words), std::move(h.lines), true};
      if (f.data[c].ok) {
        ep[c] = &f.data[c].words;
        fp[c] = &res[c];
        rfiles[c] = p;
        ++used;
      }
    } catch (const std::exception& e) {
      rep.problems.push_back(e.what());
    }
  }
  if (auto mm = compare("results", m.columns, ep, fp, rfiles, m.first)) {
    rep.problems.push_back(mm->text());
    rep.first_results_mismatch = mm;
  } else if (used > 0) {
    rep.checked.push_back("results: " + std::to_string(used) + " file(s) equal the expected words");
  }
}

}  // namespace

replay_report replay(const replay_options& o) {
  replay_report rep;
  folder f;
  f.dir = fs::path(o.vectors_dir);
  f.m = read_manifest((f.dir / "manifest.json").string());
  check_hashes(f, rep);
  load_columns(f, rep);
  check_models(f, o, rep);
  if (!o.results.empty()) check_results(f, o.results, rep);
  return rep;
}

}  // namespace magfx::vectors
