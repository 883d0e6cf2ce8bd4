/* A plain C importer of the FMI 3.0 tire FMU: dlopen the binary, look up the
 * fmi3 functions, drive them in Model Exchange and in Co-Simulation. No
 * Python anywhere in the process.
 *
 *   host3 relax LIBRARY TOKEN RESOURCES
 *       a step of lambda from 0 to 0.1 at t = 0 with relaxation_length_x = 0.5
 *       at 20 m/s, integrated by explicit Euler in Model Exchange (h = 1e-4)
 *       and stepped in Co-Simulation (h = 1e-3), one line per millisecond:
 *       time lambda_relaxed(ME) Fx(ME) lambda_relaxed(CS) Fx(CS) der(lambda_relaxed)(ME)
 *   host3 cycles LIBRARY TOKEN RESOURCES COUNT [TIR_FILE]
 *       COUNT Co-Simulation and Model Exchange instance lifetimes through every
 *       allocating path, for valgrind
 *   host3 vectors LIBRARY TOKEN RESOURCES FILE
 *       the stored test vectors in Co-Simulation, FILE as host.c's vectors mode
 *       reads it (an "enumeration" is set with fmi3SetInt64): one line of the
 *       ten outputs per point
 *
 * Compiled against the FMU's own sources/ (-I): fmi/fmi3_api.h for the types,
 * fmi/variables.h for the value references. It builds for Windows
 * (LoadLibrary) as well, to run under wine. Exit status 0 on success. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/fmi3_api.h"
#include "fmi/variables.h"

#if defined(_WIN32)
#include <windows.h>

static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void close_library(void *library) { FreeLibrary((HMODULE)library); }
/* GetProcAddress returns a function pointer, which BIND copies into the Api's function pointer. */
static void *library_symbol(void *library, const char *name)
{
    FARPROC address = GetProcAddress((HMODULE)library, name);
    void *pointer;
    memcpy(&pointer, &address, sizeof pointer);
    return pointer;
}
static const char *library_error(void)
{
    static char text[64];
    snprintf(text, sizeof text, "Windows error %lu", (unsigned long)GetLastError());
    return text;
}
#else
#include <dlfcn.h>

static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void close_library(void *library) { dlclose(library); }
/* dlsym returns an object pointer; POSIX guarantees it converts to a function pointer. */
static void *library_symbol(void *library, const char *name) { return dlsym(library, name); }
static const char *library_error(void) { return dlerror(); }
#endif

typedef struct {
    void *library;
    fmi3Instance (*instantiate_me)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean,
                                   fmi3InstanceEnvironment, fmi3LogMessageCallback);
    fmi3Instance (*instantiate_cs)(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean,
                                   fmi3Boolean, const fmi3ValueReference[], size_t, fmi3InstanceEnvironment,
                                   fmi3LogMessageCallback, fmi3IntermediateUpdateCallback);
    void (*free_instance)(fmi3Instance);
    fmi3Status (*set_debug_logging)(fmi3Instance, fmi3Boolean, size_t, const fmi3String[]);
    fmi3Status (*enter_initialization)(fmi3Instance, fmi3Boolean, fmi3Float64, fmi3Float64, fmi3Boolean,
                                       fmi3Float64);
    fmi3Status (*exit_initialization)(fmi3Instance);
    fmi3Status (*enter_event_mode)(fmi3Instance);
    fmi3Status (*enter_continuous_time_mode)(fmi3Instance);
    fmi3Status (*terminate)(fmi3Instance);
    fmi3Status (*reset)(fmi3Instance);
    fmi3Status (*get_float64)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3Float64[], size_t);
    fmi3Status (*set_float64)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Float64[], size_t);
    fmi3Status (*set_int32)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Int32[], size_t);
    fmi3Status (*set_int64)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Int64[], size_t);
    fmi3Status (*set_boolean)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3Boolean[], size_t);
    fmi3Status (*set_string)(fmi3Instance, const fmi3ValueReference[], size_t, const fmi3String[], size_t);
    fmi3Status (*get_string)(fmi3Instance, const fmi3ValueReference[], size_t, fmi3String[], size_t);
    fmi3Status (*get_state)(fmi3Instance, fmi3FMUState *);
    fmi3Status (*set_state)(fmi3Instance, fmi3FMUState);
    fmi3Status (*free_state)(fmi3Instance, fmi3FMUState *);
    fmi3Status (*state_size)(fmi3Instance, fmi3FMUState, size_t *);
    fmi3Status (*serialize)(fmi3Instance, fmi3FMUState, fmi3Byte[], size_t);
    fmi3Status (*deserialize)(fmi3Instance, const fmi3Byte[], size_t, fmi3FMUState *);
    fmi3Status (*do_step)(fmi3Instance, fmi3Float64, fmi3Float64, fmi3Boolean, fmi3Boolean *, fmi3Boolean *,
                          fmi3Boolean *, fmi3Float64 *);
    fmi3Status (*set_time)(fmi3Instance, fmi3Float64);
    fmi3Status (*set_states)(fmi3Instance, const fmi3Float64[], size_t);
    fmi3Status (*get_states)(fmi3Instance, fmi3Float64[], size_t);
    fmi3Status (*get_derivatives)(fmi3Instance, fmi3Float64[], size_t);
    fmi3Status (*completed_integrator_step)(fmi3Instance, fmi3Boolean, fmi3Boolean *, fmi3Boolean *);
    fmi3Status (*update_discrete_states)(fmi3Instance, fmi3Boolean *, fmi3Boolean *, fmi3Boolean *,
                                         fmi3Boolean *, fmi3Boolean *, fmi3Float64 *);
} Api;

static int quiet; /* the logger prints nothing (cycles) */

static void logger(fmi3InstanceEnvironment environment, fmi3Status status, fmi3String category,
                   fmi3String message)
{
    (void)environment;
    if (!quiet)
        fprintf(stderr, "[%d %s] %s\n", (int)status, category, message);
}

static void fail(const char *what)
{
    fprintf(stderr, "host3: %s\n", what);
    exit(1);
}

static void *symbol(void *library, const char *name)
{
    void *address = library_symbol(library, name);
    if (!address) {
        fprintf(stderr, "host3: %s is missing: %s\n", name, library_error());
        exit(1);
    }
    return address;
}

#define BIND(api, field, name) memcpy(&(api)->field, &(void *){symbol((api)->library, name)}, sizeof(void *))

static void load(Api *api, const char *path)
{
    api->library = open_library(path);
    if (!api->library) {
        fprintf(stderr, "host3: cannot load %s: %s\n", path, library_error());
        exit(1);
    }
    BIND(api, instantiate_me, "fmi3InstantiateModelExchange");
    BIND(api, instantiate_cs, "fmi3InstantiateCoSimulation");
    BIND(api, free_instance, "fmi3FreeInstance");
    BIND(api, set_debug_logging, "fmi3SetDebugLogging");
    BIND(api, enter_initialization, "fmi3EnterInitializationMode");
    BIND(api, exit_initialization, "fmi3ExitInitializationMode");
    BIND(api, enter_event_mode, "fmi3EnterEventMode");
    BIND(api, enter_continuous_time_mode, "fmi3EnterContinuousTimeMode");
    BIND(api, terminate, "fmi3Terminate");
    BIND(api, reset, "fmi3Reset");
    BIND(api, get_float64, "fmi3GetFloat64");
    BIND(api, set_float64, "fmi3SetFloat64");
    BIND(api, set_int32, "fmi3SetInt32");
    BIND(api, set_int64, "fmi3SetInt64");
    BIND(api, set_boolean, "fmi3SetBoolean");
    BIND(api, set_string, "fmi3SetString");
    BIND(api, get_string, "fmi3GetString");
    BIND(api, get_state, "fmi3GetFMUState");
    BIND(api, set_state, "fmi3SetFMUState");
    BIND(api, free_state, "fmi3FreeFMUState");
    BIND(api, state_size, "fmi3SerializedFMUStateSize");
    BIND(api, serialize, "fmi3SerializeFMUState");
    BIND(api, deserialize, "fmi3DeserializeFMUState");
    BIND(api, do_step, "fmi3DoStep");
    BIND(api, set_time, "fmi3SetTime");
    BIND(api, set_states, "fmi3SetContinuousStates");
    BIND(api, get_states, "fmi3GetContinuousStates");
    BIND(api, get_derivatives, "fmi3GetContinuousStateDerivatives");
    BIND(api, completed_integrator_step, "fmi3CompletedIntegratorStep");
    BIND(api, update_discrete_states, "fmi3UpdateDiscreteStates");
}

static void expect(fmi3Status status, fmi3Status wanted, const char *call)
{
    if (status != wanted) {
        fprintf(stderr, "host3: %s returned %d, expected %d\n", call, (int)status, (int)wanted);
        exit(1);
    }
}

static const fmi3ValueReference INPUTS[] = {VR_lambda, VR_alpha, VR_v, VR_Fz};
static const fmi3ValueReference ALL_OUTPUTS[] = {
    VR_Fx,          VR_Fy,         VR_Mz,         VR_Fx_adhesion,    VR_Fx_sliding,
    VR_Fy_adhesion, VR_Fy_sliding, VR_Mz_lateral, VR_Mz_deformation, VR_psi};
static const fmi3ValueReference RELAXED_LAMBDA = FIRST_STATE_REFERENCE;

static fmi3Instance start(const Api *api, int model_exchange, const char *token, const char *resources,
                          int logging)
{
    fmi3Instance c = model_exchange
                         ? api->instantiate_me("tire", token, resources, fmi3False, logging, NULL, logger)
                         : api->instantiate_cs("tire", token, resources, fmi3False, logging, fmi3False,
                                               fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c)
        fail("instantiation failed");
    expect(api->enter_initialization(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK,
           "fmi3EnterInitializationMode");
    return c;
}

static void set_inputs(const Api *api, fmi3Instance c, double lam, double alpha, double v, double Fz)
{
    const fmi3Float64 values[] = {lam, alpha, v, Fz};
    expect(api->set_float64(c, INPUTS, 4, values, 4), fmi3OK, "fmi3SetFloat64");
}

static void set_real(const Api *api, fmi3Instance c, fmi3ValueReference vr, double value)
{
    expect(api->set_float64(c, &vr, 1, &value, 1), fmi3OK, "fmi3SetFloat64");
}

static double get_real(const Api *api, fmi3Instance c, fmi3ValueReference vr)
{
    double value;
    expect(api->get_float64(c, &vr, 1, &value, 1), fmi3OK, "fmi3GetFloat64");
    return value;
}

/* ---- relax: the lag (11) in both interface types ---- */

static int relax(const Api *api, const char *token, const char *resources)
{
    const double me_step = 1e-4, cs_step = 1e-3, stop = 0.2;
    fmi3Instance me = start(api, 1, token, resources, fmi3True);
    fmi3Instance cs = start(api, 0, token, resources, fmi3True);
    fmi3Boolean event, terminate, early;
    double time = 0.0, last;
    int k, substeps = (int)(cs_step / me_step + 0.5);

    set_real(api, me, VR_relaxation_length_x, 0.5);
    set_real(api, cs, VR_relaxation_length_x, 0.5);
    set_inputs(api, me, 0.0, 0.0, 20.0, 4000.0); /* the lag starts at the inputs: lambda' = 0 */
    set_inputs(api, cs, 0.0, 0.0, 20.0, 4000.0);
    expect(api->exit_initialization(me), fmi3OK, "fmi3ExitInitializationMode (ME)");
    expect(api->exit_initialization(cs), fmi3OK, "fmi3ExitInitializationMode (CS)");
    set_inputs(api, me, 0.1, 0.0, 20.0, 4000.0);
    set_inputs(api, cs, 0.1, 0.0, 20.0, 4000.0);
    expect(api->enter_continuous_time_mode(me), fmi3OK, "fmi3EnterContinuousTimeMode");
    for (k = 0; time < stop - 0.5 * cs_step; k++) {
        double states[CONTINUOUS_STATE_COUNT], derivatives[CONTINUOUS_STATE_COUNT];
        int j;
        expect(api->do_step(cs, time, cs_step, fmi3True, &event, &terminate, &early, &last), fmi3OK,
               "fmi3DoStep");
        for (j = 0; j < substeps; j++) {
            int i;
            expect(api->get_states(me, states, CONTINUOUS_STATE_COUNT), fmi3OK, "fmi3GetContinuousStates");
            expect(api->get_derivatives(me, derivatives, CONTINUOUS_STATE_COUNT), fmi3OK,
                   "fmi3GetContinuousStateDerivatives");
            for (i = 0; i < CONTINUOUS_STATE_COUNT; i++)
                states[i] += me_step * derivatives[i];
            expect(api->set_time(me, time + (j + 1) * me_step), fmi3OK, "fmi3SetTime");
            expect(api->set_states(me, states, CONTINUOUS_STATE_COUNT), fmi3OK, "fmi3SetContinuousStates");
            expect(api->completed_integrator_step(me, fmi3True, &event, &terminate), fmi3OK,
                   "fmi3CompletedIntegratorStep");
        }
        time = (k + 1) * cs_step;
        expect(api->get_derivatives(me, derivatives, CONTINUOUS_STATE_COUNT), fmi3OK,
               "fmi3GetContinuousStateDerivatives");
        printf("%.17g %.17g %.17g %.17g %.17g %.17g\n", time, get_real(api, me, RELAXED_LAMBDA),
               get_real(api, me, VR_Fx), get_real(api, cs, RELAXED_LAMBDA), get_real(api, cs, VR_Fx),
               derivatives[0]);
    }
    expect(api->terminate(me), fmi3OK, "fmi3Terminate (ME)");
    expect(api->terminate(cs), fmi3OK, "fmi3Terminate (CS)");
    api->free_instance(me);
    api->free_instance(cs);
    return 0;
}

/* ---- cycles: every allocating path, many times over ---- */

static void round_trip_state(const Api *api, fmi3Instance c, int model_exchange)
{
    fmi3FMUState state = NULL, restored = NULL;
    fmi3Byte *bytes;
    fmi3Boolean event, terminate, early;
    double before[10], after[10], last, moved[CONTINUOUS_STATE_COUNT] = {0.3, -0.2};
    size_t size;
    expect(api->get_state(c, &state), fmi3OK, "fmi3GetFMUState");
    expect(api->get_state(c, &state), fmi3OK, "fmi3GetFMUState (reusing the state)");
    expect(api->get_float64(c, ALL_OUTPUTS, 10, before, 10), fmi3OK, "fmi3GetFloat64");
    if (model_exchange)
        expect(api->set_states(c, moved, CONTINUOUS_STATE_COUNT), fmi3OK, "fmi3SetContinuousStates");
    else
        expect(api->do_step(c, 0.1, 0.01, fmi3False, &event, &terminate, &early, &last), fmi3OK,
               "fmi3DoStep");
    expect(api->state_size(c, state, &size), fmi3OK, "fmi3SerializedFMUStateSize");
    bytes = malloc(size);
    if (!bytes)
        fail("out of memory");
    expect(api->serialize(c, state, bytes, size), fmi3OK, "fmi3SerializeFMUState");
    expect(api->deserialize(c, bytes, size, &restored), fmi3OK, "fmi3DeserializeFMUState");
    expect(api->deserialize(c, bytes, size - 1, &restored), fmi3Error, "fmi3DeserializeFMUState (truncated)");
    expect(api->set_state(c, restored), fmi3OK, "fmi3SetFMUState");
    expect(api->get_float64(c, ALL_OUTPUTS, 10, after, 10), fmi3OK, "fmi3GetFloat64");
    if (memcmp(before, after, sizeof before) != 0)
        fail("the restored state gives other outputs");
    expect(api->free_state(c, &state), fmi3OK, "fmi3FreeFMUState");
    expect(api->free_state(c, &restored), fmi3OK, "fmi3FreeFMUState");
    free(bytes);
}

static void one_lifetime(const Api *api, int model_exchange, const char *token, const char *resources, int k,
                         const char *tir_file)
{
    static const fmi3String categories[] = {"logStatusDiscard", "logStatusError"};
    const fmi3ValueReference sliding = VR_sliding, tir = VR_tir_file, rho = VR_rho_x;
    const fmi3Int64 region = SlidingModel_region;
    fmi3Boolean flags[5];
    double derivatives[CONTINUOUS_STATE_COUNT], next_time, last;
    fmi3String text;
    int step;
    fmi3Instance c = start(api, model_exchange, token, resources, k % 2);
    expect(api->set_debug_logging(c, fmi3True, 2, categories), fmi3OK, "fmi3SetDebugLogging");
    expect(api->set_int64(c, &sliding, 1, &region, 1), fmi3OK, "fmi3SetInt64");
    set_real(api, c, VR_relaxation_length_x, 0.4);
    if (tir_file && k % 4 == 0)
        expect(api->set_string(c, &tir, 1, &tir_file, 1), fmi3OK, "fmi3SetString");
    if (k % 7 == 3) { /* a failed initialisation, then reset */
        const fmi3String missing = "no-such-file.tir";
        expect(api->set_string(c, &tir, 1, &missing, 1), fmi3OK, "fmi3SetString");
        set_inputs(api, c, 0.1, 0.0, 10.0, 4000.0);
        expect(api->exit_initialization(c), fmi3Error, "fmi3ExitInitializationMode (missing .tir)");
        expect(api->reset(c), fmi3OK, "fmi3Reset");
        expect(api->enter_initialization(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), fmi3OK,
               "fmi3EnterInitializationMode");
    }
    set_inputs(api, c, 0.01 * (k % 50), 0.002 * (k % 30), 15.0, 3000.0 + k);
    expect(api->exit_initialization(c), fmi3OK, "fmi3ExitInitializationMode");
    if (model_exchange) {
        expect(
            api->update_discrete_states(c, &flags[0], &flags[1], &flags[2], &flags[3], &flags[4], &next_time),
            fmi3OK, "fmi3UpdateDiscreteStates");
        expect(api->enter_continuous_time_mode(c), fmi3OK, "fmi3EnterContinuousTimeMode");
    }
    for (step = 0; step < 6; step++) {
        set_inputs(api, c, 0.3 * step - 0.5, 0.05 * step, 10.0 + step, 4000.0);
        if (model_exchange) {
            expect(api->set_time(c, 0.01 * step), fmi3OK, "fmi3SetTime");
            expect(api->get_derivatives(c, derivatives, CONTINUOUS_STATE_COUNT), fmi3OK,
                   "fmi3GetContinuousStateDerivatives");
            expect(api->completed_integrator_step(c, fmi3False, &flags[0], &flags[1]), fmi3OK,
                   "fmi3CompletedIntegratorStep");
        } else {
            expect(api->do_step(c, 0.01 * step, 0.01, fmi3False, &flags[0], &flags[1], &flags[2], &last),
                   fmi3OK, "fmi3DoStep");
        }
    }
    set_inputs(api, c, 2.0, NAN, 10.0, 4000.0); /* saturation warning, then a rejection */
    if (model_exchange)
        expect(api->get_derivatives(c, derivatives, CONTINUOUS_STATE_COUNT), fmi3Discard,
               "fmi3GetContinuousStateDerivatives (NaN input)");
    else
        expect(api->do_step(c, 0.06, 0.01, fmi3False, &flags[0], &flags[1], &flags[2], &last), fmi3Error,
               "fmi3DoStep (NaN input)");
    set_inputs(api, c, 0.2, 0.1, 10.0, 4000.0);
    if (model_exchange) {
        expect(api->set_float64(c, &rho, 1, &(fmi3Float64){-1.0}, 1), fmi3Error,
               "fmi3SetFloat64 (tunable, continuous-time mode)");
        expect(api->enter_event_mode(c), fmi3OK, "fmi3EnterEventMode");
    }
    set_real(api, c, rho, -1.0);
    if (model_exchange)
        expect(api->get_derivatives(c, derivatives, CONTINUOUS_STATE_COUNT), fmi3Discard,
               "fmi3GetContinuousStateDerivatives (invalid rho_x)");
    else
        expect(api->do_step(c, 0.06, 0.01, fmi3False, &flags[0], &flags[1], &flags[2], &last), fmi3Error,
               "fmi3DoStep (invalid rho_x)");
    set_real(api, c, rho, 1.0);
    if (model_exchange)
        expect(api->enter_continuous_time_mode(c), fmi3OK, "fmi3EnterContinuousTimeMode");
    round_trip_state(api, c, model_exchange);
    expect(api->set_int64(c, &sliding, 1, &region, 1), fmi3Error,
           "fmi3SetInt64 (fixed, after initialisation)");
    expect(api->get_string(c, &tir, 1, &text, 1), fmi3OK, "fmi3GetString");
    expect(api->terminate(c), fmi3OK, "fmi3Terminate");
    expect(api->exit_initialization(c), fmi3Error, "fmi3ExitInitializationMode (after terminate)");
    api->free_instance(c);
}

static int cycles(const Api *api, const char *token, const char *resources, long count, const char *tir_file)
{
    long k;
    quiet = 1;
    for (k = 0; k < count; k++) {
        one_lifetime(api, 0, token, resources, (int)k, tir_file);
        one_lifetime(api, 1, token, resources, (int)k, tir_file);
    }
    printf("%ld cycles\n", count);
    return 0;
}

/* ---- vectors: the stored test vectors, one Co-Simulation instance per group ---- */

static void set_parameter(const Api *api, fmi3Instance c, const char *kind, fmi3ValueReference vr,
                          const char *value)
{
    if (strcmp(kind, "real") == 0) {
        set_real(api, c, vr, strtod(value, NULL));
    } else if (strcmp(kind, "integer") == 0) {
        const fmi3Int32 integer = atoi(value);
        expect(api->set_int32(c, &vr, 1, &integer, 1), fmi3OK, "fmi3SetInt32");
    } else if (strcmp(kind, "enumeration") == 0) {
        const fmi3Int64 enumeration = atoi(value);
        expect(api->set_int64(c, &vr, 1, &enumeration, 1), fmi3OK, "fmi3SetInt64");
    } else if (strcmp(kind, "boolean") == 0) {
        const fmi3Boolean boolean = atoi(value) != 0;
        expect(api->set_boolean(c, &vr, 1, &boolean, 1), fmi3OK, "fmi3SetBoolean");
    } else if (strcmp(kind, "string") == 0) {
        expect(api->set_string(c, &vr, 1, &value, 1), fmi3OK, "fmi3SetString");
    } else {
        fail("unknown parameter kind in the vector file");
    }
}

static void end_group(const Api *api, fmi3Instance c, int points)
{
    if (points == 0)
        expect(api->exit_initialization(c), fmi3OK, "fmi3ExitInitializationMode");
    expect(api->terminate(c), fmi3OK, "fmi3Terminate");
    api->free_instance(c);
}

static int vectors(const Api *api, const char *token, const char *resources, const char *path)
{
    char line[4096], kind[16];
    unsigned reference;
    double point[4], outputs[10], last;
    fmi3Boolean event, terminate, early;
    int points = 0, length, k;
    fmi3Instance c = NULL;
    FILE *file = fopen(path, "r");
    if (!file)
        fail("cannot open the vector file");
    while (fgets(line, sizeof line, file)) {
        line[strcspn(line, "\r\n")] = '\0';
        if (strncmp(line, "group ", 6) == 0) {
            if (c)
                end_group(api, c, points);
            c = start(api, 0, token, resources, fmi3True);
            points = 0;
        } else if (!c) {
            fail("the vector file must start with a group");
        } else if (sscanf(line, "point %lf %lf %lf %lf", &point[0], &point[1], &point[2], &point[3]) == 4) {
            set_inputs(api, c, point[0], point[1], point[2], point[3]);
            if (points == 0)
                expect(api->exit_initialization(c), fmi3OK, "fmi3ExitInitializationMode");
            else
                expect(api->do_step(c, 0.001 * points, 0.001, fmi3True, &event, &terminate, &early, &last),
                       fmi3OK, "fmi3DoStep");
            expect(api->get_float64(c, ALL_OUTPUTS, 10, outputs, 10), fmi3OK, "fmi3GetFloat64");
            for (k = 0; k < 10; k++)
                printf(k ? " %.17g" : "%.17g", outputs[k]);
            putchar('\n');
            points++;
        } else if (sscanf(line, "%15s %u%n", kind, &reference, &length) == 2) {
            const char *value = line + length; /* the rest of the line after one space: "" may be a string */
            set_parameter(api, c, kind, reference, *value == ' ' ? value + 1 : value);
        } else {
            fail("unreadable line in the vector file");
        }
    }
    if (c)
        end_group(api, c, points);
    fclose(file);
    return 0;
}

int main(int argc, char **argv)
{
    Api api;
    int status = 1;
    if (argc < 5) {
        fprintf(stderr,
                "usage: host3 relax|cycles|vectors LIBRARY TOKEN RESOURCES [COUNT [TIR_FILE] | FILE]\n");
        return 2;
    }
    load(&api, argv[2]);
    if (strcmp(argv[1], "relax") == 0)
        status = relax(&api, argv[3], argv[4]);
    else if (strcmp(argv[1], "cycles") == 0 && argc >= 6)
        status = cycles(&api, argv[3], argv[4], atol(argv[5]), argc >= 7 ? argv[6] : NULL);
    else if (strcmp(argv[1], "vectors") == 0 && argc >= 6)
        status = vectors(&api, argv[3], argv[4], argv[5]);
    else
        fail("unknown mode or missing COUNT or FILE");
    close_library(api.library);
    return status;
}
