/* One FMU instance over a unit, as FMI 2.0 and FMI 3.0 share it (instance.h). */
#include "fmi/instance.h"

#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi/file_uri.h"
#include "fmi/python_repr.h"

#define MESSAGE_SIZE 2048
#define INSTANCE_TAG 0x43535449u /* identifies live instances and FMU states */
#define STATE_TAG 0x43535453u

/* A unit with continuous states (CONTINUOUS_STATE_COUNT in its variables.h) has Model Exchange. */
#if defined(CONTINUOUS_STATE_COUNT)
#define STATE_COUNT CONTINUOUS_STATE_COUNT
#else
#define STATE_COUNT 0
#define FIRST_STATE_REFERENCE 0u
#define FIRST_DERIVATIVE_REFERENCE 0u
static const char *const CONTINUOUS_STATE_NAMES[1] = {""};
static const char *const DERIVATIVE_NAMES[1] = {""};
#endif

/* An FMU state. */
typedef struct {
    unsigned tag;
    InterfaceType type;
    Phase phase;
    double time;
    UnitState *unit_state;
} SavedState;

/* ---- Entering a call, logging ---- */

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

static const char *interface_name(InterfaceType type)
{
    return type == INTERFACE_MODEL_EXCHANGE ? "Model Exchange" : "Co-Simulation";
}

static LogCategory category_of(Status status)
{
    switch (status) {
    case STATUS_WARNING:
        return LOG_logStatusWarning;
    case STATUS_DISCARD:
        return LOG_logStatusDiscard;
    case STATUS_ERROR:
        return LOG_logStatusError;
    case STATUS_FATAL:
        return LOG_logStatusFatal;
    default:
        return LOG_logAll;
    }
}

static int passes_filter(const Instance *instance, Status status)
{
    if (!instance->logger)
        return 0;
    if (status == STATUS_WARNING || status >= STATUS_ERROR)
        return 1;
    return instance->logging_on
           && (instance->category_on[category_of(status)] || instance->category_on[LOG_logAll]);
}

void instance_log(const Instance *instance, Status status, const char *format, ...)
{
    char message[MESSAGE_SIZE];
    va_list arguments;
    if (!passes_filter(instance, status))
        return;
    va_start(arguments, format);
    vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    instance->standard->emit(instance->logger, instance->environment, instance->name, status,
                             LOG_CATEGORY_NAMES[category_of(status)], message);
}

static void log_unit_message(void *context, UnitStatus status, const char *message)
{
    static const Status statuses[] = {STATUS_OK, STATUS_WARNING, STATUS_DISCARD, STATUS_ERROR};
    instance_log(context, statuses[status], "%s", message);
}

void instance_log_before(const Standard *standard, Callback logger, void *environment, const char *name,
                         const char *function, const char *message)
{
    char text[MESSAGE_SIZE + 64]; /* the function name and the message */
    snprintf(text, sizeof text, "%s: %s", function, message);
    if (logger)
        standard->emit(logger, environment, name ? name : "", STATUS_ERROR,
                       LOG_CATEGORY_NAMES[LOG_logStatusError], text);
}

Instance *instance_of(void *c)
{
    Instance *instance = c;
    return instance && instance->tag == INSTANCE_TAG ? instance : NULL;
}

Instance *instance_enter(void *c, const char *function, unsigned phases)
{
    Instance *instance = instance_of(c);
    if (!instance)
        return NULL;
    instance->function = function;
    if (instance->phase & phases)
        return instance;
    instance_log(instance, STATUS_ERROR, "%s must not be called in %s (illegal call sequence)", function,
                 phase_name(instance->phase));
    return NULL;
}

Instance *instance_enter_as(void *c, const char *function, InterfaceType type, unsigned phases)
{
    Instance *instance = instance_of(c);
    if (instance && instance->type != type) {
        instance_log(instance, STATUS_ERROR, "%s is a %s function; this instance is for %s", function,
                     interface_name(type), interface_name(instance->type));
        return NULL;
    }
    return instance_enter(c, function, phases);
}

Status instance_null_argument(const Instance *instance, const char *argument)
{
    instance_log(instance, STATUS_ERROR, "%s: %s must not be NULL", instance->function, argument);
    return STATUS_ERROR;
}

Status instance_wrong_size(const Instance *instance, const char *what, size_t given, size_t expected)
{
    instance_log(instance, STATUS_ERROR, "%s: %s is %zu, must be %zu", instance->function, what, given,
                 expected);
    return STATUS_ERROR;
}

Status instance_unsupported(const Instance *instance, const char *capability)
{
    if (instance)
        instance_log(instance, STATUS_ERROR, "%s is not supported (%s)", instance->function, capability);
    return STATUS_ERROR;
}

/* ---- Instances and phases ---- */

static char *copy_text(const char *text)
{
    char *copy = malloc(strlen(text) + 1);
    if (copy)
        strcpy(copy, text);
    return copy;
}

static void enable_all_categories(Instance *instance, int on)
{
    size_t i;
    for (i = 0; i < LOG_CATEGORY_COUNT; i++)
        instance->category_on[i] = on;
}

/* The local folder of a resource location: a file: URI, or (where the standard allows) a path. 0, or -1
 * when out of memory. */
static int resource_folder(const Standard *standard, const char *location, char **folder)
{
    *folder = NULL;
    if (!location)
        return 0;
    if (strncmp(location, "file:", 5) == 0)
        *folder = path_from_file_uri(location, NULL);
    else if (standard->resource_paths)
        *folder = copy_text(location);
    else
        return 0;
    return *folder ? 0 : -1;
}

Instance *instance_create(const Standard *standard, InterfaceType type, const char *function,
                          const char *name, const char *token, const char *resources, int logging_on,
                          Callback logger, void *environment)
{
    char message[MESSAGE_SIZE];
    char *folder;
    Instance *instance;
    if (!name) {
        instance_log_before(standard, logger, environment, name, function, "instanceName must not be NULL");
        return NULL;
    }
    if (!token || strcmp(token, standard->token) != 0) {
        snprintf(message, sizeof message, "%s %s does not match this FMU's %s", standard->token_name,
                 token ? token : "NULL", standard->token);
        instance_log_before(standard, logger, environment, name, function, message);
        return NULL;
    }
    if (resource_folder(standard, resources, &folder)) {
        instance_log_before(standard, logger, environment, name, function, "out of memory");
        return NULL;
    }
    instance = calloc(1, sizeof *instance);
    if (instance) {
        instance->standard = standard;
        instance->logger = logger;
        instance->environment = environment;
    }
    if (!instance || !(instance->name = copy_text(name))
        || !(instance->unit = unit_create(folder, log_unit_message, instance))) {
        if (instance)
            free(instance->name);
        free(instance);
        free(folder);
        instance_log_before(standard, logger, environment, name, function, "out of memory");
        return NULL;
    }
    free(folder);
    instance->tag = INSTANCE_TAG;
    instance->type = type;
    instance->phase = PHASE_INSTANTIATED;
    instance->function = function;
    instance->logging_on = logging_on;
    enable_all_categories(instance, logging_on);
    instance->outdated = 1;
    return instance;
}

void instance_free(void *c)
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

Status instance_set_debug_logging(Instance *instance, int logging_on, size_t count,
                                  const char *const categories[])
{
    Status status = STATUS_OK;
    size_t i;
    if (!instance)
        return STATUS_ERROR;
    if (count > 0 && !categories)
        return instance_null_argument(instance, "categories");
    instance->logging_on = logging_on;
    enable_all_categories(instance, count == 0);
    for (i = 0; i < count; i++) {
        int index = categories[i] ? category_index(categories[i]) : -1;
        if (index < 0) {
            instance_log(instance, STATUS_ERROR, "%s: unknown log category %s", instance->function,
                         categories[i] ? categories[i] : "NULL");
            status = STATUS_ERROR;
        } else {
            instance->category_on[index] = 1;
        }
    }
    return status;
}

Status instance_to_phase(Instance *instance, Phase phase)
{
    if (!instance)
        return STATUS_ERROR;
    instance->phase = phase;
    return STATUS_OK;
}

Status instance_exit_initialization(Instance *instance)
{
    if (!instance)
        return STATUS_ERROR;
    if (unit_initialize(instance->unit) != UNIT_OK) {
        instance->phase = PHASE_ERROR;
        return STATUS_ERROR;
    }
    instance->phase = instance->type == INTERFACE_MODEL_EXCHANGE ? PHASE_EVENT : PHASE_STEP;
    instance->outdated = 1;
    return STATUS_OK;
}

Status instance_reset(Instance *instance)
{
    if (!instance)
        return STATUS_ERROR;
    if (unit_reset(instance->unit)) {
        instance->phase = PHASE_ERROR;
        instance_log(instance, STATUS_FATAL, "%s: out of memory", instance->function);
        return STATUS_FATAL;
    }
    instance->phase = PHASE_INSTANTIATED;
    instance->time = 0.0;
    instance->outdated = 1;
    return STATUS_OK;
}

Status instance_set_time(Instance *instance, double time)
{
    if (!instance)
        return STATUS_ERROR;
    instance->time = time; /* a unit does not depend on time itself */
    return STATUS_OK;
}

Status instance_do_step(Instance *instance, double time, double step_size)
{
    if (!instance)
        return STATUS_ERROR;
    if (unit_step(instance->unit, step_size) != UNIT_OK)
        return STATUS_ERROR;
    instance->time = time + step_size;
    return STATUS_OK;
}

/* ---- Variables ---- */

#if STATE_COUNT > 0
static int is_state(unsigned vr)
{
    return vr >= FIRST_STATE_REFERENCE && vr < FIRST_STATE_REFERENCE + STATE_COUNT;
}

static int is_derivative(unsigned vr)
{
    return vr >= FIRST_DERIVATIVE_REFERENCE && vr < FIRST_DERIVATIVE_REFERENCE + STATE_COUNT;
}
#else
static int is_state(unsigned vr) { return (void)vr, 0; }
static int is_derivative(unsigned vr) { return (void)vr, 0; }
#endif

static int is_time(const Instance *instance, unsigned vr)
{
    return instance->standard->time_reference >= 0 && vr == (unsigned)instance->standard->time_reference;
}

/* The name of a variable the standard adds after the unit's. */
static const char *added_name(const Instance *instance, unsigned vr)
{
    if (is_time(instance, vr))
        return "time";
    return is_state(vr) ? CONTINUOUS_STATE_NAMES[vr - FIRST_STATE_REFERENCE]
                        : DERIVATIVE_NAMES[vr - FIRST_DERIVATIVE_REFERENCE];
}

/* 0 if ``vr`` names a variable of one of ``kinds``; else logged. */
static int check_reference(const Instance *instance, unsigned vr, unsigned kinds)
{
    const char *const *names = instance->standard->kind_names;
    if (vr < VARIABLE_COUNT) {
        if (kinds & KIND_BIT(VARIABLE_INFO[vr].kind))
            return 0;
        instance_log(instance, STATUS_ERROR, "%s: variable %s (value reference %u) is of type %s",
                     instance->function, VARIABLE_INFO[vr].name, vr, names[VARIABLE_INFO[vr].kind]);
        return 1;
    }
    if (is_time(instance, vr) || is_state(vr) || is_derivative(vr)) {
        if (kinds & KIND_BIT(KIND_REAL))
            return 0;
        instance_log(instance, STATUS_ERROR, "%s: variable %s (value reference %u) is of type %s",
                     instance->function, added_name(instance, vr), vr, names[KIND_REAL]);
        return 1;
    }
    instance_log(instance, STATUS_ERROR, "%s: unknown value reference %u", instance->function, vr);
    return 1;
}

/* The current value of a variable as Python's repr writes it, for messages. */
static void format_value(const Instance *instance, unsigned vr, char *text, size_t size)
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
static int check_settable(const Instance *instance, unsigned vr)
{
    const VariableInfo *info;
    char kept[256];
    if (vr >= VARIABLE_COUNT) {
        instance_log(instance, STATUS_ERROR, "%s: %s is %s and cannot be set", instance->function,
                     added_name(instance, vr),
                     is_time(instance, vr) ? "the independent variable" : "a calculated local variable");
        return 1;
    }
    info = &VARIABLE_INFO[vr];
    if (info->causality == CAUSALITY_OUTPUT) {
        instance_log(instance, STATUS_ERROR, "%s: %s is an output and cannot be set", instance->function,
                     info->name);
        return 1;
    }
    if (info->variability == VARIABILITY_FIXED && (instance->phase & PHASES_RUNNING)) {
        format_value(instance, vr, kept, sizeof kept);
        instance_log(instance, STATUS_ERROR, "fixed parameter %s cannot change after initialisation; kept %s",
                     info->name, kept);
        return 1;
    }
    if (info->variability == VARIABILITY_TUNABLE && instance->phase == PHASE_CONTINUOUS_TIME
        && !instance->standard->continuous_tunables) {
        instance_log(instance, STATUS_ERROR, "%s: tunable parameter %s can change in event mode only",
                     instance->function, info->name);
        return 1;
    }
    return 0;
}

/* Sizes, pointers, references and (when ``setting``) settability of a whole call. */
static int check_call(const Instance *instance, const unsigned vr[], size_t nvr, const void *values,
                      size_t count, unsigned kinds, int setting)
{
    size_t i;
    if (count != nvr) {
        instance_wrong_size(instance, "nValues", count, nvr);
        return 1;
    }
    if (nvr == 0)
        return 0;
    if (!vr || !values) {
        instance_null_argument(instance,
                               vr ? instance->standard->values_name : instance->standard->references_name);
        return 1;
    }
    for (i = 0; i < nvr; i++)
        if (check_reference(instance, vr[i], kinds) || (setting && check_settable(instance, vr[i])))
            return 1;
    return 0;
}

/* Model Exchange: the outputs at the current inputs and states, once after each change; STATUS_DISCARD
 * (logged by the unit) with the last outputs left. Co-simulation outputs change only in a step. */
static Status evaluate(Instance *instance)
{
    if (instance->type != INTERFACE_MODEL_EXCHANGE || !instance->outdated
        || !(instance->phase & PHASES_RUNNING))
        return STATUS_OK;
#if STATE_COUNT > 0
    if (unit_evaluate(instance->unit) != UNIT_OK)
        return STATUS_DISCARD;
#endif
    instance->outdated = 0;
    return STATUS_OK;
}

/* A Real variable's value: the unit's, time, or (Model Exchange) a state or a derivative. */
static Status get_real(Instance *instance, unsigned vr, double *value)
{
    Status status = STATUS_OK;
    if (is_time(instance, vr)) {
        *value = instance->time;
    } else if (vr < VARIABLE_COUNT) {
        if (VARIABLE_INFO[vr].causality == CAUSALITY_OUTPUT)
            status = evaluate(instance);
        *value = unit_get_real(instance->unit, vr);
    }
#if STATE_COUNT > 0
    else {
        double states[STATE_COUNT];
        if (is_state(vr)) {
            unit_get_continuous_states(instance->unit, states);
            *value = states[vr - FIRST_STATE_REFERENCE];
        } else if ((status = instance_get_derivatives(instance, states)) == STATUS_OK) {
            *value = states[vr - FIRST_DERIVATIVE_REFERENCE];
        }
    }
#endif
    return status;
}

Status instance_get_values(Instance *instance, unsigned kinds, ValueLayout layout, const unsigned vr[],
                           size_t nvr, void *values, size_t count)
{
    Status status = STATUS_OK;
    size_t i;
    if (!instance || check_call(instance, vr, nvr, values, count, kinds, 0))
        return STATUS_ERROR;
    for (i = 0; i < nvr && status == STATUS_OK; i++) {
        switch (layout) {
        case VALUES_FLOAT64:
            status = get_real(instance, vr[i], &((double *)values)[i]);
            break;
        case VALUES_INT32:
            ((int *)values)[i] = unit_get_integer(instance->unit, vr[i]);
            break;
        case VALUES_INT64:
            ((int64_t *)values)[i] = unit_get_integer(instance->unit, vr[i]);
            break;
        case VALUES_INT_BOOLEAN:
            ((int *)values)[i] = unit_get_integer(instance->unit, vr[i]) != 0;
            break;
        case VALUES_BOOL:
            ((bool *)values)[i] = unit_get_integer(instance->unit, vr[i]) != 0;
            break;
        case VALUES_STRING:
            ((const char **)values)[i] = unit_get_string(instance->unit, vr[i]);
            break;
        }
    }
    return status;
}

/* The values a set call's layout cannot hold: NULL strings, enumerations beyond int. 0, else logged. */
static int check_values(const Instance *instance, ValueLayout layout, const unsigned vr[], size_t nvr,
                        const void *values)
{
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (layout == VALUES_STRING && !((const char *const *)values)[i]) {
            instance_log(instance, STATUS_ERROR, "%s: %s[i] must not be NULL", instance->function,
                         instance->standard->values_name);
            return 1;
        }
        if (layout == VALUES_INT64) {
            int64_t value = ((const int64_t *)values)[i];
            if (value < INT32_MIN || value > INT32_MAX) {
                instance_log(instance, STATUS_ERROR, "%s: %s = %lld is not a value of its enumeration",
                             instance->function, VARIABLE_INFO[vr[i]].name, (long long)value);
                return 1;
            }
        }
    }
    return 0;
}

Status instance_set_values(Instance *instance, unsigned kinds, ValueLayout layout, const unsigned vr[],
                           size_t nvr, const void *values, size_t count)
{
    size_t i;
    if (!instance || check_call(instance, vr, nvr, values, count, kinds, 1)
        || check_values(instance, layout, vr, nvr, values))
        return STATUS_ERROR;
    for (i = 0; i < nvr; i++) {
        switch (layout) {
        case VALUES_FLOAT64:
            unit_set_real(instance->unit, vr[i], ((const double *)values)[i]);
            break;
        case VALUES_INT32:
        case VALUES_INT_BOOLEAN:
            unit_set_integer(instance->unit, vr[i],
                             layout == VALUES_INT32 ? ((const int *)values)[i]
                                                    : ((const int *)values)[i] != 0);
            break;
        case VALUES_INT64:
            unit_set_integer(instance->unit, vr[i], (int)((const int64_t *)values)[i]);
            break;
        case VALUES_BOOL:
            unit_set_integer(instance->unit, vr[i], ((const bool *)values)[i] ? 1 : 0);
            break;
        case VALUES_STRING:
            if (unit_set_string(instance->unit, vr[i], ((const char *const *)values)[i])) {
                instance_log(instance, STATUS_ERROR, "%s: out of memory", instance->function);
                return STATUS_ERROR;
            }
            break;
        }
        instance->outdated = 1;
    }
    return STATUS_OK;
}

/* ---- Model Exchange ---- */

Status instance_check_states(const Instance *instance, const void *vector, size_t count,
                             const char *count_name, const char *vector_name)
{
    if (!instance)
        return STATUS_ERROR;
    if (count != STATE_COUNT)
        return instance_wrong_size(instance, count_name, count, STATE_COUNT);
    if (!vector)
        return instance_null_argument(instance, vector_name);
    return STATUS_OK;
}

Status instance_set_continuous_states(Instance *instance, const double states[])
{
#if STATE_COUNT > 0
    unit_set_continuous_states(instance->unit, states);
#else
    (void)states;
#endif
    instance->outdated = 1;
    return STATUS_OK;
}

Status instance_get_continuous_states(Instance *instance, double states[])
{
#if STATE_COUNT > 0
    unit_get_continuous_states(instance->unit, states);
#else
    (void)instance, (void)states;
#endif
    return STATUS_OK;
}

Status instance_get_derivatives(Instance *instance, double derivatives[])
{
    Status status = evaluate(instance);
#if STATE_COUNT > 0
    if (status == STATUS_OK && unit_derivatives(instance->unit, derivatives) != UNIT_OK)
        status = STATUS_DISCARD;
#else
    (void)derivatives;
#endif
    return status;
}

/* ---- FMU states ---- */

static SavedState *state_of(void *pointer)
{
    SavedState *state = pointer;
    return state && state->tag == STATE_TAG ? state : NULL;
}

static Status not_a_state(const Instance *instance)
{
    instance_log(instance, STATUS_ERROR, "%s: the %s argument is not a state of this FMU", instance->function,
                 instance->standard->state_name);
    return STATUS_ERROR;
}

/* A phase a state of ``type`` can be in, consistent with whether initialisation had ended. */
static int consistent_phase(int32_t type, int32_t phase, int initialized)
{
    switch (phase) {
    case PHASE_INSTANTIATED:
    case PHASE_INITIALIZATION:
        return !initialized;
    case PHASE_EVENT:
    case PHASE_CONTINUOUS_TIME:
        return initialized && type == INTERFACE_MODEL_EXCHANGE;
    case PHASE_STEP:
        return initialized && type == INTERFACE_CO_SIMULATION;
    case PHASE_TERMINATED: /* from a running phase, or from a failed initialisation */
    case PHASE_ERROR:
        return 1;
    default:
        return 0;
    }
}

/* Stores the state in *pointer: in the state given there when ``reuse`` is set and one is given, else in a
 * new one. Takes ownership of ``unit_state``. */
static Status store_state(const Instance *instance, void **pointer, int reuse, InterfaceType type,
                          Phase phase, double time, UnitState *unit_state)
{
    int reusing = reuse && *pointer;
    SavedState *state = reusing ? state_of(*pointer) : calloc(1, sizeof *state);
    if (!state) {
        unit_state_free(unit_state);
        if (reusing)
            return not_a_state(instance);
        instance_log(instance, STATUS_ERROR, "%s: out of memory", instance->function);
        return STATUS_ERROR;
    }
    if (reusing)
        unit_state_free(state->unit_state);
    state->tag = STATE_TAG;
    state->type = type;
    state->phase = phase;
    state->time = time;
    state->unit_state = unit_state;
    *pointer = state;
    return STATUS_OK;
}

Status instance_get_state(Instance *instance, void **state)
{
    UnitState *copy;
    if (!instance)
        return STATUS_ERROR;
    if (!state)
        return instance_null_argument(instance, instance->standard->state_name);
    if (!(copy = unit_state_get(instance->unit))) {
        instance_log(instance, STATUS_ERROR, "%s: out of memory", instance->function);
        return STATUS_ERROR;
    }
    return store_state(instance, state, 1, instance->type, instance->phase, instance->time, copy);
}

Status instance_set_state(Instance *instance, void *pointer)
{
    SavedState *state = state_of(pointer);
    if (!instance)
        return STATUS_ERROR;
    if (!pointer)
        return instance_null_argument(instance, instance->standard->state_name);
    if (!state)
        return not_a_state(instance);
    if (state->type != instance->type) {
        instance_log(instance, STATUS_ERROR, "%s: the state is of a %s instance", instance->function,
                     interface_name(state->type));
        return STATUS_ERROR;
    }
    if (unit_state_set(instance->unit, state->unit_state) != UNIT_OK)
        return STATUS_ERROR;
    instance->phase = state->phase;
    instance->time = state->time;
    instance->outdated = 1;
    return STATUS_OK;
}

Status instance_free_state(Instance *instance, void **pointer)
{
    SavedState *state;
    if (!instance)
        return STATUS_ERROR;
    if (!pointer)
        return instance_null_argument(instance, instance->standard->state_name);
    if (!*pointer)
        return STATUS_OK;
    if (!(state = state_of(*pointer)))
        return not_a_state(instance);
    unit_state_free(state->unit_state);
    state->tag = 0;
    free(state);
    *pointer = NULL;
    return STATUS_OK;
}

/* Serialised layout: the standard's format tag, the format version, the total size, the token (a state
 * fits only this interface), interface type, phase and time, then the unit's bytes. */
typedef struct {
    uint32_t version;
    uint64_t total;
    int32_t type, phase;
    double time;
} Header;

static size_t header_size(const Standard *standard)
{
    return sizeof standard->state_format + sizeof(uint32_t) + sizeof(uint64_t) + strlen(standard->token)
           + 2 * sizeof(int32_t) + sizeof(double);
}

/* Copies ``size`` bytes between the buffer at *at and ``field`` and moves *at past them. */
static void put(unsigned char **at, const void *field, size_t size)
{
    memcpy(*at, field, size);
    *at += size;
}

static void take(const unsigned char **at, void *field, size_t size)
{
    memcpy(field, *at, size);
    *at += size;
}

Status instance_serialized_state_size(Instance *instance, void *pointer, size_t *size)
{
    SavedState *state = state_of(pointer);
    if (!instance)
        return STATUS_ERROR;
    if (!size)
        return instance_null_argument(instance, "size");
    if (!state)
        return not_a_state(instance);
    *size = header_size(instance->standard) + unit_state_serialized_size(state->unit_state);
    return STATUS_OK;
}

Status instance_serialize_state(Instance *instance, void *pointer, unsigned char bytes[], size_t size)
{
    const Standard *standard;
    SavedState *state = state_of(pointer);
    unsigned char *at = bytes;
    Header header;
    if (!instance)
        return STATUS_ERROR;
    if (!bytes)
        return instance_null_argument(instance, "serializedState");
    if (!state)
        return not_a_state(instance);
    standard = instance->standard;
    header.version = standard->state_version;
    header.total = header_size(standard) + unit_state_serialized_size(state->unit_state);
    header.type = (int32_t)state->type;
    header.phase = (int32_t)state->phase;
    header.time = state->time;
    if (size < header.total) {
        instance_log(instance, STATUS_ERROR, "%s: %zu bytes given, the state needs %zu", instance->function,
                     size, (size_t)header.total);
        return STATUS_ERROR;
    }
    put(&at, standard->state_format, sizeof standard->state_format);
    put(&at, &header.version, sizeof header.version);
    put(&at, &header.total, sizeof header.total);
    put(&at, standard->token, strlen(standard->token));
    put(&at, &header.type, sizeof header.type);
    put(&at, &header.phase, sizeof header.phase);
    put(&at, &header.time, sizeof header.time);
    unit_state_serialize(state->unit_state, at);
    return STATUS_OK;
}

/* The header of serialised bytes, or 1 with the reason in ``message``. */
static int read_header(const Standard *standard, const unsigned char *bytes, size_t size, Header *header,
                       char *message, size_t message_size)
{
    const unsigned char *at = bytes + sizeof standard->state_format;
    size_t token_length = strlen(standard->token);
    if (size < header_size(standard)
        || memcmp(bytes, standard->state_format, sizeof standard->state_format)) {
        snprintf(message, message_size, "not a serialized state of this FMU");
        return 1;
    }
    take(&at, &header->version, sizeof header->version);
    take(&at, &header->total, sizeof header->total);
    if (header->version != standard->state_version) {
        snprintf(message, message_size, "state format version %u, this FMU reads version %u",
                 (unsigned)header->version, standard->state_version);
        return 1;
    }
    if (header->total != size) {
        snprintf(message, message_size, "the state holds %zu bytes, %zu were given", (size_t)header->total,
                 size);
        return 1;
    }
    if (memcmp(at, standard->token, token_length) != 0) {
        snprintf(message, message_size, "the state belongs to an FMU with another %s", standard->token_name);
        return 1;
    }
    at += token_length;
    take(&at, &header->type, sizeof header->type);
    take(&at, &header->phase, sizeof header->phase);
    take(&at, &header->time, sizeof header->time);
    return 0;
}

Status instance_deserialize_state(Instance *instance, const unsigned char bytes[], size_t size, void **state)
{
    char message[MESSAGE_SIZE];
    UnitState *unit_state = NULL;
    Header header;
    size_t skip;
    if (!instance)
        return STATUS_ERROR;
    if (!bytes)
        return instance_null_argument(instance, "serializedState");
    if (!state)
        return instance_null_argument(instance, instance->standard->state_name);
    skip = header_size(instance->standard);
    if (read_header(instance->standard, bytes, size, &header, message, sizeof message)
        || !(unit_state = unit_state_deserialize(bytes + skip, size - skip, message, sizeof message))) {
        instance_log(instance, STATUS_ERROR, "%s: %s", instance->function, message);
        return STATUS_ERROR;
    }
    if ((header.type != INTERFACE_MODEL_EXCHANGE && header.type != INTERFACE_CO_SIMULATION)
        || !consistent_phase(header.type, header.phase, unit_state_initialized(unit_state))) {
        unit_state_free(unit_state);
        instance_log(instance, STATUS_ERROR, "%s: the state's interface type %d or phase %d is invalid",
                     instance->function, (int)header.type, (int)header.phase);
        return STATUS_ERROR;
    }
    return store_state(instance, state, 0, (InterfaceType)header.type, (Phase)header.phase, header.time,
                       unit_state);
}
