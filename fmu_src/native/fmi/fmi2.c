/* The FMI 2.0 co-simulation and model-exchange interfaces over a unit.
 *
 * A thin layer over unit.h, with no knowledge of the model behind it: it
 * checks each call against the FMI state machine, checks pointers and value
 * references against the variable table, moves values across the boundary
 * and turns the unit's messages into logger calls. Each function names
 * itself once, in its signature: messages take the name from __func__ (the
 * prefixed one when compiled with FMI2_FUNCTION_PREFIX).
 *
 * Phases and the calls each allows (a subset of FMI 2.0 section 4.2.4). A
 * rejected step is fmi2Error, never fmi2Discard: no smaller step fixes a bad
 * input or parameter, and a master that retries a discarded step spins. The
 * instance stays in step mode with its state unchanged (see unit.h), so a
 * master may restore a state, or correct the value and step again:
 *
 *   instantiated --enterInitializationMode--> initialization
 *   initialization --exitInitializationMode--> step      (co-simulation, or error on failure)
 *                                           --> event     (model exchange, or error on failure)
 *   event --enterContinuousTimeMode--> continuous time --enterEventMode--> event
 *   step, event, continuous time or error --terminate--> terminated
 *   any --reset--> instantiated
 *
 * Model exchange has no events (the unit declares no event indicators and
 * no time events): event mode only passes through. The outputs and the
 * derivatives are evaluated by the unit when they are read after an input,
 * a parameter or a state changed.
 *
 * (FMI 2.0 lists only reset and free for the error phase; terminate is
 * accepted there too so that a master's usual clean-up, terminate then
 * free, works after a failed initialisation.)
 *
 * A call outside its phases returns fmi2Error with a message and changes
 * nothing. So do unknown value references, a wrong variable type, setting an
 * output or a fixed parameter after initialisation, and NULL pointers. */
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/file_uri.h"
#include "fmi/fmi2_api.h"
#include "fmi/python_repr.h"
#include "fmi/unit.h"
#include "fmi/variables.h"

/* Model Exchange needs a unit with continuous states (CONTINUOUS_STATE_COUNT in its variables.h); over
 * another unit this layer is co-simulation only. */
#if defined(CONTINUOUS_STATE_COUNT)
#define MODEL_EXCHANGE 1
#else
#define MODEL_EXCHANGE 0
#endif

#define MESSAGE_SIZE 2048
#define INSTANCE_TAG 0x43535449u /* identifies live instances and FMU states */
#define STATE_TAG 0x43535453u

typedef enum {
    PHASE_INSTANTIATED = 1 << 0,
    PHASE_INITIALIZATION = 1 << 1,
    PHASE_STEP = 1 << 2,
    PHASE_TERMINATED = 1 << 3,
    PHASE_ERROR = 1 << 4,
    PHASE_EVENT = 1 << 5,
    PHASE_CONTINUOUS = 1 << 6
} Phase;

#define PHASES_RUNNING (PHASE_STEP | PHASE_EVENT | PHASE_CONTINUOUS) /* initialisation has ended */
#define ANY_PHASE                                                                                            \
    (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASES_RUNNING | PHASE_TERMINATED | PHASE_ERROR)
#define PHASES_GET (PHASE_INITIALIZATION | PHASES_RUNNING | PHASE_TERMINATED | PHASE_ERROR)
#define PHASES_SET (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASES_RUNNING)
#define PHASES_EXCHANGE (PHASE_EVENT | PHASE_CONTINUOUS)
#define PHASES_STATUS (PHASE_STEP | PHASE_TERMINATED)

typedef struct {
    unsigned tag;
    Phase phase;
    char *name;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment environment;
    int logging_on;
    int category_on[LOG_CATEGORY_COUNT];
    fmi2Type type;
    double time;  /* the last communication point reached, or the model-exchange time */
    int outdated; /* model exchange: an input, parameter or state changed since the unit evaluated */
    Unit *unit;
} Instance;

/* An fmi2FMUstate. */
typedef struct {
    unsigned tag;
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
    case PHASE_STEP:
        return "step mode";
    case PHASE_TERMINATED:
        return "terminated";
    case PHASE_EVENT:
        return "event mode";
    case PHASE_CONTINUOUS:
        return "continuous-time mode";
    default:
        return "error";
    }
}

static LogCategory category_of(fmi2Status status)
{
    switch (status) {
    case fmi2Warning:
        return LOG_logStatusWarning;
    case fmi2Discard:
        return LOG_logStatusDiscard;
    case fmi2Error:
        return LOG_logStatusError;
    case fmi2Fatal:
        return LOG_logStatusFatal;
    default:
        return LOG_logAll;
    }
}

/* The logger takes a printf format, so a '%' of the message (a percent-encoded
 * path, say) is doubled. */
static void emit(fmi2CallbackLogger logger, fmi2ComponentEnvironment environment, const char *name,
                 fmi2Status status, const char *message)
{
    char escaped[2 * MESSAGE_SIZE];
    size_t i, length = 0;
    for (i = 0; message[i] && length + 2 < sizeof escaped; i++) {
        if (message[i] == '%')
            escaped[length++] = '%';
        escaped[length++] = message[i];
    }
    escaped[length] = '\0';
    logger(environment, name, status, LOG_CATEGORY_NAMES[category_of(status)], escaped);
}

/* Warnings and errors always reach the logger (a warning is the user's input saturated, or a load outside
 * the .tir's range, once per instance); other messages when debug logging is on for their category. */
static int passes_filter(const Instance *instance, fmi2Status status)
{
    if (!instance->logger)
        return 0;
    if (status == fmi2Warning || status >= fmi2Error)
        return 1;
    return instance->logging_on
           && (instance->category_on[category_of(status)] || instance->category_on[LOG_logAll]);
}

#if defined(__GNUC__)
#define PRINTF_FORMAT(a, b) __attribute__((format(printf, a, b)))
#else
#define PRINTF_FORMAT(a, b)
#endif

static void log_message(const Instance *instance, fmi2Status status, const char *format, ...)
    PRINTF_FORMAT(3, 4);

static void log_message(const Instance *instance, fmi2Status status, const char *format, ...)
{
    char message[MESSAGE_SIZE];
    va_list arguments;
    if (!passes_filter(instance, status))
        return;
    va_start(arguments, format);
    vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    emit(instance->logger, instance->environment, instance->name, status, message);
}

static void log_unit_message(void *context, UnitStatus status, const char *message)
{
    static const fmi2Status statuses[] = {fmi2OK, fmi2Warning, fmi2Discard, fmi2Error};
    log_message(context, statuses[status], "%s", message);
}

/* ---- Call checks ---- */

static Instance *instance_of(fmi2Component c)
{
    Instance *instance = c;
    return instance && instance->tag == INSTANCE_TAG ? instance : NULL;
}

/* The instance of ``c`` if ``function`` may be called in its phase, else NULL (logged). */
static Instance *enter(fmi2Component c, const char *function, unsigned phases)
{
    Instance *instance = instance_of(c);
    if (!instance)
        return NULL;
    if (instance->phase & phases)
        return instance;
    log_message(instance, fmi2Error, "%s must not be called in %s (illegal call sequence)", function,
                phase_name(instance->phase));
    return NULL;
}

static fmi2Status null_argument(const Instance *instance, const char *function, const char *argument)
{
    log_message(instance, fmi2Error, "%s: %s must not be NULL", function, argument);
    return fmi2Error;
}

static const char *kind_name(VariableKind kind)
{
    static const char *const names[] = {"Real", "Integer", "Boolean", "String", "Enumeration"};
    return names[kind];
}

#define KIND_BIT(kind) (1u << (kind))
#define REAL_KINDS KIND_BIT(KIND_REAL)
#define INTEGER_KINDS (KIND_BIT(KIND_INTEGER) | KIND_BIT(KIND_ENUMERATION))
#define BOOLEAN_KINDS KIND_BIT(KIND_BOOLEAN)
#define STRING_KINDS KIND_BIT(KIND_STRING)

/* Model Exchange's Real variables after the unit's: the continuous states and their derivatives. */
#if MODEL_EXCHANGE
static int is_state(fmi2ValueReference vr)
{
    return vr >= FIRST_STATE_REFERENCE && vr < FIRST_STATE_REFERENCE + CONTINUOUS_STATE_COUNT;
}

static int is_derivative(fmi2ValueReference vr)
{
    return vr >= FIRST_DERIVATIVE_REFERENCE && vr < FIRST_DERIVATIVE_REFERENCE + CONTINUOUS_STATE_COUNT;
}

static const char *exchange_name(fmi2ValueReference vr)
{
    return is_state(vr) ? CONTINUOUS_STATE_NAMES[vr - FIRST_STATE_REFERENCE]
                        : DERIVATIVE_NAMES[vr - FIRST_DERIVATIVE_REFERENCE];
}
#else
static int is_state(fmi2ValueReference vr) { return (void)vr, 0; }
static int is_derivative(fmi2ValueReference vr) { return (void)vr, 0; }
static const char *exchange_name(fmi2ValueReference vr) { return (void)vr, ""; }
#endif

/* 0 if ``vr`` names a variable of one of ``kinds``; else logged. */
static int check_reference(const Instance *instance, const char *function, fmi2ValueReference vr,
                           unsigned kinds)
{
    if (is_state(vr) || is_derivative(vr)) {
        if (kinds & KIND_BIT(KIND_REAL))
            return 0;
        log_message(instance, fmi2Error, "%s: variable %s (value reference %u) is of type Real", function,
                    exchange_name(vr), vr);
        return 1;
    }
    if (vr >= VARIABLE_COUNT) {
        log_message(instance, fmi2Error, "%s: unknown value reference %u", function, vr);
        return 1;
    }
    if (!(kinds & KIND_BIT(VARIABLE_INFO[vr].kind))) {
        log_message(instance, fmi2Error, "%s: variable %s (value reference %u) is of type %s", function,
                    VARIABLE_INFO[vr].name, vr, kind_name(VARIABLE_INFO[vr].kind));
        return 1;
    }
    return 0;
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

/* 0 if the variable may be set now; else logged. */
static int check_settable(const Instance *instance, const char *function, fmi2ValueReference vr)
{
    const VariableInfo *info;
    char kept[256];
    if (is_state(vr) || is_derivative(vr)) {
        log_message(instance, fmi2Error, "%s: %s is a calculated local variable and cannot be set", function,
                    exchange_name(vr));
        return 1;
    }
    info = &VARIABLE_INFO[vr];
    if (info->causality == CAUSALITY_OUTPUT) {
        log_message(instance, fmi2Error, "%s: %s is an output and cannot be set", function, info->name);
        return 1;
    }
    if (info->variability == VARIABILITY_FIXED && (instance->phase & PHASES_RUNNING)) {
        format_value(instance, vr, kept, sizeof kept);
        log_message(instance, fmi2Error, "fixed parameter %s cannot change after initialisation; kept %s",
                    info->name, kept);
        return 1;
    }
    return 0;
}

/* Pointers, references and settability of a whole set call, before any value changes. */
static int check_set_call(const Instance *instance, const char *function, const fmi2ValueReference vr[],
                          size_t nvr, const void *value, unsigned kinds)
{
    size_t i;
    if (nvr == 0)
        return 0;
    if (!vr || !value) {
        null_argument(instance, function, vr ? "value" : "vr");
        return 1;
    }
    for (i = 0; i < nvr; i++)
        if (check_reference(instance, function, vr[i], kinds) || check_settable(instance, function, vr[i]))
            return 1;
    return 0;
}

static int check_get_call(const Instance *instance, const char *function, const fmi2ValueReference vr[],
                          size_t nvr, const void *value, unsigned kinds)
{
    size_t i;
    if (nvr == 0)
        return 0;
    if (!vr || !value) {
        null_argument(instance, function, vr ? "value" : "vr");
        return 1;
    }
    for (i = 0; i < nvr; i++)
        if (check_reference(instance, function, vr[i], kinds))
            return 1;
    return 0;
}

/* ---- Library, instance and phase functions ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

static char *copy_text(const char *text)
{
    char *copy = malloc(strlen(text) + 1);
    if (copy)
        strcpy(copy, text);
    return copy;
}

static void log_before_instance(const fmi2CallbackFunctions *functions, const char *name,
                                const char *function, const char *message)
{
    char text[MESSAGE_SIZE + 64]; /* the function name and the message */
    snprintf(text, sizeof text, "%s: %s", function, message);
    if (functions->logger)
        emit(functions->logger, functions->componentEnvironment, name ? name : "", fmi2Error, text);
}

static int enable_all_categories(Instance *instance, int on)
{
    size_t i;
    for (i = 0; i < LOG_CATEGORY_COUNT; i++)
        instance->category_on[i] = on;
    return on;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    char message[MESSAGE_SIZE];
    char *resources = NULL;
    Instance *instance;
    (void)visible;
    if (!functions)
        return NULL;
    if (!instanceName) {
        log_before_instance(functions, instanceName, __func__, "instanceName must not be NULL");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation && !(MODEL_EXCHANGE && fmuType == fmi2ModelExchange)) {
        log_before_instance(functions, instanceName, __func__,
                            MODEL_EXCHANGE ? "fmuType must be fmi2ModelExchange or fmi2CoSimulation"
                                           : "this FMU supports co-simulation only");
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, FMU_GUID) != 0) {
        snprintf(message, sizeof message, "GUID %s does not match this FMU's %s", fmuGUID ? fmuGUID : "NULL",
                 FMU_GUID);
        log_before_instance(functions, instanceName, __func__, message);
        return NULL;
    }
    if (fmuResourceLocation && strncmp(fmuResourceLocation, "file:", 5) == 0
        && !(resources = path_from_file_uri(fmuResourceLocation, NULL))) {
        log_before_instance(functions, instanceName, __func__, "out of memory");
        return NULL;
    }
    instance = calloc(1, sizeof *instance);
    if (!instance || !(instance->name = copy_text(instanceName))
        || !(instance->unit = unit_create(resources, log_unit_message, instance))) {
        if (instance)
            free(instance->name);
        free(instance);
        free(resources);
        log_before_instance(functions, instanceName, __func__, "out of memory");
        return NULL;
    }
    free(resources);
    instance->tag = INSTANCE_TAG;
    instance->phase = PHASE_INSTANTIATED;
    instance->type = fmuType;
    instance->logger = functions->logger;
    instance->environment = functions->componentEnvironment;
    instance->logging_on = enable_all_categories(instance, loggingOn != fmi2False);
    return instance;
}

void fmi2FreeInstance(fmi2Component c)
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

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    fmi2Status status = fmi2OK;
    size_t i;
    if (!instance)
        return fmi2Error;
    if (nCategories > 0 && !categories)
        return null_argument(instance, __func__, "categories");
    instance->logging_on = loggingOn != fmi2False;
    enable_all_categories(instance, nCategories == 0);
    for (i = 0; i < nCategories; i++) {
        int index = categories[i] ? category_index(categories[i]) : -1;
        if (index < 0) {
            log_message(instance, fmi2Error, "%s: unknown log category %s", __func__,
                        categories[i] ? categories[i] : "NULL");
            status = fmi2Error;
        } else {
            instance->category_on[index] = 1;
        }
    }
    return status;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    Instance *instance = enter(c, __func__, PHASE_INSTANTIATED);
    (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
    if (!instance)
        return fmi2Error;
    instance->time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    Instance *instance = enter(c, __func__, PHASE_INSTANTIATED);
    if (!instance)
        return fmi2Error;
    instance->phase = PHASE_INITIALIZATION;
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    Instance *instance = enter(c, __func__, PHASE_INITIALIZATION);
    if (!instance)
        return fmi2Error;
    if (unit_initialize(instance->unit) != UNIT_OK) {
        instance->phase = PHASE_ERROR;
        return fmi2Error;
    }
    instance->phase = instance->type == fmi2ModelExchange ? PHASE_EVENT : PHASE_STEP;
    instance->outdated = 0;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    Instance *instance = enter(c, __func__, PHASES_RUNNING | PHASE_ERROR);
    if (!instance)
        return fmi2Error;
    instance->phase = PHASE_TERMINATED;
    return fmi2OK;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    if (!instance)
        return fmi2Error;
    if (unit_reset(instance->unit)) {
        instance->phase = PHASE_ERROR;
        log_message(instance, fmi2Fatal, "%s: out of memory", __func__);
        return fmi2Fatal;
    }
    instance->phase = PHASE_INSTANTIATED;
    instance->time = 0.0;
    return fmi2OK;
}

/* ---- Getting and setting variables ---- */

/* The variable kinds a get or set call of the FMI type ``type`` reaches. */
static unsigned kinds_of(VariableKind type) { return type == KIND_INTEGER ? INTEGER_KINDS : KIND_BIT(type); }

/* Model exchange: the unit's outputs and derivatives brought up to date after a change. 0 if the unit
 * rejected the evaluation (logged), with the values of the last evaluation left. */
static int current(Instance *instance)
{
    if (!(instance->type == fmi2ModelExchange && (instance->phase & PHASES_EXCHANGE) && instance->outdated))
        return 1;
#if MODEL_EXCHANGE
    if (unit_evaluate(instance->unit) != UNIT_OK)
        return 0;
#endif
    instance->outdated = 0;
    return 1;
}

/* A state's or a derivative's value: 0, or -1 if the unit rejected the derivatives (logged). */
static int exchange_value(const Instance *instance, fmi2ValueReference vr, fmi2Real *value)
{
#if MODEL_EXCHANGE
    double values[CONTINUOUS_STATE_COUNT];
    if (is_state(vr)) {
        unit_get_continuous_states(instance->unit, values);
        *value = values[vr - FIRST_STATE_REFERENCE];
        return 0;
    }
    if (unit_derivatives(instance->unit, values) != UNIT_OK)
        return -1;
    *value = values[vr - FIRST_DERIVATIVE_REFERENCE];
#else
    (void)instance, (void)vr, (void)value;
#endif
    return 0;
}

/* fmi2Get<type>: one helper for the four types, ``value`` an array of the FMI type of ``type``. */
static fmi2Status get_values(fmi2Component c, const char *function, VariableKind type,
                             const fmi2ValueReference vr[], size_t nvr, void *value)
{
    Instance *instance = enter(c, function, PHASES_GET);
    size_t i;
    if (!instance || check_get_call(instance, function, vr, nvr, value, kinds_of(type)))
        return fmi2Error;
    if (nvr > 0 && !current(instance))
        return fmi2Discard;
    for (i = 0; i < nvr; i++) {
        switch (type) {
        case KIND_REAL:
            if (!(is_state(vr[i]) || is_derivative(vr[i])))
                ((fmi2Real *)value)[i] = unit_get_real(instance->unit, vr[i]);
            else if (exchange_value(instance, vr[i], &((fmi2Real *)value)[i]))
                return fmi2Discard;
            break;
        case KIND_BOOLEAN:
            ((fmi2Boolean *)value)[i] = unit_get_integer(instance->unit, vr[i]) ? fmi2True : fmi2False;
            break;
        case KIND_STRING:
            ((fmi2String *)value)[i] = unit_get_string(instance->unit, vr[i]);
            break;
        default:
            ((fmi2Integer *)value)[i] = unit_get_integer(instance->unit, vr[i]);
            break;
        }
    }
    return fmi2OK;
}

/* fmi2Set<type>: every reference and (for strings) every value is checked before any value changes. */
static fmi2Status set_values(fmi2Component c, const char *function, VariableKind type,
                             const fmi2ValueReference vr[], size_t nvr, const void *value)
{
    Instance *instance = enter(c, function, PHASES_SET);
    size_t i;
    if (!instance || check_set_call(instance, function, vr, nvr, value, kinds_of(type)))
        return fmi2Error;
    for (i = 0; type == KIND_STRING && i < nvr; i++)
        if (!((const fmi2String *)value)[i])
            return null_argument(instance, function, "value[i]");
    for (i = 0; i < nvr; i++) {
        switch (type) {
        case KIND_REAL:
            unit_set_real(instance->unit, vr[i], ((const fmi2Real *)value)[i]);
            break;
        case KIND_BOOLEAN:
            unit_set_integer(instance->unit, vr[i], ((const fmi2Boolean *)value)[i] != fmi2False);
            break;
        case KIND_STRING:
            if (unit_set_string(instance->unit, vr[i], ((const fmi2String *)value)[i])) {
                log_message(instance, fmi2Error, "%s: out of memory", function);
                return fmi2Error;
            }
            break;
        default:
            unit_set_integer(instance->unit, vr[i], ((const fmi2Integer *)value)[i]);
            break;
        }
        instance->outdated = 1;
    }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    return get_values(c, __func__, KIND_REAL, vr, nvr, value);
}

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    return get_values(c, __func__, KIND_INTEGER, vr, nvr, value);
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    return get_values(c, __func__, KIND_BOOLEAN, vr, nvr, value);
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    return get_values(c, __func__, KIND_STRING, vr, nvr, value);
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    return set_values(c, __func__, KIND_REAL, vr, nvr, value);
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Integer value[])
{
    return set_values(c, __func__, KIND_INTEGER, vr, nvr, value);
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                          const fmi2Boolean value[])
{
    return set_values(c, __func__, KIND_BOOLEAN, vr, nvr, value);
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    return set_values(c, __func__, KIND_STRING, vr, nvr, value);
}

/* ---- FMU states ---- */

/* A phase a state can be in, consistent with whether initialisation has ended and
 * with the instance's interface. */
static int consistent_phase(int32_t phase, int initialized, fmi2Type type)
{
    switch (phase) {
    case PHASE_INSTANTIATED:
    case PHASE_INITIALIZATION:
        return !initialized;
    case PHASE_STEP:
        return initialized && type == fmi2CoSimulation;
    case PHASE_EVENT:
    case PHASE_CONTINUOUS:
        return initialized && type == fmi2ModelExchange;
    case PHASE_TERMINATED: /* from step mode, or from a failed initialisation */
    case PHASE_ERROR:
        return 1;
    default:
        return 0;
    }
}

static SavedState *state_of(fmi2FMUstate FMUstate)
{
    SavedState *state = FMUstate;
    return state && state->tag == STATE_TAG ? state : NULL;
}

static fmi2Status not_a_state(const Instance *instance, const char *function)
{
    log_message(instance, fmi2Error, "%s: the FMUstate argument is not a state of this FMU", function);
    return fmi2Error;
}

/* Stores ``values`` in *FMUstate: in the state given there when ``reuse`` is
 * set and one is given (fmi2GetFMUstate may reuse it), else in a new one.
 * Takes ownership of ``unit_state``. */
static fmi2Status store_state(const Instance *instance, const char *function, fmi2FMUstate *FMUstate,
                              int reuse, Phase phase, double time, UnitState *unit_state)
{
    int reusing = reuse && *FMUstate;
    SavedState *state = reusing ? state_of(*FMUstate) : calloc(1, sizeof *state);
    if (!state) {
        unit_state_free(unit_state);
        if (reusing)
            return not_a_state(instance, function);
        log_message(instance, fmi2Error, "%s: out of memory", function);
        return fmi2Error;
    }
    if (reusing)
        unit_state_free(state->unit_state);
    state->tag = STATE_TAG;
    state->phase = phase;
    state->time = time;
    state->unit_state = unit_state;
    *FMUstate = state;
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    UnitState *copy;
    if (!instance)
        return fmi2Error;
    if (!FMUstate)
        return null_argument(instance, __func__, "FMUstate");
    if (!(copy = unit_state_get(instance->unit))) {
        log_message(instance, fmi2Error, "%s: out of memory", __func__);
        return fmi2Error;
    }
    return store_state(instance, __func__, FMUstate, 1, instance->phase, instance->time, copy);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state = state_of(FMUstate);
    if (!instance)
        return fmi2Error;
    if (!FMUstate)
        return null_argument(instance, __func__, "FMUstate");
    if (!state)
        return not_a_state(instance, __func__);
    if (!consistent_phase(state->phase, unit_state_initialized(state->unit_state), instance->type)) {
        log_message(instance, fmi2Error, "%s: a state in %s does not belong to a %s instance", __func__,
                    phase_name(state->phase),
                    instance->type == fmi2ModelExchange ? "model-exchange" : "co-simulation");
        return fmi2Error;
    }
    if (unit_state_set(instance->unit, state->unit_state) != UNIT_OK)
        return fmi2Error;
    instance->phase = state->phase;
    instance->time = state->time;
    instance->outdated = 1;
    return fmi2OK;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state;
    if (!instance)
        return fmi2Error;
    if (!FMUstate)
        return null_argument(instance, __func__, "FMUstate");
    if (!*FMUstate)
        return fmi2OK;
    if (!(state = state_of(*FMUstate)))
        return not_a_state(instance, __func__);
    unit_state_free(state->unit_state);
    state->tag = 0;
    free(state);
    *FMUstate = NULL;
    return fmi2OK;
}

/* Serialised layout: a format tag, its version, the total size, the GUID
 * (a state fits only this interface), phase and time, then the values. */
static const char STATE_FORMAT[8] = {'C', 'S', 'T', 'S', 'T', 'A', 'T', 'E'};
#define STATE_FORMAT_VERSION 1u
#define GUID_LENGTH (sizeof FMU_GUID - 1)
#define HEADER_SIZE                                                                                          \
    (sizeof STATE_FORMAT + sizeof(uint32_t) + sizeof(uint64_t) + GUID_LENGTH + sizeof(int32_t)               \
     + sizeof(double))

static size_t serialized_size(const SavedState *state)
{
    return HEADER_SIZE + unit_state_serialized_size(state->unit_state);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state = state_of(FMUstate);
    if (!instance)
        return fmi2Error;
    if (!size)
        return null_argument(instance, __func__, "size");
    if (!state)
        return not_a_state(instance, __func__);
    *size = serialized_size(state);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    SavedState *state = state_of(FMUstate);
    unsigned char *at = (unsigned char *)serializedState;
    uint32_t version = STATE_FORMAT_VERSION;
    uint64_t total;
    int32_t phase;
    if (!instance)
        return fmi2Error;
    if (!serializedState)
        return null_argument(instance, __func__, "serializedState");
    if (!state)
        return not_a_state(instance, __func__);
    total = serialized_size(state);
    if (size < total) {
        log_message(instance, fmi2Error, "%s: %zu bytes given, the state needs %zu", __func__, size,
                    (size_t)total);
        return fmi2Error;
    }
    phase = (int32_t)state->phase;
    memcpy(at, STATE_FORMAT, sizeof STATE_FORMAT), at += sizeof STATE_FORMAT;
    memcpy(at, &version, sizeof version), at += sizeof version;
    memcpy(at, &total, sizeof total), at += sizeof total;
    memcpy(at, FMU_GUID, GUID_LENGTH), at += GUID_LENGTH;
    memcpy(at, &phase, sizeof phase), at += sizeof phase;
    memcpy(at, &state->time, sizeof state->time), at += sizeof state->time;
    unit_state_serialize(state->unit_state, at);
    return fmi2OK;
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
    if (memcmp(bytes + sizeof STATE_FORMAT + sizeof version + sizeof total, FMU_GUID, GUID_LENGTH) != 0) {
        snprintf(message, message_size, "the state belongs to an FMU with another GUID");
        return 1;
    }
    return 0;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    const unsigned char *bytes = (const unsigned char *)serializedState;
    char message[MESSAGE_SIZE];
    UnitState *unit_state = NULL;
    int32_t phase;
    double time;
    if (!instance)
        return fmi2Error;
    if (!serializedState)
        return null_argument(instance, __func__, "serializedState");
    if (!FMUstate)
        return null_argument(instance, __func__, "FMUstate");
    if (header_problem(bytes, size, message, sizeof message)
        || !(unit_state =
                 unit_state_deserialize(bytes + HEADER_SIZE, size - HEADER_SIZE, message, sizeof message))) {
        log_message(instance, fmi2Error, "%s: %s", __func__, message);
        return fmi2Error;
    }
    memcpy(&phase, bytes + HEADER_SIZE - sizeof time - sizeof phase, sizeof phase);
    memcpy(&time, bytes + HEADER_SIZE - sizeof time, sizeof time);
    if (!consistent_phase(phase, unit_state_initialized(unit_state), instance->type)) {
        unit_state_free(unit_state);
        log_message(instance, fmi2Error, "%s: the state's phase %d is invalid", __func__, (int)phase);
        return fmi2Error;
    }
    return store_state(instance, __func__, FMUstate, 0, (Phase)phase, time, unit_state);
}

/* ---- Stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    Instance *instance = enter(c, __func__, PHASE_STEP);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi2Error;
    if (unit_step(instance->unit, communicationStepSize) != UNIT_OK)
        return fmi2Error;
    instance->time = currentCommunicationPoint + communicationStepSize;
    return fmi2OK;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    Instance *instance = enter(c, __func__, ANY_PHASE);
    if (!instance)
        return fmi2Error;
    log_message(instance, fmi2Error, "%s: doStep completes before it returns, so there is no step to cancel",
                __func__);
    return fmi2Error;
}

/* The status queries: only the last successful time and "terminated" have an answer. */
static fmi2Status no_status(const Instance *instance, const char *function, fmi2StatusKind kind)
{
    log_message(instance, fmi2Discard, "%s: no status of kind %d (doStep never returns fmi2Pending)",
                function, (int)kind);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    Instance *instance = enter(c, __func__, PHASES_STATUS);
    if (!instance)
        return fmi2Error;
    if (!value)
        return null_argument(instance, __func__, "value");
    return no_status(instance, __func__, s);
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    Instance *instance = enter(c, __func__, PHASES_STATUS);
    if (!instance)
        return fmi2Error;
    if (!value)
        return null_argument(instance, __func__, "value");
    if (s != fmi2LastSuccessfulTime)
        return no_status(instance, __func__, s);
    *value = instance->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    Instance *instance = enter(c, __func__, PHASES_STATUS);
    if (!instance)
        return fmi2Error;
    if (!value)
        return null_argument(instance, __func__, "value");
    return no_status(instance, __func__, s);
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    Instance *instance = enter(c, __func__, PHASES_STATUS);
    if (!instance)
        return fmi2Error;
    if (!value)
        return null_argument(instance, __func__, "value");
    if (s != fmi2Terminated)
        return no_status(instance, __func__, s);
    *value = fmi2False; /* a unit never asks the master to stop */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    Instance *instance = enter(c, __func__, PHASES_STATUS);
    if (!instance)
        return fmi2Error;
    if (!value)
        return null_argument(instance, __func__, "value");
    return no_status(instance, __func__, s);
}

/* ---- Capabilities the modelDescription does not declare ---- */

static fmi2Status unsupported(fmi2Component c, const char *function, const char *capability)
{
    Instance *instance = enter(c, function, ANY_PHASE);
    if (instance)
        log_message(instance, fmi2Error, "%s is not supported (%s)", function, capability);
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown, (void)dvUnknown;
    return unsupported(c, __func__, "providesDirectionalDerivative is false");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return unsupported(c, __func__, "canInterpolateInputs is false");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return unsupported(c, __func__, "maxOutputDerivativeOrder is 0");
}

/* ---- Model exchange ---- */

#if MODEL_EXCHANGE

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    Instance *instance = enter(c, __func__, PHASES_EXCHANGE);
    if (!instance)
        return fmi2Error;
    instance->phase = PHASE_EVENT;
    return fmi2OK;
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *eventInfo)
{
    Instance *instance = enter(c, __func__, PHASE_EVENT);
    if (!instance)
        return fmi2Error;
    if (!eventInfo)
        return null_argument(instance, __func__, "eventInfo");
    memset(eventInfo, 0, sizeof *eventInfo); /* no discrete states, no time events */
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    Instance *instance = enter(c, __func__, PHASE_EVENT);
    if (!instance)
        return fmi2Error;
    instance->phase = PHASE_CONTINUOUS;
    return fmi2OK;
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    Instance *instance = enter(c, __func__, PHASE_CONTINUOUS);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi2Error;
    if (!enterEventMode || !terminateSimulation)
        return null_argument(instance, __func__, enterEventMode ? "terminateSimulation" : "enterEventMode");
    *enterEventMode = fmi2False;
    *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    Instance *instance = enter(c, __func__, PHASES_EXCHANGE);
    if (!instance)
        return fmi2Error;
    instance->time = time; /* the unit does not depend on time itself */
    return fmi2OK;
}

/* The call checks of the state vector functions: the phase, the pointer and the count. */
static Instance *enter_states(fmi2Component c, const char *function, unsigned phases, const void *x,
                              size_t nx)
{
    Instance *instance = enter(c, function, phases);
    if (!instance)
        return NULL;
    if (nx != CONTINUOUS_STATE_COUNT) {
        log_message(instance, fmi2Error, "%s: nx = %zu, this FMU has %d continuous states", function, nx,
                    CONTINUOUS_STATE_COUNT);
        return NULL;
    }
    if (!x) {
        null_argument(instance, function, "the state vector");
        return NULL;
    }
    return instance;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, PHASES_EXCHANGE, x, nx);
    if (!instance)
        return fmi2Error;
    unit_set_continuous_states(instance->unit, x);
    instance->outdated = 1;
    return fmi2OK;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, PHASES_EXCHANGE | PHASE_TERMINATED, x, nx);
    if (!instance)
        return fmi2Error;
    unit_get_continuous_states(instance->unit, x);
    return fmi2OK;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, PHASES_EXCHANGE | PHASE_TERMINATED, derivatives, nx);
    if (!instance)
        return fmi2Error;
    return unit_derivatives(instance->unit, derivatives) == UNIT_OK ? fmi2OK : fmi2Discard;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, ANY_PHASE, x_nominal, nx);
    if (!instance)
        return fmi2Error;
    memcpy(x_nominal, CONTINUOUS_STATE_NOMINALS, sizeof CONTINUOUS_STATE_NOMINALS);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    Instance *instance = enter(c, __func__, PHASES_GET);
    (void)eventIndicators;
    if (!instance)
        return fmi2Error;
    if (ni != 0) {
        log_message(instance, fmi2Error, "%s: ni = %zu, this FMU has no event indicators", __func__, ni);
        return fmi2Error;
    }
    return fmi2OK;
}

#endif
