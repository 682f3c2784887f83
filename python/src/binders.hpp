// The pieces of the Python module magfx._magfx, one binder per concept (module.cpp calls them),
// and the numpy conversions they share.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <string>
#include <vector>

#include "magfx/vectors/column.hpp"

namespace magfx::python {

namespace py = pybind11;

void bind_spec(py::module_& m);     // Spec, QFormat, Constants, quantisation
void bind_blocks(py::module_& m);   // Block (pipeline and units), CordicAtan2, CordicRotate, matvec
void bind_vectors(py::module_& m);  // read_vectors, read_manifest
void bind_analysis(py::module_& m);  // budget, cross_check

/// A 1-D int64 copy of an integer numpy array (or sequence); TypeError naming `what` for floats,
/// booleans or anything else that is not integral.
py::array_t<std::int64_t> integer_array(const py::handle& values, const std::string& what);

/// A numpy array of the raw values of `col`: int64 if the column is signed, uint64 if not.
py::array column_array(const vectors::column& col, const std::vector<std::int64_t>& values);

/// The column's description as a dict (name, stage, direction, width, frac, signed, units,
/// description).
py::dict column_dict(const vectors::column& col);

}  // namespace magfx::python
