// fixed::elaborated_spec: every derived quantity equals its documented formula (the "Derived
// widths" table of docs/pipeline.md, printed here for each shipped spec and for dual-sensor,
// accelerometer variants of each), the pipeline's units are built from it, and sincos_table keys
// its cache on the whole configuration. Regenerate the doc's table with
//   MAGFX_REGENERATE_DOCS=1 <build>/tests/fixed_unit_elaborated_spec
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "magfx/analysis/marked_section.hpp"
#include "magfx/analysis/spec_json.hpp"
#include "magfx/analysis/text_file.hpp"
#include "magfx/fixed/elaborated_spec.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/sincos_table.hpp"

namespace mf = magfx::fixed;
namespace analysis = magfx::analysis;

namespace {

const std::string doc_path = std::string(MAGFX_SOURCE_DIR) + "/docs/pipeline.md";

/// One row of the table: the quantity, its formula in spec keys, the formula evaluated
/// independently from the spec, and the value the elaborated spec holds. `applies` says whether
/// the spec has the unit (else the row shows "-").
struct derived_row {
  std::string quantity;
  std::string formula;
  std::function<bool(const mf::pipeline_spec&)> applies;
  std::function<int(const mf::pipeline_spec&)> expected;
  std::function<int(const mf::elaborated_spec&)> actual;
};

bool always(const mf::pipeline_spec&) {
  return true;
}
bool accel(const mf::pipeline_spec& s) {
  return s.attitude == mf::attitude_source::accelerometer;
}
bool rotation(const mf::pipeline_spec& s) {
  return s.tilt == mf::tilt_form::cordic_rotation;
}
bool eq5(const mf::pipeline_spec& s) {
  return s.tilt == mf::tilt_form::eq5_sincos;
}
bool deviation(const mf::pipeline_spec& s) {
  return s.deviation;
}
int ceil_log2(int n) {
  int k = 0;
  while ((1 << k) < n) ++k;
  return k;
}

/// The rows for the units every spec has; one function per section keeps each short.
void calibration_rows(std::vector<derived_row>& r) {
  using S = const mf::pipeline_spec&;
  using E = const mf::elaborated_spec&;
  r.push_back({"centred width", "`max(magnetometer.bits + offset.frac, offset.width) + 1`", always,
               [](S s) { return std::max(s.mag_bits + s.offset.frac, s.offset.width) + 1; },
               [](E e) { return e.centred.width; }});
  r.push_back({"centred frac", "`offset.frac`", always, [](S s) { return s.offset.frac; },
               [](E e) { return e.centred.frac; }});
  r.push_back({"matrix coefficient frac in the sum", "`matrix.coef.frac + sensors - 1`", always,
               [](S s) { return s.matrix.frac + s.sensors - 1; },
               [](E e) { return e.calibration_mac.a.frac; }});
  r.push_back({"calibration dot-product terms", "`3 sensors`", always,
               [](S s) { return 3 * s.sensors; }, [](E e) { return e.calibration_terms; }});
  r.push_back({"calibration exact sum width",
               "`matrix.coef.width + centred width + ceil(log2(3 sensors))` (rounded products: "
               "`matrix.accumulation.product.width + ...`)",
               always,
               [](S s) {
                 const int pw = s.matrix_accumulation.round_products
                                    ? s.matrix_accumulation.product.width
                                    : s.matrix.width +
                                          std::max(s.mag_bits + s.offset.frac, s.offset.width) + 1;
                 return pw + ceil_log2(3 * s.sensors);
               },
               [](E e) { return e.calibration_mac.full_acc_width(e.calibration_terms); }});
}

void attitude_rows(std::vector<derived_row>& r) {
  using S = const mf::pipeline_spec&;
  using E = const mf::elaborated_spec&;
  r.push_back({"pitch atan2 input_bits", "`accelerometer_bits + 1` (-a_z)", accel,
               [](S s) { return s.accel_bits + 1; },
               [](E e) { return e.attitude_pitch->input_bits; }});
  r.push_back({"pitch atan2 datapath (x, y registers)", "`accelerometer_bits + 1 + 2 + guard_bits`",
               accel, [](S s) { return s.accel_bits + 3 + s.attitude_cordic.guard_bits; },
               [](E e) { return e.attitude_pitch->datapath_bits(); }});
  r.push_back({"magnitude r of (a_x, -a_z)", "`accelerometer_bits + 2`", accel,
               [](S s) { return s.accel_bits + 2; },
               [](E e) { return e.attitude_magnitude_bits; }});
  r.push_back({"roll atan2 input_bits", "`accelerometer_bits + 2`", accel,
               [](S s) { return s.accel_bits + 2; },
               [](E e) { return e.attitude_roll->input_bits; }});
  r.push_back({"attitude angle register", "`attitude.bits + attitude.cordic.angle_guard_bits`",
               accel, [](S s) { return s.attitude_bits + s.attitude_cordic.angle_guard_bits; },
               [](E e) { return e.attitude_pitch->accumulator_bits(); }});
}

void tilt_rows(std::vector<derived_row>& r) {
  using S = const mf::pipeline_spec&;
  using E = const mf::elaborated_spec&;
  r.push_back({"tilt sin/cos vector_bits", "`tilt.trig.width`", eq5,
               [](S s) { return s.trig.width; }, [](E e) { return e.tilt_sincos.vector_bits; }});
  r.push_back({"tilt sin/cos angle_bits", "`attitude.bits`", eq5,
               [](S s) { return s.attitude_bits; }, [](E e) { return e.tilt_sincos.angle_bits; }});
  r.push_back({"tilt sin/cos datapath (x, y registers)", "`tilt.trig.width + 2 + guard_bits`", eq5,
               [](S s) { return s.trig.width + 2 + s.tilt_cordic.guard_bits; },
               [](E e) { return e.tilt_sincos.datapath_bits(); }});
  r.push_back(
      {"eq. 5 exact level sum", "`calibrated.width + max(trig.width, trig_product.width) + 2`", eq5,
       [](S s) { return s.calibrated.width + std::max(s.trig.width, s.trig_product.width) + 2; },
       [](E e) { return e.tilt_sum_bits; }});
  r.push_back({"eq. 5 level_x sum (Verilog)", "`calibrated.width + trig.width + 1`", eq5,
               [](S s) { return s.calibrated.width + s.trig.width + 1; },
               [](E e) { return e.level_x_sum_bits; }});
  r.push_back({"eq. 5 level_y sum (Verilog)",
               "`max(calibrated.width + trig_product.width + 1 + f - trig_product.frac, "
               "calibrated.width + trig.width + f - trig.frac) + 1`, f = `max(trig.frac, "
               "trig_product.frac)`",
               eq5,
               [](S s) {
                 const int f = std::max(s.trig.frac, s.trig_product.frac);
                 return std::max(s.calibrated.width + s.trig_product.width + 1 +
                                     (f - s.trig_product.frac),
                                 s.calibrated.width + s.trig.width + (f - s.trig.frac)) +
                        1;
               },
               [](E e) { return e.level_y_sum_bits; }});
  r.push_back({"pitch rotation vector_bits", "`calibrated.width`", rotation,
               [](S s) { return s.calibrated.width; },
               [](E e) { return e.tilt_pitch_rotate->vector_bits; }});
  r.push_back({"pitch rotation outputs (x', rotated_z)", "`calibrated.width + 1`", rotation,
               [](S s) { return s.calibrated.width + 1; },
               [](E e) { return e.pitch_rotated_bits; }});
  r.push_back({"pitch rotation result register (Verilog x_o, y_o)", "`calibrated.width + 2`",
               rotation, [](S s) { return s.calibrated.width + 2; },
               [](E e) { return e.tilt_pitch_rotate->result_bits(); }});
  r.push_back({"roll rotation vector_bits", "`calibrated.width + 1`", rotation,
               [](S s) { return s.calibrated.width + 1; },
               [](E e) { return e.tilt_roll_rotate->vector_bits; }});
  r.push_back({"roll rotation outputs", "`calibrated.width + 2`", rotation,
               [](S s) { return s.calibrated.width + 2; },
               [](E e) { return e.roll_rotated_bits; }});
  r.push_back({"roll rotation result register (Verilog x_o, y_o)", "`calibrated.width + 3`",
               rotation, [](S s) { return s.calibrated.width + 3; },
               [](E e) { return e.tilt_roll_rotate->result_bits(); }});
  r.push_back({"roll rotation datapath (x, y registers)", "`calibrated.width + 1 + 2 + guard_bits`",
               rotation, [](S s) { return s.calibrated.width + 3 + s.tilt_cordic.guard_bits; },
               [](E e) { return e.tilt_roll_rotate->datapath_bits(); }});
}

void heading_rows(std::vector<derived_row>& r) {
  using S = const mf::pipeline_spec&;
  using E = const mf::elaborated_spec&;
  r.push_back({"heading atan2 input_bits", "`level.width`", always,
               [](S s) { return s.level.width; }, [](E e) { return e.heading_atan2.input_bits; }});
  r.push_back({"heading atan2 datapath (x, y registers)", "`level.width + 2 + guard_bits`", always,
               [](S s) { return s.level.width + 2 + s.heading_cordic.guard_bits; },
               [](E e) { return e.heading_atan2.datapath_bits(); }});
  r.push_back({"heading angle register", "`heading.bits + heading.cordic.angle_guard_bits`", always,
               [](S s) { return s.heading_bits + s.heading_cordic.angle_guard_bits; },
               [](E e) { return e.heading_atan2.accumulator_bits(); }});
  r.push_back({"deviation sin/cos vector_bits", "`deviation.trig.width`", deviation,
               [](S s) { return s.deviation_trig.width; },
               [](E e) { return e.deviation_sincos->vector_bits; }});
  r.push_back({"deviation sin/cos angle_bits", "`heading.bits`", deviation,
               [](S s) { return s.heading_bits; },
               [](E e) { return e.deviation_sincos->angle_bits; }});
  r.push_back({"deviation exact sum", "`deviation.coef.width + deviation.trig.width + 3`",
               deviation, [](S s) { return s.deviation_coef.width + s.deviation_trig.width + 3; },
               [](E e) { return e.deviation_sum_bits; }});
  r.push_back({"A + declination", "`deviation.coef.width + 1`", deviation,
               [](S s) { return s.deviation_coef.width + 1; },
               [](E e) { return e.deviation_offset_sum_bits; }});
  r.push_back({"deviation constant term (A + declination) 2^tf",
               "`deviation.coef.width + 1 + deviation.trig.frac`", deviation,
               [](S s) { return s.deviation_coef.width + 1 + s.deviation_trig.frac; },
               [](E e) { return e.deviation_constant_bits; }});
  r.push_back({"correction (rtl-model register)",
               "`deviation.coef.width - deviation.coef.frac + 3`", deviation,
               [](S s) { return s.deviation_coef.width - s.deviation_coef.frac + 3; },
               [](E e) { return e.correction_bits; }});
  r.push_back({"correction (vector column)", "`deviation.coef.width - deviation.coef.frac + 4`",
               deviation, [](S s) { return s.deviation_coef.width - s.deviation_coef.frac + 4; },
               [](E e) { return e.vector_correction_bits; }});
  // The port is the sum width less the rounding shift, plus one: this row checks that the
  // elaborated spec's correction_bits + 3 is that width for every spec variant.
  r.push_back({"correction (Verilog port)",
               "`deviation exact sum - (deviation.coef.frac + deviation.trig.frac) + 1` (= "
               "`deviation.coef.width - deviation.coef.frac + 6`)",
               deviation,
               [](S s) {
                 return s.deviation_coef.width + s.deviation_trig.width + 3 -
                        (s.deviation_coef.frac + s.deviation_trig.frac) + 1;
               },
               [](E e) { return e.hdl_correction_bits; }});
}

std::vector<derived_row> rows() {
  std::vector<derived_row> r;
  calibration_rows(r);
  attitude_rows(r);
  tilt_rows(r);
  heading_rows(r);
  return r;
}

/// A shipped spec turned into one with two sensors and the accelerometer source (low-power-12
/// already has the cordic_rotation form; the wider specs' guard bits do not fit it).
mf::pipeline_spec every_unit(mf::pipeline_spec s) {
  s.name = s.name + " (dual, accelerometer)";
  s.sensors = 2;
  s.attitude = mf::attitude_source::accelerometer;
  s.accel_bits = s.mag_bits;
  return s;
}

std::vector<mf::pipeline_spec> shipped() {
  std::vector<mf::pipeline_spec> v;
  for (const std::string& n : analysis::shipped_spec_names()) v.push_back(analysis::load_spec(n));
  return v;
}

/// The table of docs/pipeline.md: one column per shipped spec.
std::string generate() {
  const std::vector<mf::pipeline_spec> specs = shipped();
  std::ostringstream os;
  os << "| quantity | formula |";
  for (const auto& s : specs) os << " `" << s.name << "` |";
  os << "\n|---|---|";
  for (std::size_t i = 0; i < specs.size(); ++i) os << "---|";
  os << '\n';
  for (const derived_row& row : rows()) {
    os << "| " << row.quantity << " | " << row.formula << " |";
    for (const auto& s : specs) {
      const mf::elaborated_spec e(s);
      os << ' ' << (row.applies(s) ? std::to_string(row.actual(e)) : std::string("-")) << " |";
    }
    os << '\n';
  }
  return os.str();
}

}  // namespace

TEST(ElaboratedSpec, every_derived_quantity_equals_its_formula) {
  std::vector<mf::pipeline_spec> specs = shipped();
  for (const mf::pipeline_spec& s : shipped()) specs.push_back(every_unit(s));
  for (const mf::pipeline_spec& s : specs) {
    const mf::elaborated_spec e(s);
    std::cout << s.name << ":\n";
    for (const derived_row& row : rows()) {
      if (!row.applies(s)) continue;
      std::cout << "  " << row.quantity << " = " << row.formula << " = " << row.actual(e) << '\n';
      EXPECT_EQ(row.actual(e), row.expected(s)) << s.name << ": " << row.quantity;
    }
    EXPECT_EQ(e.attitude_pitch.has_value(), accel(s)) << s.name;
    EXPECT_EQ(e.tilt_roll_rotate.has_value(), rotation(s)) << s.name;
    EXPECT_EQ(e.deviation_sincos.has_value(), deviation(s)) << s.name;
  }
}

TEST(ElaboratedSpec, the_docs_table_is_the_generated_one) {
  const std::string generated = generate();
  if (const char* regen = std::getenv("MAGFX_REGENERATE_DOCS"); regen != nullptr && *regen == '1') {
    analysis::update_marked_section(doc_path, "derived-widths", generated);
    std::cout << "regenerated " << doc_path << '\n';
    return;
  }
  const std::string doc = analysis::read_text_file(doc_path);
  EXPECT_EQ(analysis::marked_section(doc, "derived-widths", doc_path), generated)
      << doc_path << " is stale; regenerate with MAGFX_REGENERATE_DOCS=1 and this test binary";
}

TEST(ElaboratedSpec, the_pipeline_builds_its_units_from_it) {
  for (const mf::pipeline_spec& base : shipped()) {
    for (const mf::pipeline_spec& s : {base, every_unit(base)}) {
      const mf::heading_pipeline p(s, {});
      const mf::elaborated_spec e(s);
      EXPECT_EQ(p.heading_unit().config(), e.heading_atan2) << s.name;
      EXPECT_EQ(p.tilt_sincos_unit().config(), e.tilt_sincos) << s.name;
      EXPECT_EQ(p.centred_format(), e.centred) << s.name;
      EXPECT_EQ(p.elaborated().plan, e.plan) << s.name;
      if (e.attitude_roll) {
        EXPECT_EQ(p.attitude_roll_unit()->config(), *e.attitude_roll) << s.name;
      }
      if (e.tilt_roll_rotate) {
        EXPECT_EQ(p.tilt_roll_unit()->config(), *e.tilt_roll_rotate) << s.name;
      }
      if (e.deviation_sincos) {
        EXPECT_EQ(p.deviation_unit()->config(), *e.deviation_sincos) << s.name;
      }
    }
  }
}

TEST(ElaboratedSpec, an_invalid_spec_is_refused_by_field) {
  mf::pipeline_spec s = analysis::load_spec("default-16");
  s.tilt_cordic.iterations = 0;
  try {
    const mf::elaborated_spec e(s);
    FAIL() << "accepted tilt.cordic.iterations = 0";
  } catch (const mf::spec_error& err) {
    EXPECT_NE(std::string(err.what()).find("tilt.cordic.iterations"), std::string::npos)
        << err.what();
  }
}

TEST(SincosTableCache, the_key_is_the_whole_configuration) {
  mf::cordic_rotate_config a = mf::cordic_rotate_config::sized(12, 10);
  mf::cordic_rotate_config b = a;
  b.final_rounding = mf::rounding::trunc_to_neg_inf;  // a field a hand-listed key could miss
  ASSERT_NE(a, b);
  const mf::cordic_rotate ua(a), ub(b), ua2(a);
  const auto ta = mf::sincos_table::shared(ua);
  const auto tb = mf::sincos_table::shared(ub);
  EXPECT_NE(ta, tb);
  EXPECT_EQ(mf::sincos_table::shared(ua2), ta);
  bool differs = false;
  for (std::uint64_t angle = 0; angle < ta->size(); ++angle) {
    EXPECT_EQ((*ta)(angle), ua.sincos(angle));
    EXPECT_EQ((*tb)(angle), ub.sincos(angle));
    differs = differs || !((*ta)(angle) == (*tb)(angle));
  }
  EXPECT_TRUE(differs) << "the two roundings give the same table: the test proves nothing";
}
