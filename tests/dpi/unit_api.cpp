// The C API of libmagfx_dpi.so: every model output and block result equals the fixed/ models
// bit for bit, two models of different specs coexist, and every misuse comes back as a status
// and a message naming the function, argument and value (never an exception or an abort).
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "magfx/analysis/spec_json.hpp"
#include "magfx/dpi/magfx_dpi.h"
#include "magfx/fixed/cordic_atan2.hpp"
#include "magfx/fixed/cordic_rotate.hpp"
#include "magfx/fixed/heading_pipeline.hpp"
#include "magfx/fixed/matrix.hpp"
#include "magfx/vectors/blocks.hpp"
#include "magfx/vectors/inputs_io.hpp"
#include "magfx/vectors/reading_synthesis.hpp"
#include "support/seed.hpp"

namespace {

using namespace magfx;
using test_support::test_seed;

/// A model handle freed at scope exit.
struct handle {
  void* h = nullptr;
  ~handle() { magfx_dpi_destroy(h); }
};

std::string last_error() {
  return magfx_dpi_last_error();
}

/// Random raw inputs of every input column of `b`.
std::array<long long, MAGFX_DPI_MAX_COLUMNS> random_inputs(const vectors::block& b,
                                                           std::mt19937_64& rng) {
  std::array<long long, MAGFX_DPI_MAX_COLUMNS> in{};
  for (std::size_t i = 0; i < b.inputs().size(); ++i) {
    const vectors::column& c = b.inputs()[i];
    const std::int64_t lo = c.is_signed ? -(std::int64_t{1} << (c.width - 1)) : 0;
    const std::int64_t hi =
        c.is_signed ? (std::int64_t{1} << (c.width - 1)) - 1 : (std::int64_t{1} << c.width) - 1;
    in[i] = std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  }
  return in;
}

/// Every output of `samples` random inputs through the DPI model of `spec` equals the pipeline
/// block of vectors/ (the golden vectors' model) with the default constants.
void expect_model_matches_block(void* model, const std::string& spec, int samples,
                                std::mt19937_64& rng) {
  vectors::block_params p;
  p.spec = analysis::load_spec(spec);
  p.constants = vectors::default_constants(p.spec);
  const auto block = vectors::make_block("pipeline", p);
  ASSERT_EQ(magfx_dpi_model_input_count(model), static_cast<int>(block->inputs().size()));
  ASSERT_EQ(magfx_dpi_model_output_count(model), static_cast<int>(block->outputs().size()));
  for (int s = 0; s < samples; ++s) {
    const auto in = random_inputs(*block, rng);
    std::array<long long, MAGFX_DPI_MAX_COLUMNS> out{};
    ASSERT_EQ(magfx_dpi_model_run(model, in.data(), out.data()), MAGFX_DPI_OK) << last_error();
    std::array<std::int64_t, MAGFX_DPI_MAX_COLUMNS> in64{}, want{};
    for (std::size_t i = 0; i < in.size(); ++i) in64[i] = in[i];
    block->compute(in64.data(), want.data());
    for (std::size_t o = 0; o < block->outputs().size(); ++o)
      ASSERT_EQ(out[o], want[o]) << spec << " sample " << s << " column "
                                 << block->outputs()[o].name;
  }
}

TEST(dpi_model, every_stage_output_equals_the_vector_model) {
  std::mt19937_64 rng(test_seed(1));
  for (const std::string spec : {"default-16", "low-power-12", "precise-24"}) {
    handle m;
    ASSERT_EQ(magfx_dpi_model_create(spec.c_str(), "", "", 0.0, &m.h), MAGFX_DPI_OK)
        << last_error();
    expect_model_matches_block(m.h, spec, 2000, rng);
  }
}

TEST(dpi_model, two_models_of_different_specs_coexist) {
  std::mt19937_64 rng(test_seed(2));
  handle a, b;
  ASSERT_EQ(magfx_dpi_model_create("default-16", "", "", 0.0, &a.h), MAGFX_DPI_OK);
  ASSERT_EQ(magfx_dpi_model_create("low-power-12", "", "", 0.0, &b.h), MAGFX_DPI_OK);
  const int ha = magfx_dpi_model_output_index(a.h, "heading");
  const int hb = magfx_dpi_model_output_index(b.h, "heading");
  EXPECT_EQ(magfx_dpi_model_output_width(a.h, ha), 16);
  EXPECT_EQ(magfx_dpi_model_output_width(b.h, hb), 12);
  for (int round = 0; round < 3; ++round) {  // interleaved use
    expect_model_matches_block(a.h, "default-16", 100, rng);
    expect_model_matches_block(b.h, "low-power-12", 100, rng);
  }
}

TEST(dpi_model, columns_and_constants_by_name) {
  handle m;
  ASSERT_EQ(magfx_dpi_model_create("default-16", "", "", 0.0, &m.h), MAGFX_DPI_OK);
  EXPECT_STREQ(magfx_dpi_model_input_name(m.h, 0), "mag_x");
  EXPECT_EQ(magfx_dpi_model_input_index(m.h, "roll"), 4);
  const int h = magfx_dpi_model_output_index(m.h, "heading");
  EXPECT_STREQ(magfx_dpi_model_output_name(m.h, h), "heading");
  EXPECT_EQ(magfx_dpi_model_output_signed(m.h, h), 0);
  EXPECT_EQ(magfx_dpi_model_output_signed(m.h, magfx_dpi_model_output_index(m.h, "level_x")), 1);
  const auto spec = analysis::load_spec("default-16");
  const fixed::pipeline_constants k = vectors::default_constants(spec);
  long long v = 0;
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "off_y", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.sensor[0].offset[1]);
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "mr7", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.sensor[0].matrix[7]);
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "dev_e", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.deviation[4]);
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "decl", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.declination);
}

TEST(dpi_model, status_word_is_an_output) {
  // docs/status.md: an unsigned 8-bit output column; a rail (bit 6) and a weak field (bit 4) set
  // it, a clean sample leaves it 0, as fixed::heading_pipeline computes it.
  handle m;
  ASSERT_EQ(magfx_dpi_model_create("default-16", "", "", 0.0, &m.h), MAGFX_DPI_OK);
  const int st = magfx_dpi_model_output_index(m.h, "status");
  ASSERT_GE(st, 0) << last_error();
  EXPECT_EQ(magfx_dpi_model_output_width(m.h, st), 8);
  EXPECT_EQ(magfx_dpi_model_output_signed(m.h, st), 0);
  const auto spec = analysis::load_spec("default-16");
  const fixed::heading_pipeline p(spec, vectors::default_constants(spec));
  std::uint8_t seen = 0;
  for (const std::array<long long, 3> mag :
       {std::array<long long, 3>{32767, 0, 0}, {3000, -2000, 500}, {-800, 300, 1000}}) {
    std::array<long long, MAGFX_DPI_MAX_COLUMNS> in{}, out{};
    for (std::size_t i = 0; i < 3; ++i) in[i] = mag[i];
    ASSERT_EQ(magfx_dpi_model_run(m.h, in.data(), out.data()), MAGFX_DPI_OK) << last_error();
    fixed::pipeline_input x;
    x.mag[0] = {mag[0], mag[1], mag[2]};
    const std::uint8_t want = p.run(x).status;
    EXPECT_EQ(out[static_cast<std::size_t>(st)], want) << mag[0];
    seen |= want;
  }
  EXPECT_NE(seen & fixed::status_mask(fixed::status_bit::input_at_rail), 0);
}

TEST(dpi_model, constants_from_a_calibration_file_as_magfx_vectors_quantises_them) {
  const std::string dir = ::testing::TempDir();
  const std::string calib = dir + "/dpi_calib.json", dev = dir + "/dpi_deviation.json";
  std::ofstream(calib) << R"({"method": "ellipsoid-lm", "offset": [120.5, -340.25, 77.0],
    "matrix": [[1.02, 0.01, 0.0], [0.01, 0.98, -0.005], [0.0, -0.005, 1.0]],
    "field_radius": 1200.0})";
  std::ofstream(dev) << R"({"A": 0.5, "B": -1.25, "C": 0.75, "D": 0.1, "E": -0.2})";
  handle m;
  ASSERT_EQ(magfx_dpi_model_create("default-16", calib.c_str(), dev.c_str(), 2.5, &m.h),
            MAGFX_DPI_OK)
      << last_error();
  const auto spec = analysis::load_spec("default-16");
  const fixed::pipeline_constants k = vectors::constants_from_files(spec, calib, dev, 2.5);
  long long v = 0;
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "off_y", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.sensor[0].offset[1]);
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "mr5", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.sensor[0].matrix[5]);
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "dev_b", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.deviation[1]);
  ASSERT_EQ(magfx_dpi_model_constant(m.h, "decl", &v), MAGFX_DPI_OK);
  EXPECT_EQ(v, k.declination);
  std::array<long long, MAGFX_DPI_MAX_COLUMNS> in{1000, -200, 300, 1234, 60000}, out{};
  ASSERT_EQ(magfx_dpi_model_run(m.h, in.data(), out.data()), MAGFX_DPI_OK) << last_error();
  const fixed::heading_pipeline pipe(spec, k);
  fixed::pipeline_input pin;
  pin.mag[0] = {1000, -200, 300};
  pin.pitch = 1234;
  pin.roll = 60000;
  EXPECT_EQ(static_cast<std::uint64_t>(
                out[static_cast<std::size_t>(magfx_dpi_model_output_index(m.h, "heading"))]),
            pipe.run(pin).heading);
  std::filesystem::remove(calib);
  std::filesystem::remove(dev);
}

TEST(dpi_errors, come_back_as_status_and_message) {
  void* m = reinterpret_cast<void*>(1);
  EXPECT_EQ(magfx_dpi_model_create("no-such-spec", "", "", 0.0, &m), MAGFX_DPI_ERROR);
  EXPECT_EQ(m, nullptr);
  EXPECT_NE(last_error().find("magfx_dpi_model_create"), std::string::npos) << last_error();
  EXPECT_NE(last_error().find("no-such-spec"), std::string::npos) << last_error();
  EXPECT_EQ(magfx_dpi_model_create("default-16", "/nonexistent/calib.json", "", 0.0, &m),
            MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("/nonexistent/calib.json"), std::string::npos) << last_error();

  handle good;
  ASSERT_EQ(magfx_dpi_model_create("default-16", "", "", 0.0, &good.h), MAGFX_DPI_OK);
  std::array<long long, MAGFX_DPI_MAX_COLUMNS> in{}, out{};
  in[1] = 40000;  // mag_y of a 16-bit magnetometer
  EXPECT_EQ(magfx_dpi_model_run(good.h, in.data(), out.data()), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("mag_y"), std::string::npos) << last_error();
  EXPECT_NE(last_error().find("40000"), std::string::npos) << last_error();
  EXPECT_EQ(magfx_dpi_model_run(nullptr, in.data(), out.data()), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("null"), std::string::npos) << last_error();
  EXPECT_EQ(magfx_dpi_model_output_index(good.h, "headng"), -1);
  EXPECT_NE(last_error().find("headng"), std::string::npos) << last_error();
  EXPECT_STREQ(magfx_dpi_model_output_name(good.h, 99), "");
  EXPECT_NE(last_error().find("99"), std::string::npos) << last_error();
  EXPECT_EQ(magfx_dpi_model_constant(good.h, "mr9", out.data()), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("mr9"), std::string::npos) << last_error();

  handle unit;
  ASSERT_EQ(magfx_dpi_atan2_create(16, 16, 18, 4, 4, "half-to-even", 1, &unit.h), MAGFX_DPI_OK);
  EXPECT_EQ(magfx_dpi_model_run(unit.h, in.data(), out.data()), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("not a model"), std::string::npos) << last_error();
  EXPECT_EQ(magfx_dpi_atan2_create(16, 16, 18, 4, 4, "nearest", 1, &m), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("'nearest'"), std::string::npos) << last_error();
  EXPECT_EQ(magfx_dpi_atan2_create(16, 16, 99, 4, 4, "half_to_even", 1, &m), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("iterations = 99"), std::string::npos) << last_error();
  long long a = 0, mag = 0;
  EXPECT_EQ(magfx_dpi_atan2(unit.h, 1 << 15, 0, &a, &mag), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("32768"), std::string::npos) << last_error();
}

TEST(dpi_blocks, equal_the_fixed_units) {
  std::mt19937_64 rng(test_seed(3));
  const fixed::cordic_atan2_config ac{16, 16, 18, 4, 4, fixed::rounding::half_to_even, false};
  const fixed::cordic_rotate_config rc{18, 16, 20, 5, 4, fixed::rounding::half_to_zero};
  const fixed::cordic_atan2 atan2(ac);
  const fixed::cordic_rotate rot(rc);
  handle ua, ur;
  ASSERT_EQ(magfx_dpi_atan2_create(16, 16, 18, 4, 4, "half_to_even", 0, &ua.h), MAGFX_DPI_OK);
  ASSERT_EQ(magfx_dpi_rotate_create(18, 16, 20, 5, 4, "half-to-zero", &ur.h), MAGFX_DPI_OK);
  std::uniform_int_distribution<std::int64_t> v16(-32768, 32767), a16(0, 65535);
  for (int k = 0; k < 5000; ++k) {
    const std::int64_t y = v16(rng), x = v16(rng), ang = a16(rng);
    long long angle = 0, mag = 0, c = 0, s = 0, rx = 0, ry = 0;
    ASSERT_EQ(magfx_dpi_atan2(ua.h, y, x, &angle, &mag), MAGFX_DPI_OK) << last_error();
    const fixed::cordic_atan2_result r = atan2(y, x);
    ASSERT_EQ(static_cast<std::uint64_t>(angle), r.angle) << y << ", " << x;
    ASSERT_EQ(mag, r.magnitude) << y << ", " << x;
    ASSERT_EQ(magfx_dpi_sincos(ur.h, ang, &c, &s), MAGFX_DPI_OK) << last_error();
    const fixed::cordic_vec2 sc = rot.sincos(static_cast<std::uint64_t>(ang));
    ASSERT_EQ(c, sc.x) << ang;
    ASSERT_EQ(s, sc.y) << ang;
    const std::int64_t vx = v16(rng) * 2, vy = v16(rng) * 2;  // 18-bit vectors
    ASSERT_EQ(magfx_dpi_rotate(ur.h, vx, vy, ang, &rx, &ry), MAGFX_DPI_OK) << last_error();
    const fixed::cordic_vec2 rv = rot.rotate(vx, vy, static_cast<std::uint64_t>(ang));
    ASSERT_EQ(rx, rv.x);
    ASSERT_EQ(ry, rv.y);
  }
}

TEST(dpi_blocks, matvec_equals_fixed_matvec) {
  std::mt19937_64 rng(test_seed(4));
  const fixed::qformat mf{22, 20, true}, xf{25, 8, true};
  const fixed::qformat yf{30, 12, true, fixed::rounding::half_to_even, fixed::overflow::saturate};
  const fixed::mac_config mc{mf, xf, yf, {}};
  handle u;
  ASSERT_EQ(magfx_dpi_matvec_create(22, 20, 25, 8, 30, 12, "half_to_even", "saturate", &u.h),
            MAGFX_DPI_OK)
      << last_error();
  std::uniform_int_distribution<std::int64_t> m22(mf.min_raw(), mf.max_raw()),
      x25(xf.min_raw(), xf.max_raw());
  for (int k = 0; k < 2000; ++k) {
    std::array<long long, 9> m{};
    std::array<long long, 3> x{}, y{};
    std::array<std::int64_t, 9> m64{};
    std::array<std::int64_t, 3> x64{}, want{};
    for (std::size_t i = 0; i < 9; ++i) m[i] = m64[i] = m22(rng);
    for (std::size_t i = 0; i < 3; ++i) x[i] = x64[i] = x25(rng);
    ASSERT_EQ(magfx_dpi_matvec(u.h, m.data(), x.data(), y.data()), MAGFX_DPI_OK) << last_error();
    fixed::matvec(m64.data(), x64.data(), want.data(), 3, 3, mc);
    for (std::size_t i = 0; i < 3; ++i) ASSERT_EQ(y[i], want[i]) << "row " << i;
  }
  std::array<long long, 9> m{};
  std::array<long long, 3> x{}, y{};
  m[4] = std::int64_t{1} << 21;  // one past the 22-bit range
  EXPECT_EQ(magfx_dpi_matvec(u.h, m.data(), x.data(), y.data()), MAGFX_DPI_ERROR);
  EXPECT_NE(last_error().find("m[4]"), std::string::npos) << last_error();
}

}  // namespace
