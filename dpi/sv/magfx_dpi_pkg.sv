// magfx_dpi_pkg: the magfx bit-exact models in a SystemVerilog simulation, through DPI-C
// (libmagfx_dpi.so; the C side is magfx/dpi/magfx_dpi.h, docs/dpi.md the guide).
//
//   import magfx_dpi_pkg::*;
//   chandle m;
//   longint in_v[MAGFX_MAX_COLUMNS], out_v[MAGFX_MAX_COLUMNS];
//   if (magfx_dpi_model_create("default-16", "", "", 0.0, m) != MAGFX_OK)
//     $fatal(1, "%s", magfx_dpi_last_error());
//   in_v[0] = mag_x; ...; void'(magfx_dpi_model_run(m, in_v, out_v));
//
// Every object is a chandle; every int-returning call gives MAGFX_OK or MAGFX_ERROR (or a count
// or index, -1 on error) and magfx_dpi_last_error() says why. Values are raw integers in the
// formats of the vector columns (docs/vectors.md), in longint.
package magfx_dpi_pkg;

  localparam int MAGFX_OK = 0;
  localparam int MAGFX_ERROR = -1;
  localparam int MAGFX_MAX_COLUMNS = 32;  // size of the model's in/out arrays

  import "DPI-C" function string magfx_dpi_last_error();
  import "DPI-C" function string magfx_dpi_version();
  import "DPI-C" function void magfx_dpi_destroy(input chandle handle);

  // The whole pipeline of a spec (a shipped name or a JSON file). calib_json "" = the documented
  // default constants (those of the golden vectors); else a `magfx calibrate` JSON with an
  // optional deviation JSON and a declination in degrees.
  import "DPI-C" function int magfx_dpi_model_create(input string spec, input string calib_json,
                                                     input string deviation_json,
                                                     input real declination_deg,
                                                     output chandle model);
  import "DPI-C" function int magfx_dpi_model_input_count(input chandle model);
  import "DPI-C" function int magfx_dpi_model_output_count(input chandle model);
  import "DPI-C" function string magfx_dpi_model_input_name(input chandle model, input int index);
  import "DPI-C" function string magfx_dpi_model_output_name(input chandle model, input int index);
  import "DPI-C" function int magfx_dpi_model_input_index(input chandle model, input string name);
  import "DPI-C" function int magfx_dpi_model_output_index(input chandle model, input string name);
  import "DPI-C" function int magfx_dpi_model_input_width(input chandle model, input int index);
  import "DPI-C" function int magfx_dpi_model_output_width(input chandle model, input int index);
  import "DPI-C" function int magfx_dpi_model_output_signed(input chandle model, input int index);
  // A quantised constant by its magfx_heading port name (off_x, mr0..mr8, dev_a..dev_e, decl).
  import "DPI-C" function int magfx_dpi_model_constant(input chandle model, input string port,
                                                       output longint value);
  // One sample: in_v[0 .. input_count) in, every stage output out_v[0 .. output_count) out.
  import "DPI-C" function int magfx_dpi_model_run(input chandle model,
                                                  input longint in_v[MAGFX_MAX_COLUMNS],
                                                  output longint out_v[MAGFX_MAX_COLUMNS]);

  // Blocks alone, by their own config (rounding, overflow: mode names as in the specs).
  import "DPI-C" function int magfx_dpi_atan2_create(input int input_bits, input int angle_bits,
                                                     input int iterations, input int xy_guard_bits,
                                                     input int angle_guard_bits,
                                                     input string rounding,
                                                     input int compensate_gain,
                                                     output chandle unit);
  import "DPI-C" function int magfx_dpi_atan2(input chandle unit, input longint y, input longint x,
                                              output longint angle, output longint magnitude);
  import "DPI-C" function int magfx_dpi_rotate_create(input int vector_bits, input int angle_bits,
                                                      input int iterations,
                                                      input int xy_guard_bits,
                                                      input int angle_guard_bits,
                                                      input string rounding,
                                                      output chandle unit);
  import "DPI-C" function int magfx_dpi_sincos(input chandle unit, input longint angle,
                                               output longint cos_out, output longint sin_out);
  import "DPI-C" function int magfx_dpi_rotate(input chandle unit, input longint x, input longint y,
                                               input longint angle, output longint x_out,
                                               output longint y_out);
  import "DPI-C" function int magfx_dpi_matvec_create(input int m_width, input int m_frac,
                                                      input int x_width, input int x_frac,
                                                      input int out_width, input int out_frac,
                                                      input string rounding,
                                                      input string overflow,
                                                      output chandle unit);
  import "DPI-C" function int magfx_dpi_matvec(input chandle unit, input longint m[9],
                                               input longint x[3], output longint y[3]);

  // The low `width` bits of a raw value: what a DUT port of that width carries.
  function automatic longint magfx_word(longint value, int width);
    return width >= 64 ? value : value & ((longint'(1) << width) - 1);
  endfunction

endpackage
