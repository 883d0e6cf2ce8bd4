/* Elementary functions over short arrays; see vector_math.h.
 *
 * Each kernel works on a pair of lanes, the two doubles of the baseline
 * vector registers (SSE2, NEON), with no branch on a lane's value: the cases
 * of a reduction are picked by selects, so that the loop over the pair is
 * straight-line code the compiler vectorises. A call takes its values in
 * passes of up to VECTOR_MATH_LANES, each as many pairs as it needs. The polynomials are fitted to the
 * relative error by tools/vector_math_coefficients.py; each holds on its
 * reduced interval to better than 1e-17, so that the rounding of the few
 * operations after it sets the error. */
#include "model/vector_math.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#define LANES VECTOR_MATH_LANES
#define PAIR 2

/* The arctangent is reduced to |t| <= tan(π/8) by atan(y/x) = π/4 + atan((y − x)/(y + x)) and
 * atan(y/x) = π/2 + atan(−x/y), where atan(t) = t + t³·P(t²). */
static const double TAN_PI_8 = 0.41421356237309503;
static const double ATAN_COEFFICIENTS[] = {-0.33333333333333187, 0.19999999999950926,  -0.1428571427995767,
                                           0.11111110772592217,  -0.09090897469676378, 0.07692055449853824,
                                           -0.06663053340245798, 0.05847542047725568,  -0.05037825840946403,
                                           0.03802892501546976,  -0.017870089887888393};

/* sin r = r + r³·S(r²) and cos r = 1 − r²/2 + r⁴·C(r²) on |r| <= π/4. */
static const double SIN_COEFFICIENTS[] = {-0.1666666666666663,     0.008333333333321901,
                                          -0.000198412698294475,   2.7557313579263176e-06,
                                          -2.5050741950091883e-08, 1.589592681082381e-10};
static const double COS_COEFFICIENTS[] = {0.04166666666666659,    -0.0013888888888872496,
                                          2.48015872885483e-05,   -2.7557314101411044e-07,
                                          2.0875691268202165e-09, -1.1358082267715546e-11};

/* π/4, π/2 and π, each as the nearest double and the rest. */
static const double PI_4_HIGH = 0x1.921fb54442d18p-1, PI_4_LOW = 0x1.1a62633145c07p-55;
static const double PI_2_HIGH = 0x1.921fb54442d18p+0, PI_2_LOW = 0x1.1a62633145c07p-54;
static const double THREE_PI_4_HIGH = 0x1.2d97c7f3321d2p+1, THREE_PI_4_LOW = 0x1.a79394c9e8a0ap-54;
static const double PI_HIGH = 0x1.921fb54442d18p+1, PI_LOW = 0x1.1a62633145c07p-53;

/* π/2 in three parts, the first two of 33 bits, so that k·part is exact for |k| < 2^20: the
 * reduction x − k·π/2 of Cody and Waite, exact to far below the result's last bit within the limit. */
static const double PI_2_PART1 = 0x1.921fb544p+0, PI_2_PART2 = 0x1.0b4611a6p-34,
                    PI_2_PART3 = 0x1.3198a2e037073p-69;
static const double TWO_OVER_PI = 0x1.45f306dc9c883p-1;
/* Adding 1.5·2^52 rounds |v| < 2^51 to an integer, held in the low bits of the sum. */
static const double ROUNDING_SHIFT = 0x1.8p52;

/* The polynomials in Estrin's scheme: pairs, then pairs of pairs, so that the lanes wait on a few
 * products in turn rather than on one product per coefficient. Written out, not looped, so that the
 * loop over the lanes vectorises. */
static inline double atan_polynomial(double u)
{
    const double *c = ATAN_COEFFICIENTS;
    double u2 = u * u, u4 = u2 * u2, u8 = u4 * u4;
    double low = (c[0] + c[1] * u) + u2 * (c[2] + c[3] * u);
    double middle = (c[4] + c[5] * u) + u2 * (c[6] + c[7] * u);
    double high = (c[8] + c[9] * u) + u2 * c[10];
    return (low + u4 * middle) + u8 * high;
}

static inline double sin_polynomial(double u)
{
    const double *c = SIN_COEFFICIENTS;
    double u2 = u * u;
    return ((c[0] + c[1] * u) + u2 * (c[2] + c[3] * u)) + (u2 * u2) * (c[4] + c[5] * u);
}

static inline double cos_polynomial(double u)
{
    const double *c = COS_COEFFICIENTS;
    double u2 = u * u;
    return ((c[0] + c[1] * u) + u2 * (c[2] + c[3] * u)) + (u2 * u2) * (c[4] + c[5] * u);
}

/* Lane selects work on the bits: a comparison of doubles would be a branch (the flags keep
 * -ftrapping-math), a mask from a sign bit is integer arithmetic that vectorises. */
static const uint64_t SIGN_BIT = (uint64_t)1 << 63;

static uint64_t bits_of(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    return bits;
}

static double double_of(uint64_t bits)
{
    double x;
    memcpy(&x, &bits, sizeof x);
    return x;
}

/* All ones where the sign bit of x is clear (x >= 0, or +0 for an exact difference of zero), else zero. */
static uint64_t mask_where_not_negative(double x) { return (bits_of(x) >> 63) - 1; }

static double choose(uint64_t mask, double if_set, double otherwise)
{
    return double_of((bits_of(if_set) & mask) | (bits_of(otherwise) & ~mask));
}

/* atan(y/x) in [0, π/2] for y, x >= 0 not both zero nor both infinite, or π − atan(y/x) in the lanes
 * where ``left`` is set (x < 0 in atan2). Which reduction a lane takes is read from the signs of
 * x·tan(π/8) − y and y·tan(π/8) − x, whose rounding keeps the sign; the reflection negates the reduced
 * part and takes π less the offset, so that it costs no accuracy. */
static inline void half_plane_angle(const double *restrict y, const double *restrict x,
                                    const uint64_t *restrict left, double *restrict angle)
{
    int k;
    for (k = 0; k < PAIR; k++) {
        uint64_t below = mask_where_not_negative(x[k] * TAN_PI_8 - y[k]);          /* y/x <= tan(π/8) */
        uint64_t above = mask_where_not_negative(y[k] * TAN_PI_8 - x[k]) & ~below; /* y/x >= tan(3π/8) */
        double numerator = choose(below, y[k], choose(above, -x[k], y[k] - x[k]));
        double denominator = choose(below, x[k], choose(above, y[k], y[k] + x[k]));
        double offset_high = choose(below, choose(left[k], PI_HIGH, 0.0),
                                    choose(above, PI_2_HIGH, choose(left[k], THREE_PI_4_HIGH, PI_4_HIGH)));
        double offset_low = choose(below, choose(left[k], PI_LOW, 0.0),
                                   choose(above, PI_2_LOW, choose(left[k], THREE_PI_4_LOW, PI_4_LOW)));
        double t = double_of(bits_of(numerator / denominator) ^ (left[k] & SIGN_BIT));
        double t2 = t * t;
        double tail = t * (t2 * atan_polynomial(t2));
        angle[k] = offset_high + (t + (tail + offset_low));
    }
}

static int lanes_of_pass(int count, int start) { return count - start < LANES ? count - start : LANES; }

static void half_plane_angles(int lanes, const double *y, const double *x, const uint64_t *left,
                              double *angle)
{
    int k;
    for (k = 0; k < lanes; k += PAIR)
        half_plane_angle(y + k, x + k, left + k, angle + k);
}

void vector_atan(int count, const double *x, double *result)
{
    double magnitude[LANES], one[LANES], angle[LANES];
    uint64_t right[LANES];
    int start, k;
    for (k = 0; k < LANES; k++) {
        one[k] = 1.0;
        right[k] = 0;
    }
    for (start = 0; start < count; start += LANES) {
        int lanes = lanes_of_pass(count, start);
        for (k = 0; k < lanes + (lanes & 1); k++) /* an odd count's last pair, filled with 0 */
            magnitude[k] = k < lanes ? fabs(x[start + k]) : 0.0;
        half_plane_angles(lanes, magnitude, one, right, angle);
        for (k = 0; k < lanes; k++)
            result[start + k] = double_of(bits_of(angle[k]) | (bits_of(x[start + k]) & SIGN_BIT));
    }
}

/* atan2 as C99 has it: the sign of x, even of a zero, picks the half plane, the sign of y the half. */
void vector_atan2(int count, const double *y, const double *x, double *result)
{
    double opposite[LANES], adjacent[LANES], angle[LANES];
    uint64_t left[LANES];
    int start, k;
    for (start = 0; start < count; start += LANES) {
        int lanes = lanes_of_pass(count, start);
        for (k = 0; k < lanes + (lanes & 1); k++) {
            opposite[k] = k < lanes ? fabs(y[start + k]) : 0.0;
            adjacent[k] = k < lanes ? fabs(x[start + k]) : 1.0;
            left[k] = k < lanes ? ~mask_where_not_negative(x[start + k]) : 0;
            if (opposite[k] == adjacent[k] && (opposite[k] == 0.0 || isinf(opposite[k]))) {
                /* 0/0 lies on the x axis, ∞/∞ on the diagonal */
                adjacent[k] = 1.0;
                opposite[k] = opposite[k] == 0.0 ? 0.0 : 1.0;
            }
        }
        half_plane_angles(lanes, opposite, adjacent, left, angle);
        for (k = 0; k < lanes; k++)
            result[start + k] = double_of(bits_of(angle[k]) | (bits_of(y[start + k]) & SIGN_BIT));
    }
}

/* x = q·π/2 + r with |r| <= π/4: sin r, cos r and q mod 4 of each lane. */
static inline void reduced_sin_cos(const double *restrict x, double *restrict sine, double *restrict cosine,
                                   uint64_t *restrict quadrant)
{
    int k;
    for (k = 0; k < PAIR; k++) {
        double shifted = x[k] * TWO_OVER_PI + ROUNDING_SHIFT;
        double q = shifted - ROUNDING_SHIFT;
        double r = ((x[k] - q * PI_2_PART1) - q * PI_2_PART2) - q * PI_2_PART3;
        double u = r * r;
        quadrant[k] = bits_of(shifted) & 3u;
        /* r's sign on the sum: the same for r != 0, and sin(−0) = −0, where −0 + 0 would give +0 */
        sine[k] = double_of(bits_of(r + r * (u * sin_polynomial(u))) | (bits_of(r) & SIGN_BIT));
        cosine[k] = 1.0 - (0.5 * u - u * (u * cos_polynomial(u)));
    }
}

/* sin(q·π/2 + r) is ±sin r for even q, ±cos r for odd q; the sign flips for q mod 4 >= 2. */
static inline void sine_pair(const double *restrict x, double *restrict value)
{
    double sine[PAIR], cosine[PAIR];
    uint64_t quadrant[PAIR];
    int k;
    reduced_sin_cos(x, sine, cosine, quadrant);
    for (k = 0; k < PAIR; k++) {
        uint64_t odd = (uint64_t)0 - (quadrant[k] & 1u);
        value[k] = double_of(bits_of(choose(odd, cosine[k], sine[k])) ^ ((quadrant[k] & 2u) << 62));
    }
}

/* tan(q·π/2 + r) is tan r for even q, −1/tan r for odd q. */
static inline void tangent_pair(const double *restrict x, double *restrict value)
{
    double sine[PAIR], cosine[PAIR];
    uint64_t quadrant[PAIR];
    int k;
    reduced_sin_cos(x, sine, cosine, quadrant);
    for (k = 0; k < PAIR; k++) {
        uint64_t odd = (uint64_t)0 - (quadrant[k] & 1u);
        value[k] = choose(odd, -cosine[k], sine[k]) / choose(odd, sine[k], cosine[k]);
    }
}

/* sin or tan over count values in passes: the lanes within the reduction limit by the pair kernel,
 * libm's function for the arguments beyond it, NaN and the infinities. */
static inline void reduced_function(int count, const double *x, double *result,
                                    void (*pair)(const double *restrict, double *restrict),
                                    double (*libm)(double))
{
    double lane[LANES], value[LANES];
    int start, k;
    for (start = 0; start < count; start += LANES) {
        int lanes = lanes_of_pass(count, start);
        for (k = 0; k < lanes + (lanes & 1); k++)
            lane[k] = k < lanes && fabs(x[start + k]) <= VECTOR_MATH_REDUCTION_LIMIT ? x[start + k] : 0.0;
        for (k = 0; k < lanes; k += PAIR)
            pair(lane + k, value + k);
        for (k = 0; k < lanes; k++)
            result[start + k] =
                fabs(x[start + k]) <= VECTOR_MATH_REDUCTION_LIMIT ? value[k] : libm(x[start + k]);
    }
}

void vector_sin(int count, const double *x, double *result)
{
    reduced_function(count, x, result, sine_pair, sin);
}

void vector_tan(int count, const double *x, double *result)
{
    reduced_function(count, x, result, tangent_pair, tan);
}
