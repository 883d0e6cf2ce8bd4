/* The FMI 2.0 co-simulation and model-exchange interfaces over a unit.
 *
 * An adapter over instance.h, with no knowledge of the model behind it: each
 * function enters the instance in the phases FMI 2.0 allows it, hands the
 * arguments to the shared operation and casts its status. Each function
 * names itself once, in its signature: messages take the name from __func__
 * (the prefixed one when compiled with FMI2_FUNCTION_PREFIX).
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
#include <string.h>

#include "fmi/fmi2_api.h"
#include "fmi/instance.h"

/* Model Exchange needs a unit with continuous states (CONTINUOUS_STATE_COUNT in its variables.h); over
 * another unit this layer is co-simulation only. */
#if defined(CONTINUOUS_STATE_COUNT)
#define HAS_MODEL_EXCHANGE 1
#else
#define HAS_MODEL_EXCHANGE 0
#endif

#define ESCAPED_SIZE 4096

/* The logger takes a printf format, so a '%' of the message (a percent-encoded path, say) is doubled. */
static void emit(Callback logger, void *environment, const char *name, Status status, const char *category,
                 const char *message)
{
    char escaped[ESCAPED_SIZE];
    size_t i, length = 0;
    for (i = 0; message[i] && length + 2 < sizeof escaped; i++) {
        if (message[i] == '%')
            escaped[length++] = '%';
        escaped[length++] = message[i];
    }
    escaped[length] = '\0';
    ((fmi2CallbackLogger)logger)(environment, name, (fmi2Status)status, category, escaped);
}

static const Standard FMI2 = {emit,       {"Real", "Integer", "Boolean", "String", "Enumeration"},
                              FMU_GUID,   "GUID",
                              "FMUstate", "vr",
                              "value",    {'C', 'S', 'T', 'S', 'T', 'A', 'T', 'E'},
                              2,          0,
                              -1,         1};

/* An FMI 2.0 Integer call reaches Integer and Enumeration variables. */
#define REAL_CALL KIND_BIT(KIND_REAL), VALUES_FLOAT64
#define INTEGER_CALL KIND_BIT(KIND_INTEGER) | KIND_BIT(KIND_ENUMERATION), VALUES_INT32
#define BOOLEAN_CALL KIND_BIT(KIND_BOOLEAN), VALUES_INT_BOOLEAN
#define STRING_CALL KIND_BIT(KIND_STRING), VALUES_STRING

#define ENTER(phases) instance_enter(c, __func__, (phases))

/* ---- Library, instance and phase functions ---- */

const char *fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }

const char *fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)visible;
    if (!functions)
        return NULL;
    if (fmuType != fmi2CoSimulation && !(HAS_MODEL_EXCHANGE && fmuType == fmi2ModelExchange)) {
        instance_log_before(&FMI2, (Callback)functions->logger, functions->componentEnvironment, instanceName,
                            __func__,
                            HAS_MODEL_EXCHANGE ? "fmuType must be fmi2ModelExchange or fmi2CoSimulation"
                                               : "this FMU supports co-simulation only");
        return NULL;
    }
    return instance_create(&FMI2,
                           fmuType == fmi2ModelExchange ? INTERFACE_MODEL_EXCHANGE : INTERFACE_CO_SIMULATION,
                           __func__, instanceName, fmuGUID, fmuResourceLocation, loggingOn != fmi2False,
                           (Callback)functions->logger, functions->componentEnvironment);
}

void fmi2FreeInstance(fmi2Component c) { instance_free(c); }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    return (fmi2Status)instance_set_debug_logging(ENTER(ANY_PHASE), loggingOn != fmi2False, nCategories,
                                                  categories);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
    return (fmi2Status)instance_set_time(ENTER(PHASE_INSTANTIATED), startTime);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    return (fmi2Status)instance_to_phase(ENTER(PHASE_INSTANTIATED), PHASE_INITIALIZATION);
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    return (fmi2Status)instance_exit_initialization(ENTER(PHASE_INITIALIZATION));
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    return (fmi2Status)instance_to_phase(ENTER(PHASES_RUNNING | PHASE_ERROR), PHASE_TERMINATED);
}

fmi2Status fmi2Reset(fmi2Component c) { return (fmi2Status)instance_reset(ENTER(ANY_PHASE)); }

/* ---- Getting and setting variables ---- */

#define GET_AND_SET(Type, call)                                                                              \
    fmi2Status fmi2Get##Type(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2##Type value[]) \
    {                                                                                                        \
        return (fmi2Status)instance_get_values(ENTER(PHASES_GET), call, vr, nvr, value, nvr);                \
    }                                                                                                        \
    fmi2Status fmi2Set##Type(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,                     \
                             const fmi2##Type value[])                                                       \
    {                                                                                                        \
        return (fmi2Status)instance_set_values(ENTER(PHASES_SET), call, vr, nvr, value, nvr);                \
    }

GET_AND_SET(Real, REAL_CALL)
GET_AND_SET(Integer, INTEGER_CALL)
GET_AND_SET(Boolean, BOOLEAN_CALL)
GET_AND_SET(String, STRING_CALL)

/* ---- FMU states ---- */

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    return (fmi2Status)instance_get_state(ENTER(ANY_PHASE), FMUstate);
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    return (fmi2Status)instance_set_state(ENTER(ANY_PHASE), FMUstate);
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    return (fmi2Status)instance_free_state(ENTER(ANY_PHASE), FMUstate);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    return (fmi2Status)instance_serialized_state_size(ENTER(ANY_PHASE), FMUstate, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[],
                                 size_t size)
{
    return (fmi2Status)instance_serialize_state(ENTER(ANY_PHASE), FMUstate, (unsigned char *)serializedState,
                                                size);
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    return (fmi2Status)instance_deserialize_state(ENTER(ANY_PHASE), (const unsigned char *)serializedState,
                                                  size, FMUstate);
}

/* ---- Stepping ---- */

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    (void)noSetFMUStatePriorToCurrentPoint;
    return (fmi2Status)instance_do_step(ENTER(PHASE_STEP), currentCommunicationPoint, communicationStepSize);
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return (fmi2Status)instance_unsupported(
        ENTER(ANY_PHASE), "doStep completes before it returns, so there is no step to cancel");
}

/* The status queries: only the last successful time and "terminated" have an answer. The instance if the
 * query may be made with ``value``, else NULL (logged). */
static Instance *enter_status(fmi2Component c, const char *function, const void *value)
{
    Instance *instance = instance_enter(c, function, PHASE_STEP | PHASE_TERMINATED);
    if (instance && !value) {
        instance_null_argument(instance, "value");
        return NULL;
    }
    return instance;
}

static fmi2Status no_status(const Instance *instance, fmi2StatusKind kind)
{
    if (!instance)
        return fmi2Error;
    instance_log(instance, STATUS_DISCARD, "%s: no status of kind %d (doStep never returns fmi2Pending)",
                 instance->function, (int)kind);
    return fmi2Discard;
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    return no_status(enter_status(c, __func__, value), s);
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    Instance *instance = enter_status(c, __func__, value);
    if (!instance || s != fmi2LastSuccessfulTime)
        return no_status(instance, s);
    *value = instance->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    return no_status(enter_status(c, __func__, value), s);
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    Instance *instance = enter_status(c, __func__, value);
    if (!instance || s != fmi2Terminated)
        return no_status(instance, s);
    *value = fmi2False; /* a unit never asks the master to stop */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    return no_status(enter_status(c, __func__, value), s);
}

/* ---- Capabilities the modelDescription does not declare ---- */

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[],
                                        size_t nUnknown, const fmi2ValueReference vKnown_ref[], size_t nKnown,
                                        const fmi2Real dvKnown[], fmi2Real dvUnknown[])
{
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown, (void)dvUnknown;
    return (fmi2Status)instance_unsupported(ENTER(ANY_PHASE), "providesDirectionalDerivative is false");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return (fmi2Status)instance_unsupported(ENTER(ANY_PHASE), "canInterpolateInputs is false");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return (fmi2Status)instance_unsupported(ENTER(ANY_PHASE), "maxOutputDerivativeOrder is 0");
}

/* ---- Model exchange ---- */

#if HAS_MODEL_EXCHANGE

fmi2Status fmi2EnterEventMode(fmi2Component c)
{
    return (fmi2Status)instance_to_phase(ENTER(PHASES_EXCHANGE), PHASE_EVENT);
}

fmi2Status fmi2NewDiscreteStates(fmi2Component c, fmi2EventInfo *eventInfo)
{
    Instance *instance = ENTER(PHASE_EVENT);
    if (!instance)
        return fmi2Error;
    if (!eventInfo)
        return (fmi2Status)instance_null_argument(instance, "eventInfo");
    memset(eventInfo, 0, sizeof *eventInfo); /* no discrete states, no time events */
    return fmi2OK;
}

fmi2Status fmi2EnterContinuousTimeMode(fmi2Component c)
{
    return (fmi2Status)instance_to_phase(ENTER(PHASE_EVENT), PHASE_CONTINUOUS_TIME);
}

fmi2Status fmi2CompletedIntegratorStep(fmi2Component c, fmi2Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi2Boolean *enterEventMode, fmi2Boolean *terminateSimulation)
{
    Instance *instance = ENTER(PHASE_CONTINUOUS_TIME);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi2Error;
    if (!enterEventMode || !terminateSimulation)
        return (fmi2Status)instance_null_argument(instance,
                                                  enterEventMode ? "terminateSimulation" : "enterEventMode");
    *enterEventMode = *terminateSimulation = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2SetTime(fmi2Component c, fmi2Real time)
{
    return (fmi2Status)instance_set_time(ENTER(PHASES_EXCHANGE), time);
}

/* The instance of a state-vector call, with the phase, the count and the pointer checked; else NULL. */
static Instance *enter_states(fmi2Component c, const char *function, unsigned phases, const void *x,
                              size_t nx)
{
    Instance *instance = instance_enter(c, function, phases);
    return instance_check_states(instance, x, nx, "nx", "the state vector") == STATUS_OK ? instance : NULL;
}

fmi2Status fmi2SetContinuousStates(fmi2Component c, const fmi2Real x[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, PHASES_EXCHANGE, x, nx);
    return instance ? (fmi2Status)instance_set_continuous_states(instance, x) : fmi2Error;
}

fmi2Status fmi2GetContinuousStates(fmi2Component c, fmi2Real x[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, PHASES_EXCHANGE | PHASE_TERMINATED, x, nx);
    return instance ? (fmi2Status)instance_get_continuous_states(instance, x) : fmi2Error;
}

fmi2Status fmi2GetDerivatives(fmi2Component c, fmi2Real derivatives[], size_t nx)
{
    Instance *instance = enter_states(c, __func__, PHASES_EXCHANGE | PHASE_TERMINATED, derivatives, nx);
    return instance ? (fmi2Status)instance_get_derivatives(instance, derivatives) : fmi2Error;
}

fmi2Status fmi2GetNominalsOfContinuousStates(fmi2Component c, fmi2Real x_nominal[], size_t nx)
{
    if (!enter_states(c, __func__, ANY_PHASE, x_nominal, nx))
        return fmi2Error;
    memcpy(x_nominal, CONTINUOUS_STATE_NOMINALS, sizeof CONTINUOUS_STATE_NOMINALS);
    return fmi2OK;
}

fmi2Status fmi2GetEventIndicators(fmi2Component c, fmi2Real eventIndicators[], size_t ni)
{
    Instance *instance = ENTER(PHASES_GET);
    (void)eventIndicators;
    if (!instance)
        return fmi2Error;
    return ni == 0 ? fmi2OK : (fmi2Status)instance_wrong_size(instance, "ni", ni, 0);
}

#endif
