// Specs, Q formats and constants in Python: loading and writing specs, the default and the
// file-based constants of the vector sets, and quantisation of a reference calibration.
#include <pybind11/stl.h>

#include <array>
#include <string>

#include "binders.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/ref/calibration_json.hpp"
#include "magfx/vectors/inputs_io.hpp"
#include "magfx/vectors/reading_synthesis.hpp"

namespace magfx::python {

namespace {

using fixed::pipeline_constants;
using fixed::pipeline_spec;

/// "half_to_even" or "half-to-even" to the enum; ValueError listing the names otherwise.
template <class E>
E mode_named(const std::string& text, const char* what) {
  std::string t = text;
  for (char& c : t) c = c == '-' ? '_' : c;
  if (const auto e = fixed::parse_enum<E>(t)) return *e;
  std::string names;
  for (const E e : fixed::all_values_of<E>) names += " " + std::string(fixed::name(e));
  throw py::value_error(std::string(what) + " '" + text + "' is not one of:" + names);
}

void bind_qformat(py::module_& m) {
  py::class_<fixed::qformat>(m, "QFormat", "A fixed-point format: raw r stands for r * 2^-frac")
      .def(py::init([](int width, int frac, bool is_signed, const std::string& rounding,
                       const std::string& overflow) {
             fixed::qformat f{width, frac, is_signed,
                              mode_named<fixed::rounding>(rounding, "rounding"),
                              mode_named<fixed::overflow>(overflow, "overflow")};
             if (const std::string e = f.validate(); !e.empty()) throw py::value_error(e);
             return f;
           }),
           py::arg("width"), py::arg("frac"), py::arg("signed") = true,
           py::arg("rounding") = "trunc_to_neg_inf", py::arg("overflow") = "wrap")
      .def_readonly("width", &fixed::qformat::width)
      .def_readonly("frac", &fixed::qformat::frac)
      .def_readonly("signed", &fixed::qformat::is_signed)
      .def_property_readonly("rounding",
                             [](const fixed::qformat& f) { return std::string(name(f.round)); })
      .def_property_readonly("overflow",
                             [](const fixed::qformat& f) { return std::string(name(f.ovf)); })
      .def("__repr__", [](const fixed::qformat& f) { return "QFormat(" + f.name() + ")"; });
}

void bind_spec_class(py::module_& m) {
  py::class_<pipeline_spec>(m, "Spec", "A pipeline spec (docs/pipeline.md); fields via to_json()")
      .def_readonly("name", &pipeline_spec::name)
      .def_readonly("description", &pipeline_spec::description)
      .def_readonly("sensors", &pipeline_spec::sensors)
      .def_readonly("mag_bits", &pipeline_spec::mag_bits)
      .def_readonly("attitude_bits", &pipeline_spec::attitude_bits)
      .def_readonly("heading_bits", &pipeline_spec::heading_bits)
      .def_readonly("deviation", &pipeline_spec::deviation)
      .def_readonly("level", &pipeline_spec::level)
      .def_readonly("calibrated", &pipeline_spec::calibrated)
      .def_readonly("matrix", &pipeline_spec::matrix)
      .def_readonly("trig", &pipeline_spec::trig)
      .def("to_json", &analysis::spec_to_json, "canonical JSON: every key, fixed order")
      .def("__eq__",
           [](const pipeline_spec& a, const pipeline_spec& b) {
             return analysis::spec_to_json(a) == analysis::spec_to_json(b);
           })
      .def("__repr__", [](const pipeline_spec& s) { return "Spec('" + s.name + "')"; });
  m.def("load_spec", &analysis::load_spec, py::arg("name_or_path"),
        "a shipped spec by name (e.g. 'default-16') or a spec JSON file");
  m.def("parse_spec", &analysis::parse_spec, py::arg("json_text"), py::arg("origin") = "spec");
  m.def("shipped_spec_names", &analysis::shipped_spec_names);
}

template <std::size_t N>
py::array_t<std::int64_t> row(const std::array<std::int64_t, N>& a) {
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(N));
  std::copy(a.begin(), a.end(), out.mutable_data());
  return out;
}

template <std::size_t N>
void set_row(std::array<std::int64_t, N>& a, const py::handle& v, const char* what) {
  const auto in = integer_array(v, what);
  if (static_cast<std::size_t>(in.size()) != N)
    throw py::value_error(std::string(what) + ": " + std::to_string(N) + " values expected, got " +
                          std::to_string(in.size()));
  std::copy(in.data(), in.data() + N, a.begin());
}

void bind_constants(py::module_& m) {
  py::class_<pipeline_constants>(m, "Constants",
                                 "Quantised per-unit constants: raw integers in the spec formats")
      .def(py::init<>())
      .def_property(
          "offset", [](const pipeline_constants& k) { return row(k.sensor[0].offset); },
          [](pipeline_constants& k, const py::handle& v) {
            set_row(k.sensor[0].offset, v, "offset");
          })
      .def_property(
          "matrix", [](const pipeline_constants& k) { return row(k.sensor[0].matrix); },
          [](pipeline_constants& k, const py::handle& v) {
            set_row(k.sensor[0].matrix, v, "matrix");
          })
      .def_property(
          "offset2", [](const pipeline_constants& k) { return row(k.sensor[1].offset); },
          [](pipeline_constants& k, const py::handle& v) {
            set_row(k.sensor[1].offset, v, "offset2");
          })
      .def_property(
          "matrix2", [](const pipeline_constants& k) { return row(k.sensor[1].matrix); },
          [](pipeline_constants& k, const py::handle& v) {
            set_row(k.sensor[1].matrix, v, "matrix2");
          })
      .def_property(
          "deviation", [](const pipeline_constants& k) { return row(k.deviation); },
          [](pipeline_constants& k, const py::handle& v) { set_row(k.deviation, v, "deviation"); })
      .def_readwrite("declination", &pipeline_constants::declination)
      .def("__eq__", [](const pipeline_constants& a, const pipeline_constants& b) {
        return a.sensor[0].offset == b.sensor[0].offset &&
               a.sensor[0].matrix == b.sensor[0].matrix &&
               a.sensor[1].offset == b.sensor[1].offset &&
               a.sensor[1].matrix == b.sensor[1].matrix && a.deviation == b.deviation &&
               a.declination == b.declination;
      });
  m.def("default_constants", &vectors::default_constants, py::arg("spec"),
        "the documented default constants of the vector sets (docs/vectors.md)");
  m.def("constants_from_files", &vectors::constants_from_files, py::arg("spec"),
        py::arg("calib_json"), py::arg("deviation_json") = "", py::arg("declination_deg") = 0.0,
        "a `magfx calibrate` JSON (and deviation JSON) quantised to the spec, as magfx vectors");
}

}  // namespace

void bind_quantisation(py::module_& m);  // bind_quantise.cpp

void bind_spec(py::module_& m) {
  bind_qformat(m);
  bind_spec_class(m);
  bind_constants(m);
  bind_quantisation(m);
}

}  // namespace magfx::python
