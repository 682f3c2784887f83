// magfx HDL primitives: requantisation (shift with one of the eight rounding modes of
// docs/rounding-and-overflow.md, then fit to a width by one of the four overflow modes), written
// once with parameters; every generated magfx design instantiates them. Verilog-2005.
`ifndef MAGFX_REQUANT_V
`define MAGFX_REQUANT_V

// y = round(v / 2^SH) (SH > 0), v * 2^-SH (SH < 0, exact) or v (SH = 0), fitted to WO bits.
// RND: 0 trunc_to_neg_inf, 1 trunc_to_zero, 2 half_to_pos_inf, 3 half_to_zero,
//      4 half_away_from_zero, 5 half_to_neg_inf, 6 half_to_even, 7 half_to_odd.
// OVF: 0 wrap, 1 saturate, 2 saturate_to_zero, 3 saturate_symmetric. Signed in and out.
// clipped: the rounded value did not fit the overflow mode's range, so y is saturated, zeroed
// or wrapped (saturate_symmetric's range is [-max, max]: its in-range minimum counts too), the
// test of fixed::overflow_site::observe; the status word ORs it per site group (docs/status.md).
module magfx_requant #(
  parameter integer WI = 8,
  parameter integer SH = 0,
  parameter integer WO = 8,
  parameter integer RND = 6,
  parameter integer OVF = 1
) (
  input  wire signed [WI-1:0] v,
  output wire signed [WO-1:0] y,
  output wire clipped
);
  // Width of the shifted value before fitting: one bit more than the quotient, for the round-up.
  localparam integer WT = (SH > 0) ? (WI - SH + 1) : (WI - SH);
  // The shifted value t = tq + up: tq before the round-up and the round-up itself, kept apart
  // so that the overflow test below runs in parallel with the +1 carry (place and route).
  wire signed [WT-1:0] tq;
  wire up;
  generate
    if (SH > 0) begin : g_right
      wire signed [WI-SH-1:0] q = v[WI-1:SH];     // floor(v / 2^SH)
      wire [SH-1:0] r = v[SH-1:0];                 // dropped bits, unsigned
      wire [SH-1:0] lo_mask = {SH{1'b1}} >> 1;     // bits below the half bit
      wire half_bit = r[SH-1];
      wire lo_nz = |(r & lo_mask);
      wire above = half_bit & lo_nz;               // r > half
      wire tie = half_bit & ~lo_nz;                // r == half
      wire neg = v[WI-1];
      assign up = (RND == 0) ? 1'b0 :
                (RND == 1) ? (neg & (|r)) :
                (RND == 2) ? half_bit :
                (RND == 3) ? (above | (tie & neg)) :
                (RND == 4) ? (above | (tie & ~neg)) :
                (RND == 5) ? above :
                (RND == 6) ? (above | (tie & q[0])) :
                             (above | (tie & ~q[0]));
      assign tq = {q[WI-SH-1], q};  // q sign-extended to WT bits
    end else if (SH < 0) begin : g_left
      assign tq = {v, {(-SH){1'b0}}};  // exact: WT = WI - SH bits
      assign up = 1'b0;
    end else begin : g_none
      assign tq = v;
      assign up = 1'b0;
    end
  endgenerate

  localparam signed [WO-1:0] MAXV = {1'b0, {(WO-1){1'b1}}};
  localparam signed [WO-1:0] MINV = {1'b1, {(WO-1){1'b0}}};
  wire signed [WO-1:0] fitted;
  wire out_of_range;
  generate
    if (WT == WO) begin : g_same
      assign fitted = tq + {{(WT-1){1'b0}}, up};
      assign out_of_range = 1'b0;
    end else if (WT < WO) begin : g_wide
      wire signed [WT-1:0] t = tq + {{(WT-1){1'b0}}, up};
      assign fitted = {{(WO-WT){t[WT-1]}}, t};  // sign-extended
      assign out_of_range = 1'b0;
    end else begin : g_narrow
      // In range iff the bits of t above WO-1 all equal the sign bit of the WO-bit result.
      // Those bits are tq's plus the carry of the round-up through tq's low WO-1 bits (all
      // ones), so the test is decided from tq for both values of up while the +1 carry of the
      // low WO bits runs. t has tq's sign whenever it overflows (tq + 1 changes the sign only
      // at -1).
      wire [WT-WO:0] top_q = tq[WT-1:WO-1];
      wire low_ones;
      if (WO > 1) begin : g_low
        assign low_ones = &tq[WO-2:0];
      end else begin : g_bit
        assign low_ones = 1'b1;
      end
      wire [WT-WO:0] top_u = top_q + {{(WT-WO){1'b0}}, low_ones};
      wire ovf_q = ~((&top_q) | ~(|top_q));
      wire ovf_u = ~((&top_u) | ~(|top_u));
      wire ovf = up ? ovf_u : ovf_q;
      wire signed [WO-1:0] low = tq[WO-1:0] + {{(WO-1){1'b0}}, up};
      assign fitted = (!ovf || OVF == 0) ? low :
                      (OVF == 2) ? {WO{1'b0}} :
                      (OVF == 3) ? (tq[WT-1] ? -MAXV : MAXV) :
                      (tq[WT-1] ? MINV : MAXV);
      assign out_of_range = ovf;
    end
  endgenerate
  // saturate_symmetric also maps the in-range minimum to -max.
  wire sym_min = OVF == 3 && fitted == MINV;
  assign y = sym_min ? -MAXV : fitted;
  assign clipped = out_of_range | sym_min;
endmodule

`endif
