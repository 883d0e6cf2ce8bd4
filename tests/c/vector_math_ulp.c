/* The error of the kernels of model/vector_math.h against libm, in units in
 * the last place of libm's result, over COUNT pseudo-random arguments per
 * domain (COUNT rounded up to whole chunks of 60000; a fixed xorshift
 * sequence, so that each run draws the same):
 *
 *   vector_math_ulp COUNT
 *       one line per function and domain: "NAME DOMAIN max_ulp MAX mean_ulp
 *       MEAN worst_argument X [Y] ns_per_value NS libm NS", the times in
 *       CPU time of this thread
 *   vector_math_ulp special
 *       "NAME Y X OURS LIBM" (%a) at the signed zeros, the infinities and
 *       NaN, each function of a batch of them
 *
 * Exit status 0. Compiled with the model's sources:
 *   gcc -std=c99 -O2 -I fmu_src/native tests/c/vector_math_ulp.c \
 *       fmu_src/native/model/vector_math.c -lm
 * (benchmarks/bench_vector_math.py does it). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "model/vector_math.h"

#define BATCH 6     /* the six channels of one point, as the step takes them */
#define CHUNK 60000 /* arguments drawn, then timed through the kernel, then checked */

static uint64_t state = 0x9e3779b97f4a7c15u;

static double uniform(void) /* [0, 1) */
{
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return (double)(state >> 11) * 0x1p-53;
}

static double between(double low, double high) { return low + (high - low) * uniform(); }

/* ±2^e, e uniform in [-30, 30]: the magnitudes of slips, angles and their ratios alike. */
static double scattered(void)
{
    double value = ldexp(1.0 + uniform(), (int)floor(between(-30.0, 30.0)));
    return uniform() < 0.5 ? -value : value;
}

/* |a − b| in units of the last place of b; 0 when both are the same NaN or infinity. */
static double ulp_error(double a, double b)
{
    double unit;
    if (a == b || (isnan(a) && isnan(b)))
        return 0.0;
    if (!isfinite(a) || !isfinite(b))
        return INFINITY;
    unit = b == 0.0 ? nextafter(0.0, 1.0) : nextafter(fabs(b), INFINITY) - fabs(b);
    return fabs(a - b) / unit;
}

typedef enum { ATAN, ATAN2, SIN, TAN } Function;

typedef struct {
    const char *name, *domain;
    Function function;
    double low, high; /* uniform in [low, high]; low == high: scattered() */
} Domain;

static double seconds(void)
{
    struct timespec now;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

static double argument(const Domain *d) { return d->low == d->high ? scattered() : between(d->low, d->high); }

/* The kernel over CHUNK arguments in batches of BATCH, as the step calls it. */
static void kernel(Function function, const double *y, const double *x, double *result)
{
    long k;
    for (k = 0; k < CHUNK; k += BATCH) {
        switch (function) {
        case ATAN:
            vector_atan(BATCH, x + k, result + k);
            break;
        case ATAN2:
            vector_atan2(BATCH, y + k, x + k, result + k);
            break;
        case SIN:
            vector_sin(BATCH, x + k, result + k);
            break;
        default:
            vector_tan(BATCH, x + k, result + k);
            break;
        }
    }
}

static double reference(Function function, double y, double x)
{
    switch (function) {
    case ATAN:
        return atan(x);
    case ATAN2:
        return atan2(y, x);
    case SIN:
        return sin(x);
    default:
        return tan(x);
    }
}

static void measure(const Domain *d, long count)
{
    static double y[CHUNK], x[CHUNK], ours[CHUNK], expected[CHUNK];
    double worst = 0.0, sum = 0.0, worst_y = 0.0, worst_x = 0.0, elapsed = 0.0, libm_elapsed = 0.0;
    long done, k;
    for (done = 0; done < count; done += CHUNK) {
        double begin;
        for (k = 0; k < CHUNK; k++) {
            y[k] = argument(d);
            x[k] = argument(d);
        }
        begin = seconds();
        kernel(d->function, y, x, ours);
        elapsed += seconds() - begin;
        begin = seconds();
        for (k = 0; k < CHUNK; k++)
            expected[k] = reference(d->function, y[k], x[k]);
        libm_elapsed += seconds() - begin;
        for (k = 0; k < CHUNK; k++) {
            double error = ulp_error(ours[k], expected[k]);
            sum += error;
            if (error > worst) {
                worst = error;
                worst_y = y[k];
                worst_x = x[k];
            }
        }
    }
    if (d->function == ATAN2)
        printf("%s %s max_ulp %.3f mean_ulp %.4f worst_argument %.17g %.17g ns_per_value %.2f libm %.2f\n",
               d->name, d->domain, worst, sum / (double)done, worst_y, worst_x, 1e9 * elapsed / (double)done,
               1e9 * libm_elapsed / (double)done);
    else
        printf("%s %s max_ulp %.3f mean_ulp %.4f worst_argument %.17g ns_per_value %.2f libm %.2f\n", d->name,
               d->domain, worst, sum / (double)done, worst_x, 1e9 * elapsed / (double)done,
               1e9 * libm_elapsed / (double)done);
}

/* atan2 at each pair of the special values, and atan, sin and tan at each value. */
static void special(void)
{
    static const double values[] = {0.0, -0.0, 1.0, -1.0, INFINITY, -INFINITY, NAN, 1e-310, -1e300};
    enum { N = sizeof values / sizeof values[0] };
    double y[N * N], x[N * N], ours[N * N];
    int i, j;
    for (i = 0; i < N; i++)
        for (j = 0; j < N; j++) {
            y[i * N + j] = values[i];
            x[i * N + j] = values[j];
        }
    vector_atan2(N * N, y, x, ours);
    for (i = 0; i < N * N; i++)
        printf("atan2 %a %a %a %a\n", y[i], x[i], ours[i], atan2(y[i], x[i]));
    vector_atan(N, values, ours);
    for (i = 0; i < N; i++)
        printf("atan 0 %a %a %a\n", values[i], ours[i], atan(values[i]));
    vector_sin(N, values, ours);
    for (i = 0; i < N; i++)
        printf("sin 0 %a %a %a\n", values[i], ours[i], sin(values[i]));
    vector_tan(N, values, ours);
    for (i = 0; i < N; i++)
        printf("tan 0 %a %a %a\n", values[i], ours[i], tan(values[i]));
}

int main(int argc, char **argv)
{
    static const Domain domains[] = {
        {"atan", "[-4,4]", ATAN, -4.0, 4.0},
        {"atan", "+-2^[-30,30]", ATAN, 0.0, 0.0},
        {"atan2", "[-1,1]^2", ATAN2, -1.0, 1.0},
        {"atan2", "+-2^[-30,30]^2", ATAN2, 0.0, 0.0},
        {"sin", "[-2pi,2pi]", SIN, -6.283185307179586, 6.283185307179586},
        {"sin", "[-1e5,1e5]", SIN, -1e5, 1e5},
        {"tan", "[-pi/2,pi/2]", TAN, -1.5707963267948966, 1.5707963267948966},
        {"tan", "[-1e5,1e5]", TAN, -1e5, 1e5},
    };
    long count = argc > 1 ? atol(argv[1]) : 1000000;
    size_t k;
    if (argc > 1 && strcmp(argv[1], "special") == 0) {
        special();
        return 0;
    }
    if (count < CHUNK) {
        fprintf(stderr, "usage: vector_math_ulp COUNT (>= %d, taken in chunks of as many)\n", CHUNK);
        return 2;
    }
    for (k = 0; k < sizeof domains / sizeof domains[0]; k++)
        measure(&domains[k], count);
    return 0;
}
