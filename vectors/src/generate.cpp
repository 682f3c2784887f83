// Vector folder generation: scenario -> block -> hex writers, then the manifest.
#include "magfx/vectors/generate.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <future>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/ref/output_file.hpp"
#include "magfx/ref/output_folder.hpp"
#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/manifest.hpp"
#include "provenance.hpp"

namespace magfx::vectors {

namespace fs = std::filesystem;

std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t total, int index, int n) {
  if (n < 1 || index < 0 || index >= n)
    throw std::invalid_argument("--shard " + std::to_string(index) + "/" + std::to_string(n) +
                                ": need 0 <= i < n");
  const auto at = [&](int i) {
    return static_cast<std::uint64_t>(static_cast<fixed::u128>(total) * static_cast<unsigned>(i) /
                                      static_cast<unsigned>(n));
  };
  return {at(index), at(index + 1) - at(index)};
}

namespace {

/// Header lines shared by every file of the set.
std::vector<std::string> common_header(const generate_options& o, std::uint64_t first,
                                       std::uint64_t count, std::uint64_t total) {
  return {"spec " + o.spec.name + ", scenario " + o.scenario + ", seed " + std::to_string(o.seed) +
              ", records " + std::to_string(first) + ".." + std::to_string(first + count) +
              " (exclusive) of " + std::to_string(total) + ", shard " +
              std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count),
          "generator: magfx vectors " + generator_version() + "; see manifest.json",
          "command: " + o.command_line};
}

void write_header(hex_writer& w, const column& c, const std::vector<std::string>& common) {
  w.comment("magfx vectors: " + c.name + ".hex, " +
            (c.dir == direction::input ? "input" : "expected output") + " of stage " + c.stage +
            ": " + c.description);
  w.comment("format: " + c.format_text() + ", one record per line, $readmemh");
  w.comment("units: " + c.units + (c.frac != 0 ? " (raw / 2^" + std::to_string(c.frac) + ")" : ""));
  for (const std::string& l : common) w.comment(l);
}

using writer_list = std::vector<std::unique_ptr<hex_writer>>;

/// A small file of constants (one word per line), closed into `staged`; returns its hash.
std::string write_constants(const std::string& path, const column& c,
                            const std::vector<std::int64_t>& values,
                            const std::vector<std::string>& common, const std::string& order,
                            writer_list& staged) {
  staged.push_back(std::make_unique<hex_writer>(path, c));
  hex_writer& w = *staged.back();
  write_header(w, c, common);
  w.comment("order: " + order);
  for (const std::int64_t v : values) w.put(v);
  return w.close();
}

/// The set's record count (the scenario's own, or --count) and this shard's records.
void size_the_set(const generate_options& o, const scenario& sc, generate_result& res) {
  const std::optional<std::uint64_t> natural = sc.natural_count();
  if (natural) {
    res.total = o.count.value_or(*natural);
    if (res.total > *natural)
      throw std::invalid_argument("--count " + std::to_string(res.total) + ": scenario " +
                                  o.scenario + " has only " + std::to_string(*natural) +
                                  " records");
  } else {
    if (!o.count)
      throw std::invalid_argument("--count: scenario " + o.scenario + " needs a record count");
    res.total = *o.count;
  }
  if (res.total == 0) throw std::invalid_argument("--count 0: a vector set needs records");
  std::tie(res.first, res.count) = shard_range(res.total, o.shard_index, o.shard_count);
  if (res.count == 0)  // an empty part is refused like --count 0
    throw std::invalid_argument(
        "--shard " + std::to_string(o.shard_index) + "/" + std::to_string(o.shard_count) +
        ": part " + std::to_string(o.shard_index) + " of " + std::to_string(res.total) +
        " records is empty (use at most " + std::to_string(res.total) + " parts)");
}

/// The block's input and output columns, then one cycle column per rtl-model architecture
/// when `timed`.
std::vector<column> set_columns(const generate_options& o, const block& blk, bool timed) {
  const auto& outs = blk.outputs();
  std::vector<column> cols = blk.inputs();
  cols.insert(cols.end(), outs.begin(), outs.end());
  for (const cycle_source& cs : (timed ? o.cycles : std::vector<cycle_source>{}))
    cols.push_back({"cycle_" + cs.arch, "cycle", direction::output, 48, 0, false,
                    "clock cycles after reset", "rtl-model " + cs.arch + ": " + cs.description});
  return cols;
}

/// The rtl-model runs of the cycle columns (writers from `first_writer` on), fed chunk by chunk.
class cycle_writers {
 public:
  cycle_writers(const generate_options& o, std::uint64_t first, writer_list& writers,
                std::size_t first_writer)
      : o_(o), first_(first), writers_(writers), first_writer_(first_writer) {
    for (const cycle_source& cs : o.cycles) runs_.push_back(cs.start());
  }
  /// Offers `inputs` to every architecture (on threads of their own with `parallel`) and writes
  /// the cycles that came out.
  void feed(const std::vector<fixed::pipeline_input>& inputs, bool last, bool parallel) {
    std::vector<std::vector<std::uint64_t>> out(runs_.size());
    std::vector<std::future<void>> jobs;
    for (std::size_t a = 0; a < runs_.size(); ++a) {
      auto job = [&, a] { out[a] = runs_[a](inputs, last); };
      if (parallel)
        jobs.push_back(std::async(std::launch::async, job));
      else
        job();
    }
    for (auto& j : jobs) j.get();
    for (std::size_t a = 0; a < runs_.size(); ++a) {
      // Cycles count from reset of the whole set, records offered back to back from record 0;
      // the architectures' timing does not depend on the data, so a shard is offset exactly.
      const std::uint64_t offset = first_ * o_.cycles[a].cycles_per_sample;
      for (const std::uint64_t c : out[a])
        writers_[first_writer_ + a]->put(static_cast<std::int64_t>(c + offset));
      written_[a] += out[a].size();
    }
  }
  /// Throws std::logic_error unless every architecture gave one cycle per record.
  void check(std::uint64_t records) const {
    for (std::size_t a = 0; a < runs_.size(); ++a)
      if (written_.at(a) != records)
        throw std::logic_error("rtl-model " + o_.cycles[a].arch + ": " +
                               std::to_string(written_.at(a)) + " cycles for " +
                               std::to_string(records) + " records");
  }

 private:
  const generate_options& o_;
  std::uint64_t first_;
  writer_list& writers_;
  std::size_t first_writer_;
  std::vector<cycle_source::run> runs_;
  std::map<std::size_t, std::uint64_t> written_;
};

/// Every record of the shard into the block's columns (and the cycle columns when `timed`).
void write_records(const generate_options& o, const scenario& sc, const block& blk,
                   const generate_result& res, writer_list& writers, bool timed) {
  const auto& ins = blk.inputs();
  // Records in chunks: a worker makes and computes chunk c + 1 (scenario, then the block's
  // batch form) while this thread formats, hashes and writes chunk c. Only the worker touches
  // the scenario and the block, one chunk after another in record order, so the files are the
  // same bytes as a one-thread loop's. Nothing is kept across chunks but the rtl-model state.
  const std::size_t nin = ins.size(), nout = blk.outputs().size(), width = nin + nout;
  constexpr std::uint64_t chunk = 4096;
  const auto produce = [&](std::uint64_t k0, std::uint64_t n, std::vector<std::int64_t>& rows) {
    rows.resize(static_cast<std::size_t>(n) * width);
    for (std::uint64_t r = 0; r < n; ++r) {
      std::int64_t* row = rows.data() + r * width;
      sc.inputs(k0 + r, res.total, row);
      for (std::size_t i = 0; i < nin; ++i)
        if (!ins[i].contains(row[i]))
          throw std::logic_error("vectors: scenario " + o.scenario + " record " +
                                 std::to_string(k0 + r) + ": input " + ins[i].name + " = " +
                                 std::to_string(row[i]) + " outside its column");
    }
    blk.compute_rows(rows.data(), static_cast<std::size_t>(n), width);
  };
  std::optional<cycle_writers> cycles;
  if (timed) cycles.emplace(o, res.first, writers, width);
  std::vector<fixed::pipeline_input> timed_inputs;
  const std::uint64_t end = res.first + res.count;
  std::vector<std::int64_t> ready, next;
  const auto chunk_at = [&](std::uint64_t k0) { return std::min(chunk, end - k0); };
  produce(res.first, chunk_at(res.first), ready);
  for (std::uint64_t k0 = res.first; k0 < end; k0 += chunk) {
    const std::uint64_t n = chunk_at(k0), k1 = k0 + n;
    std::future<void> worker;
    if (k1 < end)
      worker = std::async(o.threads > 1 ? std::launch::async : std::launch::deferred, produce, k1,
                          chunk_at(k1), std::ref(next));
    try {
      timed_inputs.clear();
      for (std::uint64_t r = 0; r < n; ++r) {
        const std::int64_t* row = ready.data() + r * width;
        for (std::size_t i = 0; i < width; ++i) writers[i]->put(row[i]);
        if (timed) timed_inputs.push_back(pipeline_input_from_row(o.spec, row));
      }
      if (cycles) cycles->feed(timed_inputs, k1 == end, o.threads > 2);
    } catch (...) {
      if (worker.valid()) worker.wait();  // the worker uses locals of this frame
      throw;
    }
    if (worker.valid()) worker.get();  // rethrows the worker's error
    std::swap(ready, next);
    if (o.progress) o.progress(k1 - res.first, res.count);
  }
  if (cycles) cycles->check(res.count);
}

/// Constants the testbench loads as parameters (pipeline block only).
void write_pipeline_constants(const generate_options& o, const std::vector<std::string>& common,
                              generate_result& res, writer_list& staged) {
  const auto& s = o.spec;
  std::vector<std::int64_t> off, mat, dev;
  for (std::size_t n = 0; n < static_cast<std::size_t>(s.sensors); ++n) {
    off.insert(off.end(), o.constants.sensor[n].offset.begin(), o.constants.sensor[n].offset.end());
    mat.insert(mat.end(), o.constants.sensor[n].matrix.begin(), o.constants.sensor[n].matrix.end());
  }
  dev.assign(o.constants.deviation.begin(), o.constants.deviation.end());
  dev.push_back(o.constants.declination);
  const auto path = [&](const char* f) { return (fs::path(o.out_dir) / f).string(); };
  res.files["const_offset.hex"] = write_constants(
      path("const_offset.hex"),
      {"const_offset", "constant", direction::input, s.offset.width, s.offset.frac, true,
       "magnetometer counts", "MR0, hard-iron offset (eq. 7)"},
      off, common, "sensor 1 x, y, z" + std::string(s.sensors == 2 ? ", sensor 2 x, y, z" : ""),
      staged);
  res.files["const_matrix.hex"] = write_constants(
      path("const_matrix.hex"),
      {"const_matrix", "constant", direction::input, s.matrix.width, s.matrix.frac, true,
       "dimensionless", "MR, calibration matrix (eq. 7)"},
      mat, common,
      "row-major m00 m01 m02 m10 .. m22" + std::string(s.sensors == 2 ? ", sensor 1 then 2" : ""),
      staged);
  res.files["const_deviation.hex"] = write_constants(
      path("const_deviation.hex"),
      {"const_deviation", "constant", direction::input, s.deviation_coef.width,
       s.deviation_coef.frac, true, "heading LSBs", "eq. 4 coefficients and declination"},
      dev, common, "A, B, C, D, E, declination (east positive)", staged);
}

/// manifest.json of the written set, closed under its temporary name.
std::unique_ptr<ref::output_file> write_set_manifest(const generate_options& o, const block& blk,
                                                     const std::vector<column>& cols,
                                                     const generate_result& res) {
  manifest m;
  m.command = o.command_line;
  m.spec_json = analysis::spec_to_json(o.spec);
  m.scenario = o.scenario;
  m.block = blk.kind();
  m.seed = o.seed;
  m.exhaustive_bits = o.exhaustive_bits;
  m.total = res.total;
  m.first = res.first;
  m.count = res.count;
  m.shard_index = o.shard_index;
  m.shard_count = o.shard_count;
  m.constants = o.constants;
  m.constants_source = o.constants_source;
  m.recording_source = o.rec != nullptr ? o.rec->source : "";
  m.columns = cols;
  m.files = res.files;
  m.bound = res.bound;
  if (const fixed::overflow_telemetry* t = blk.telemetry())
    for (const auto& site : t->sites())
      m.telemetry.push_back({site->name, site->samples, site->saturations, site->wraps});
  auto f = std::make_unique<ref::output_file>((fs::path(o.out_dir) / "manifest.json").string(),
                                              ref::link_rule::refuse);
  f->write(manifest_text(m));
  f->close();
  return f;
}

/// Free bytes where `dir` is (or would be created).
std::uintmax_t free_bytes_at(const fs::path& dir) {
  fs::path p = fs::absolute(dir);
  std::error_code ec;
  while (!fs::exists(p, ec) && p.has_parent_path() && p != p.parent_path()) p = p.parent_path();
  const fs::space_info si = fs::space(p, ec);
  return ec ? ~std::uintmax_t{0} : si.available;
}

/// Refuses a set whose files would not fit, or exceed max_set_bytes unless `force`.
void check_size(const generate_options& o, const std::vector<column>& cols,
                const generate_result& res) {
  const std::uintmax_t bytes = estimated_set_bytes(cols, res.count, o.command_line);
  const std::uintmax_t free = free_bytes_at(o.out_dir);
  const auto gib = [](std::uintmax_t b) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g GiB", static_cast<double>(b) / (1ULL << 30));
    return std::string(buf);
  };
  // The free space is a hard limit: such a run could only fail part-way.
  if (bytes > free)
    throw std::invalid_argument("--count " + std::to_string(res.total) + ": the files need about " +
                                gib(bytes) + ", the file system of " + o.out_dir + " has " +
                                gib(free) + " free");
  if (bytes > max_set_bytes && !o.force)
    throw std::invalid_argument("--count " + std::to_string(res.total) + ": the files need about " +
                                gib(bytes) + ", more than the " + gib(max_set_bytes) +
                                " a set may take without --force");
}

}  // namespace

std::uintmax_t estimated_set_bytes(const std::vector<column>& cols, std::uint64_t records,
                                   const std::string& command_line) {
  // Per file: the header (about 600 bytes and the command line), then one line per record.
  const std::uintmax_t header = 1024 + command_line.size();
  std::uintmax_t bytes = 4 * header + (std::uintmax_t{64} << 10);  // constants and manifest
  for (const column& c : cols) {
    const auto line = static_cast<std::uintmax_t>(c.hex_digits()) + 1;
    const std::uintmax_t most = ~std::uintmax_t{0} / 2;
    bytes += header + (records > most / line ? most : records * line);
    if (bytes > most) return most;
  }
  return bytes;
}

namespace {

/// The earlier run's files: the manifest's sha256 keys.
std::vector<std::string> manifest_files(const std::string& path) {
  std::vector<std::string> names;
  for (const auto& [name, hash] : read_manifest(path).files) names.push_back(name);
  return names;
}

}  // namespace

generate_result generate(const generate_options& o) {
  if (o.out_dir.empty()) throw std::invalid_argument("--out: no output folder given");
  block_params bp{o.spec, o.constants, o.exhaustive_bits};
  const std::unique_ptr<block> blk = make_block(block_kind_of(o.scenario), bp);
  const std::unique_ptr<scenario> sc = make_scenario(o.scenario, bp, *blk, o.seed, o.rec);

  generate_result res;
  size_the_set(o, *sc, res);

  const bool timed = blk->kind() == "pipeline" && !o.cycles.empty();
  const std::vector<column> cols = set_columns(o, *blk, timed);
  check_size(o, cols, res);
  ref::prepare_output_folder(o.out_dir, o.force, {"manifest.json", manifest_files, false});

  const auto common = common_header(o, res.first, res.count, res.total);
  writer_list writers;
  for (const column& c : cols) {
    writers.push_back(
        std::make_unique<hex_writer>((fs::path(o.out_dir) / (c.name + ".hex")).string(), c));
    write_header(*writers.back(), c, common);
  }
  write_records(o, *sc, *blk, res, writers, timed);
  for (std::size_t i = 0; i < cols.size(); ++i)
    res.files[cols[i].name + ".hex"] = writers[i]->close();

  if (blk->kind() == "pipeline") write_pipeline_constants(o, common, res, writers);

  res.bound = blk->kind() == "pipeline" && o.pipeline_bound ? *o.pipeline_bound : blk->bound();
  if (const fixed::overflow_telemetry* t = blk->telemetry()) res.telemetry_text = t->report();
  const std::unique_ptr<ref::output_file> manifest_file = write_set_manifest(o, *blk, cols, res);
  // Every file is complete: they get their names, the manifest last, so a folder with a
  // manifest always holds the files it lists.
  for (const auto& w : writers) w->commit();
  manifest_file->commit();
  return res;
}

}  // namespace magfx::vectors
