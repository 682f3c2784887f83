// The Python module magfx._magfx (wrapped by magfx/__init__.py): the bit-exact models, vector
// sets and analysis of magfx on numpy arrays. docs/python.md is the user's guide.
#include <stdexcept>
#include <string>

#include "binders.hpp"
#include "magfx/fixed/pipeline_spec.hpp"

namespace magfx::python {

py::array_t<std::int64_t> integer_array(const py::handle& values, const std::string& what) {
  py::array a = py::array::ensure(values);
  if (!a) throw py::type_error(what + ": not convertible to a numpy array");
  const char kind = a.dtype().kind();
  if (kind != 'i' && kind != 'u')
    throw py::type_error(what + ": integer raw values expected, got dtype " +
                         std::string(py::str(a.dtype())));
  return py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(
      a.reshape({a.size()}));
}

py::array column_array(const vectors::column& col, const std::vector<std::int64_t>& values) {
  const auto n = static_cast<py::ssize_t>(values.size());
  if (col.is_signed) {
    py::array_t<std::int64_t> out(n);
    std::copy(values.begin(), values.end(), out.mutable_data());
    return out;
  }
  py::array_t<std::uint64_t> out(n);
  auto* p = out.mutable_data();
  for (std::size_t k = 0; k < values.size(); ++k) p[k] = static_cast<std::uint64_t>(values[k]);
  return out;
}

py::dict column_dict(const vectors::column& col) {
  py::dict d;
  d["name"] = col.name;
  d["stage"] = col.stage;
  d["direction"] = col.dir == vectors::direction::input ? "input" : "output";
  d["width"] = col.width;
  d["frac"] = col.frac;
  d["signed"] = col.is_signed;
  d["units"] = col.units;
  d["description"] = col.description;
  return d;
}

}  // namespace magfx::python

PYBIND11_MODULE(_magfx, m) {
  using namespace magfx::python;
  m.doc() = "magfx: bit-exact fixed-point models of a magnetometer heading pipeline";
  // A spec that does not hold together is a ValueError naming the field, as any invalid_argument.
  py::register_exception<magfx::fixed::spec_error>(m, "SpecError", PyExc_ValueError);
  bind_spec(m);
  bind_blocks(m);
  bind_vectors(m);
  bind_analysis(m);
}
