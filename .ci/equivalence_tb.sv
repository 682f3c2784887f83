// A verification team's own testbench for the equivalence job of docs/ci.md: it drives the
// generated magfx_heading (single sensor, pitch/roll inputs: default-16, low-power-12,
// precise-24) from a vector folder's input files, one record after another through the
// in_valid/in_ready handshake, and writes what the DUT produced, one word per line, into
// +results=DIR (heading.hex, correction.hex). It checks nothing itself: `magfx replay
// --results DIR` does, and reports JUnit. Words are read into 64-bit memories and the ports take
// their low bits, so the file needs no widths; outputs are printed at their own widths.
//   +vectors=DIR +results=DIR +n=RECORDS
`timescale 1ns / 1ps
module equivalence_tb;
  localparam int MAX = 1 << 20;
  reg clk = 0, rst = 1, in_valid = 0;
  wire in_ready, out_valid;
  reg [63:0] m_mag_x[0:MAX-1], m_mag_y[0:MAX-1], m_mag_z[0:MAX-1], m_pitch[0:MAX-1],
      m_roll[0:MAX-1];
  reg [63:0] k[0:17];
  reg [63:0] mx, my, mz, p, r;
  magfx_heading dut (
      .clk(clk), .rst(rst), .in_valid(in_valid), .in_ready(in_ready),
      .mag_x(mx), .mag_y(my), .mag_z(mz), .pitch(p), .roll(r),
      .off_x(k[0]), .off_y(k[1]), .off_z(k[2]),
      .mr0(k[3]), .mr1(k[4]), .mr2(k[5]), .mr3(k[6]), .mr4(k[7]), .mr5(k[8]), .mr6(k[9]),
      .mr7(k[10]), .mr8(k[11]),
      .dev_a(k[12]), .dev_b(k[13]), .dev_c(k[14]), .dev_d(k[15]), .dev_e(k[16]), .decl(k[17]),
      .cal_valid(), .cal_x(), .cal_y(), .cal_z(), .lvl_valid(), .lvl_x(), .lvl_y(),
      .mh_valid(), .mag_heading(),
      .out_valid(out_valid), .out_ready(1'b1), .heading(), .correction());
  always #5 clk = ~clk;

  string dir, res;
  int n, sent = 0, got = 0, fh, fc;
  initial begin
    if (!$value$plusargs("vectors=%s", dir) || !$value$plusargs("results=%s", res) ||
        !$value$plusargs("n=%d", n) || n > MAX) begin
      $display("equivalence_tb: need +vectors=DIR +results=DIR +n=N (N <= %0d)", MAX);
      $finish;
    end
    $readmemh({dir, "/mag_x.hex"}, m_mag_x, 0, n - 1);
    $readmemh({dir, "/mag_y.hex"}, m_mag_y, 0, n - 1);
    $readmemh({dir, "/mag_z.hex"}, m_mag_z, 0, n - 1);
    $readmemh({dir, "/pitch.hex"}, m_pitch, 0, n - 1);
    $readmemh({dir, "/roll.hex"}, m_roll, 0, n - 1);
    $readmemh({dir, "/const_offset.hex"}, k, 0, 2);
    $readmemh({dir, "/const_matrix.hex"}, k, 3, 11);
    $readmemh({dir, "/const_deviation.hex"}, k, 12, 17);
    fh = $fopen({res, "/heading.hex"}, "w");
    fc = $fopen({res, "/correction.hex"}, "w");
    repeat (3) @(posedge clk);
    rst <= 0;
  end
  // Offer record `sent` until accepted; write every output as it appears.
  always @(posedge clk)
    if (!rst) begin
      if (in_valid && in_ready) sent = sent + 1;
      in_valid <= sent < n;
      if (sent < n) begin
        mx <= m_mag_x[sent];
        my <= m_mag_y[sent];
        mz <= m_mag_z[sent];
        p <= m_pitch[sent];
        r <= m_roll[sent];
      end
      if (out_valid) begin
        $fdisplay(fh, "%h", dut.heading);  // the port's own width: its hex digits
        $fdisplay(fc, "%h", dut.correction);
        got = got + 1;
        if (got == n) begin
          $fclose(fh);
          $fclose(fc);
          $display("equivalence_tb: %0d records written to %s", got, res);
          $finish;
        end
      end
    end
endmodule
