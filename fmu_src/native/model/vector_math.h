/* Elementary functions over short arrays: the arctangent, sine and tangent
 * that the model's step takes of several values at once (the six Magic
 * Formula channels of one point, its lateral equivalent slips).
 *
 * The C twin of numpy's ufuncs np.arctan, np.arctan2, np.sin and np.tan in the
 * model. Portable C99 with libm for nothing but the arguments outside the
 * reduced range: branch-free lanes that the compiler may vectorise, and the
 * same IEEE double operations on every platform, so that all builds give the
 * same bits. Accuracy against glibc's libm, measured over 10^8 arguments by
 * benchmarks/bench_vector_math.py (max ulp, mean ulp):
 *
 *   vector_atan   any double                                  see the script's output
 *   vector_atan2  any finite pair                             in fmu_src/native/README.md
 *   vector_sin    |x| <= VECTOR_MATH_REDUCTION_LIMIT, else libm
 *   vector_tan    |x| <= VECTOR_MATH_REDUCTION_LIMIT, else libm
 *
 * NaN in gives NaN out; the signs of zeros and the infinities follow C99. */
#ifndef COMBINED_SLIP_VECTOR_MATH_H
#define COMBINED_SLIP_VECTOR_MATH_H

/* |x| up to which sin and tan reduce by π/2 themselves (Cody and Waite's
 * three-part π/2); beyond, a lane takes libm's function. */
#define VECTOR_MATH_REDUCTION_LIMIT 1e5

/* result[k] = atan(x[k]) for k < count; result may be x, in each of these. */
void vector_atan(int count, const double *x, double *result);
/* result[k] = atan2(y[k], x[k]) for k < count. */
void vector_atan2(int count, const double *y, const double *x, double *result);
/* result[k] = sin(x[k]) for k < count. */
void vector_sin(int count, const double *x, double *result);
/* result[k] = tan(x[k]) for k < count. */
void vector_tan(int count, const double *x, double *result);

#endif
