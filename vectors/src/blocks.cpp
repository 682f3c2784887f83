// The blocks: column layouts and compute() for the pipeline and its units.
#include "magfx/vectors/blocks.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "magfx/fixed/cordic_sizing.hpp"
#include "magfx/fixed/elaborated_spec.hpp"

namespace magfx::vectors {

int block::input_index(const std::string& name) const {
  for (std::size_t i = 0; i < in_.size(); ++i)
    if (in_[i].name == name) return static_cast<int>(i);
  return -1;
}
int block::output_index(const std::string& name) const {
  for (std::size_t i = 0; i < out_.size(); ++i)
    if (out_[i].name == name) return static_cast<int>(i);
  return -1;
}
void block::compute_rows(std::int64_t* rows, std::size_t n, std::size_t stride) const {
  for (std::size_t r = 0; r < n; ++r) compute(rows + r * stride, rows + r * stride + in_.size());
}

namespace {

using fixed::pipeline_spec;
using fixed::qformat;

std::string angle_units(int bits) {
  return "binary angle, 2^" + std::to_string(bits) + " = 360 degrees";
}

column col(std::string name, std::string stage, direction d, int width, int frac, bool is_signed,
           std::string units, std::string description) {
  return {std::move(name),  std::move(stage),      d, width, frac, is_signed,
          std::move(units), std::move(description)};
}
column col(std::string name, std::string stage, direction d, const qformat& f, std::string units,
           std::string description) {
  return col(std::move(name), std::move(stage), d, f.width, f.frac, f.is_signed, std::move(units),
             std::move(description));
}

double lsb_deg(int bits) {
  return 360.0 / std::ldexp(1.0, bits);
}

const char* xyz[3] = {"x", "y", "z"};

// ---------------------------------------------------------------------------------------------
class pipeline_block final : public block {
 public:
  explicit pipeline_block(const block_params& p) : spec_(p.spec), pipe_(p.spec, p.constants) {
    pipe_.attach_telemetry(&telemetry_);
    add_inputs();
    add_field_outputs();
    add_tilt_outputs();
    add_heading_outputs();
  }

  std::string kind() const override { return "pipeline"; }

  void compute(const std::int64_t* in, std::int64_t* out) const override {
    const fixed::pipeline_input pin = pipeline_input_from_row(spec_, in);
    fixed::pipeline_stages st;
    pipe_.centre(pin, st);
    pipe_.calibrate(st);
    pipe_.attitude(pin, st);
    pipe_.tilt(st);
    pipe_.heading(st);
    pipe_.correct(st);
    pipeline_outputs_from_stages(spec_, st, out);
  }

  void compute_rows(std::int64_t* rows, std::size_t n, std::size_t stride) const override {
    const std::size_t nin = in_.size();
    std::vector<fixed::pipeline_input> pin(n);
    for (std::size_t r = 0; r < n; ++r) pin[r] = pipeline_input_from_row(spec_, rows + r * stride);
    std::vector<fixed::pipeline_stages> st(n);
    pipe_.run_batch(pin, st);  // == the stage functions of compute(), telemetry included (tested)
    for (std::size_t r = 0; r < n; ++r)
      pipeline_outputs_from_stages(spec_, st[r], rows + r * stride + nin);
  }

  error_bound bound() const override {
    error_bound b;
    b.output = "heading";
    b.note = "pipeline bound: filled from analysis::analyse() by the caller";
    return b;
  }
  const fixed::overflow_telemetry* telemetry() const override { return &telemetry_; }

 private:
  // The columns in stage order, one method per part of the datapath.
  void add_inputs() {
    const pipeline_spec& s = spec_;
    const auto in = direction::input;
    for (int n = 0; n < s.sensors; ++n) {
      const std::string m = n == 0 ? "mag_" : "mag2_";
      for (const char* a : xyz)
        in_.push_back(col(m + a, "input", in, s.mag_bits, 0, true, "magnetometer counts",
                          "raw reading, sensor " + std::to_string(n + 1) + " body axis " + a +
                              " (x forward, y right, z down)"));
    }
    if (s.attitude == fixed::attitude_source::angles) {
      in_.push_back(col("pitch", "input", in, s.attitude_bits, 0, false,
                        angle_units(s.attitude_bits), "pitch, positive nose up"));
      in_.push_back(col("roll", "input", in, s.attitude_bits, 0, false,
                        angle_units(s.attitude_bits), "roll, positive right wing down"));
    } else {
      for (const char* a : xyz)
        in_.push_back(col(
            std::string("accel_") + a, "input", in, s.accel_bits, 0, true, "accelerometer counts",
            std::string("specific force, body axis ") + a + " (level and at rest: (0, 0, -1 g))"));
    }
  }
  void add_field_outputs() {
    const pipeline_spec& s = spec_;
    const auto out = direction::output;
    const qformat& cf = pipe_.centred_format();
    for (int n = 0; n < s.sensors; ++n) {
      const std::string c = n == 0 ? "centred_" : "centred2_";
      for (const char* a : xyz)
        out_.push_back(col(c + a, "centre", out, cf, "magnetometer counts",
                           std::string("mag * 2^offset.frac - offset (exact), axis ") + a));
    }
    for (const char* a : xyz)
      out_.push_back(col(std::string("calibrated_") + a, "calibrate", out, s.calibrated,
                         "magnetometer counts",
                         std::string("M1 = MR (M - MR0), eq. 7, axis ") + a));
    if (s.attitude == fixed::attitude_source::accelerometer) {
      out_.push_back(col("pitch", "attitude", out, s.attitude_bits, 0, false,
                         angle_units(s.attitude_bits), "pitch = atan2(a_x, -a_z) by CORDIC"));
      out_.push_back(col("roll", "attitude", out, s.attitude_bits, 0, false,
                         angle_units(s.attitude_bits),
                         "roll = atan2(-a_y, |(a_x, a_z)|) by CORDIC"));
      out_.push_back(col("attitude_magnitude", "attitude", out,
                         pipe_.elaborated().attitude_magnitude_bits, 0, true,
                         "accelerometer counts",
                         "r = |(a_x, -a_z)|, the pitch CORDIC's gain-compensated magnitude"));
    }
  }
  void add_tilt_outputs() {
    const pipeline_spec& s = spec_;
    const auto out = direction::output;
    if (s.tilt == fixed::tilt_form::eq5_sincos) {
      const std::string u =
          "Q" + std::to_string(s.trig.int_bits()) + "." + std::to_string(s.trig.frac);
      out_.push_back(col("cos_pitch", "tilt", out, s.trig, u, "CORDIC cos(pitch)"));
      out_.push_back(col("sin_pitch", "tilt", out, s.trig, u, "CORDIC sin(pitch)"));
      out_.push_back(col("cos_roll", "tilt", out, s.trig, u, "CORDIC cos(roll)"));
      out_.push_back(col("sin_roll", "tilt", out, s.trig, u, "CORDIC sin(roll)"));
      const std::string pu = "Q" + std::to_string(s.trig_product.int_bits()) + "." +
                             std::to_string(s.trig_product.frac);
      out_.push_back(col("sin_roll_sin_pitch", "tilt", out, s.trig_product, pu,
                         "rq(sin_roll * sin_pitch, trig_product)"));
      out_.push_back(col("sin_roll_cos_pitch", "tilt", out, s.trig_product, pu,
                         "rq(sin_roll * cos_pitch, trig_product)"));
    } else {
      const fixed::elaborated_spec& e = pipe_.elaborated();
      out_.push_back(col("rotated_x", "tilt", out, e.pitch_rotated_bits, s.calibrated.frac, true,
                         "magnetometer counts",
                         "x after the pitch rotation R(-pitch)(M1x, M1z): Mx2 before rq"));
      out_.push_back(col("rotated_z", "tilt", out, e.pitch_rotated_bits, s.calibrated.frac, true,
                         "magnetometer counts", "z after the pitch rotation R(-pitch)(M1x, M1z)"));
      out_.push_back(col("rolled_y", "tilt", out, e.roll_rotated_bits, s.calibrated.frac, true,
                         "magnetometer counts",
                         "x after the roll rotation R(roll)(M1y, z'): My2 before rq"));
    }
    out_.push_back(col("level_x", "tilt", out, s.level, "magnetometer counts", "Mx2, eq. 5"));
    out_.push_back(col("level_y", "tilt", out, s.level, "magnetometer counts", "My2, eq. 5"));
  }
  void add_heading_outputs() {
    const pipeline_spec& s = spec_;
    const auto out = direction::output;
    out_.push_back(col("magnetic_heading", "heading", out, s.heading_bits, 0, false,
                       angle_units(s.heading_bits),
                       "CK = atan2(-My2, Mx2), eq. 6, clockwise from north"));
    if (s.deviation) {
      const std::string u = "Q2." + std::to_string(s.deviation_trig.frac);
      out_.push_back(col("cos_heading", "correct", out, s.deviation_trig, u, "CORDIC cos(CK)"));
      out_.push_back(col("sin_heading", "correct", out, s.deviation_trig, u, "CORDIC sin(CK)"));
      out_.push_back(
          col("cos_2heading", "correct", out, s.deviation_trig, u, "CORDIC cos(2 CK mod turn)"));
      out_.push_back(
          col("sin_2heading", "correct", out, s.deviation_trig, u, "CORDIC sin(2 CK mod turn)"));
    }
    out_.push_back(col("correction", "correct", out, pipe_.elaborated().vector_correction_bits, 0,
                       true, "heading LSBs", "round(Delta(CK) + declination), eq. 4"));
    out_.push_back(col("heading", "output", out, s.heading_bits, 0, false,
                       angle_units(s.heading_bits),
                       "CK + correction mod 2^heading_bits, [0, 360)"));
    out_.push_back(col("status", "output", out, fixed::status_word_bits, 0, false, "flags",
                       "status word: bit 0 calibrated, 1 trig, 2 level, 3 correction clipped, 4 "
                       "weak horizontal field, 5 acceleration out of window, 6 input at rail "
                       "(docs/status.md)"));
  }

  pipeline_spec spec_;
  fixed::overflow_telemetry telemetry_;
  fixed::heading_pipeline pipe_;
};

// ---------------------------------------------------------------------------------------------
/// The spec's heading unit (inputs level.width bits), or a narrow copy of it for exhaustive sets.
class atan2_block final : public block {
 public:
  atan2_block(const pipeline_spec& s, int input_bits, std::string kind_name)
      : kind_(std::move(kind_name)), unit_(config(s, input_bits)) {
    const auto& c = unit_.config();
    const auto in = direction::input, out = direction::output;
    in_.push_back(col("y", "input", in, c.input_bits, 0, true, "input units", "atan2 y input"));
    in_.push_back(col("x", "input", in, c.input_bits, 0, true, "input units", "atan2 x input"));
    out_.push_back(col("angle", "atan2", out, c.angle_bits, 0, false, angle_units(c.angle_bits),
                       "atan2(y, x) counter-clockwise from +x, 0 for (0, 0)"));
    out_.push_back(col("magnitude", "atan2", out, c.magnitude_bits(), 0, false, "input units x K_n",
                       "final x register without gain compensation: K_n |(x, y)| rounded"));
  }
  static fixed::cordic_atan2_config config(const pipeline_spec& s, int input_bits) {
    fixed::cordic_atan2_config c = fixed::elaborated_spec(s).heading_atan2;
    c.input_bits = input_bits;
    return c;
  }
  std::string kind() const override { return kind_; }
  void compute(const std::int64_t* in, std::int64_t* out) const override {
    const fixed::cordic_atan2_result r = unit_(in[0], in[1]);
    out[0] = static_cast<std::int64_t>(r.angle);
    out[1] = r.magnitude;
  }
  error_bound bound() const override {
    const auto& c = unit_.config();
    error_bound b;
    b.known = true;
    b.output = "angle";
    const double m = std::ldexp(1.0, c.input_bits / 2);
    b.lsb = fixed::cordic_atan2_error_bound_lsb(c.angle_bits, c.iterations, c.xy_guard_bits,
                                                c.angle_guard_bits, c.final_rounding, m);
    b.degrees = b.lsb * lsb_deg(c.angle_bits);
    b.source = "fixed::cordic_atan2_error_bound_lsb (docs/cordic.md)";
    b.note = "for |(x, y)| >= 2^" + std::to_string(c.input_bits / 2) +
             "; shorter vectors have a larger path term, (0, 0) gives 0 by definition";
    return b;
  }

 private:
  std::string kind_;
  fixed::cordic_atan2 unit_;
};

// ---------------------------------------------------------------------------------------------
/// The spec's tilt sin/cos unit: attitude_bits angle in, Q2.(trig.width-2) cos and sin out.
class sincos_block final : public block {
 public:
  explicit sincos_block(const pipeline_spec& s) : unit_(config(s)) {
    const auto& c = unit_.config();
    const std::string u = "Q2." + std::to_string(c.sincos_frac_bits());
    in_.push_back(col("angle", "input", direction::input, c.angle_bits, 0, false,
                      angle_units(c.angle_bits), "rotation angle"));
    out_.push_back(col("cos", "sincos", direction::output, c.vector_bits, c.sincos_frac_bits(),
                       true, u, "CORDIC cos(angle)"));
    out_.push_back(col("sin", "sincos", direction::output, c.vector_bits, c.sincos_frac_bits(),
                       true, u, "CORDIC sin(angle)"));
  }
  static fixed::cordic_rotate_config config(const pipeline_spec& s) {
    return fixed::elaborated_spec(s).tilt_sincos;
  }
  std::string kind() const override { return "cordic-sincos"; }
  void compute(const std::int64_t* in, std::int64_t* out) const override {
    const fixed::cordic_vec2 v = unit_.sincos(static_cast<std::uint64_t>(in[0]));
    out[0] = v.x;
    out[1] = v.y;
  }
  error_bound bound() const override {
    const auto& c = unit_.config();
    error_bound b;
    b.known = true;
    b.output = "cos, sin";
    b.lsb = unit_.error_bound_lsb(std::ldexp(1.0, c.sincos_frac_bits()));
    b.source = "fixed::cordic_rotate::error_bound_lsb(2^(B-2)) (docs/cordic.md)";
    b.note = "per component, in Q2." + std::to_string(c.sincos_frac_bits()) + " LSB";
    return b;
  }

 private:
  fixed::cordic_rotate unit_;
};

// ---------------------------------------------------------------------------------------------
/// The calibration matrix x vector of the spec (single sensor): matrix and centred vector both
/// per record, so the unit is exercised over its whole input space.
class matvec_block final : public block {
 public:
  explicit matvec_block(const block_params& p) : spec_(p.spec) {
    const fixed::heading_pipeline pipe(p.spec, p.constants);  // checks the constants too
    const qformat cf = pipe.elaborated().centred;
    mac_ = {p.spec.matrix, cf, p.spec.calibrated, p.spec.matrix_accumulation};
    if (const std::string e = mac_.validate(3); !e.empty())
      throw std::invalid_argument("matvec: " + e);
    const std::string mu =
        "Q" + std::to_string(p.spec.matrix.int_bits()) + "." + std::to_string(p.spec.matrix.frac);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        in_.push_back(
            col(std::string("m").append(std::to_string(r)).append(std::to_string(c)), "input",
                direction::input, p.spec.matrix, mu,
                "matrix coefficient row " + std::to_string(r) + " column " + std::to_string(c)));
    for (const char* a : xyz)
      in_.push_back(col(std::string("v_") + a, "input", direction::input, cf, "magnetometer counts",
                        std::string("centred reading, axis ") + a));
    for (const char* a : xyz)
      out_.push_back(col(std::string("out_") + a, "matvec", direction::output, p.spec.calibrated,
                         "magnetometer counts",
                         std::string("rq(sum_j m_ij v_j, calibrated), axis ") + a));
  }
  std::string kind() const override { return "matvec"; }
  void compute(const std::int64_t* in, std::int64_t* out) const override {
    fixed::matvec(in, in + 9, out, 3, 3, mac_);
  }
  error_bound bound() const override {
    error_bound b;
    b.known = true;
    b.output = "out_x, out_y, out_z";
    const bool trunc = mac_.out.round == fixed::rounding::trunc_to_neg_inf ||
                       mac_.out.round == fixed::rounding::trunc_to_zero;
    b.lsb = mac_.acc.round_products ? (trunc ? 1.0 : 0.5) * 4.0 : (trunc ? 1.0 : 0.5);
    b.source = mac_.acc.round_products ? "three product roundings and the output rounding"
                                       : "exact products and sum, one output rounding";
    b.note = "in calibrated LSB, when no saturation occurs";
    return b;
  }

 private:
  pipeline_spec spec_;
  fixed::mac_config mac_;
};

}  // namespace

void pipeline_outputs_from_stages(const pipeline_spec& spec_, const fixed::pipeline_stages& st,
                                  std::int64_t* out) {
  std::size_t k = 0;
  for (int n = 0; n < spec_.sensors; ++n)
    for (std::size_t i = 0; i < 3; ++i) out[k++] = st.centred[static_cast<std::size_t>(n)][i];
  for (std::size_t i = 0; i < 3; ++i) out[k++] = st.calibrated[i];
  if (spec_.attitude == fixed::attitude_source::accelerometer) {
    out[k++] = static_cast<std::int64_t>(st.pitch);
    out[k++] = static_cast<std::int64_t>(st.roll);
    out[k++] = st.attitude_magnitude;
  }
  if (spec_.tilt == fixed::tilt_form::eq5_sincos) {
    out[k++] = st.cos_pitch;
    out[k++] = st.sin_pitch;
    out[k++] = st.cos_roll;
    out[k++] = st.sin_roll;
    out[k++] = st.sin_roll_sin_pitch;
    out[k++] = st.sin_roll_cos_pitch;
  } else {
    out[k++] = st.rotated_x;
    out[k++] = st.rotated_z;
    out[k++] = st.rolled_y;
  }
  out[k++] = st.level_x;
  out[k++] = st.level_y;
  out[k++] = static_cast<std::int64_t>(st.magnetic_heading);
  if (spec_.deviation) {
    out[k++] = st.cos_heading;
    out[k++] = st.sin_heading;
    out[k++] = st.cos_2heading;
    out[k++] = st.sin_2heading;
  }
  out[k++] = st.correction;
  out[k++] = static_cast<std::int64_t>(st.heading);
  out[k++] = st.status;
}

fixed::pipeline_input pipeline_input_from_row(const pipeline_spec& s, const std::int64_t* row) {
  fixed::pipeline_input in;
  std::size_t k = 0;
  for (int n = 0; n < s.sensors; ++n)
    for (std::size_t i = 0; i < 3; ++i) in.mag[static_cast<std::size_t>(n)][i] = row[k++];
  if (s.attitude == fixed::attitude_source::angles) {
    in.pitch = static_cast<std::uint64_t>(row[k++]);
    in.roll = static_cast<std::uint64_t>(row[k++]);
  } else {
    for (std::size_t i = 0; i < 3; ++i) in.accel[i] = row[k++];
  }
  return in;
}

std::unique_ptr<block> make_block(const std::string& kind, const block_params& p) {
  if (kind == "pipeline") return std::make_unique<pipeline_block>(p);
  if (kind == "cordic-atan2")
    return std::make_unique<atan2_block>(p.spec, p.spec.level.width, kind);
  if (kind == "cordic-atan2-small") {
    if (p.exhaustive_bits < 2 || p.exhaustive_bits > 12)
      throw std::invalid_argument("--bits = " + std::to_string(p.exhaustive_bits) +
                                  " is outside 2..12 (2^(2 bits) records)");
    return std::make_unique<atan2_block>(p.spec, p.exhaustive_bits, kind);
  }
  if (kind == "cordic-sincos") return std::make_unique<sincos_block>(p.spec);
  if (kind == "matvec") {
    if (p.spec.sensors != 1)
      throw std::invalid_argument("matvec: the block is the single-sensor 3x3 unit (spec has " +
                                  std::to_string(p.spec.sensors) + " sensors)");
    return std::make_unique<matvec_block>(p);
  }
  throw std::invalid_argument("unknown block '" + kind + "'");
}

}  // namespace magfx::vectors
