// tb_magfx_scoreboard: a UVM-free scoreboard around the generated magfx_heading (`magfx hdl`),
// with the magfx DPI-C model (magfx_dpi_pkg) as its reference. Seeded random stimulus (no vector
// files) under random input stalls; each model output is queued when its sample is accepted and
// compared with the DUT's output of that stage as it arrives (calibrated, level, magnetic heading,
// heading and correction), then a drain fails on any missing or extra output.
//
//   plusargs: +spec=NAME_OR_FILE (the spec the DUT was generated from)  +n=SAMPLES  +seed=N
//             +calib=FILE (default: the documented default constants)  +stall=PERCENT
//   defines:  MAGFX_HAS_OUT_READY when the design has an out_ready port (it is driven to 1)
//
// The testbench's signals are 64 bits wide: the port widths come from the spec, so every
// comparison is on the low bits of the model's column width (magfx_word).
module tb_magfx_scoreboard;
  import magfx_dpi_pkg::*;

  // ---- DUT ----------------------------------------------------------------------------------
  logic clk = 1'b0, rst = 1'b1, in_valid = 1'b0;
  wire in_ready;
  logic [63:0] mag_x, mag_y, mag_z, pitch, roll;
  logic [63:0] konst[18];  // off_x/y/z, mr0..mr8, dev_a..dev_e, decl
  wire cal_valid, lvl_valid, mh_valid, out_valid;
  wire [63:0] cal_x, cal_y, cal_z, lvl_x, lvl_y, mag_heading, heading, correction;

  magfx_heading dut (
    .clk(clk), .rst(rst), .in_valid(in_valid), .in_ready(in_ready),
`ifdef MAGFX_HAS_OUT_READY
    .out_ready(1'b1),
`endif
    .mag_x(mag_x), .mag_y(mag_y), .mag_z(mag_z), .pitch(pitch), .roll(roll),
    .off_x(konst[0]), .off_y(konst[1]), .off_z(konst[2]),
    .mr0(konst[3]), .mr1(konst[4]), .mr2(konst[5]), .mr3(konst[6]), .mr4(konst[7]),
    .mr5(konst[8]), .mr6(konst[9]), .mr7(konst[10]), .mr8(konst[11]),
    .dev_a(konst[12]), .dev_b(konst[13]), .dev_c(konst[14]), .dev_d(konst[15]),
    .dev_e(konst[16]), .decl(konst[17]),
    .cal_valid(cal_valid), .cal_x(cal_x), .cal_y(cal_y), .cal_z(cal_z),
    .lvl_valid(lvl_valid), .lvl_x(lvl_x), .lvl_y(lvl_y),
    .mh_valid(mh_valid), .mag_heading(mag_heading),
    .out_valid(out_valid), .heading(heading), .correction(correction));

  always #5 clk = ~clk;

  // ---- The model and its columns ------------------------------------------------------------
  localparam int TAPS = 8;  // compared DUT outputs, in this order:
  localparam string tap_port[TAPS] = '{"cal_x", "cal_y", "cal_z", "lvl_x", "lvl_y",
                                       "mag_heading", "heading", "correction"};
  localparam string tap_column[TAPS] = '{"calibrated_x", "calibrated_y", "calibrated_z",
                                         "level_x", "level_y", "magnetic_heading", "heading",
                                         "correction"};
  localparam string konst_port[18] = '{"off_x", "off_y", "off_z", "mr0", "mr1", "mr2", "mr3",
                                       "mr4", "mr5", "mr6", "mr7", "mr8", "dev_a", "dev_b",
                                       "dev_c", "dev_d", "dev_e", "decl"};
  chandle model;
  int tap_index[TAPS], tap_width[TAPS];
  int in_width[5];
  longint expected[TAPS][$];  // per tap, the model's values of the samples still in flight
  longint accepted = 0, sent = 0, compared = 0, errors = 0;
  string spec = "default-16", calib = "";
  longint n = 1000, seed = 1, stall = 30;

  function automatic void check(int status, string what);
    if (status < 0) $fatal(1, "tb_magfx_scoreboard: %s: %s", what, magfx_dpi_last_error());
  endfunction

  task automatic open_model();
    string in_names[5] = '{"mag_x", "mag_y", "mag_z", "pitch", "roll"};
    check(magfx_dpi_model_create(spec, calib, "", 0.0, model), "model");
    for (int i = 0; i < 5; ++i) begin
      check(magfx_dpi_model_input_index(model, in_names[i]) == i ? 0 : -1,
            $sformatf("input %0d is not %s", i, in_names[i]));
      in_width[i] = magfx_dpi_model_input_width(model, i);
    end
    for (int t = 0; t < TAPS; ++t) begin
      tap_index[t] = magfx_dpi_model_output_index(model, tap_column[t]);
      check(tap_index[t], tap_column[t]);
      tap_width[t] = magfx_dpi_model_output_width(model, tap_index[t]);
    end
    for (int k = 0; k < 18; ++k) begin
      longint v;
      check(magfx_dpi_model_constant(model, konst_port[k], v), konst_port[k]);
      konst[k] = v;
    end
  endtask

  // ---- Seeded stimulus (splitmix64: the same stream in every simulator) --------------------
  longint unsigned rng_state;
  function automatic longint unsigned next_random();
    longint unsigned z;
    rng_state += 64'h9E3779B97F4A7C15;
    z = rng_state;
    z = (z ^ (z >> 30)) * 64'hBF58476D1CE4E5B9;
    z = (z ^ (z >> 27)) * 64'h94D049BB133111EB;
    return z ^ (z >> 31);
  endfunction
  // A signed value of `bits` bits: full range, or (one time in four) within +-2^(bits/2) so
  // that short vectors and near-zero fields are exercised too.
  function automatic longint random_signed(int bits);
    int b = (next_random() % 4 == 0) ? bits / 2 : bits;
    longint v = longint'(next_random() & ((64'd1 << b) - 1));
    return v - (longint'(1) << (b - 1));
  endfunction
  function automatic longint random_angle(int bits);
    return longint'(next_random() & ((64'd1 << bits) - 1));
  endfunction
  // The source: a pending sample, offered with in_valid and held until accepted; while in_valid
  // is low the data inputs carry junk, which the DUT must ignore.
  longint pending[5];
  task automatic make_pending();
    for (int i = 0; i < 3; ++i) pending[i] = random_signed(in_width[i]);
    for (int i = 3; i < 5; ++i) pending[i] = random_angle(in_width[i]);
  endtask
  task automatic offer(bit valid);
    in_valid = valid;
    mag_x = valid ? pending[0] : next_random();
    mag_y = valid ? pending[1] : next_random();
    mag_z = valid ? pending[2] : next_random();
    pitch = valid ? pending[3] : next_random();
    roll = valid ? pending[4] : next_random();
  endtask

  // ---- Scoreboard: queue at acceptance, compare at arrival ---------------------------------
  function automatic void expect_sample();
    longint in_v[MAGFX_MAX_COLUMNS], out_v[MAGFX_MAX_COLUMNS];
    in_v[0] = $signed(mag_x);
    in_v[1] = $signed(mag_y);
    in_v[2] = $signed(mag_z);
    in_v[3] = pitch;
    in_v[4] = roll;
    check(magfx_dpi_model_run(model, in_v, out_v), "run");
    for (int t = 0; t < TAPS; ++t) expected[t].push_back(out_v[tap_index[t]]);
    accepted++;
  endfunction

  function automatic void compare(int t, logic [63:0] dut_value);
    longint want, got;
    if (expected[t].size() == 0) begin
      $display("FAIL %s: output without an accepted sample (value 0x%0h)", tap_port[t],
               dut_value);
      errors++;
      return;
    end
    want = magfx_word(expected[t].pop_front(), tap_width[t]);
    got = magfx_word(longint'(dut_value), tap_width[t]);
    compared++;
    if (want != got) begin
      errors++;
      if (errors <= 10)
        $display("FAIL %s (model column %s) at time %0t: expected 0x%0h, DUT 0x%0h (xor 0x%0h)",
                 tap_port[t], tap_column[t], $time, want, got, want ^ got);
    end
  endfunction

  always @(posedge clk) begin
    if (!rst) begin
      if (cal_valid) begin compare(0, cal_x); compare(1, cal_y); compare(2, cal_z); end
      if (lvl_valid) begin compare(3, lvl_x); compare(4, lvl_y); end
      if (mh_valid) compare(5, mag_heading);
      if (out_valid) begin compare(6, heading); compare(7, correction); end
      if (in_valid && in_ready) expect_sample();
    end
  end

  // ---- Sequence -----------------------------------------------------------------------------
  function automatic bit in_flight();
    for (int t = 0; t < TAPS; ++t) if (expected[t].size() != 0) return 1;
    return 0;
  endfunction

  initial begin
    void'($value$plusargs("spec=%s", spec));
    void'($value$plusargs("calib=%s", calib));
    void'($value$plusargs("n=%d", n));
    void'($value$plusargs("seed=%d", seed));
    void'($value$plusargs("stall=%d", stall));
    rng_state = longint'(seed);
    $display("tb_magfx_scoreboard: spec %s, %0d samples, seed %0d, %0d%% stalls, magfx %s", spec,
             n, seed, stall, magfx_dpi_version());
    open_model();
    make_pending();
    offer(1'b0);
    // The source changes its outputs at falling edges only (no race with the DUT's rising-edge
    // logic); it learns of an acceptance from the scoreboard's count of accepted samples.
    repeat (3) @(negedge clk);
    rst = 1'b0;
    offer((next_random() % 100) >= longint'(stall));
    while (sent < n) begin
      @(negedge clk);
      if (accepted > sent) begin  // taken at the last rising edge: offer the next one
        sent = accepted;
        make_pending();
        offer(sent < n && (next_random() % 100) >= longint'(stall));
      end else if (!in_valid) begin  // an offered sample is held until accepted
        offer((next_random() % 100) >= longint'(stall));
      end
    end
    for (int c = 0; c < 100000 && in_flight(); ++c) @(posedge clk);
    repeat (200) @(posedge clk);  // an extra output after the drain is an error too
    for (int t = 0; t < TAPS; ++t)
      if (expected[t].size() != 0) begin
        $display("FAIL %s: %0d outputs never arrived", tap_port[t], expected[t].size());
        errors++;
      end
    magfx_dpi_destroy(model);
    if (errors == 0 && compared == longint'(TAPS) * n)
      $display("PASS: %0d samples, %0d outputs compared, seed %0d", n, compared, seed);
    else $fatal(1, "FAIL: %0d errors in %0d outputs compared (%0d samples), seed %0d", errors,
                compared, n, seed);
    $finish;
  end
endmodule
