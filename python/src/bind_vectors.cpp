// Vector folders in Python: the manifest, and every column as a numpy array of its declared
// signedness after the manifest's SHA-256 of every file has been checked.
#include <pybind11/stl.h>

#include <filesystem>
#include <string>
#include <vector>

#include "binders.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/vectors/hex_io.hpp"
#include "magfx/vectors/manifest.hpp"
#include "magfx/vectors/sha256.hpp"

namespace magfx::python {

namespace {

namespace fs = std::filesystem;
using vectors::manifest;

manifest folder_manifest(const std::string& folder) {
  return vectors::read_manifest((fs::path(folder) / "manifest.json").string());
}

/// ValueError naming the file unless every file the manifest lists has its SHA-256.
void check_hashes(const std::string& folder, const manifest& m) {
  for (const auto& [file, hash] : m.files) {
    const std::string path = (fs::path(folder) / file).string();
    const std::string h = vectors::sha256_file(path);
    if (h != hash)
      throw py::value_error(path + ": SHA-256 " + h + " differs from the manifest's " + hash);
  }
}

/// One column's raw values: its file hashed in the manifest, m.count words that fit the width.
std::vector<std::int64_t> column_values(const std::string& folder, const manifest& m,
                                        const vectors::column& col) {
  const std::string file = col.name + ".hex";
  const std::string path = (fs::path(folder) / file).string();
  if (m.files.count(file) == 0)
    throw py::value_error(path + ": column " + col.name + " has no SHA-256 in the manifest");
  const vectors::hex_file h = vectors::read_hex_file(path, col.hex_digits());
  if (h.words.size() != m.count)
    throw py::value_error(path + ": " + std::to_string(h.words.size()) +
                          " records, the manifest says " + std::to_string(m.count));
  std::vector<std::int64_t> v(h.words.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    if ((h.words[k] & ~col.mask()) != 0U)
      throw py::value_error(path + ":" + std::to_string(h.lines[k]) + ": word exceeds " +
                            std::to_string(col.width) + " bits");
    v[k] = col.from_word(h.words[k]);
  }
  return v;
}

py::dict read_vectors(const std::string& folder) {
  const manifest m = folder_manifest(folder);
  check_hashes(folder, m);
  py::dict out;
  for (const auto& col : m.columns)
    out[py::str(col.name)] = column_array(col, column_values(folder, m, col));
  return out;
}

}  // namespace

void bind_vectors(py::module_& m) {
  py::class_<manifest>(m, "Manifest", "manifest.json of a vector folder (docs/vectors.md)")
      .def_readonly("format", &manifest::format)
      .def_readonly("generator_version", &manifest::generator_version)
      .def_readonly("git_revision", &manifest::git_revision)
      .def_readonly("command", &manifest::command)
      .def_readonly("spec_json", &manifest::spec_json)
      .def_property_readonly(
          "spec",
          [](const manifest& x) { return analysis::parse_spec(x.spec_json, "manifest spec"); })
      .def_readonly("scenario", &manifest::scenario)
      .def_readonly("block", &manifest::block)
      .def_readonly("seed", &manifest::seed)
      .def_readonly("exhaustive_bits", &manifest::exhaustive_bits)
      .def_readonly("total", &manifest::total)
      .def_readonly("first", &manifest::first)
      .def_readonly("count", &manifest::count)
      .def_readonly("shard_index", &manifest::shard_index)
      .def_readonly("shard_count", &manifest::shard_count)
      .def_readonly("constants", &manifest::constants)
      .def_readonly("files", &manifest::files)
      .def_property_readonly("columns", [](const manifest& x) {
        py::list l;
        for (const auto& c : x.columns) l.append(column_dict(c));
        return l;
      });
  m.def("read_manifest", &folder_manifest, py::arg("folder"), "the folder's manifest.json");
  m.def("read_vectors", &read_vectors, py::arg("folder"),
        "every column of a vector folder as a numpy array (int64 signed, uint64 unsigned), after "
        "checking the SHA-256 of every file, the record counts and the word widths");
}

}  // namespace magfx::python
