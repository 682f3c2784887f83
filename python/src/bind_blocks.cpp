// The models in Python on numpy arrays: a vector-set block (the whole pipeline through
// run_batch, or one unit as the vector sets configure it) and the CORDIC and matrix units by
// their own config.
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "binders.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/matrix.hpp"
#include "magfx/vectors/blocks.hpp"

namespace magfx::python {

namespace {

/// Raw values of `what` checked against `col`: ValueError naming the first one outside.
void check_column(const vectors::column& col, const std::int64_t* v, std::size_t n,
                  const std::string& what) {
  for (std::size_t k = 0; k < n; ++k)
    if (!col.contains(v[k]))
      throw py::value_error(what + "[" + std::to_string(k) + "] = " + std::to_string(v[k]) +
                            " outside " + col.format_text());
}

/// Every input column of `b` from `arrays` (other keys are ignored: a read_vectors dict works),
/// computed through compute_rows (the pipeline: run_batch), every output column back.
py::dict run_block(const vectors::block& b, const py::dict& arrays) {
  const auto& ins = b.inputs();
  const auto& outs = b.outputs();
  const std::size_t stride = ins.size() + outs.size();
  std::vector<py::array_t<std::int64_t>> in;
  for (const auto& c : ins) {
    if (!arrays.contains(c.name)) {
      std::string names;
      for (const auto& k : ins) names += " " + k.name;
      throw py::key_error("missing input column '" + c.name + "' (inputs:" + names + ")");
    }
    in.push_back(integer_array(arrays[py::str(c.name)], c.name));
    if (in.back().size() != in.front().size())
      throw py::value_error(c.name + ": " + std::to_string(in.back().size()) + " values, " +
                            ins.front().name + " has " + std::to_string(in.front().size()));
  }
  const auto n = static_cast<std::size_t>(in.empty() ? 0 : in.front().size());
  std::vector<std::int64_t> rows(n * stride);
  for (std::size_t c = 0; c < ins.size(); ++c) {
    check_column(ins[c], in[c].data(), n, ins[c].name);
    for (std::size_t r = 0; r < n; ++r) rows[r * stride + c] = in[c].data()[r];
  }
  b.compute_rows(rows.data(), n, stride);
  py::dict out;
  std::vector<std::int64_t> v(n);
  for (std::size_t c = 0; c < outs.size(); ++c) {
    for (std::size_t r = 0; r < n; ++r) v[r] = rows[r * stride + ins.size() + c];
    out[py::str(outs[c].name)] = column_array(outs[c], v);
  }
  return out;
}

py::list column_list(const std::vector<vectors::column>& cols) {
  py::list l;
  for (const auto& c : cols) l.append(column_dict(c));
  return l;
}

void bind_block(py::module_& m) {
  using block_ptr = std::unique_ptr<vectors::block>;
  py::class_<vectors::block, block_ptr>(m, "Block",
                                        "A unit of the vector sets: 'pipeline', 'cordic-atan2', "
                                        "'cordic-atan2-small', 'cordic-sincos' or 'matvec'")
      .def(py::init([](const std::string& kind, const fixed::pipeline_spec& spec,
                       const fixed::pipeline_constants& constants, int exhaustive_bits) {
             return vectors::make_block(kind, {spec, constants, exhaustive_bits});
           }),
           py::arg("kind"), py::arg("spec"), py::arg("constants"), py::arg("exhaustive_bits") = 8)
      .def_property_readonly("kind", &vectors::block::kind)
      .def_property_readonly("inputs",
                             [](const vectors::block& b) { return column_list(b.inputs()); })
      .def_property_readonly("outputs",
                             [](const vectors::block& b) { return column_list(b.outputs()); })
      .def("run", &run_block, py::arg("arrays"),
           "dict of input columns (raw integers) -> dict of every output column");
}

/// y[k] = f(k) for k < n into (int64 or uint64) arrays, with the models' range errors as
/// ValueError.
template <class F>
void each(std::size_t n, F f) {
  try {
    for (std::size_t k = 0; k < n; ++k) f(k);
  } catch (const std::out_of_range& e) {
    throw py::value_error(e.what());
  }
}

void check_angles(const py::array_t<std::int64_t>& a, int bits) {
  for (py::ssize_t k = 0; k < a.size(); ++k)
    if (a.data()[k] < 0 || a.data()[k] >= (std::int64_t{1} << bits))
      throw py::value_error("angle[" + std::to_string(k) + "] = " + std::to_string(a.data()[k]) +
                            " is not a " + std::to_string(bits) + "-bit binary angle");
}

fixed::rounding rounding_named(const std::string& text) {
  std::string t = text;
  for (char& c : t) c = c == '-' ? '_' : c;
  if (const auto r = fixed::parse_rounding(t)) return *r;
  throw py::value_error("rounding '" + text + "' is not a rounding mode name (e.g. half_to_even)");
}

void bind_atan2(py::module_& m) {
  using fixed::cordic_atan2;
  py::class_<cordic_atan2>(m, "CordicAtan2", "CORDIC vectoring: binary-angle atan2 and magnitude")
      .def(py::init([](int input_bits, int angle_bits, int iterations, int xy_guard_bits,
                       int angle_guard_bits, const std::string& rounding, bool compensate_gain) {
             return cordic_atan2({input_bits, angle_bits, iterations, xy_guard_bits,
                                  angle_guard_bits, rounding_named(rounding), compensate_gain});
           }),
           py::arg("input_bits"), py::arg("angle_bits"), py::arg("iterations"),
           py::arg("xy_guard_bits"), py::arg("angle_guard_bits"),
           py::arg("rounding") = "half_to_even", py::arg("compensate_gain") = true)
      .def_static(
          "sized",
          [](int input_bits, int angle_bits) {
            return cordic_atan2(fixed::cordic_atan2_config::sized(input_bits, angle_bits));
          },
          py::arg("input_bits"), py::arg("angle_bits"), "the default sizing for these widths")
      .def(
          "__call__",
          [](const cordic_atan2& u, const py::handle& y, const py::handle& x) {
            const auto ya = integer_array(y, "y"), xa = integer_array(x, "x");
            if (ya.size() != xa.size()) throw py::value_error("y and x differ in length");
            const auto n = static_cast<std::size_t>(ya.size());
            py::array_t<std::uint64_t> angle(ya.size());
            py::array_t<std::int64_t> magnitude(ya.size());
            each(n, [&](std::size_t k) {
              const fixed::cordic_atan2_result r = u(ya.data()[k], xa.data()[k]);
              angle.mutable_data()[k] = r.angle;
              magnitude.mutable_data()[k] = r.magnitude;
            });
            return py::make_tuple(angle, magnitude);
          },
          py::arg("y"), py::arg("x"), "(angle, magnitude) arrays of atan2(y, x)");
}

void bind_rotate(py::module_& m) {
  using fixed::cordic_rotate;
  py::class_<cordic_rotate>(m, "CordicRotate", "CORDIC rotation: sin/cos and vector rotation")
      .def(py::init([](int vector_bits, int angle_bits, int iterations, int xy_guard_bits,
                       int angle_guard_bits, const std::string& rounding) {
             return cordic_rotate({vector_bits, angle_bits, iterations, xy_guard_bits,
                                   angle_guard_bits, rounding_named(rounding)});
           }),
           py::arg("vector_bits"), py::arg("angle_bits"), py::arg("iterations"),
           py::arg("xy_guard_bits"), py::arg("angle_guard_bits"),
           py::arg("rounding") = "half_to_even")
      .def(
          "sincos",
          [](const cordic_rotate& u, const py::handle& angle) {
            const auto a = integer_array(angle, "angle");
            check_angles(a, u.config().angle_bits);
            py::array_t<std::int64_t> c(a.size()), s(a.size());
            each(static_cast<std::size_t>(a.size()), [&](std::size_t k) {
              const fixed::cordic_vec2 v = u.sincos(static_cast<std::uint64_t>(a.data()[k]));
              c.mutable_data()[k] = v.x;
              s.mutable_data()[k] = v.y;
            });
            return py::make_tuple(c, s);
          },
          py::arg("angle"), "(cos, sin) arrays, Q2.(vector_bits-2)")
      .def(
          "rotate",
          [](const cordic_rotate& u, const py::handle& x, const py::handle& y,
             const py::handle& angle) {
            const auto xa = integer_array(x, "x"), ya = integer_array(y, "y");
            const auto a = integer_array(angle, "angle");
            if (xa.size() != ya.size() || xa.size() != a.size())
              throw py::value_error("x, y and angle differ in length");
            check_angles(a, u.config().angle_bits);
            py::array_t<std::int64_t> xo(a.size()), yo(a.size());
            each(static_cast<std::size_t>(a.size()), [&](std::size_t k) {
              const fixed::cordic_vec2 v =
                  u.rotate(xa.data()[k], ya.data()[k], static_cast<std::uint64_t>(a.data()[k]));
              xo.mutable_data()[k] = v.x;
              yo.mutable_data()[k] = v.y;
            });
            return py::make_tuple(xo, yo);
          },
          py::arg("x"), py::arg("y"), py::arg("angle"),
          "(x, y) rotated by angle, gain compensated");
}

/// Rows of M (n x 9, or one 9-vector for every row) times rows of x (n x 3).
py::array_t<std::int64_t> matvec_rows(const py::handle& m, const py::handle& x,
                                      const fixed::qformat& m_format,
                                      const fixed::qformat& x_format,
                                      const fixed::qformat& out_format) {
  const fixed::mac_config c{m_format, x_format, out_format, {}};
  if (const std::string e = c.validate(3); !e.empty()) throw py::value_error("matvec: " + e);
  const auto ma = integer_array(m, "m"), xa = integer_array(x, "x");
  if (xa.size() % 3 != 0) throw py::value_error("x: rows of 3 values expected");
  const auto n = static_cast<std::size_t>(xa.size() / 3);
  const bool one_m = ma.size() == 9;
  if (!one_m && static_cast<std::size_t>(ma.size()) != 9 * n)
    throw py::value_error("m: 9 values, or 9 per row of x, expected");
  for (py::ssize_t k = 0; k < ma.size(); ++k)
    if (!m_format.contains(ma.data()[k]))
      throw py::value_error("m[" + std::to_string(k) + "] outside " + m_format.name());
  for (py::ssize_t k = 0; k < xa.size(); ++k)
    if (!x_format.contains(xa.data()[k]))
      throw py::value_error("x[" + std::to_string(k) + "] outside " + x_format.name());
  py::array_t<std::int64_t> y({static_cast<py::ssize_t>(n), py::ssize_t{3}});
  for (std::size_t r = 0; r < n; ++r)
    fixed::matvec(ma.data() + (one_m ? 0 : 9 * r), xa.data() + 3 * r, y.mutable_data() + 3 * r, 3,
                  3, c);
  return y;
}

}  // namespace

void bind_blocks(py::module_& m) {
  bind_block(m);
  bind_atan2(m);
  bind_rotate(m);
  m.def("matvec", &matvec_rows, py::arg("m"), py::arg("x"), py::arg("m_format"),
        py::arg("x_format"), py::arg("out_format"),
        "y = M x per row, exact products and sum, one rounding into out_format");
}

}  // namespace magfx::python
