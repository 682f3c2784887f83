/* The C API of libmagfx_dpi.so: the bit-exact magfx models behind DPI-C, for SystemVerilog
 * scoreboards (dpi/sv/magfx_dpi_pkg.sv imports every function below) and any C caller.
 *
 *   void* model = NULL;
 *   if (magfx_dpi_model_create("default-16", "", "", 0.0, &model) != 0)
 *     fprintf(stderr, "%s\n", magfx_dpi_last_error());
 *   long long in[MAGFX_DPI_MAX_COLUMNS] = {mag_x, mag_y, mag_z, pitch, roll};
 *   long long out[MAGFX_DPI_MAX_COLUMNS];
 *   magfx_dpi_model_run(model, in, out);   // out[magfx_dpi_model_output_index(model, "heading")]
 *   magfx_dpi_destroy(model);
 *
 * Every object is a handle (SystemVerilog chandle): two models of different specs live side by
 * side. Every function returning int returns MAGFX_DPI_OK or MAGFX_DPI_ERROR (or a count/index,
 * -1 on error); on error, magfx_dpi_last_error() says what failed, naming the function, the
 * argument and its value. No function throws or aborts. docs/dpi.md is the user's guide. */
#ifndef MAGFX_DPI_H
#define MAGFX_DPI_H

#ifdef __cplusplus
extern "C" {
#endif

/* Exported from the shared library (everything else in it is hidden). */
#define MAGFX_DPI_API __attribute__((visibility("default")))

#define MAGFX_DPI_OK 0
#define MAGFX_DPI_ERROR (-1)
/* Size of the in/out arrays of magfx_dpi_model_run (the SystemVerilog package's arrays). */
#define MAGFX_DPI_MAX_COLUMNS 32

/* The message of the last failed call on this thread ("" if none failed yet). */
MAGFX_DPI_API const char* magfx_dpi_last_error(void);
/* The library's version, e.g. "0.1.0". */
MAGFX_DPI_API const char* magfx_dpi_version(void);
/* Frees a handle of any kind; NULL is ignored. */
MAGFX_DPI_API void magfx_dpi_destroy(void* handle);

/* ---- The whole pipeline --------------------------------------------------------------------
 * spec: a shipped spec name ("default-16") or a spec JSON file. calib_json: "" for the
 * documented default constants (docs/vectors.md, those of the golden vectors), else a
 * `magfx calibrate` JSON, with deviation_json ("" for none: A..E = 0) and declination_deg. */
MAGFX_DPI_API int magfx_dpi_model_create(const char* spec, const char* calib_json,
                                         const char* deviation_json, double declination_deg,
                                         void** model);
/* The columns of the vector sets (docs/vectors.md): inputs (mag_x .. roll) and every stage
 * output (centred_x .. heading), in the order of magfx_dpi_model_run's arrays. */
MAGFX_DPI_API int magfx_dpi_model_input_count(void* model);
MAGFX_DPI_API int magfx_dpi_model_output_count(void* model);
MAGFX_DPI_API const char* magfx_dpi_model_input_name(void* model, int index);  /* "" on error */
MAGFX_DPI_API const char* magfx_dpi_model_output_name(void* model, int index); /* "" on error */
MAGFX_DPI_API int magfx_dpi_model_input_index(void* model, const char* name);  /* -1 on error */
MAGFX_DPI_API int magfx_dpi_model_output_index(void* model, const char* name); /* -1 on error */
/* Width in bits and signedness (1 signed, 0 unsigned) of a column; -1 on error. */
MAGFX_DPI_API int magfx_dpi_model_input_width(void* model, int index);
MAGFX_DPI_API int magfx_dpi_model_output_width(void* model, int index);
MAGFX_DPI_API int magfx_dpi_model_output_signed(void* model, int index);
/* A quantised constant by its magfx_heading port name: off_x/y/z, mr0..mr8, dev_a..dev_e, decl
 * (sensor 2 of a dual spec: off2_x.., mr2_0..). */
MAGFX_DPI_API int magfx_dpi_model_constant(void* model, const char* port, long long* value);
/* One sample: in[0..input_count) raw input values, out[0..output_count) every stage output as a
 * raw value (signed columns sign-extended, unsigned ones zero-extended). An input outside its
 * column's range is an error naming the column and value. */
MAGFX_DPI_API int magfx_dpi_model_run(void* model, const long long* in, long long* out);

/* ---- Blocks alone, each by its own config (fixed/cordic_atan2.hpp, cordic_rotate.hpp,
 * matrix.hpp). rounding and overflow are mode names as in the specs ("half_to_even" or
 * "half-to-even", "saturate"). */
MAGFX_DPI_API int magfx_dpi_atan2_create(int input_bits, int angle_bits, int iterations,
                                         int xy_guard_bits, int angle_guard_bits,
                                         const char* rounding, int compensate_gain, void** unit);
/* angle = atan2(y, x) binary angle; magnitude = |(x, y)| (times K_n unless compensate_gain). */
MAGFX_DPI_API int magfx_dpi_atan2(void* unit, long long y, long long x, long long* angle,
                                  long long* magnitude);
MAGFX_DPI_API int magfx_dpi_rotate_create(int vector_bits, int angle_bits, int iterations,
                                          int xy_guard_bits, int angle_guard_bits,
                                          const char* rounding, void** unit);
/* (cos, sin) of a binary angle, Q2.(vector_bits-2). */
MAGFX_DPI_API int magfx_dpi_sincos(void* unit, long long angle, long long* cos_out,
                                   long long* sin_out);
/* (x, y) rotated counter-clockwise by a binary angle, gain compensated. */
MAGFX_DPI_API int magfx_dpi_rotate(void* unit, long long x, long long y, long long angle,
                                   long long* x_out, long long* y_out);
/* y = M x: M 3x3 row-major in Q(m_width, m_frac), x in Q(x_width, x_frac), y rounded once into
 * Q(out_width, out_frac) with `rounding` and `overflow` (exact products and sum before that). */
MAGFX_DPI_API int magfx_dpi_matvec_create(int m_width, int m_frac, int x_width, int x_frac,
                                          int out_width, int out_frac, const char* rounding,
                                          const char* overflow, void** unit);
MAGFX_DPI_API int magfx_dpi_matvec(void* unit, const long long* m, const long long* x,
                                   long long* y);

#ifdef __cplusplus
}
#endif

#endif /* MAGFX_DPI_H */
