/* One FMU instance over a unit, as FMI 2.0 and FMI 3.0 share it.
 *
 * Everything of an instance that does not depend on the version of the
 * standard lives here once: the phases and the checks of a call against
 * them, logging with the debug-logging filter, the checks of value
 * references, kinds and settability, moving values between the standard's
 * arrays and the unit, the lazy Model Exchange evaluation, FMU states
 * (copy, restore, free, (de)serialise with the header checks) and the
 * resource location. fmi2.c and fmi3.c are adapters over it: they translate
 * the standard's signatures, choose the phases each of their functions
 * allows, and cast the status (Status numbers as fmi2Status and fmi3Status
 * do). The version-dependent rest comes in a Standard that each adapter
 * fills once.
 *
 * Every operation takes the instance that instance_enter returned, which is
 * NULL when the call is not allowed (already logged): the operation then
 * returns STATUS_ERROR and does nothing. Messages name the function that
 * entered. */
#ifndef COMBINED_SLIP_INSTANCE_H
#define COMBINED_SLIP_INSTANCE_H

#include <stddef.h>

#include "fmi/unit.h"
#include "fmi/variables.h"

/* The numbering of fmi2Status and fmi3Status. */
typedef enum { STATUS_OK, STATUS_WARNING, STATUS_DISCARD, STATUS_ERROR, STATUS_FATAL } Status;

/* The numbering of fmi2Type. */
typedef enum { INTERFACE_MODEL_EXCHANGE, INTERFACE_CO_SIMULATION } InterfaceType;

typedef enum {
    PHASE_INSTANTIATED = 1 << 0,
    PHASE_INITIALIZATION = 1 << 1,
    PHASE_EVENT = 1 << 2,
    PHASE_CONTINUOUS_TIME = 1 << 3,
    PHASE_STEP = 1 << 4,
    PHASE_TERMINATED = 1 << 5,
    PHASE_ERROR = 1 << 6
} Phase;

#define PHASES_RUNNING (PHASE_EVENT | PHASE_CONTINUOUS_TIME | PHASE_STEP) /* initialisation has ended */
#define PHASES_EXCHANGE (PHASE_EVENT | PHASE_CONTINUOUS_TIME)
#define ANY_PHASE                                                                                            \
    (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASES_RUNNING | PHASE_TERMINATED | PHASE_ERROR)
#define PHASES_GET (PHASE_INITIALIZATION | PHASES_RUNNING | PHASE_TERMINATED | PHASE_ERROR)
#define PHASES_SET (PHASE_INSTANTIATED | PHASE_INITIALIZATION | PHASES_RUNNING)

/* The variable kinds a get or set call reaches, as a mask. */
#define KIND_BIT(kind) (1u << (kind))

/* How a get or set call's values are laid out: the C type of one element. */
typedef enum {
    VALUES_FLOAT64,     /* double */
    VALUES_INT32,       /* int */
    VALUES_INT64,       /* int64_t; an enumeration in FMI 3.0 */
    VALUES_INT_BOOLEAN, /* int, nonzero true (fmi2Boolean) */
    VALUES_BOOL,        /* _Bool (fmi3Boolean) */
    VALUES_STRING       /* const char * */
} ValueLayout;

/* Any function pointer: the standard's logger, called back by its adapter in the type it has. */
typedef void (*Callback)(void);

/* What differs between the versions of the standard. */
typedef struct {
    /* The logger call: ``logger`` as the instance received it, ``name`` the instance name. */
    void (*emit)(Callback logger, void *environment, const char *name, Status status, const char *category,
                 const char *message);
    const char *kind_names[5];                 /* each VariableKind as the standard names its type */
    const char *token;                         /* the GUID or the instantiation token */
    const char *token_name;                    /* what the standard calls it */
    const char *state_name;                    /* what the standard calls an FMU state argument */
    const char *references_name, *values_name; /* and the arguments of a get or set call */
    char state_format[8];                      /* the tag that opens a serialised state */
    unsigned state_version;                    /* the version of the layout after it */
    int resource_paths;      /* resource locations may be plain paths as well as file: URIs */
    int time_reference;      /* the value reference of time as a variable, or -1 */
    int continuous_tunables; /* tunable parameters may change in continuous-time mode too */
} Standard;

typedef struct {
    unsigned tag;
    const Standard *standard;
    InterfaceType type;
    Phase phase;
    const char *function; /* the function that entered last, for messages */
    char *name;
    Callback logger;
    void *environment;
    int logging_on;
    int category_on[LOG_CATEGORY_COUNT];
    double time;  /* the last communication point (co-simulation) or the time set (Model Exchange) */
    int outdated; /* Model Exchange: an input, parameter or state changed since the unit evaluated */
    Unit *unit;
} Instance;

/* ---- Entering a call, logging ---- */

/* The instance of ``c`` if ``function`` may be called in its phase, else NULL (logged). */
Instance *instance_enter(void *c, const char *function, unsigned phases);
/* As instance_enter, for a function of one interface type only. */
Instance *instance_enter_as(void *c, const char *function, InterfaceType type, unsigned phases);
/* The live instance ``c`` names, or NULL. */
Instance *instance_of(void *c);

/* Errors always reach the logger; other messages when debug logging is on for their category. */
void instance_log(const Instance *instance, Status status, const char *format, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;
Status instance_null_argument(const Instance *instance, const char *argument);
Status instance_wrong_size(const Instance *instance, const char *what, size_t given, size_t expected);
/* A capability the modelDescription does not declare: fmi3Error with a message. */
Status instance_unsupported(const Instance *instance, const char *capability);
/* An error of ``function`` before there is an instance to log through. */
void instance_log_before(const Standard *standard, Callback logger, void *environment, const char *name,
                         const char *function, const char *message);

/* ---- Instances and phases ---- */

/* A new instance, or NULL (logged through ``logger``). ``resources`` is the standard's resource
 * location, may be NULL. */
Instance *instance_create(const Standard *standard, InterfaceType type, const char *function,
                          const char *name, const char *token, const char *resources, int logging_on,
                          Callback logger, void *environment);
void instance_free(void *c);
Status instance_set_debug_logging(Instance *instance, int logging_on, size_t count,
                                  const char *const categories[]);
/* Moves to ``phase``, nothing else. */
Status instance_to_phase(Instance *instance, Phase phase);
Status instance_exit_initialization(Instance *instance);
Status instance_reset(Instance *instance);
Status instance_set_time(Instance *instance, double time);
/* Co-simulation: one step from ``time``; an error leaves the instance in step mode at ``time``. */
Status instance_do_step(Instance *instance, double time, double step_size);

/* ---- Variables ---- */

/* A whole get or set call, checked (phase aside) before any value moves: ``kinds`` the mask of the
 * variable kinds the call's type reaches, ``layout`` its values' C type, ``count`` the values given. */
Status instance_get_values(Instance *instance, unsigned kinds, ValueLayout layout, const unsigned vr[],
                           size_t nvr, void *values, size_t count);
Status instance_set_values(Instance *instance, unsigned kinds, ValueLayout layout, const unsigned vr[],
                           size_t nvr, const void *values, size_t count);

/* ---- Model Exchange ---- */

/* The checks of a state-vector call: the count (``count_name`` in messages), then the pointer. */
Status instance_check_states(const Instance *instance, const void *vector, size_t count,
                             const char *count_name, const char *vector_name);
Status instance_set_continuous_states(Instance *instance, const double states[]);
Status instance_get_continuous_states(Instance *instance, double states[]);
/* The derivatives at the current inputs and states, after the evaluation that checks them: STATUS_DISCARD
 * (logged) if the unit rejects them. */
Status instance_get_derivatives(Instance *instance, double derivatives[]);

/* ---- FMU states ---- */

/* A copy of the instance's state in *state: in the state given there if any, else a new one. */
Status instance_get_state(Instance *instance, void **state);
Status instance_set_state(Instance *instance, void *state);
Status instance_free_state(Instance *instance, void **state);
Status instance_serialized_state_size(Instance *instance, void *state, size_t *size);
/* Fails, writing nothing, if ``size`` is smaller than the serialised size. */
Status instance_serialize_state(Instance *instance, void *state, unsigned char bytes[], size_t size);
Status instance_deserialize_state(Instance *instance, const unsigned char bytes[], size_t size, void **state);

#endif
