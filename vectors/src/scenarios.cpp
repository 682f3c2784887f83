// The scenarios: random envelope, heading sweep, corners, replay, and the block-level sets.
#include "magfx/vectors/scenarios.hpp"

#include <algorithm>
#include <stdexcept>

#include "magfx/fixed/binary_angle.hpp"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/vectors/reading_synthesis.hpp"
#include "magfx/vectors/start_value.hpp"

namespace magfx::vectors {

namespace {

using fixed::attitude_source;
using fixed::pipeline_spec;
using raw3 = std::array<std::int64_t, 3>;

std::uint32_t deg32(std::int64_t d) {  // whole degrees as a 32-bit binary angle
  return static_cast<std::uint32_t>(degrees_to_angle(d, 1, 32));
}

/// Writes pipeline input rows: magnetometer counts per sensor, then the attitude as angles or as
/// accelerometer counts, from 32-bit pitch and roll.
class pipeline_rows {
 public:
  pipeline_rows(const block_params& p) : spec_(p.spec), synth_(p.spec, p.constants) {}
  const pipeline_spec& spec() const { return spec_; }
  const reading_synth& synth() const { return synth_; }

  /// The attitude the inputs can carry: angle specs round 32-bit angles to attitude_bits.
  std::uint32_t representable(std::uint32_t a) const {
    if (spec_.attitude != attitude_source::angles) return a;
    const int drop = 32 - spec_.attitude_bits;
    const std::uint64_t r = ((std::uint64_t{a} + (std::uint64_t{1} << (drop - 1))) >> drop) << drop;
    return static_cast<std::uint32_t>(r);
  }
  /// Raw rows for a given body field (2^-frac counts) at an attitude.
  void field_row(std::int64_t* row, const raw3& body, std::uint32_t pitch,
                 std::uint32_t roll) const {
    std::array<raw3, 2> raw{};
    for (int n = 0; n < spec_.sensors; ++n)
      raw[static_cast<std::size_t>(n)] = synth_.raw_for(body, n);
    raw_row(row, raw, pitch, roll);
  }
  /// A full situation: field strength, inclination, heading, pitch, roll (all 32-bit angles).
  void situation_row(std::int64_t* row, std::int64_t field, std::uint32_t incl, std::uint32_t psi,
                     std::uint32_t pitch, std::uint32_t roll) const {
    pitch = representable(pitch);
    roll = representable(roll);
    field_row(row, synth_.body_field(field, incl, psi, pitch, roll), pitch, roll);
  }
  /// Given raw readings and a 32-bit attitude (accelerometer counts synthesised if needed).
  void raw_row(std::int64_t* row, const std::array<raw3, 2>& raw, std::uint32_t pitch,
               std::uint32_t roll) const {
    std::size_t k = 0;
    for (int n = 0; n < spec_.sensors; ++n)
      for (std::size_t i = 0; i < 3; ++i) row[k++] = raw[static_cast<std::size_t>(n)][i];
    if (spec_.attitude == attitude_source::angles) {
      const int drop = 32 - spec_.attitude_bits;
      row[k++] = static_cast<std::int64_t>(representable(pitch) >> drop);
      row[k++] = static_cast<std::int64_t>(representable(roll) >> drop);
    } else {
      for (const std::int64_t a : synth_.accel_for(pitch, roll)) row[k++] = a;
    }
  }
  /// Field strength in 2^-frac counts for `counts16` counts of a 16-bit magnetometer.
  std::int64_t field16(std::int64_t counts16) const {
    return (counts16 << (synth_.field_frac() + spec_.mag_bits)) >> 16;
  }

 private:
  pipeline_spec spec_;
  reading_synth synth_;
};

// --- directed start-value records -----------------------------------------------------------
/// Seeded candidates tried for the start-value records; every shipped spec needs far fewer.
constexpr std::uint64_t start_value_candidates = 1U << 16;
constexpr std::uint64_t start_value_seed = 0x57a27;

/// Records that make a pipeline set sensitive to every sin/cos start-value rule of its spec
/// (start_value.hpp): candidates over the random envelope's attitudes at an ordinary field, each
/// kept when it exposes a rule no earlier one did, until all are seen (at most 4 records).
class start_value_records {
 public:
  start_value_records(const block_params& p, const pipeline_rows& rows, std::size_t width)
      : width_(width) {
    const fixed::heading_pipeline pipe(p.spec, p.constants);
    const unsigned all = start_value_rules(pipe);
    const std::int64_t att_lim = (std::int64_t{1} << 32) / 6;
    std::vector<std::int64_t> row(width);
    unsigned seen = 0;
    for (std::uint64_t j = 0; seen != all && j < start_value_candidates; ++j) {
      counter_rng r(start_value_seed, j);
      const auto psi = static_cast<std::uint32_t>(r.next());
      const auto pitch = static_cast<std::uint32_t>(r.uniform(-att_lim, att_lim));
      const auto roll = static_cast<std::uint32_t>(r.uniform(-att_lim, att_lim));
      rows.situation_row(row.data(), rows.field16(8192), deg32(60), psi, pitch, roll);
      const unsigned now =
          start_value_rules_seen(pipe, pipe.run(pipeline_input_from_row(p.spec, row.data())));
      if ((now & ~seen) == 0U) continue;
      seen |= now;
      rows_.insert(rows_.end(), row.begin(), row.end());
    }
  }
  [[nodiscard]] std::uint64_t count() const { return rows_.size() / width_; }
  /// Record k of the directed list into `row`; false (row untouched) when k is past its end.
  bool fill(std::uint64_t k, std::int64_t* row) const {
    if (k >= count()) return false;
    std::copy_n(rows_.begin() + static_cast<std::ptrdiff_t>(k * width_), width_, row);
    return true;
  }

 private:
  std::size_t width_;
  std::vector<std::int64_t> rows_;
};

// --- random over the operating envelope ----------------------------------------------------
class random_scenario final : public scenario {
 public:
  random_scenario(const block_params& p, const block& b, std::uint64_t seed)
      : rows_(p), directed_(p, rows_, b.inputs().size()), seed_(seed) {}
  void inputs(std::uint64_t k, std::uint64_t, std::int64_t* row) const override {
    if (directed_.fill(k, row)) return;  // the first records: the start-value ones
    counter_rng r(seed_, k);
    const std::int64_t field = r.uniform(rows_.field16(300), rows_.field16(30000));
    const std::int64_t incl_lim = (std::int64_t{75} << 32) / 360,
                       att_lim = (std::int64_t{1} << 32) / 6;
    const auto incl = static_cast<std::uint32_t>(r.uniform(-incl_lim, incl_lim));
    const auto psi = static_cast<std::uint32_t>(r.next());
    const auto pitch = static_cast<std::uint32_t>(r.uniform(-att_lim, att_lim));
    const auto roll = static_cast<std::uint32_t>(r.uniform(-att_lim, att_lim));
    rows_.situation_row(row, field, incl, psi, pitch, roll);
  }

 private:
  pipeline_rows rows_;
  start_value_records directed_;
  std::uint64_t seed_;
};

// --- fine heading sweep at several attitudes -----------------------------------------------
class sweep_scenario final : public scenario {
 public:
  sweep_scenario(const block_params& p, const block& b)
      : rows_(p), directed_(p, rows_, b.inputs().size()) {}
  void inputs(std::uint64_t k, std::uint64_t total, std::int64_t* row) const override {
    if (directed_.fill(k, row)) return;  // the first records: the start-value ones
    static constexpr std::array<std::array<int, 2>, 9> attitudes{
        {{0, 0}, {30, 0}, {-30, 0}, {0, 30}, {0, -30}, {45, 45}, {-45, -45}, {60, -20}, {-20, 60}}};
    const std::uint64_t per = (total + attitudes.size() - 1) / attitudes.size();
    const auto& a = attitudes[static_cast<std::size_t>(k / per)];
    const auto psi = static_cast<std::uint32_t>((static_cast<fixed::u128>(k % per) << 32) / per);
    rows_.situation_row(row, rows_.field16(8192), deg32(60), psi, deg32(a[0]), deg32(a[1]));
  }

 private:
  pipeline_rows rows_;
  start_value_records directed_;
};

/// Scenarios whose records are listed up front.
class listed_scenario : public scenario {
 public:
  std::optional<std::uint64_t> natural_count() const override { return rows_.size() / width_; }
  void inputs(std::uint64_t k, std::uint64_t, std::int64_t* row) const override {
    std::copy_n(rows_.begin() + static_cast<std::ptrdiff_t>(k * width_), width_, row);
  }

 protected:
  explicit listed_scenario(std::size_t width) : width_(width) {}
  std::int64_t* add() {
    rows_.resize(rows_.size() + width_);
    return rows_.data() + rows_.size() - width_;
  }
  std::size_t width_;
  std::vector<std::int64_t> rows_;
};

// --- corners -------------------------------------------------------------------------------
class corners_scenario final : public listed_scenario {
 public:
  corners_scenario(const block_params& p, const block& b) : listed_scenario(b.inputs().size()) {
    const pipeline_rows rows(p);
    const pipeline_spec& s = p.spec;
    const std::int64_t f = rows.field16(8192);
    const std::uint32_t q[4] = {0, deg32(90), deg32(180), deg32(270)};
    // Axis-aligned calibrated fields (+-x, +-y, +-z) at every quarter-turn pitch and roll.
    for (int axis = 0; axis < 3; ++axis)
      for (const std::int64_t sign : {1, -1})
        for (const std::uint32_t pitch : q)
          for (const std::uint32_t roll : q) {
            raw3 body{};
            body[static_cast<std::size_t>(axis)] = sign * f;
            rows.field_row(add(), body, pitch, roll);
          }
    // Quadrant boundaries and octant ties of the heading, and one heading LSB either side.
    const std::uint32_t lsb = std::uint32_t{1} << (32 - s.heading_bits);
    for (std::uint32_t m = 0; m < 8; ++m)
      for (const std::uint32_t d : {0U, lsb, 0U - lsb})
        for (const std::int64_t att : {0, 1})
          rows.situation_row(add(), f, deg32(60), (m << 29) + d, deg32(30 * att), deg32(-20 * att));
    // Zero field: the reading equals the offset (rounded), and an all-zero reading.
    for (const std::uint32_t att : {0U, deg32(45)}) {
      std::array<raw3, 2> raw{};
      for (std::size_t n = 0; n < 2; ++n)
        for (std::size_t i = 0; i < 3; ++i)
          raw[n][i] = fixed::shift_right(p.constants.sensor[n].offset[i], s.offset.frac,
                                         fixed::rounding::half_to_even);
      rows.raw_row(add(), raw, att, att);
      rows.raw_row(add(), {}, att, att);
    }
    // Largest magnitudes and most negative values: every reading in {min, 0, max}^3 at level,
    // 45/45, -45/135 degrees, the most negative angle (180) and the largest angle code.
    const std::int64_t mmax = (std::int64_t{1} << (s.mag_bits - 1)) - 1, mmin = -mmax - 1;
    const std::uint32_t top = s.attitude == attitude_source::angles
                                  ? ~std::uint32_t{0} << (32 - s.attitude_bits)
                                  : ~std::uint32_t{0};
    const std::array<std::array<std::uint32_t, 2>, 5> atts{{{0, 0},
                                                            {deg32(45), deg32(45)},
                                                            {deg32(-45), deg32(135)},
                                                            {deg32(180), deg32(180)},
                                                            {top, top}}};
    const std::int64_t levels[3] = {mmin, 0, mmax};
    for (const auto& att : atts)
      for (int c = 0; c < 27; ++c) {
        std::array<raw3, 2> raw{};
        for (std::size_t n = 0; n < 2; ++n)
          raw[n] = {levels[c % 3], levels[(c / 3) % 3], levels[c / 9]};
        rows.raw_row(add(), raw, att[0], att[1]);
      }
    // Attitude codes at their extremes and boundaries with an ordinary field.
    const std::uint32_t one =
        s.attitude == attitude_source::angles ? std::uint32_t{1} << (32 - s.attitude_bits) : 1U;
    const std::uint32_t codes[7] = {0,          one, deg32(90), deg32(180), deg32(180) + one,
                                    deg32(270), top};
    for (const std::uint32_t pitch : codes)
      for (const std::uint32_t roll : codes)
        rows.situation_row(add(), f, deg32(60), deg32(30), pitch, roll);
    // Tiny fields: a few counts, where the heading CORDIC has the least to work with.
    for (std::int64_t c = 1; c <= 4; ++c)
      rows.situation_row(add(), c * rows.synth().count(), 0, deg32(37 * c), 0, 0);
    // The sin/cos start-value records, last.
    const start_value_records directed(p, rows, width_);
    for (std::uint64_t k = 0; k < directed.count(); ++k) directed.fill(k, add());
  }
};

// --- replay of a recording ----------------------------------------------------------------
class replay_scenario final : public listed_scenario {
 public:
  replay_scenario(const block_params& p, const block& b, const recording& rec)
      : listed_scenario(b.inputs().size()) {
    const pipeline_rows rows(p);
    const pipeline_spec& s = p.spec;
    // Attitude from the accelerometer like the pipeline's accelerometer stage
    // (docs/pipeline.md): pitch = atan2(a_x, -a_z), roll = atan2(-a_y, |(a_x, a_z)|), 32-bit
    // angles.
    const int ab = rec.accel_bits;
    fixed::cordic_atan2_config c1;
    c1.input_bits = fixed::elaborated_spec::attitude_pitch_input_width(ab);
    c1.angle_bits = 32;
    c1.iterations = 34;
    c1.xy_guard_bits = 6;
    c1.angle_guard_bits = 6;
    c1.compensate_gain = true;
    fixed::cordic_atan2_config c2 = c1;
    c2.input_bits = c1.magnitude_bits();
    c2.compensate_gain = false;
    const fixed::cordic_atan2 pitch_unit(c1), roll_unit(c2);
    const std::int64_t lim = std::int64_t{1} << (ab - 1);
    std::size_t line = 0;
    for (const recorded_sample& smp : rec.samples) {
      ++line;
      std::array<raw3, 2> raw{};
      raw[0] = raw[1] = smp.mag;
      for (const std::int64_t v : smp.mag)
        if (!fixed_fits(v, s.mag_bits))
          throw std::invalid_argument(
              rec.source + ": sample " + std::to_string(line) + ": reading " + std::to_string(v) +
              " does not fit magnetometer.bits = " + std::to_string(s.mag_bits));
      std::uint32_t pitch = 0, roll = 0;
      if (smp.has_accel) {
        for (const std::int64_t v : smp.accel)
          if (v < -lim || v >= lim)
            throw std::invalid_argument(rec.source + ": sample " + std::to_string(line) +
                                        ": accelerometer " + std::to_string(v) + " outside " +
                                        std::to_string(ab) + " bits");
        const fixed::cordic_atan2_result pr = pitch_unit(smp.accel[0], -smp.accel[2]);
        pitch = static_cast<std::uint32_t>(pr.angle);
        roll = static_cast<std::uint32_t>(roll_unit(-smp.accel[1], pr.magnitude).angle);
      }
      std::int64_t* row = add();
      if (s.attitude == attitude_source::accelerometer && smp.has_accel) {
        // Feed the recorded counts themselves, rescaled to accelerometer_bits.
        rows.raw_row(row, raw, 0, 0);
        const std::size_t k = 3 * static_cast<std::size_t>(s.sensors);
        for (std::size_t i = 0; i < 3; ++i)
          row[k + i] = s.accel_bits >= ab ? smp.accel[i] * (std::int64_t{1} << (s.accel_bits - ab))
                                          : smp.accel[i] >> (ab - s.accel_bits);
      } else {
        rows.raw_row(row, raw, pitch, roll);
      }
    }
    if (rows_.empty()) throw std::invalid_argument(rec.source + ": no samples");
  }

 private:
  static bool fixed_fits(std::int64_t v, int bits) {
    const std::int64_t lim = std::int64_t{1} << (bits - 1);
    return v >= -lim && v < lim;
  }
};

// --- block level -----------------------------------------------------------------------------
std::int64_t smin(int bits) {
  return -(std::int64_t{1} << (bits - 1));
}
std::int64_t smax(int bits) {
  return (std::int64_t{1} << (bits - 1)) - 1;
}

/// Corner records first, then seeded random ones: half uniform over the range, half with a random
/// magnitude (so short vectors, where CORDIC is weakest, are well represented).
class atan2_scenario final : public scenario {
 public:
  atan2_scenario(const block& b, std::uint64_t seed) : bits_(b.inputs()[0].width), seed_(seed) {
    const std::int64_t v[9] = {0,
                               1,
                               -1,
                               2,
                               smax(bits_),
                               smin(bits_),
                               smax(bits_) - 1,
                               smin(bits_) + 1,
                               std::int64_t{1} << (bits_ - 2)};
    for (const std::int64_t y : v)
      for (const std::int64_t x : v) corners_.push_back({y, x});
    for (const std::int64_t a : {std::int64_t{3}, std::int64_t{1000} % smax(bits_), smax(bits_)})
      for (int q = 0; q < 4; ++q)  // exact ties |y| == |x| in each quadrant
        corners_.push_back({q & 1 ? -a : a, q & 2 ? -a : a});
  }
  void inputs(std::uint64_t k, std::uint64_t, std::int64_t* row) const override {
    if (k < corners_.size()) {
      row[0] = corners_[k][0];
      row[1] = corners_[k][1];
      return;
    }
    counter_rng r(seed_, k);
    if (k % 2 == 0) {
      row[0] = r.uniform(smin(bits_), smax(bits_));
      row[1] = r.uniform(smin(bits_), smax(bits_));
    } else {
      const int m = static_cast<int>(r.uniform(1, bits_ - 1));
      row[0] = r.uniform(smin(m + 1), smax(m + 1));
      row[1] = r.uniform(smin(m + 1), smax(m + 1));
    }
  }

 private:
  int bits_;
  std::uint64_t seed_;
  std::vector<std::array<std::int64_t, 2>> corners_;
};

/// Every (y, x) pair of a narrow unit: record k = (y, x) with y = k >> bits, x = k mod 2^bits,
/// both read as signed.
class exhaustive_scenario final : public scenario {
 public:
  explicit exhaustive_scenario(const block& b) : bits_(b.inputs()[0].width) {}
  std::optional<std::uint64_t> natural_count() const override {
    return std::uint64_t{1} << (2 * bits_);
  }
  void inputs(std::uint64_t k, std::uint64_t, std::int64_t* row) const override {
    const std::uint64_t m = (std::uint64_t{1} << bits_) - 1U;
    row[0] = signed_of(k >> bits_);
    row[1] = signed_of(k & m);
  }

 private:
  std::int64_t signed_of(std::uint64_t w) const {
    const std::uint64_t sign = std::uint64_t{1} << (bits_ - 1);
    return static_cast<std::int64_t>(w ^ sign) - static_cast<std::int64_t>(sign);
  }
  int bits_;
};

/// Angles at the octant boundaries and one LSB either side, the largest code, then random codes.
class sincos_scenario final : public scenario {
 public:
  sincos_scenario(const block_params& p, const block& b, std::uint64_t seed)
      : bits_(b.inputs()[0].width), seed_(seed) {
    const std::uint64_t mask = (std::uint64_t{1} << bits_) - 1U;
    for (std::uint64_t m = 0; m < 8; ++m)
      for (const std::uint64_t d : {std::uint64_t{0}, std::uint64_t{1}, mask})
        corners_.push_back(static_cast<std::int64_t>(((m << (bits_ - 3)) + d) & mask));
    add_start_value_angles(fixed::cordic_rotate(fixed::elaborated_spec(p.spec).tilt_sincos));
  }
  void inputs(std::uint64_t k, std::uint64_t, std::int64_t* row) const override {
    if (k < corners_.size()) {
      row[0] = corners_[k];
      return;
    }
    counter_rng r(seed_, k);
    row[0] = r.uniform(0, (std::int64_t{1} << bits_) - 1);
  }

 private:
  /// The first angles (in a seeded order) whose words change with the start value x0 + 1 and
  /// x0 - 1 (start_value.hpp), one each (or one for both).
  void add_start_value_angles(const fixed::cordic_rotate& unit) {
    bool plus = false, minus = false;
    for (std::uint64_t j = 0; !(plus && minus) && j < start_value_candidates; ++j) {
      counter_rng r(start_value_seed, j);
      const auto a = static_cast<std::uint64_t>(r.uniform(0, (std::int64_t{1} << bits_) - 1));
      const bool p = !plus && start_value_visible(unit, a, 1);
      const bool m = !minus && start_value_visible(unit, a, -1);
      if (p || m) corners_.push_back(static_cast<std::int64_t>(a));
      plus = plus || p;
      minus = minus || m;
    }
  }
  int bits_;
  std::uint64_t seed_;
  std::vector<std::int64_t> corners_;
};

/// Matrix and vector extremes (all-min and all-max coefficients against every sign pattern of
/// extreme vectors, the spec's constants against extreme vectors, a zero matrix), then random.
class matvec_scenario final : public scenario {
 public:
  matvec_scenario(const block_params& p, const block& b, std::uint64_t seed)
      : seed_(seed), mw_(b.inputs()[0].width), vw_(b.inputs()[9].width) {
    const auto& m0 = p.constants.sensor[0].matrix;
    std::vector<std::array<std::int64_t, 9>> mats{{}, {}, {}};
    mats[0].fill(smin(mw_));
    mats[1].fill(smax(mw_));
    std::copy(m0.begin(), m0.end(), mats[2].begin());
    for (const auto& m : mats)
      for (int sgn = 0; sgn < 8; ++sgn) {
        std::array<std::int64_t, 12> r{};
        std::copy(m.begin(), m.end(), r.begin());
        for (int i = 0; i < 3; ++i)
          r[9 + static_cast<std::size_t>(i)] = (sgn >> i) & 1 ? smin(vw_) : smax(vw_);
        corners_.push_back(r);
      }
    corners_.push_back({});  // zero matrix, zero vector
  }
  void inputs(std::uint64_t k, std::uint64_t, std::int64_t* row) const override {
    if (k < corners_.size()) {
      std::copy(corners_[k].begin(), corners_[k].end(), row);
      return;
    }
    counter_rng r(seed_, k);
    for (int i = 0; i < 9; ++i) row[i] = r.uniform(smin(mw_), smax(mw_));
    for (int i = 9; i < 12; ++i) row[i] = r.uniform(smin(vw_), smax(vw_));
  }

 private:
  std::uint64_t seed_;
  int mw_, vw_;
  std::vector<std::array<std::int64_t, 12>> corners_;
};

}  // namespace

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names{"random", "sweep",        "corners",
                                              "replay", "cordic-atan2", "cordic-sincos",
                                              "matvec", "exhaustive"};
  return names;
}

std::string block_kind_of(const std::string& n) {
  if (n == "random" || n == "sweep" || n == "corners" || n == "replay") return "pipeline";
  if (n == "cordic-atan2" || n == "cordic-sincos" || n == "matvec") return n;
  if (n == "exhaustive") return "cordic-atan2-small";
  throw std::invalid_argument("unknown scenario '" + n +
                              "' (random, sweep, corners, replay, "
                              "cordic-atan2, cordic-sincos, matvec, exhaustive)");
}

std::unique_ptr<scenario> make_scenario(const std::string& name, const block_params& p,
                                        const block& b, std::uint64_t seed, const recording* rec) {
  if (b.kind() != block_kind_of(name))
    throw std::invalid_argument("scenario '" + name + "' does not drive block '" + b.kind() + "'");
  if (name == "random") return std::make_unique<random_scenario>(p, b, seed);
  if (name == "sweep") return std::make_unique<sweep_scenario>(p, b);
  if (name == "corners") return std::make_unique<corners_scenario>(p, b);
  if (name == "replay") {
    if (rec == nullptr) throw std::invalid_argument("scenario 'replay' needs a recording");
    return std::make_unique<replay_scenario>(p, b, *rec);
  }
  if (name == "cordic-atan2") return std::make_unique<atan2_scenario>(b, seed);
  if (name == "exhaustive") return std::make_unique<exhaustive_scenario>(b);
  if (name == "cordic-sincos") return std::make_unique<sincos_scenario>(p, b, seed);
  return std::make_unique<matvec_scenario>(p, b, seed);
}

}  // namespace magfx::vectors
