// Reference calibrations in Python: reading a `magfx calibrate` JSON, quantising a reference
// calibration and deviation model into a spec's formats, and the exact dequantised values back.
#include <pybind11/stl.h>

#include <string>

#include "binders.hpp"
#include "magfx/analysis/quantise.hpp"
#include "magfx/ref/calibration_json.hpp"

namespace magfx::python {

namespace {

py::dict calibration_dict(const ref::sensor_calibration& c) {
  py::array_t<double> offset(3), matrix({3, 3});
  for (int i = 0; i < 3; ++i) {
    offset.mutable_at(i) = c.offset[i];
    for (int j = 0; j < 3; ++j) matrix.mutable_at(i, j) = c.matrix(i, j);
  }
  py::dict d;
  d["offset"] = offset;
  d["matrix"] = matrix;
  d["field_radius"] = c.field_radius;
  return d;
}

ref::sensor_calibration calibration_from(const py::dict& d) {
  ref::sensor_calibration c;
  const auto offset =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["offset"]);
  const auto matrix =
      py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["matrix"]);
  if (!offset || offset.size() != 3) throw py::value_error("calibration: offset needs 3 numbers");
  if (!matrix || matrix.size() != 9) throw py::value_error("calibration: matrix needs 3x3 numbers");
  for (int i = 0; i < 3; ++i) {
    c.offset[i] = offset.data()[i];
    for (int j = 0; j < 3; ++j) c.matrix(i, j) = matrix.data()[3 * i + j];
  }
  if (d.contains("field_radius")) c.field_radius = d["field_radius"].cast<double>();
  return c;
}

analysis::reference_constants reference_from(const py::dict& calibration,
                                             const py::object& calibration2,
                                             const std::array<double, 5>& deviation,
                                             double declination_deg) {
  analysis::reference_constants r;
  r.calibration[0] = calibration_from(calibration);
  if (!calibration2.is_none()) r.calibration[1] = calibration_from(calibration2.cast<py::dict>());
  r.deviation = {deviation[0], deviation[1], deviation[2], deviation[3], deviation[4]};
  r.declination_deg = declination_deg;
  return r;
}

}  // namespace

void bind_quantisation(py::module_& m) {
  m.def(
      "read_calibration",
      [](const std::string& path) { return calibration_dict(ref::read_calibration_json(path)); },
      py::arg("path"), "a `magfx calibrate` JSON as {offset, matrix (3x3), field_radius}");
  m.def(
      "quantise",
      [](const fixed::pipeline_spec& spec, const py::dict& calibration,
         const std::array<double, 5>& deviation, double declination_deg,
         const py::object& calibration2) {
        analysis::quantisation_report report;
        const fixed::pipeline_constants k = analysis::quantise(
            spec, reference_from(calibration, calibration2, deviation, declination_deg), &report);
        py::dict errors;
        errors["offset_counts"] = report.offset_counts;
        errors["matrix_abs"] = report.matrix_abs;
        errors["deviation_lsb"] = report.deviation_lsb;
        return py::make_tuple(k, errors);
      },
      py::arg("spec"), py::arg("calibration"), py::arg("deviation") = std::array<double, 5>{},
      py::arg("declination_deg") = 0.0, py::arg("calibration2") = py::none(),
      "(Constants, largest quantisation error per group): calibration {offset, matrix}, deviation "
      "A..E and declination in degrees, each rounded with its format's rounding");
  m.def(
      "dequantise",
      [](const fixed::pipeline_spec& spec, const fixed::pipeline_constants& k) {
        const analysis::reference_constants r = analysis::dequantise(spec, k);
        py::dict d;
        d["calibration"] = calibration_dict(r.calibration[0]);
        d["calibration2"] = calibration_dict(r.calibration[1]);
        const ref::deviation_model& dv = r.deviation;
        d["deviation"] = py::make_tuple(dv.A, dv.B, dv.C, dv.D, dv.E);
        d["declination_deg"] = r.declination_deg;
        return d;
      },
      py::arg("spec"), py::arg("constants"),
      "the constants' exact values, as quantise() takes them");
}

}  // namespace magfx::python
