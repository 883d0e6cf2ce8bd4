/* The combined-slip model of fmu_src/native/model over arrays: the entry points
 * of the library behind CombinedSlip(..., backend="native"), loaded by
 * combined_slip/model/native.py with ctypes.
 *
 * The caller passes each input and output as a base pointer with a stride in
 * bytes (0 for a broadcast value), so that numpy arrays and their broadcast
 * views are read in place. A point the model refuses or an input outside the
 * model's domain stops the evaluation and returns its index: the Python side
 * then leaves the whole call to the numpy model, which raises its own error
 * or returns its own non-finite values.
 *
 * Magic Formula curves go through blocks of points, each step of the model
 * over a whole block, so that the transcendental calls are loops the
 * compiler turns into vector calls (glibc's libmvec, when the library is
 * built with COMBINED_ARRAY_VECTOR_MATH). The formulas are those of
 * combined_slip/model/combined.py in its order of operations, as in
 * fmu_src/native/model/combined.c; the stored vectors pin both. Where a step
 * would magnify the vector functions' last-bit errors (a curve read next to
 * a zero, tan(α/2) near |α| = π/2) it calls the scalar ones, and a point
 * whose norms the block path cannot take exactly goes alone through
 * combined_slip_evaluate; which path a point takes, and so its result,
 * depends on that point only. The curves of a .tir file go point by point
 * through combined_slip_evaluate. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "model/combined.h"
#include "pure_slip/magic_formula.h"
#include "pure_slip/tir_file.h"
#include "pure_slip/tir_tire.h"

#define EXPORT __attribute__((visibility("default")))

#ifdef COMBINED_ARRAY_VECTOR_MATH
/* libmvec has vector variants of these; declaring them lets the loops below call them: 8 lanes with
 * AVX-512, else the compiler's choice (4 with AVX2, 2 with SSE). */
#ifdef __AVX512F__
#define LANES simdlen(8)
#else
#define LANES
#endif
#pragma omp declare simd notinbranch LANES
double atan(double x);
#pragma omp declare simd notinbranch LANES
double atan2(double y, double x);
#pragma omp declare simd notinbranch LANES
double sin(double x);
#pragma omp declare simd notinbranch LANES
double tan(double x);
#endif

#define BLOCK 128 /* points per block of the Magic Formula path */
/* The largest factor by which a step may magnify the last-bit errors of the vector functions before it
 * takes the scalar ones (channel, block_kinematics): vector and scalar functions differ by a few units in
 * the last place, which a factor of 100 keeps near 1e-13, inside the vectors' 1e-12. */
#define MAGNIFICATION 100.0

#define INPUTS 4
#define OUTPUTS 10 /* in the order of CombinedSlipResult */

typedef struct {
    CombinedSlip model;
    MagicFormulaTire magic_formula;
    TirModel tir;
    int blocks;                 /* 1: the Magic Formula block path; 0: point by point */
    double load_low, load_high; /* the loads the curves are read at, combined_slip_load_range */
} ArrayModel;

/* A model of the curves of ``magic_formula`` (Bx, Cx, Dx, Ex, By, ..., Ez) or, when ``tir_path`` is not
 * NULL, of that .tir file. NULL when out of memory, when the file cannot be read or when the choices are
 * ones CombinedSlip refuses. */
EXPORT ArrayModel *combined_array_create(const double *magic_formula, const char *tir_path, int tir_shifts,
                                         int adhesion, int sliding, int friction, double rho_x, double rho_y,
                                         double v0, int driving_correction, int carcass_compensation,
                                         double limit_slip_x, double limit_slip_y)
{
    char message[1024];
    ArrayModel *array = calloc(1, sizeof *array);
    CombinedSlip *model;
    if (!array)
        return NULL;
    model = &array->model;
    if (tir_path) {
        if (tir_load(tir_path, tir_shifts, &array->tir, message, sizeof message) != 0) {
            free(array);
            return NULL;
        }
        model->pure_slip = tir_pure_slip(&array->tir);
    } else {
        MagicFormula *channels[3] = {&array->magic_formula.x, &array->magic_formula.y,
                                     &array->magic_formula.z};
        int i;
        for (i = 0; i < 3; i++) {
            channels[i]->B = magic_formula[4 * i];
            channels[i]->C = magic_formula[4 * i + 1];
            channels[i]->D = magic_formula[4 * i + 2];
            channels[i]->E = magic_formula[4 * i + 3];
        }
        model->pure_slip = magic_formula_pure_slip(&array->magic_formula);
        array->blocks = 1;
    }
    model->adhesion = (EquivalentSlip)adhesion;
    model->sliding = (EquivalentSlip)sliding;
    model->friction = (FrictionModel)friction;
    model->rho_x = rho_x;
    model->rho_y = rho_y;
    model->v0 = v0;
    model->driving_correction = driving_correction;
    model->carcass_compensation = carcass_compensation;
    model->limit_slip_x = limit_slip_x;
    model->limit_slip_y = limit_slip_y;
    if (combined_slip_check(model, message, sizeof message) != 0) {
        free(array);
        return NULL;
    }
    curve_load_range(&model->pure_slip, &array->load_low, &array->load_high);
    return array;
}

EXPORT void combined_array_free(ArrayModel *array) { free(array); }

static double element(const char *base, ptrdiff_t stride, size_t i)
{
    return *(const double *)(base + (ptrdiff_t)i * stride);
}

/* The inputs CombinedSlip.evaluate accepts: finite, |λ| ≤ 1, |α| ≤ π/2, v ≥ 0 (x − x == 0: finite). */
static int in_domain(double lam, double alpha, double v, double Fz)
{
    return fabs(lam) <= 1.0 && fabs(alpha) <= 0.5 * 3.14159265358979323846 && v >= 0.0 && v - v == 0.0
           && Fz - Fz == 0.0;
}

/* ---- Magic Formula curves, a block at a time ---- */

/* np.minimum and np.maximum of numbers that are not NaN, in a form the loops below vectorise (fmin and fmax,
 * with their NaN rules, do not). */
static double min_of(double a, double b) { return b < a ? b : a; }

static double max_of(double a, double b) { return b > a ? b : a; }

static void vector_atan(const double *restrict x, double *restrict y)
{
    size_t i;
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        y[i] = atan(x[i]);
}

static void vector_sin(const double *restrict x, double *restrict y)
{
    size_t i;
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        y[i] = sin(x[i]);
}

static void vector_tan(const double *restrict x, double *restrict y)
{
    size_t i;
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        y[i] = tan(x[i]);
}

static void vector_atan2(const double *restrict y, const double *restrict x, double *restrict angle)
{
    size_t i;
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        angle[i] = atan2(y[i], x[i]);
}

/* The scalar tan: through a volatile pointer the compiler cannot turn its calls into the vector variant. */
static double (*volatile scalar_tan)(double) = tan;

/* The curve's scalar twin, the point model's: fx0, fy0 or mz0 of a PureSlip, and its data. */
typedef struct {
    double (*at)(const void *data, double x, double Fz);
    const void *data;
} ScalarCurve;

/* sign · (D·Fz)·sin(C·arctan(Bx − E(Bx − arctan Bx))), MagicFormula.__call__ with the sign of the curve.
 * Next to a zero of the sine (a curve with C > 2 crossing zero at large slip) the last bits by which the
 * vector functions may differ from the scalar ones become a large relative error of the force, magnified
 * by |φ cot φ| ≤ |φ / sin φ|, which the sliding direction passes on to the other force: there the force is
 * the scalar twin's, as in the point model and numpy. */
static void channel(const MagicFormula *mf, double sign, ScalarCurve scalar, const double *restrict x,
                    const double *restrict load, double *restrict y)
{
    double bx[BLOCK], inner[BLOCK], phase[BLOCK];
    size_t i;
    int near_zero = 0;
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        bx[i] = mf->B * x[i];
    vector_atan(bx, inner);
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        inner[i] = bx[i] - mf->E * (bx[i] - inner[i]);
    vector_atan(inner, phase);
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        phase[i] = mf->C * phase[i];
    vector_sin(phase, inner);
#pragma omp simd reduction(| : near_zero)
    for (i = 0; i < BLOCK; i++) {
        y[i] = sign * ((mf->D * load[i]) * inner[i]);
        near_zero |= fabs(phase[i]) > MAGNIFICATION * fabs(inner[i]);
    }
    for (i = 0; near_zero && i < BLOCK; i++)
        if (fabs(phase[i]) > MAGNIFICATION * fabs(inner[i]))
            y[i] = scalar.at(scalar.data, x[i], load[i]);
}

static ScalarCurve longitudinal_curve(const ArrayModel *array)
{
    ScalarCurve curve = {array->model.pure_slip.fx0, array->model.pure_slip.data};
    return curve;
}

static ScalarCurve lateral_curve(const ArrayModel *array)
{
    ScalarCurve curve = {array->model.pure_slip.fy0, array->model.pure_slip.data};
    return curve;
}

static ScalarCurve aligning_curve(const ArrayModel *array)
{
    ScalarCurve curve = {array->model.pure_slip.mz0, array->model.pure_slip.data};
    return curve;
}

static double sign_of(double x) { return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0); }

static double clip_unit(double x) { return min_of(max_of(x, -1.0), 1.0); }

static double denominator_p(double psi, double rho)
{
    return 3.0 * rho + psi * ((3.0 - 6.0 * rho) + (3.0 * rho - 2.0) * psi);
}

/* F0(x)/x, with its limit −C below 1e-8: combined.secant_slope. */
static double secant(double force, double slip, double stiffness)
{
    return fabs(slip) < 1e-8 ? -stiffness : force / slip;
}

/* Whether √(x² + y²) = ``norm`` is slips.norm: inside [1e-150, 1e150], or both components 0. Elsewhere the
 * squares may have under- or overflowed and slips.norm takes hypot; that point then goes through the
 * point model, combined_slip_evaluate, and only that point. */
static int exact_norm(double norm, double x, double y)
{
    return ((norm >= 1e-150) & (norm <= 1e150)) | ((x == 0.0) & (y == 0.0));
}

static double scale_of(double sigma, double force, double slip, double complement, double limit,
                       double stiffness, double rho)
{
    double psi0 = fabs(slip) / max_of(fabs(slip), limit * complement);
    return (3.0 * rho) * sigma * complement * secant(force, slip, stiffness) / denominator_p(psi0, rho);
}

static double estimate_of(double force, double slip, double complement, double limit, double stiffness,
                          double rho)
{
    double saturating = max_of(fabs(slip), limit * complement);
    return secant(force, slip, stiffness) * saturating / -denominator_p(fabs(slip) / saturating, rho);
}

/* The kinematics of a block, slips.kinematics, and the quantities the equivalent slips are made of. */
typedef struct {
    double load[BLOCK], load_scale[BLOCK], c_lambda[BLOCK], c_alpha[BLOCK], c_z[BLOCK], limit_x[BLOCK],
        limit_y[BLOCK];
    double lam[BLOCK], cos_alpha[BLOCK], sin_alpha[BLOCK], slip_x[BLOCK], numerator[BLOCK];
    double denominator[BLOCK], psi[BLOCK], sigma_x[BLOCK], sigma_y[BLOCK], cos_beta[BLOCK], sin_beta[BLOCK];
    double slip_speed[BLOCK], speed_ratio[BLOCK];
} BlockKinematics;

/* An equivalent pure slip angle over a block, LateralPureSlip, with F0y there. */
typedef struct {
    int used;
    double alpha0[BLOCK], sin0[BLOCK], cos0[BLOCK], force[BLOCK];
} BlockLateral;

/* Marks in ``pointwise`` the points whose norm is not exact (exact_norm). */
static void block_lateral(const ArrayModel *array, EquivalentSlip variant, const BlockKinematics *k,
                          BlockLateral *out, int64_t *restrict pointwise)
{
    double opposite[BLOCK], adjacent[BLOCK];
    size_t i;
    if (variant == SLIP_DEFORMATION || variant == SLIP_REGION) {
        int region = variant == SLIP_REGION;
#pragma omp simd
        for (i = 0; i < BLOCK; i++) {
            double o = region ? copysign(k->limit_y[i] * k->numerator[i], k->sin_alpha[i]) : k->sin_alpha[i];
            double a = k->denominator[i];
            double norm = sqrt(o * o + a * a);
            double degenerate = norm == 0.0;
            double divisor = norm + degenerate;
            pointwise[i] |= !exact_norm(norm, o, a);
            opposite[i] = o;
            adjacent[i] = a;
            out->sin0[i] = o / divisor;
            out->cos0[i] = (a + degenerate) / divisor;
        }
    } else {
        int velocity = variant == SLIP_VELOCITY;
#pragma omp simd
        for (i = 0; i < BLOCK; i++) {
            double s = velocity ? copysign(min_of(k->speed_ratio[i] * k->slip_speed[i], 1.0), k->sin_alpha[i])
                                : clip_unit(k->speed_ratio[i] * k->sin_alpha[i]);
            double c = sqrt(1.0 - s * s);
            opposite[i] = out->sin0[i] = s;
            adjacent[i] = out->cos0[i] = c;
        }
    }
    vector_atan2(opposite, adjacent, out->alpha0);
    channel(&array->magic_formula.y, -1.0, lateral_curve(array), out->alpha0, k->load, out->force);
    out->used = 1;
}

/* λ0 of an equivalent-slip variant over a block, (150a), (153a), (155a), (158a). */
static void block_longitudinal(EquivalentSlip variant, const BlockKinematics *k, double *lam0)
{
    size_t i;
    switch (variant) {
    case SLIP_DEFORMATION:
        for (i = 0; i < BLOCK; i++)
            lam0[i] = k->lam[i];
        break;
    case SLIP_REGION:
#pragma omp simd
        for (i = 0; i < BLOCK; i++) {
            double region_slip = k->limit_x[i] * k->numerator[i];
            double braking = region_slip / (k->denominator[i] + region_slip);
            double driving = region_slip / max_of(k->denominator[i] - region_slip, region_slip);
            lam0[i] = braking * (k->lam[i] > 0.0 ? 1.0 : 0.0) - driving * (k->lam[i] < 0.0 ? 1.0 : 0.0);
        }
        break;
    case SLIP_VELOCITY:
#pragma omp simd
        for (i = 0; i < BLOCK; i++)
            lam0[i] = sign_of(k->lam[i]) * min_of(k->speed_ratio[i] * k->slip_speed[i], 1.0);
        break;
    default:
#pragma omp simd
        for (i = 0; i < BLOCK; i++)
            lam0[i] = clip_unit(k->speed_ratio[i] * k->slip_x[i]);
    }
}

/* F0x at the equivalent slips λ0 of a block, with the driving correction (108) or (109) when it applies. */
static void block_fx0(const ArrayModel *array, int adhesion, const double *lam0, const double *load,
                      double *force)
{
    double argument[BLOCK];
    size_t i;
    int corrected = array->model.driving_correction;
    if (!corrected) {
        channel(&array->magic_formula.x, -1.0, longitudinal_curve(array), lam0, load, force);
        return;
    }
    if (adhesion) {
#pragma omp simd
        for (i = 0; i < BLOCK; i++)
            argument[i] = fabs(lam0[i]) / (1.0 - 2.0 * min_of(lam0[i], 0.0));
    } else {
#pragma omp simd
        for (i = 0; i < BLOCK; i++)
            argument[i] = fabs(lam0[i]);
    }
    channel(&array->magic_formula.x, -1.0, longitudinal_curve(array), argument, load, force);
#pragma omp simd
    for (i = 0; i < BLOCK; i++)
        force[i] = sign_of(lam0[i]) * force[i];
}

/* Cλ, Cα > 0 and finite limit slips > 0, the checks of CombinedSlip._evaluate_block (x − x == 0: finite). */
static int usable(double c_lambda, double c_alpha, double limit_x, double limit_y)
{
    return (c_lambda > 0.0) & (c_alpha > 0.0) & (limit_x - limit_x == 0.0) & (limit_x > 0.0)
           & (limit_y - limit_y == 0.0) & (limit_y > 0.0);
}

/* Kinematics of a block: limit slips at each load, (94a) and (105) or (94b), then slips.kinematics.
 * -1, or the index of the first point whose stiffness or limit slips the model refuses. Each point
 * whose norms are not exact (exact_norm) is marked in ``pointwise``. */
static int block_kinematics(const ArrayModel *array, const double *lam, const double *alpha, const double *v,
                            const double *Fz, BlockKinematics *k, int64_t *restrict pointwise)
{
    const CombinedSlip *model = &array->model;
    const MagicFormulaTire *tire = &array->magic_formula;
    const double PI = 3.14159265358979323846;
    double shape_x = tire->x.C >= 1.0 ? 1.0 : sin(0.5 * PI * tire->x.C);
    double shape_y = tire->y.C >= 1.0 ? 1.0 : sin(0.5 * PI * tire->y.C);
    const double slope_x = tire->x.B * tire->x.C * tire->x.D, slope_y = tire->y.B * tire->y.C * tire->y.D;
    const double slope_z = tire->z.B * tire->z.C * tire->z.D;
    const double peak_x = tire->x.D * shape_x, peak_y = tire->y.D * shape_y;
    const double explicit_x = model->limit_slip_x, explicit_y = model->limit_slip_y;
    const int carcass = model->carcass_compensation;
    const double low = array->load_low, high = array->load_high;
    double half[BLOCK], t[BLOCK];
    size_t i;
    int bad = 0, steep = 0;
#pragma omp simd
    for (i = 0; i < BLOCK; i++) {
        double given = Fz[i] > 0.0 ? Fz[i] : 1.0; /* evaluation_load: MagicFormulaTire has no nominal_load */
        double load = min_of(max_of(given, low), high);
        double c_lambda = slope_x * load, c_alpha = slope_y * load;
        double derived_y =
            carcass ? (peak_y * load) * (2.0 / c_lambda + 1.0 / c_alpha) : 3.0 * (peak_y * load) / c_alpha;
        k->load[i] = load;
        k->load_scale[i] = given / load; /* exactly 1 where the load is inside the range */
        k->c_lambda[i] = c_lambda;
        k->c_alpha[i] = c_alpha;
        k->c_z[i] = slope_z * load;
        k->limit_x[i] = explicit_x > 0.0 ? explicit_x : 3.0 * (peak_x * load) / c_lambda;
        k->limit_y[i] = explicit_y > 0.0 ? explicit_y : derived_y;
        half[i] = 0.5 * alpha[i];
    }
#pragma omp simd reduction(| : bad)
    for (i = 0; i < BLOCK; i++)
        bad |= !usable(k->c_lambda[i], k->c_alpha[i], k->limit_x[i], k->limit_y[i]);
    if (bad)
        for (i = 0; i < BLOCK; i++)
            if (!usable(k->c_lambda[i], k->c_alpha[i], k->limit_x[i], k->limit_y[i]))
                return (int)i;
    vector_tan(half, t);
    /* Near |α| = π/2, cos α = (1 − t²)/(1 + t²) magnifies the error of t by 4t²/(1 − t⁴): there t is
     * the scalar tan's, as numpy's (at α = π/2 a last bit of t is all of cos α, and so of Fx). */
#pragma omp simd reduction(| : steep)
    for (i = 0; i < BLOCK; i++)
        steep |= 4.0 * (t[i] * t[i]) > MAGNIFICATION * (1.0 - (t[i] * t[i]) * (t[i] * t[i]));
    for (i = 0; steep && i < BLOCK; i++)
        if (4.0 * (t[i] * t[i]) > MAGNIFICATION * (1.0 - (t[i] * t[i]) * (t[i] * t[i])))
            t[i] = scalar_tan(half[i]);
#pragma omp simd
    for (i = 0; i < BLOCK; i++) {
        double t2 = t[i] * t[i];
        double inverse = 1.0 / (1.0 + t2);
        double cos_alpha = (1.0 - t2) * inverse, sin_alpha = 2.0 * t[i] * inverse;
        double slip_x = lam[i] * cos_alpha;
        double nx = slip_x / k->limit_x[i], ny = sin_alpha / k->limit_y[i];
        double numerator = sqrt(nx * nx + ny * ny);
        double norm = sqrt(slip_x * slip_x + sin_alpha * sin_alpha);
        double divisor = norm + (norm == 0.0);
        double denominator = (1.0 - lam[i]) * cos_alpha;
        double saturating = max_of(numerator, denominator);
        double factor = (numerator < denominator) / saturating;
        pointwise[i] = !exact_norm(numerator, nx, ny) | !exact_norm(norm, slip_x, sin_alpha);
        k->lam[i] = lam[i];
        k->cos_alpha[i] = cos_alpha;
        k->sin_alpha[i] = sin_alpha;
        k->slip_x[i] = slip_x;
        k->numerator[i] = numerator;
        k->denominator[i] = denominator;
        k->psi[i] = numerator / saturating;
        k->sigma_x[i] = slip_x * factor;
        k->sigma_y[i] = sin_alpha * factor;
        k->cos_beta[i] = slip_x / divisor;
        k->sin_beta[i] = sin_alpha / divisor;
        k->slip_speed[i] = norm;
        k->speed_ratio[i] = v[i] / model->v0;
    }
    return -1;
}

/* CombinedSlip._evaluate_block over one block of Magic Formula points, of which the first ``n`` count.
 * -1, or the index of the first of them that is refused or has an output that is not finite. The points
 * marked in ``pointwise`` (an inexact norm) are not checked: their outputs are the point model's. */
static int block_evaluate(const ArrayModel *array, size_t n, const double *lam, const double *alpha,
                          const double *v, const double *Fz, double *const *out, int64_t *restrict pointwise)
{
    BlockKinematics k;
    BlockLateral lateral[SLIP_VARIANT_COUNT];
    const CombinedSlip *model = &array->model;
    double lam_adhesion[BLOCK], fx_adhesion[BLOCK], lam_sliding[BLOCK], fx_sliding[BLOCK], mz_region[BLOCK];
    const BlockLateral *adhesion, *sliding, *region;
    double probe = 0.0;
    int refused = block_kinematics(array, lam, alpha, v, Fz, &k, pointwise);
    const int projection = model->friction == FRICTION_PROJECTION,
              collinear = model->friction == FRICTION_COLLINEAR;
    size_t i;
    int variant;
    if (refused >= 0)
        return refused;
    for (variant = 0; variant < SLIP_VARIANT_COUNT; variant++)
        lateral[variant].used = 0;
    block_lateral(array, model->adhesion, &k, &lateral[model->adhesion], pointwise);
    if (!lateral[model->sliding].used)
        block_lateral(array, model->sliding, &k, &lateral[model->sliding], pointwise);
    if (!lateral[SLIP_REGION].used)
        block_lateral(array, SLIP_REGION, &k, &lateral[SLIP_REGION], pointwise);
    adhesion = &lateral[model->adhesion];
    sliding = &lateral[model->sliding];
    region = &lateral[SLIP_REGION];
    block_longitudinal(model->adhesion, &k, lam_adhesion);
    block_longitudinal(model->sliding, &k, lam_sliding);
    block_fx0(array, 1, lam_adhesion, k.load, fx_adhesion);
    block_fx0(array, 0, lam_sliding, k.load, fx_sliding);
    channel(&array->magic_formula.z, 1.0, aligning_curve(array), region->alpha0, k.load, mz_region);

#pragma omp simd reduction(+ : probe)
    for (i = 0; i < BLOCK; i++) {
        double psi = k.psi[i], rho_x = model->rho_x, rho_y = model->rho_y;
        double c_lambda = k.c_lambda[i], c_alpha = k.c_alpha[i];
        double on_ground = Fz[i] > 0.0;
        double scale_x, scale_y, one_minus_psi, adhering, Fax, Fay, mu_x, mu_y, cos_f, sin_f, sliding_load;
        double Fsx, Fsy, half_length, abs_sin_f, trail, complement, fraction, Mz_lateral, compliance;
        double polynomial, Mz_deformation;
        double lam0 = lam_adhesion[i], wx, wy, norm, divisor;
        scale_x = scale_of(k.sigma_x[i], fx_adhesion[i], lam0, 1.0 - lam0, k.limit_x[i], c_lambda, rho_x);
        scale_y = scale_of(k.sigma_y[i], adhesion->force[i], adhesion->sin0[i], adhesion->cos0[i],
                           k.limit_y[i], c_alpha, rho_y);
        one_minus_psi = 1.0 - psi;
        adhering = one_minus_psi * one_minus_psi;
        Fax = scale_x * adhering;
        Fay = scale_y * adhering;

        lam0 = lam_sliding[i];
        mu_x = estimate_of(fx_sliding[i], lam0, 1.0 - lam0, k.limit_x[i], c_lambda, rho_x);
        mu_y =
            estimate_of(sliding->force[i], sliding->sin0[i], sliding->cos0[i], k.limit_y[i], c_alpha, rho_y);
        /* sliding_direction: (cos β, sin β) for projection, else the unit vector of the weighted one */
        wx = collinear ? mu_y * k.cos_beta[i] : mu_x * k.cos_beta[i];
        wy = collinear ? mu_x * k.sin_beta[i] : mu_y * k.sin_beta[i];
        norm = sqrt(wx * wx + wy * wy);
        divisor = norm + (norm == 0.0);
        pointwise[i] |= !projection & !exact_norm(norm, wx, wy);
        cos_f = projection ? k.cos_beta[i] : wx / divisor;
        sin_f = projection ? k.sin_beta[i] : wy / divisor;
        sliding_load = psi * psi * (3.0 - 2.0 * psi);
        Fsx = -mu_x * sliding_load * cos_f;
        Fsy = -mu_y * sliding_load * sin_f;

        half_length = 3.0 * max_of(k.c_z[i], 0.0) / c_alpha;
        abs_sin_f = fabs(sin_f);
        trail = half_length * (4.0 * psi - 1.0) / 3.0;
        complement = 1.0 - psi;
        fraction = 3.0 * rho_y * (complement * complement) / denominator_p(psi, rho_y);
        Mz_lateral =
            mz_region[i] * abs_sin_f
            + trail * fraction
                  * (k.sigma_y[i] * region->cos0[i] * secant(region->force[i], region->sin0[i], c_alpha)
                     - region->force[i] * abs_sin_f);
        compliance = half_length * (1.0 / c_lambda - 1.0 / c_alpha);
        polynomial = psi * psi * psi * (10.0 - 15.0 * psi + 6.0 * psi * psi);
        Mz_deformation = compliance
                         * ((4.0 / 3.0) * scale_x * scale_y * (adhering * one_minus_psi)
                            + 1.2 * mu_x * mu_y * cos_f * sin_f * polynomial);

        /* the forces at the clamped load scaled back to the load, then zero off the ground */
        Fax = Fax * k.load_scale[i] * on_ground;
        Fsx = Fsx * k.load_scale[i] * on_ground;
        Fay = Fay * k.load_scale[i] * on_ground;
        Fsy = Fsy * k.load_scale[i] * on_ground;
        Mz_lateral = Mz_lateral * k.load_scale[i] * on_ground;
        Mz_deformation = Mz_deformation * k.load_scale[i] * on_ground;
        out[0][i] = Fax + Fsx;
        out[1][i] = Fay + Fsy;
        out[2][i] = Mz_lateral + Mz_deformation;
        out[3][i] = Fax;
        out[4][i] = Fsx;
        out[5][i] = Fay;
        out[6][i] = Fsy;
        out[7][i] = Mz_lateral;
        out[8][i] = Mz_deformation;
        out[9][i] = psi * on_ground;
        /* x − x is 0 for a finite x and NaN otherwise; a padding lane is a copy of the first point */
        probe += pointwise[i]
                     ? 0.0
                     : (Fax - Fax) + (Fsx - Fsx) + (Fay - Fay) + (Fsy - Fsy) + (Mz_lateral - Mz_lateral)
                           + (Mz_deformation - Mz_deformation) + (out[0][i] - out[0][i])
                           + (out[1][i] - out[1][i]) + (out[2][i] - out[2][i]) + (out[9][i] - out[9][i]);
    }
    if (probe == 0.0)
        return -1;
    for (i = 0; i < n; i++)
        for (variant = 0; variant < OUTPUTS && !pointwise[i]; variant++)
            if (!isfinite(out[variant][i]))
                return (int)i;
    return -1;
}

/* Points ``start`` to ``start + count`` one at a time through the FMU's model, combined_slip_evaluate. */
static long evaluate_points(const ArrayModel *array, size_t start, size_t count, char *const *data,
                            const ptrdiff_t *strides)
{
    char message[8]; /* the reason is not used: the numpy model reports it */
    size_t i;
    for (i = start; i < start + count; i++) {
        double lam = element(data[0], strides[0], i), alpha = element(data[1], strides[1], i);
        double v = element(data[2], strides[2], i), Fz = element(data[3], strides[3], i);
        CombinedSlipResult r;
        double parts[OUTPUTS];
        int k;
        if (!in_domain(lam, alpha, v, Fz))
            return (long)i;
        if (combined_slip_evaluate(&array->model, lam, alpha, v, Fz, &r, message, sizeof message) != 0)
            return (long)i;
        parts[0] = r.Fx;
        parts[1] = r.Fy;
        parts[2] = r.Mz;
        parts[3] = r.Fx_adhesion;
        parts[4] = r.Fx_sliding;
        parts[5] = r.Fy_adhesion;
        parts[6] = r.Fy_sliding;
        parts[7] = r.Mz_lateral;
        parts[8] = r.Mz_deformation;
        parts[9] = r.psi;
        for (k = 0; k < OUTPUTS; k++)
            *(double *)(data[INPUTS + k] + (ptrdiff_t)i * strides[INPUTS + k]) = parts[k];
    }
    return -1;
}

/* Every block is a whole one: a shorter one is padded with copies of its first point, so that each point
 * goes through the same vector code wherever it lies in the array (the remainder of a loop over fewer
 * points would call the scalar functions, whose last bit may differ). A point marked for the point model
 * goes through it alone; its neighbours keep their block results. */
static long evaluate_blocks(const ArrayModel *array, size_t count, char *const *data,
                            const ptrdiff_t *strides)
{
    double inputs[INPUTS][BLOCK], outputs[OUTPUTS][BLOCK];
    int64_t pointwise[BLOCK]; /* as wide as a double: the loops that set it stay vector loops */
    const double *in[INPUTS];
    double *out[OUTPUTS];
    size_t start, i;
    int k, direct_outputs = 1;
    for (k = 0; k < OUTPUTS; k++)
        direct_outputs = direct_outputs && strides[INPUTS + k] == (ptrdiff_t)sizeof(double);
    for (start = 0; start < count; start += BLOCK) {
        size_t n = count - start < BLOCK ? count - start : BLOCK;
        int whole = n == BLOCK, refused, outside = 0;
        /* Whole contiguous blocks are used in place; the others go through a block buffer. */
        for (k = 0; k < INPUTS; k++) {
            if (whole && strides[k] == (ptrdiff_t)sizeof(double)) {
                in[k] = (const double *)data[k] + start;
            } else {
                for (i = 0; i < BLOCK; i++)
                    inputs[k][i] = element(data[k], strides[k], start + (i < n ? i : 0));
                in[k] = inputs[k];
            }
        }
        for (k = 0; k < OUTPUTS; k++)
            out[k] = whole && direct_outputs ? (double *)data[INPUTS + k] + start : outputs[k];
#pragma omp simd reduction(| : outside)
        for (i = 0; i < n; i++)
            outside |= !in_domain(in[0][i], in[1][i], in[2][i], in[3][i]);
        if (outside)
            for (i = 0; i < n; i++)
                if (!in_domain(in[0][i], in[1][i], in[2][i], in[3][i]))
                    return (long)(start + i);
        refused = block_evaluate(array, n, in[0], in[1], in[2], in[3], out, pointwise);
        if (refused >= 0)
            return (long)(start + (size_t)refused);
        if (out[0] == outputs[0])
            for (k = 0; k < OUTPUTS; k++)
                for (i = 0; i < n; i++)
                    *(double *)(data[INPUTS + k] + (ptrdiff_t)(start + i) * strides[INPUTS + k]) =
                        outputs[k][i];
        for (i = 0; i < n; i++) {
            long point = pointwise[i] ? evaluate_points(array, start + i, 1, data, strides) : -1;
            if (point >= 0)
                return point;
        }
    }
    return -1;
}

/* Evaluates ``count`` points; data[0..3] are λ, α, v, Fz and data[4..13] the outputs, each with its
 * stride in bytes. Returns -1, or the index of the first point that is outside the model's domain or
 * that the model refuses; the outputs before it are written. */
EXPORT long combined_array_evaluate(const ArrayModel *array, size_t count, char *const *data,
                                    const ptrdiff_t *strides)
{
    return array->blocks ? evaluate_blocks(array, count, data, strides)
                         : evaluate_points(array, 0, count, data, strides);
}
