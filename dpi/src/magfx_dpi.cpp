// The extern "C" boundary of libmagfx_dpi.so (magfx/dpi/magfx_dpi.h): every function catches
// everything, records the message for magfx_dpi_last_error() and returns a status, so a wrong
// argument in a simulation is reported, never an abort.
#include "magfx/dpi/magfx_dpi.h"

#include <cstdint>
#include <exception>
#include <string>
#include <type_traits>

#include "dpi_objects.hpp"

namespace {

using namespace magfx;
using dpi::dpi_object;

thread_local std::string last_error;  // per thread, as errno: a simulator may run threads

/// Runs f(); on any exception records "function: what" and returns `on_error`.
template <class F, class R = std::invoke_result_t<F>>
R guarded(const char* function, R on_error, F f) noexcept {
  try {
    return f();
  } catch (const std::exception& e) {
    last_error = std::string(function) + ": " + e.what();
  } catch (...) {
    last_error = std::string(function) + ": unknown error";
  }
  return on_error;
}

/// The object of kind T behind `handle`; throws naming the argument if null or of another kind.
template <class T>
T& object(void* handle, const char* kind) {
  if (handle == nullptr) throw std::invalid_argument(std::string(kind) + " handle is null");
  auto* o = dynamic_cast<T*>(static_cast<dpi_object*>(handle));
  if (o == nullptr)
    throw std::invalid_argument(std::string("handle is not a ") + kind + " (wrong create call?)");
  return *o;
}

/// Stores a new object into *out (which must not be null).
template <class T, class... A>
int create(void** out, A&&... args) {
  if (out == nullptr) throw std::invalid_argument("output handle pointer is null");
  *out = nullptr;
  *out = static_cast<dpi_object*>(new T(std::forward<A>(args)...));
  return MAGFX_DPI_OK;
}

/// Throws naming the argument if a pointer argument is null.
template <class P>
void require_pointer(P* p, const char* name) {
  if (p == nullptr) throw std::invalid_argument(std::string(name) + " is null");
}

std::string text(const char* s) {
  return s == nullptr ? std::string() : std::string(s);
}

const vectors::column& column_at(const std::vector<vectors::column>& cols, int index,
                                 const char* which) {
  if (index < 0 || static_cast<std::size_t>(index) >= cols.size())
    throw std::out_of_range(std::string(which) + " index " + std::to_string(index) +
                            " outside 0.." + std::to_string(static_cast<int>(cols.size()) - 1));
  return cols[static_cast<std::size_t>(index)];
}

const std::vector<vectors::column>& inputs(void* m) {
  return object<dpi::model>(m, "model").columns().inputs();
}
const std::vector<vectors::column>& outputs(void* m) {
  return object<dpi::model>(m, "model").columns().outputs();
}

int index_of(const std::vector<vectors::column>& cols, const char* name, const char* which) {
  const std::string n = text(name);
  for (std::size_t i = 0; i < cols.size(); ++i)
    if (cols[i].name == n) return static_cast<int>(i);
  std::string all;
  for (const auto& c : cols) all += (all.empty() ? "" : ", ") + c.name;
  throw std::invalid_argument("no " + std::string(which) + " column '" + n + "' (" + all + ")");
}

}  // namespace

extern "C" {

const char* magfx_dpi_last_error(void) {
  return last_error.c_str();
}

const char* magfx_dpi_version(void) {
  return MAGFX_DPI_VERSION;
}

void magfx_dpi_destroy(void* handle) {
  delete static_cast<dpi_object*>(handle);
}

int magfx_dpi_model_create(const char* spec, const char* calib_json, const char* deviation_json,
                           double declination_deg, void** model) {
  return guarded("magfx_dpi_model_create", MAGFX_DPI_ERROR, [&] {
    return create<dpi::model>(model, text(spec), text(calib_json), text(deviation_json),
                              declination_deg);
  });
}

int magfx_dpi_model_input_count(void* model) {
  return guarded("magfx_dpi_model_input_count", -1,
                 [&] { return static_cast<int>(inputs(model).size()); });
}
int magfx_dpi_model_output_count(void* model) {
  return guarded("magfx_dpi_model_output_count", -1,
                 [&] { return static_cast<int>(outputs(model).size()); });
}
const char* magfx_dpi_model_input_name(void* model, int index) {
  return guarded("magfx_dpi_model_input_name", "",
                 [&] { return column_at(inputs(model), index, "input").name.c_str(); });
}
const char* magfx_dpi_model_output_name(void* model, int index) {
  return guarded("magfx_dpi_model_output_name", "",
                 [&] { return column_at(outputs(model), index, "output").name.c_str(); });
}
int magfx_dpi_model_input_index(void* model, const char* name) {
  return guarded("magfx_dpi_model_input_index", -1,
                 [&] { return index_of(inputs(model), name, "input"); });
}
int magfx_dpi_model_output_index(void* model, const char* name) {
  return guarded("magfx_dpi_model_output_index", -1,
                 [&] { return index_of(outputs(model), name, "output"); });
}
int magfx_dpi_model_input_width(void* model, int index) {
  return guarded("magfx_dpi_model_input_width", -1,
                 [&] { return column_at(inputs(model), index, "input").width; });
}
int magfx_dpi_model_output_width(void* model, int index) {
  return guarded("magfx_dpi_model_output_width", -1,
                 [&] { return column_at(outputs(model), index, "output").width; });
}
int magfx_dpi_model_output_signed(void* model, int index) {
  return guarded("magfx_dpi_model_output_signed", -1, [&] {
    return static_cast<int>(column_at(outputs(model), index, "output").is_signed);
  });
}

int magfx_dpi_model_constant(void* model, const char* port, long long* value) {
  return guarded("magfx_dpi_model_constant", MAGFX_DPI_ERROR, [&] {
    require_pointer(value, "value");
    *value = object<dpi::model>(model, "model").constant(text(port));
    return MAGFX_DPI_OK;
  });
}

int magfx_dpi_model_run(void* model, const long long* in, long long* out) {
  static_assert(sizeof(long long) == sizeof(std::int64_t));
  return guarded("magfx_dpi_model_run", MAGFX_DPI_ERROR, [&] {
    require_pointer(in, "in");
    require_pointer(out, "out");
    const dpi::model& m = object<dpi::model>(model, "model");
    std::int64_t i64[MAGFX_DPI_MAX_COLUMNS] = {}, o64[MAGFX_DPI_MAX_COLUMNS] = {};
    const std::size_t ni = m.columns().inputs().size(), no = m.columns().outputs().size();
    for (std::size_t k = 0; k < ni; ++k) i64[k] = in[k];
    m.run(i64, o64);
    for (std::size_t k = 0; k < no; ++k) out[k] = o64[k];
    return MAGFX_DPI_OK;
  });
}

int magfx_dpi_atan2_create(int input_bits, int angle_bits, int iterations, int xy_guard_bits,
                           int angle_guard_bits, const char* rounding, int compensate_gain,
                           void** unit) {
  return guarded("magfx_dpi_atan2_create", MAGFX_DPI_ERROR, [&] {
    const fixed::cordic_atan2_config c{input_bits,          angle_bits,
                                       iterations,          xy_guard_bits,
                                       angle_guard_bits,    dpi::rounding_named(text(rounding)),
                                       compensate_gain != 0};
    return create<dpi::atan2_unit>(unit, c);
  });
}

int magfx_dpi_atan2(void* unit, long long y, long long x, long long* angle, long long* magnitude) {
  return guarded("magfx_dpi_atan2", MAGFX_DPI_ERROR, [&] {
    require_pointer(angle, "angle");
    require_pointer(magnitude, "magnitude");
    const fixed::cordic_atan2_result r =
        object<dpi::atan2_unit>(unit, "cordic atan2 unit").unit(y, x);
    *angle = static_cast<long long>(r.angle);
    *magnitude = r.magnitude;
    return MAGFX_DPI_OK;
  });
}

int magfx_dpi_rotate_create(int vector_bits, int angle_bits, int iterations, int xy_guard_bits,
                            int angle_guard_bits, const char* rounding, void** unit) {
  return guarded("magfx_dpi_rotate_create", MAGFX_DPI_ERROR, [&] {
    const fixed::cordic_rotate_config c{vector_bits,      angle_bits,
                                        iterations,       xy_guard_bits,
                                        angle_guard_bits, dpi::rounding_named(text(rounding))};
    return create<dpi::rotate_unit>(unit, c);
  });
}

int magfx_dpi_sincos(void* unit, long long angle, long long* cos_out, long long* sin_out) {
  return guarded("magfx_dpi_sincos", MAGFX_DPI_ERROR, [&] {
    require_pointer(cos_out, "cos_out");
    require_pointer(sin_out, "sin_out");
    const dpi::rotate_unit& u = object<dpi::rotate_unit>(unit, "cordic rotate unit");
    u.check_angle(angle);
    const fixed::cordic_vec2 v = u.unit.sincos(static_cast<std::uint64_t>(angle));
    *cos_out = v.x;
    *sin_out = v.y;
    return MAGFX_DPI_OK;
  });
}

int magfx_dpi_rotate(void* unit, long long x, long long y, long long angle, long long* x_out,
                     long long* y_out) {
  return guarded("magfx_dpi_rotate", MAGFX_DPI_ERROR, [&] {
    require_pointer(x_out, "x_out");
    require_pointer(y_out, "y_out");
    const dpi::rotate_unit& u = object<dpi::rotate_unit>(unit, "cordic rotate unit");
    u.check_angle(angle);
    const fixed::cordic_vec2 v = u.unit.rotate(x, y, static_cast<std::uint64_t>(angle));
    *x_out = v.x;
    *y_out = v.y;
    return MAGFX_DPI_OK;
  });
}

int magfx_dpi_matvec_create(int m_width, int m_frac, int x_width, int x_frac, int out_width,
                            int out_frac, const char* rounding, const char* overflow, void** unit) {
  return guarded("magfx_dpi_matvec_create", MAGFX_DPI_ERROR, [&] {
    const fixed::qformat m{m_width, m_frac, true};
    const fixed::qformat x{x_width, x_frac, true};
    const fixed::qformat y{out_width, out_frac, true, dpi::rounding_named(text(rounding)),
                           dpi::overflow_named(text(overflow))};
    return create<dpi::matvec_unit>(unit, fixed::mac_config{m, x, y, {}});
  });
}

int magfx_dpi_matvec(void* unit, const long long* m, const long long* x, long long* y) {
  return guarded("magfx_dpi_matvec", MAGFX_DPI_ERROR, [&] {
    require_pointer(m, "m");
    require_pointer(x, "x");
    require_pointer(y, "y");
    const dpi::matvec_unit& u = object<dpi::matvec_unit>(unit, "matvec unit");
    std::int64_t m64[9], x64[3], y64[3];
    for (int i = 0; i < 9; ++i) m64[i] = m[i];
    for (int i = 0; i < 3; ++i) x64[i] = x[i];
    u.check(m64, x64);
    fixed::matvec(m64, x64, y64, 3, 3, u.config);
    for (int i = 0; i < 3; ++i) y[i] = y64[i];
    return MAGFX_DPI_OK;
  });
}

}  // extern "C"
