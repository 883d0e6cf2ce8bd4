/* The FMI 3.0 interface, Model Exchange and Co-Simulation, over a co-simulation unit.
 *
 * A thin layer over unit.h, as fmi2.c is for FMI 2.0: it checks each call
 * against the FMI 3.0 state machine, checks pointers, array sizes and value
 * references against the variable table, moves values across the boundary
 * and turns the unit's messages into log calls. The variables of unit.h keep
 * their value references; FMI 3.0 adds the independent variable and, for
 * Model Exchange, the unit's continuous states and their derivatives
 * (variables.h). Each function names itself once, in its signature: messages
 * take the name from __func__.
 *
 * Phases and the calls that move between them (FMI 3.0 sections 3.2 and 4.2;
 * no event mode in co-simulation, no early return, no intermediate update):
 *
 *   instantiated --enterInitializationMode--> initialization
 *   initialization --exitInitializationMode--> event (ME) or step (CS), or error on failure
 *   event --enterContinuousTimeMode--> continuous time --enterEventMode--> event
 *   event, continuous time, step or error --terminate--> terminated
 *   any --reset--> instantiated
 *
 * A rejected step is fmi3Error (no smaller step fixes a bad input or
 * parameter, and a master retrying a discarded step would spin); a rejected
 * Model Exchange evaluation is fmi3Discard. Either leaves the phase as it
 * was, so that the importer can correct the input or parameter and go on, as
 * the co-simulation contract of cosim.py has it. A call outside its phases
 * returns fmi3Error with a message and changes nothing; so do unknown value
 * references, a wrong variable type, setting a variable that may not be set
 * now, array sizes that do not match and NULL pointers. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/file_uri.h"
#include "fmi/fmi3_api.h"
#include "fmi/python_repr.h"
#include "fmi/unit.h"
#include "fmi/variables.h"

#define MESSAGE_SIZE 2048
#define INSTANCE_TAG 0x43535433u /* identifies live instances and FMU states */
#define STATE_TAG 0x43535335u

typedef enum { MODEL_EXCHANGE, CO_SIMULATION } InterfaceType;

typedef enum {
    PHASE_INSTANTIATED = 1 << 0,
    PHASE_INITIALIZATION = 1 << 1,
    PHASE_EVENT = 1 << 2,
    PHASE_CONTINUOUS_TIME = 1 << 3,
    PHASE_STEP = 1 << 4,
    PHASE_TERMINATED = 1 << 5,
    PHASE_ERROR = 1 << 6
} Phase;

#define ANY_PHASE                                                                                            \
    (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASE_EVENT | PHASE_CONTINUOUS_TIME | PHASE_STEP            \
     | PHASE_TERMINATED | PHASE_ERROR)
#define PHASES_RUNNING (PHASE_EVENT | PHASE_CONTINUOUS_TIME | PHASE_STEP)
#define PHASES_GET (PHASE_INITIALIZATION | PHASES_RUNNING | PHASE_TERMINATED | PHASE_ERROR)
#define PHASES_SET (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASES_RUNNING)
#define PHASES_STATES                                                                                        \
    (PHASE_INITIALIZATION | PHASE_EVENT | PHASE_CONTINUOUS_TIME | PHASE_TERMINATED | PHASE_ERROR)

typedef struct {
    unsigned tag;
    InterfaceType type;
    Phase phase;
    char *name;
    fmi3LogMessageCallback logger;
    fmi3InstanceEnvironment environment;
    int logging_on;
    int category_on[LOG_CATEGORY_COUNT];
    double time; /* the last communication point (CS) or the time set (ME) */
    int stale;   /* ME: inputs, parameters or states changed since the outputs were evaluated */
    Unit *unit;
} Instance;

/* An fmi3FMUState. */
typedef struct {
    unsigned tag;
    InterfaceType type;
    Phase phase;
    double time;
    UnitState *unit_state;
} SavedState;

/* ---- Logging ---- */

static const char *phase_name(Phase phase)
{
    switch (phase) {
    case PHASE_INSTANTIATED:
        return "instantiated";
    case PHASE_INITIALIZATION:
        return "initialization mode";
    case PHASE_EVENT:
        return "event mode";
    case PHASE_CONTINUOUS_TIME:
        return "continuous-time mode";
    case PHASE_STEP:
        return "step mode";
    case PHASE_TERMINATED:
        return "terminated";
    default:
        return "error";
    }
}

static LogCategory category_of(fmi3Status status)
{
    switch (status) {
    case fmi3Warning:
        return LOG_logStatusWarning;
    case fmi3Discard:
        return LOG_logStatusDiscard;
    case fmi3Error:
        return LOG_logStatusError;
    case fmi3Fatal:
        return LOG_logStatusFatal;
    default:
        return LOG_logAll;
    }
}

/* Warnings and errors always reach the logger (a warning is the user's input saturated, or a load outside
 * the .tir's range, once per instance); other messages when debug logging is on for their category. */
static int passes_filter(const Instance *instance, fmi3Status status)
{
    if (!instance->logger)
        return 0;
    if (status == fmi3Warning || status >= fmi3Error)
        return 1;
    return instance->logging_on
           && (instance->category_on[category_of(status)] || instance->category_on[LOG_logAll]);
}

static void log_message(const Instance *instance, fmi3Status status, const char *format, ...)
{
    char message[MESSAGE_SIZE];
    va_list arguments;
    if (!passes_filter(instance, status))
        return;
    va_start(arguments, format);
    vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    instance->logger(instance->environment, status, LOG_CATEGORY_NAMES[category_of(status)], message);
}

static void log_unit_message(void *context, UnitStatus status, const char *message)
{
    static const fmi3Status statuses[] = {fmi3OK, fmi3Warning, fmi3Discard, fmi3Error};
    log_message(context, statuses[status], "%s", message);
}

/* ---- Call checks ---- */

static Instance *instance_of(fmi3Instance c)
{
    Instance *instance = c;
    return instance && instance->tag == INSTANCE_TAG ? instance : NULL;
}

/* The instance of ``c`` if ``function`` may be called in its phase, else NULL (logged). */
static Instance *enter(fmi3Instance c, const char *function, unsigned phases)
{
    Instance *instance = instance_of(c);
    if (!instance)
        return NULL;
    if (instance->phase & phases)
        return instance;
    log_message(instance, fmi3Error, "%s must not be called in %s (illegal call sequence)", function,
                phase_name(instance->phase));
    return NULL;
}

/* As enter, for a function of one interface type only. */
static Instance *enter_as(fmi3Instance c, const char *function, InterfaceType type, unsigned phases)
{
    Instance *instance = instance_of(c);
    if (instance && instance->type != type) {
        log_message(instance, fmi3Error, "%s is a %s function; this instance is for %s", function,
                    type == MODEL_EXCHANGE ? "Model Exchange" : "Co-Simulation",
                    instance->type == MODEL_EXCHANGE ? "Model Exchange" : "Co-Simulation");
        return NULL;
    }
    return enter(c, function, phases);
}

static fmi3Status null_argument(const Instance *instance, const char *function, const char *argument)
{
    log_message(instance, fmi3Error, "%s: %s must not be NULL", function, argument);
    return fmi3Error;
}

static fmi3Status wrong_size(const Instance *instance, const char *function, const char *what, size_t given,
                             size_t expected)
{
    log_message(instance, fmi3Error, "%s: %s is %zu, must be %zu", function, what, given, expected);
    return fmi3Error;
}

/* The FMI 3.0 type of each unit kind; enumerations are Int64 in FMI 3.0. */
static const char *type_name(VariableKind kind)
{
    static const char *const names[] = {"Float64", "Int32", "Boolean", "String", "Enumeration (Int64)"};
    return names[kind];
}

/* FMI 3.0's own Float64 variables after the unit's: time, states, derivatives. */
static int is_state(fmi3ValueReference vr)
{
    return vr >= FIRST_STATE_REFERENCE && vr < FIRST_STATE_REFERENCE + CONTINUOUS_STATE_COUNT;
}

static int is_derivative(fmi3ValueReference vr)
{
    return vr >= FIRST_DERIVATIVE_REFERENCE && vr < FIRST_DERIVATIVE_REFERENCE + CONTINUOUS_STATE_COUNT;
}

static const char *fmi3_variable_name(fmi3ValueReference vr)
{
    if (vr == TIME_REFERENCE)
        return "time";
    if (is_state(vr))
        return CONTINUOUS_STATE_NAMES[vr - FIRST_STATE_REFERENCE];
    return DERIVATIVE_NAMES[vr - FIRST_DERIVATIVE_REFERENCE];
}

/* 0 if ``vr`` names a variable of FMI type ``kind`` (-1: a type no variable has); else logged. */
static int check_reference(const Instance *instance, const char *function, fmi3ValueReference vr, int kind)
{
    if (vr < VARIABLE_COUNT) {
        if ((int)VARIABLE_INFO[vr].kind == kind)
            return 0;
        log_message(instance, fmi3Error, "%s: variable %s (value reference %u) is of type %s", function,
                    VARIABLE_INFO[vr].name, (unsigned)vr, type_name(VARIABLE_INFO[vr].kind));
        return 1;
    }
    if (vr == TIME_REFERENCE || is_state(vr) || is_derivative(vr)) {
        if (kind == KIND_REAL)
            return 0;
        log_message(instance, fmi3Error, "%s: variable %s (value reference %u) is of type Float64", function,
                    fmi3_variable_name(vr), (unsigned)vr);
        return 1;
    }
    log_message(instance, fmi3Error, "%s: unknown value reference %u", function, (unsigned)vr);
    return 1;
}

/* The current value of a variable as Python's repr writes it, for messages. */
static void format_value(const Instance *instance, ValueReference vr, char *text, size_t size)
{
    switch (VARIABLE_INFO[vr].kind) {
    case KIND_REAL:
        format_real(unit_get_real(instance->unit, vr), text, size);
        break;
    case KIND_STRING:
        snprintf(text, size, "'%s'", unit_get_string(instance->unit, vr));
        break;
    case KIND_BOOLEAN:
        snprintf(text, size, "%s", unit_get_integer(instance->unit, vr) ? "True" : "False");
        break;
    default:
        snprintf(text, size, "%d", unit_get_integer(instance->unit, vr));
        break;
    }
}

/* 0 if the variable may be set now (FMI 3.0 section 2.3.2); else logged. */
static int check_settable(const Instance *instance, const char *function, fmi3ValueReference vr)
{
    const VariableInfo *info;
    char kept[256];
    if (vr >= VARIABLE_COUNT) {
        log_message(instance, fmi3Error, "%s: %s cannot be set%s", function, fmi3_variable_name(vr),
                    is_state(vr) ? " (fmi3SetContinuousStates sets the states)" : "");
        return 1;
    }
    info = &VARIABLE_INFO[vr];
    if (info->causality == CAUSALITY_OUTPUT) {
        log_message(instance, fmi3Error, "%s: %s is an output and cannot be set", function, info->name);
        return 1;
    }
    if (info->variability == VARIABILITY_FIXED && (instance->phase & PHASES_RUNNING)) {
        format_value(instance, vr, kept, sizeof kept);
        log_message(instance, fmi3Error, "fixed parameter %s cannot change after initialisation; kept %s",
                    info->name, kept);
        return 1;
    }
    if (info->variability == VARIABILITY_TUNABLE && instance->phase == PHASE_CONTINUOUS_TIME) {
        log_message(instance, fmi3Error, "%s: tunable parameter %s can change in event mode only", function,
                    info->name);
        return 1;
    }
    return 0;
}

/* Pointers, sizes and references of a whole get or set call, before any value moves. */
static int check_call(const Instance *instance, const char *function, const fmi3ValueReference vr[],
                      size_t nvr, const void *values, size_t nValues, int kind, int setting)
{
    size_t i;
    if (nValues != nvr) {
        wrong_size(instance, function, "nValues", nValues, nvr);
        return 1;
    }
    if (nvr == 0)
        return 0;
    if (!vr || !values) {
        null_argument(instance, function, vr ? "values" : "valueReferences");
        return 1;
    }
    for (i = 0; i < nvr; i++)
        if (check_reference(instance, function, vr[i], kind)
            || (setting && check_settable(instance, function, vr[i])))
            return 1;
    return 0;
}

/* ---- Model Exchange evaluation ---- */

/* ME: the outputs at the current inputs and states, once after each change.
 * Co-simulation outputs change only in doStep. */
static fmi3Status evaluate(Instance *instance)
{
    if (instance->type != MODEL_EXCHANGE || !instance->stale || !(instance->phase & PHASES_RUNNING))
        return fmi3OK;
    if (unit_evaluate(instance->unit) != UNIT_OK)
        return fmi3Discard;
    instance->stale = 0;
    return fmi3OK;
}

/* ---- Instances and phases ---- */

const char *fmi3GetVersion(void) { return fmi3Version; }

static char *copy_text(const char *text)
{
    char *copy = malloc(strlen(text) + 1);
    if (copy)
        strcpy(copy, text);
    return copy;
}

static void log_before_instance(fmi3LogMessageCallback logger, fmi3InstanceEnvironment environment,
                                const char *function, const char *message)
{
    char text[MESSAGE_SIZE + 64]; /* the function name and the message */
    snprintf(text, sizeof text, "%s: %s", function, message);
    if (logger)
        logger(environment, fmi3Error, LOG_CATEGORY_NAMES[LOG_logStatusError], text);
}

static void enable_all_categories(Instance *instance, int on)
{
    size_t i;
    for (i = 0; i < LOG_CATEGORY_COUNT; i++)
        instance->category_on[i] = on;
}

static Instance *instantiate(InterfaceType type, const char *function, fmi3String instanceName,
                             fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean loggingOn,
                             fmi3InstanceEnvironment environment, fmi3LogMessageCallback logger)
{
    char message[MESSAGE_SIZE];
    char *resources = NULL;
    Instance *instance;
    if (!instanceName) {
        log_before_instance(logger, environment, function, "instanceName must not be NULL");
        return NULL;
    }
    if (!instantiationToken || strcmp(instantiationToken, FMI3_INSTANTIATION_TOKEN) != 0) {
        snprintf(message, sizeof message, "instantiationToken %s does not match this FMU's %s",
                 instantiationToken ? instantiationToken : "NULL", FMI3_INSTANTIATION_TOKEN);
        log_before_instance(logger, environment, function, message);
        return NULL;
    }
    /* FMI 3.0 hands over the resources as a path; a file: URI is accepted too. */
    if (resourcePath
        && !(resources = strncmp(resourcePath, "file:", 5) == 0 ? path_from_file_uri(resourcePath, NULL)
                                                                : copy_text(resourcePath))) {
        log_before_instance(logger, environment, function, "out of memory");
        return NULL;
    }
    instance = calloc(1, sizeof *instance);
    if (!instance || !(instance->name = copy_text(instanceName))
        || !(instance->unit = unit_create(resources, log_unit_message, instance))) {
        if (instance)
            free(instance->name);
        free(instance);
        free(resources);
        log_before_instance(logger, environment, function, "out of memory");
        return NULL;
    }
    free(resources);
    instance->tag = INSTANCE_TAG;
    instance->type = type;
    instance->phase = PHASE_INSTANTIATED;
    instance->logger = logger;
    instance->environment = environment;
    instance->logging_on = loggingOn;
    enable_all_categories(instance, loggingOn);
    instance->stale = 1;
    return instance;
}

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage)
{
    (void)visible;
    return instantiate(MODEL_EXCHANGE, __func__, instanceName, instantiationToken, resourcePath, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateCoSimulation(fmi3String instanceName, fmi3String instantiationToken,
                                         fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                         fmi3Boolean eventModeUsed, fmi3Boolean earlyReturnAllowed,
                                         const fmi3ValueReference requiredIntermediateVariables[],
                                         size_t nRequiredIntermediateVariables,
                                         fmi3InstanceEnvironment instanceEnvironment,
                                         fmi3LogMessageCallback logMessage,
                                         fmi3IntermediateUpdateCallback intermediateUpdate)
{
    (void)visible, (void)earlyReturnAllowed, (void)requiredIntermediateVariables, (void)intermediateUpdate;
    if (eventModeUsed) {
        log_before_instance(logMessage, instanceEnvironment, __func__,
                            "hasEventMode is false: eventModeUsed must be false");
        return NULL;
    }
    if (nRequiredIntermediateVariables > 0) {
        log_before_instance(logMessage, instanceEnvironment, __func__,
                            "providesIntermediateUpdate is false: no intermediate variables can be required");
        return NULL;
    }
    return instantiate(CO_SIMULATION, __func__, instanceName, instantiationToken, resourcePath, loggingOn,
                       instanceEnvironment, logMessage);
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lockPreemption,
    fmi3UnlockPreemptionCallback unlockPreemption)
{
    (void)instanceName, (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
    (void)clockUpdate, (void)lockPreemption, (void)unlockPreemption;
    log_before_instance(logMessage, instanceEnvironment, __func__,
                        "this FMU supports Model Exchange and Co-Simulation, not Scheduled Execution");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance c)
{
    Instance *instance = instance_of(c);
    if (!instance)
        return;
    unit_destroy(instance->unit);
    free(instance->name);
    instance->tag = 0;
    free(instance);
}

static int category_index(const char *name)
{
    int i;
    for (i = 0; i < LOG_CATEGORY_COUNT; i++)
        if (strcmp(name, LOG_CATEGORY_NAMES[i]) == 0)
            return i;
    return -1;
}

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    fmi3Status status = fmi3OK;
    size_t i;
    if (!instance)
        return fmi3Error;
    if (nCategories > 0 && !categories)
        return null_argument(instance, __func__, "categories");
    instance->logging_on = loggingOn;
    enable_all_categories(instance, nCategories == 0);
    for (i = 0; i < nCategories; i++) {
        int index = categories[i] ? category_index(categories[i]) : -1;
        if (index < 0) {
            log_message(instance, fmi3Error, "%s: unknown log category %s", __func__,
                        categories[i] ? categories[i] : "NULL");
            status = fmi3Error;
        } else {
            instance->category_on[index] = 1;
        }
    }
    return status;
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined,
                                       fmi3Float64 stopTime)
{
    Instance *instance = enter(c, __func__, PHASE_INSTANTIATED);
    (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
    if (!instance)
        return fmi3Error;
    instance->time = startTime;
    instance->phase = PHASE_INITIALIZATION;
    return fmi3OK;
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c)
{
    Instance *instance = enter(c, __func__, PHASE_INITIALIZATION);
    if (!instance)
        return fmi3Error;
    if (unit_initialize(instance->unit) != UNIT_OK) {
        instance->phase = PHASE_ERROR;
        return fmi3Error;
    }
    instance->phase = instance->type == MODEL_EXCHANGE ? PHASE_EVENT : PHASE_STEP;
    instance->stale = 1;
    return fmi3OK;
}

fmi3Status fmi3EnterEventMode(fmi3Instance c)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASE_EVENT | PHASE_CONTINUOUS_TIME);
    if (!instance)
        return fmi3Error;
    instance->phase = PHASE_EVENT;
    return fmi3OK;
}

fmi3Status fmi3Terminate(fmi3Instance c)
{
    Instance *instance = enter(c, __func__, PHASES_RUNNING | PHASE_ERROR);
    if (!instance)
        return fmi3Error;
    instance->phase = PHASE_TERMINATED;
    return fmi3OK;
}

fmi3Status fmi3Reset(fmi3Instance c)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    if (!instance)
        return fmi3Error;
    if (unit_reset(instance->unit)) {
        instance->phase = PHASE_ERROR;
        log_message(instance, fmi3Fatal, "%s: out of memory", __func__);
        return fmi3Fatal;
    }
    instance->phase = PHASE_INSTANTIATED;
    instance->time = 0.0;
    instance->stale = 1;
    return fmi3OK;
}

/* ---- Getting and setting variables ---- */

/* The derivatives at the current inputs and states, after the ME evaluation that checks them. */
static fmi3Status get_derivatives(Instance *instance, double derivatives[])
{
    fmi3Status status = evaluate(instance);
    if (status == fmi3OK && unit_derivatives(instance->unit, derivatives) != UNIT_OK)
        status = fmi3Discard;
    return status;
}

static fmi3Status get_float64(Instance *instance, fmi3ValueReference vr, fmi3Float64 *value)
{
    double states[CONTINUOUS_STATE_COUNT];
    fmi3Status status = fmi3OK;
    if (vr == TIME_REFERENCE) {
        *value = instance->time;
    } else if (is_state(vr)) {
        unit_get_continuous_states(instance->unit, states);
        *value = states[vr - FIRST_STATE_REFERENCE];
    } else if (is_derivative(vr)) {
        if ((status = get_derivatives(instance, states)) == fmi3OK)
            *value = states[vr - FIRST_DERIVATIVE_REFERENCE];
    } else {
        if (VARIABLE_INFO[vr].causality == CAUSALITY_OUTPUT)
            status = evaluate(instance);
        *value = unit_get_real(instance->unit, vr);
    }
    return status;
}

/* fmi3Get<type> for the unit's kinds, ``values`` an array of the FMI 3.0 type of ``kind``. */
static fmi3Status get_values(fmi3Instance c, const char *function, int kind, const fmi3ValueReference vr[],
                             size_t nvr, void *values, size_t nValues)
{
    Instance *instance = enter(c, function, PHASES_GET);
    fmi3Status status = fmi3OK;
    size_t i;
    if (!instance || check_call(instance, function, vr, nvr, values, nValues, kind, 0))
        return fmi3Error;
    for (i = 0; i < nvr && status == fmi3OK; i++) {
        switch (kind) {
        case KIND_REAL:
            status = get_float64(instance, vr[i], &((fmi3Float64 *)values)[i]);
            break;
        case KIND_BOOLEAN:
            ((fmi3Boolean *)values)[i] = unit_get_integer(instance->unit, vr[i]) != 0;
            break;
        case KIND_STRING:
            ((fmi3String *)values)[i] = unit_get_string(instance->unit, vr[i]);
            break;
        case KIND_ENUMERATION:
            ((fmi3Int64 *)values)[i] = unit_get_integer(instance->unit, vr[i]);
            break;
        default:
            ((fmi3Int32 *)values)[i] = unit_get_integer(instance->unit, vr[i]);
            break;
        }
    }
    return status;
}

/* fmi3Set<type>: every reference and (for strings) every value is checked before any value changes. */
static fmi3Status set_values(fmi3Instance c, const char *function, int kind, const fmi3ValueReference vr[],
                             size_t nvr, const void *values, size_t nValues)
{
    Instance *instance = enter(c, function, PHASES_SET);
    size_t i;
    if (!instance || check_call(instance, function, vr, nvr, values, nValues, kind, 1))
        return fmi3Error;
    for (i = 0; kind == KIND_STRING && i < nvr; i++)
        if (!((const fmi3String *)values)[i])
            return null_argument(instance, function, "values[i]");
    for (i = 0; kind == KIND_ENUMERATION && i < nvr; i++) {
        fmi3Int64 value = ((const fmi3Int64 *)values)[i];
        if (value < INT32_MIN || value > INT32_MAX) {
            log_message(instance, fmi3Error, "%s: %s = %lld is not a value of its enumeration", function,
                        VARIABLE_INFO[vr[i]].name, (long long)value);
            return fmi3Error;
        }
    }
    for (i = 0; i < nvr; i++) {
        switch (kind) {
        case KIND_REAL:
            unit_set_real(instance->unit, vr[i], ((const fmi3Float64 *)values)[i]);
            break;
        case KIND_BOOLEAN:
            unit_set_integer(instance->unit, vr[i], ((const fmi3Boolean *)values)[i] ? 1 : 0);
            break;
        case KIND_STRING:
            if (unit_set_string(instance->unit, vr[i], ((const fmi3String *)values)[i])) {
                log_message(instance, fmi3Error, "%s: out of memory", function);
                return fmi3Error;
            }
            break;
        case KIND_ENUMERATION:
            unit_set_integer(instance->unit, vr[i], (int)((const fmi3Int64 *)values)[i]);
            break;
        default:
            unit_set_integer(instance->unit, vr[i], ((const fmi3Int32 *)values)[i]);
            break;
        }
    }
    instance->stale = 1;
    return fmi3OK;
}

fmi3Status fmi3GetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Float64 values[],
                          size_t nValues)
{
    return get_values(c, __func__, KIND_REAL, vr, nvr, values, nValues);
}

fmi3Status fmi3SetFloat64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Float64 values[], size_t nValues)
{
    return set_values(c, __func__, KIND_REAL, vr, nvr, values, nValues);
}

fmi3Status fmi3GetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Int32 values[],
                        size_t nValues)
{
    return get_values(c, __func__, KIND_INTEGER, vr, nvr, values, nValues);
}

fmi3Status fmi3SetInt32(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Int32 values[],
                        size_t nValues)
{
    return set_values(c, __func__, KIND_INTEGER, vr, nvr, values, nValues);
}

fmi3Status fmi3GetInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Int64 values[],
                        size_t nValues)
{
    return get_values(c, __func__, KIND_ENUMERATION, vr, nvr, values, nValues);
}

fmi3Status fmi3SetInt64(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Int64 values[],
                        size_t nValues)
{
    return set_values(c, __func__, KIND_ENUMERATION, vr, nvr, values, nValues);
}

fmi3Status fmi3GetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Boolean values[],
                          size_t nValues)
{
    return get_values(c, __func__, KIND_BOOLEAN, vr, nvr, values, nValues);
}

fmi3Status fmi3SetBoolean(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                          const fmi3Boolean values[], size_t nValues)
{
    return set_values(c, __func__, KIND_BOOLEAN, vr, nvr, values, nValues);
}

fmi3Status fmi3GetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3String values[],
                         size_t nValues)
{
    return get_values(c, __func__, KIND_STRING, vr, nvr, values, nValues);
}

fmi3Status fmi3SetString(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3String values[],
                         size_t nValues)
{
    return set_values(c, __func__, KIND_STRING, vr, nvr, values, nValues);
}

/* The types no variable of this FMU has: a call with references names the mismatch. */
#define NO_VARIABLES_OF(Type)                                                                                \
    fmi3Status fmi3Get##Type(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3##Type values[], \
                             size_t nValues)                                                                 \
    {                                                                                                        \
        return get_values(c, __func__, -1, vr, nvr, values, nValues);                                        \
    }                                                                                                        \
    fmi3Status fmi3Set##Type(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,                      \
                             const fmi3##Type values[], size_t nValues)                                      \
    {                                                                                                        \
        return set_values(c, __func__, -1, vr, nvr, values, nValues);                                        \
    }

NO_VARIABLES_OF(Float32)
NO_VARIABLES_OF(Int8)
NO_VARIABLES_OF(UInt8)
NO_VARIABLES_OF(Int16)
NO_VARIABLES_OF(UInt16)
NO_VARIABLES_OF(UInt32)
NO_VARIABLES_OF(UInt64)

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues)
{
    (void)valueSizes;
    return get_values(c, __func__, -1, vr, nvr, values, nValues);
}

fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues)
{
    (void)valueSizes;
    return set_values(c, __func__, -1, vr, nvr, values, nValues);
}

fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[])
{
    return get_values(c, __func__, -1, vr, nvr, values, nvr);
}

fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[])
{
    return set_values(c, __func__, -1, vr, nvr, values, nvr);
}

/* ---- FMU states ---- */

static SavedState *state_of(fmi3FMUState FMUState)
{
    SavedState *state = FMUState;
    return state && state->tag == STATE_TAG ? state : NULL;
}

static fmi3Status not_a_state(const Instance *instance, const char *function)
{
    log_message(instance, fmi3Error, "%s: the FMUState argument is not a state of this FMU", function);
    return fmi3Error;
}

/* Stores the state in *FMUState: in the state given there when ``reuse`` is
 * set and one is given (fmi3GetFMUState may reuse it), else in a new one.
 * Takes ownership of ``unit_state``. */
static fmi3Status store_state(const Instance *instance, const char *function, fmi3FMUState *FMUState,
                              int reuse, InterfaceType type, Phase phase, double time, UnitState *unit_state)
{
    int reusing = reuse && *FMUState;
    SavedState *state = reusing ? state_of(*FMUState) : calloc(1, sizeof *state);
    if (!state) {
        unit_state_free(unit_state);
        if (reusing)
            return not_a_state(instance, function);
        log_message(instance, fmi3Error, "%s: out of memory", function);
        return fmi3Error;
    }
    if (reusing)
        unit_state_free(state->unit_state);
    state->tag = STATE_TAG;
    state->type = type;
    state->phase = phase;
    state->time = time;
    state->unit_state = unit_state;
    *FMUState = state;
    return fmi3OK;
}

fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState *FMUState)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    UnitState *copy;
    if (!instance)
        return fmi3Error;
    if (!FMUState)
        return null_argument(instance, __func__, "FMUState");
    if (!(copy = unit_state_get(instance->unit))) {
        log_message(instance, fmi3Error, "%s: out of memory", __func__);
        return fmi3Error;
    }
    return store_state(instance, __func__, FMUState, 1, instance->type, instance->phase, instance->time,
                       copy);
}

fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState FMUState)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state = state_of(FMUState);
    if (!instance)
        return fmi3Error;
    if (!FMUState)
        return null_argument(instance, __func__, "FMUState");
    if (!state)
        return not_a_state(instance, __func__);
    if (state->type != instance->type) {
        log_message(instance, fmi3Error, "%s: the state is of a %s instance", __func__,
                    state->type == MODEL_EXCHANGE ? "Model Exchange" : "Co-Simulation");
        return fmi3Error;
    }
    if (unit_state_set(instance->unit, state->unit_state) != UNIT_OK)
        return fmi3Error;
    instance->phase = state->phase;
    instance->time = state->time;
    instance->stale = 1;
    return fmi3OK;
}

fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState *FMUState)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state;
    if (!instance)
        return fmi3Error;
    if (!FMUState)
        return null_argument(instance, __func__, "FMUState");
    if (!*FMUState)
        return fmi3OK;
    if (!(state = state_of(*FMUState)))
        return not_a_state(instance, __func__);
    unit_state_free(state->unit_state);
    state->tag = 0;
    free(state);
    *FMUState = NULL;
    return fmi3OK;
}

/* Serialised layout: a format tag, its version, the total size, the
 * instantiation token (a state fits only this interface), interface type,
 * phase and time, then the unit's bytes. */
static const char STATE_FORMAT[8] = {'C', 'S', 'T', 'F', 'M', 'I', '3', 'S'};
#define STATE_FORMAT_VERSION 1u
#define TOKEN_LENGTH (sizeof FMI3_INSTANTIATION_TOKEN - 1)
#define HEADER_SIZE                                                                                          \
    (sizeof STATE_FORMAT + sizeof(uint32_t) + sizeof(uint64_t) + TOKEN_LENGTH + 2 * sizeof(int32_t)          \
     + sizeof(double))

static size_t serialized_size(const SavedState *state)
{
    return HEADER_SIZE + unit_state_serialized_size(state->unit_state);
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState FMUState, size_t *size)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state = state_of(FMUState);
    if (!instance)
        return fmi3Error;
    if (!size)
        return null_argument(instance, __func__, "size");
    if (!state)
        return not_a_state(instance, __func__);
    *size = serialized_size(state);
    return fmi3OK;
}

fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state = state_of(FMUState);
    unsigned char *at = serializedState;
    uint32_t version = STATE_FORMAT_VERSION;
    uint64_t total;
    int32_t type, phase;
    if (!instance)
        return fmi3Error;
    if (!serializedState)
        return null_argument(instance, __func__, "serializedState");
    if (!state)
        return not_a_state(instance, __func__);
    total = serialized_size(state);
    if (size < total) {
        log_message(instance, fmi3Error, "%s: %zu bytes given, the state needs %zu", __func__, size,
                    (size_t)total);
        return fmi3Error;
    }
    type = (int32_t)state->type;
    phase = (int32_t)state->phase;
    memcpy(at, STATE_FORMAT, sizeof STATE_FORMAT), at += sizeof STATE_FORMAT;
    memcpy(at, &version, sizeof version), at += sizeof version;
    memcpy(at, &total, sizeof total), at += sizeof total;
    memcpy(at, FMI3_INSTANTIATION_TOKEN, TOKEN_LENGTH), at += TOKEN_LENGTH;
    memcpy(at, &type, sizeof type), at += sizeof type;
    memcpy(at, &phase, sizeof phase), at += sizeof phase;
    memcpy(at, &state->time, sizeof state->time), at += sizeof state->time;
    unit_state_serialize(state->unit_state, at);
    return fmi3OK;
}

/* A phase a state of ``type`` can be in, consistent with whether initialisation has ended. */
static int consistent_phase(int32_t type, int32_t phase, int initialized)
{
    switch (phase) {
    case PHASE_INSTANTIATED:
    case PHASE_INITIALIZATION:
        return !initialized;
    case PHASE_EVENT:
    case PHASE_CONTINUOUS_TIME:
        return initialized && type == MODEL_EXCHANGE;
    case PHASE_STEP:
        return initialized && type == CO_SIMULATION;
    case PHASE_TERMINATED: /* from a running phase, or from a failed initialisation */
    case PHASE_ERROR:
        return 1;
    default:
        return 0;
    }
}

static int header_problem(const unsigned char *bytes, size_t size, char *message, size_t message_size)
{
    uint32_t version;
    uint64_t total;
    if (size < HEADER_SIZE || memcmp(bytes, STATE_FORMAT, sizeof STATE_FORMAT) != 0) {
        snprintf(message, message_size, "not a serialized state of this FMU");
        return 1;
    }
    memcpy(&version, bytes + sizeof STATE_FORMAT, sizeof version);
    memcpy(&total, bytes + sizeof STATE_FORMAT + sizeof version, sizeof total);
    if (version != STATE_FORMAT_VERSION) {
        snprintf(message, message_size, "state format version %u, this FMU reads version %u",
                 (unsigned)version, STATE_FORMAT_VERSION);
        return 1;
    }
    if (total != size) {
        snprintf(message, message_size, "the state holds %zu bytes, %zu were given", (size_t)total, size);
        return 1;
    }
    if (memcmp(bytes + sizeof STATE_FORMAT + sizeof version + sizeof total, FMI3_INSTANTIATION_TOKEN,
               TOKEN_LENGTH)
        != 0) {
        snprintf(message, message_size, "the state belongs to an FMU with another instantiation token");
        return 1;
    }
    return 0;
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    const unsigned char *bytes = serializedState;
    const unsigned char *fields = bytes + HEADER_SIZE - sizeof(double) - 2 * sizeof(int32_t);
    char message[MESSAGE_SIZE];
    UnitState *unit_state = NULL;
    int32_t type, phase;
    double time;
    if (!instance)
        return fmi3Error;
    if (!serializedState)
        return null_argument(instance, __func__, "serializedState");
    if (!FMUState)
        return null_argument(instance, __func__, "FMUState");
    if (header_problem(bytes, size, message, sizeof message)
        || !(unit_state =
                 unit_state_deserialize(bytes + HEADER_SIZE, size - HEADER_SIZE, message, sizeof message))) {
        log_message(instance, fmi3Error, "%s: %s", __func__, message);
        return fmi3Error;
    }
    memcpy(&type, fields, sizeof type);
    memcpy(&phase, fields + sizeof type, sizeof phase);
    memcpy(&time, fields + sizeof type + sizeof phase, sizeof time);
    if ((type != MODEL_EXCHANGE && type != CO_SIMULATION)
        || !consistent_phase(type, phase, unit_state_initialized(unit_state))) {
        unit_state_free(unit_state);
        log_message(instance, fmi3Error, "%s: the state's interface type %d or phase %d is invalid", __func__,
                    (int)type, (int)phase);
        return fmi3Error;
    }
    return store_state(instance, __func__, FMUState, 0, (InterfaceType)type, (Phase)phase, time, unit_state);
}

/* ---- Model Exchange ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASE_EVENT);
    if (!instance)
        return fmi3Error;
    instance->phase = PHASE_CONTINUOUS_TIME;
    return fmi3OK;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASE_CONTINUOUS_TIME);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi3Error;
    if (!enterEventMode || !terminateSimulation)
        return null_argument(instance, __func__, enterEventMode ? "terminateSimulation" : "enterEventMode");
    *enterEventMode = fmi3False; /* no state events, no time events */
    *terminateSimulation = fmi3False;
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 time)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASE_EVENT | PHASE_CONTINUOUS_TIME);
    if (!instance)
        return fmi3Error;
    instance->time = time; /* the tire does not depend on time itself */
    return fmi3OK;
}

fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASE_CONTINUOUS_TIME);
    if (!instance)
        return fmi3Error;
    if (nContinuousStates != CONTINUOUS_STATE_COUNT)
        return wrong_size(instance, __func__, "nContinuousStates", nContinuousStates, CONTINUOUS_STATE_COUNT);
    if (!continuousStates)
        return null_argument(instance, __func__, "continuousStates");
    unit_set_continuous_states(instance->unit, continuousStates);
    instance->stale = 1;
    return fmi3OK;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 derivatives[],
                                             size_t nContinuousStates)
{
    Instance *instance =
        enter_as(c, __func__, MODEL_EXCHANGE, PHASE_EVENT | PHASE_CONTINUOUS_TIME | PHASE_TERMINATED);
    if (!instance)
        return fmi3Error;
    if (nContinuousStates != CONTINUOUS_STATE_COUNT)
        return wrong_size(instance, __func__, "nContinuousStates", nContinuousStates, CONTINUOUS_STATE_COUNT);
    if (!derivatives)
        return null_argument(instance, __func__, "derivatives");
    return get_derivatives(instance, derivatives);
}

fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 continuousStates[], size_t nContinuousStates)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASES_STATES);
    if (!instance)
        return fmi3Error;
    if (nContinuousStates != CONTINUOUS_STATE_COUNT)
        return wrong_size(instance, __func__, "nContinuousStates", nContinuousStates, CONTINUOUS_STATE_COUNT);
    if (!continuousStates)
        return null_argument(instance, __func__, "continuousStates");
    unit_get_continuous_states(instance->unit, continuousStates);
    return fmi3OK;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 nominals[], size_t nContinuousStates)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, ANY_PHASE);
    size_t i;
    if (!instance)
        return fmi3Error;
    if (nContinuousStates != CONTINUOUS_STATE_COUNT)
        return wrong_size(instance, __func__, "nContinuousStates", nContinuousStates, CONTINUOUS_STATE_COUNT);
    if (!nominals)
        return null_argument(instance, __func__, "nominals");
    for (i = 0; i < CONTINUOUS_STATE_COUNT; i++)
        nominals[i] = 1.0; /* slips and slip angles are of order one */
    return fmi3OK;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 eventIndicators[], size_t nEventIndicators)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASES_STATES);
    (void)eventIndicators;
    if (!instance)
        return fmi3Error;
    if (nEventIndicators != 0)
        return wrong_size(instance, __func__, "nEventIndicators", nEventIndicators, 0);
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t *nEventIndicators)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    if (!instance)
        return fmi3Error;
    if (!nEventIndicators)
        return null_argument(instance, __func__, "nEventIndicators");
    *nEventIndicators = 0;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t *nContinuousStates)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    if (!instance)
        return fmi3Error;
    if (!nContinuousStates)
        return null_argument(instance, __func__, "nContinuousStates");
    *nContinuousStates = CONTINUOUS_STATE_COUNT;
    return fmi3OK;
}

/* Event mode in Model Exchange: the tire has no discrete states, so an update changes nothing. */
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation,
                                    fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged,
                                    fmi3Boolean *nextEventTimeDefined, fmi3Float64 *nextEventTime)
{
    Instance *instance = enter_as(c, __func__, MODEL_EXCHANGE, PHASE_EVENT);
    if (!instance)
        return fmi3Error;
    if (!discreteStatesNeedUpdate || !terminateSimulation || !nominalsOfContinuousStatesChanged
        || !valuesOfContinuousStatesChanged || !nextEventTimeDefined || !nextEventTime)
        return null_argument(instance, __func__, "an output argument");
    *discreteStatesNeedUpdate = fmi3False;
    *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = fmi3False;
    *valuesOfContinuousStatesChanged = fmi3False;
    *nextEventTimeDefined = fmi3False;
    *nextEventTime = 0.0;
    return fmi3OK;
}

/* ---- Co-Simulation ---- */

fmi3Status fmi3DoStep(fmi3Instance c, fmi3Float64 currentCommunicationPoint,
                      fmi3Float64 communicationStepSize, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                      fmi3Boolean *eventHandlingNeeded, fmi3Boolean *terminateSimulation,
                      fmi3Boolean *earlyReturn, fmi3Float64 *lastSuccessfulTime)
{
    Instance *instance = enter_as(c, __func__, CO_SIMULATION, PHASE_STEP);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi3Error;
    if (!eventHandlingNeeded || !terminateSimulation || !earlyReturn || !lastSuccessfulTime)
        return null_argument(instance, __func__, "an output argument");
    *eventHandlingNeeded = fmi3False;
    *terminateSimulation = fmi3False;
    *earlyReturn = fmi3False;
    if (unit_step(instance->unit, communicationStepSize) != UNIT_OK) {
        *lastSuccessfulTime = currentCommunicationPoint;
        return fmi3Error;
    }
    instance->time = currentCommunicationPoint + communicationStepSize;
    *lastSuccessfulTime = instance->time;
    return fmi3OK;
}

/* ---- Capabilities the modelDescription does not declare ---- */

static fmi3Status unsupported(fmi3Instance c, const char *function, const char *capability)
{
    Instance *instance = enter(c, function, ANY_PHASE);
    if (instance)
        log_message(instance, fmi3Error, "%s is not supported (%s)", function, capability);
    return fmi3Error;
}

fmi3Status fmi3EnterStepMode(fmi3Instance c)
{
    return unsupported(c, __func__, "hasEventMode is false: co-simulation never leaves step mode");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{
    (void)vr, (void)nvr, (void)orders, (void)values, (void)nValues;
    return unsupported(c, __func__, "maxOutputDerivativeOrder is 0");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{
    (void)valueReference, (void)nDependencies;
    return unsupported(c, __func__, "providesPerElementDependencies is false");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[], size_t nDependencies)
{
    (void)dependent, (void)elementIndicesOfDependent, (void)independents, (void)elementIndicesOfIndependents;
    (void)dependencyKinds, (void)nDependencies;
    return unsupported(c, __func__, "providesPerElementDependencies is false");
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity)
{
    (void)unknowns, (void)nUnknowns, (void)knowns, (void)nKnowns, (void)seed, (void)nSeed, (void)sensitivity;
    (void)nSensitivity;
    return unsupported(c, __func__, "providesDirectionalDerivatives is false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns,
                                    const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                    size_t nSensitivity)
{
    (void)unknowns, (void)nUnknowns, (void)knowns, (void)nKnowns, (void)seed, (void)nSeed, (void)sensitivity;
    (void)nSensitivity;
    return unsupported(c, __func__, "providesAdjointDerivatives is false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance c)
{
    return unsupported(c, __func__, "the FMU has no structural parameters");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance c)
{
    return unsupported(c, __func__, "the FMU has no structural parameters");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c)
{
    return unsupported(c, __func__, "providesEvaluateDiscreteStates is false");
}

#define NO_CLOCKS "the FMU has no clocks"

fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{
    (void)vr, (void)nvr, (void)intervals, (void)qualifiers;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions, (void)qualifiers;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               fmi3Float64 shifts[])
{
    (void)vr, (void)nvr, (void)shifts;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[])
{
    (void)vr, (void)nvr, (void)intervals;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[])
{
    (void)vr, (void)nvr, (void)shifts;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions;
    return unsupported(c, __func__, NO_CLOCKS);
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime)
{
    (void)clockReference, (void)activationTime;
    return unsupported(c, __func__, "Scheduled Execution is not supported");
}
