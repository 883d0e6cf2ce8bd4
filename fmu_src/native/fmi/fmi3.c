/* The FMI 3.0 interface, Model Exchange and Co-Simulation, over a unit.
 *
 * An adapter over instance.h, as fmi2.c is for FMI 2.0: each function enters
 * the instance in the phases (and the interface type) FMI 3.0 allows it,
 * hands the arguments to the shared operation and casts its status. The
 * variables of unit.h keep their value references; FMI 3.0 adds the
 * independent variable and, for Model Exchange, the unit's continuous states
 * and their derivatives (variables.h). Each function names itself once, in
 * its signature: messages take the name from __func__.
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
#include "fmi/fmi3_api.h"
#include "fmi/instance.h"

/* The logger takes the message as it is. */
static void emit(Callback logger, void *environment, const char *name, Status status, const char *category,
                 const char *message)
{
    (void)name;
    ((fmi3LogMessageCallback)logger)(environment, (fmi3Status)status, category, message);
}

static const Standard FMI3 = {emit,
                              {"Float64", "Int32", "Boolean", "String", "Enumeration (Int64)"},
                              FMI3_INSTANTIATION_TOKEN,
                              "instantiationToken",
                              "FMUState",
                              "valueReferences",
                              "values",
                              {'C', 'S', 'T', 'F', 'M', 'I', '3', 'S'},
                              1,
                              1,
                              TIME_REFERENCE,
                              0};

#define PHASES_STATES (PHASE_INITIALIZATION | PHASES_EXCHANGE | PHASE_TERMINATED | PHASE_ERROR)

#define ENTER(phases) instance_enter(c, __func__, (phases))
#define ENTER_ME(phases) instance_enter_as(c, __func__, INTERFACE_MODEL_EXCHANGE, (phases))

/* ---- Instances and phases ---- */

const char *fmi3GetVersion(void) { return fmi3Version; }

fmi3Instance fmi3InstantiateModelExchange(fmi3String instanceName, fmi3String instantiationToken,
                                          fmi3String resourcePath, fmi3Boolean visible, fmi3Boolean loggingOn,
                                          fmi3InstanceEnvironment instanceEnvironment,
                                          fmi3LogMessageCallback logMessage)
{
    (void)visible;
    return instance_create(&FMI3, INTERFACE_MODEL_EXCHANGE, __func__, instanceName, instantiationToken,
                           resourcePath, loggingOn, (Callback)logMessage, instanceEnvironment);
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
    const char *refused =
        eventModeUsed ? "hasEventMode is false: eventModeUsed must be false"
        : nRequiredIntermediateVariables > 0
            ? "providesIntermediateUpdate is false: no intermediate variables can be required"
            : NULL;
    (void)visible, (void)earlyReturnAllowed, (void)requiredIntermediateVariables, (void)intermediateUpdate;
    if (refused) {
        instance_log_before(&FMI3, (Callback)logMessage, instanceEnvironment, instanceName, __func__,
                            refused);
        return NULL;
    }
    return instance_create(&FMI3, INTERFACE_CO_SIMULATION, __func__, instanceName, instantiationToken,
                           resourcePath, loggingOn, (Callback)logMessage, instanceEnvironment);
}

fmi3Instance fmi3InstantiateScheduledExecution(
    fmi3String instanceName, fmi3String instantiationToken, fmi3String resourcePath, fmi3Boolean visible,
    fmi3Boolean loggingOn, fmi3InstanceEnvironment instanceEnvironment, fmi3LogMessageCallback logMessage,
    fmi3ClockUpdateCallback clockUpdate, fmi3LockPreemptionCallback lockPreemption,
    fmi3UnlockPreemptionCallback unlockPreemption)
{
    (void)instantiationToken, (void)resourcePath, (void)visible, (void)loggingOn;
    (void)clockUpdate, (void)lockPreemption, (void)unlockPreemption;
    instance_log_before(&FMI3, (Callback)logMessage, instanceEnvironment, instanceName, __func__,
                        "this FMU supports Model Exchange and Co-Simulation, not Scheduled Execution");
    return NULL;
}

void fmi3FreeInstance(fmi3Instance c) { instance_free(c); }

fmi3Status fmi3SetDebugLogging(fmi3Instance c, fmi3Boolean loggingOn, size_t nCategories,
                               const fmi3String categories[])
{
    return (fmi3Status)instance_set_debug_logging(ENTER(ANY_PHASE), loggingOn, nCategories, categories);
}

fmi3Status fmi3EnterInitializationMode(fmi3Instance c, fmi3Boolean toleranceDefined, fmi3Float64 tolerance,
                                       fmi3Float64 startTime, fmi3Boolean stopTimeDefined,
                                       fmi3Float64 stopTime)
{
    Instance *instance = ENTER(PHASE_INSTANTIATED);
    (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
    instance_set_time(instance, startTime);
    return (fmi3Status)instance_to_phase(instance, PHASE_INITIALIZATION);
}

fmi3Status fmi3ExitInitializationMode(fmi3Instance c)
{
    return (fmi3Status)instance_exit_initialization(ENTER(PHASE_INITIALIZATION));
}

fmi3Status fmi3EnterEventMode(fmi3Instance c)
{
    return (fmi3Status)instance_to_phase(ENTER_ME(PHASES_EXCHANGE), PHASE_EVENT);
}

fmi3Status fmi3Terminate(fmi3Instance c)
{
    return (fmi3Status)instance_to_phase(ENTER(PHASES_RUNNING | PHASE_ERROR), PHASE_TERMINATED);
}

fmi3Status fmi3Reset(fmi3Instance c) { return (fmi3Status)instance_reset(ENTER(ANY_PHASE)); }

/* ---- Getting and setting variables ---- */

/* fmi3Get<Type> and fmi3Set<Type> over the unit's variables of ``kinds``, values laid out as ``layout``. */
#define GET_AND_SET(Type, kinds, layout)                                                                     \
    fmi3Status fmi3Get##Type(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3##Type values[], \
                             size_t nValues)                                                                 \
    {                                                                                                        \
        return (fmi3Status)instance_get_values(ENTER(PHASES_GET), kinds, layout, vr, nvr, values, nValues);  \
    }                                                                                                        \
    fmi3Status fmi3Set##Type(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,                      \
                             const fmi3##Type values[], size_t nValues)                                      \
    {                                                                                                        \
        return (fmi3Status)instance_set_values(ENTER(PHASES_SET), kinds, layout, vr, nvr, values, nValues);  \
    }

GET_AND_SET(Float64, KIND_BIT(KIND_REAL), VALUES_FLOAT64)
GET_AND_SET(Int32, KIND_BIT(KIND_INTEGER), VALUES_INT32)
GET_AND_SET(Int64, KIND_BIT(KIND_ENUMERATION), VALUES_INT64)
GET_AND_SET(Boolean, KIND_BIT(KIND_BOOLEAN), VALUES_BOOL)
GET_AND_SET(String, KIND_BIT(KIND_STRING), VALUES_STRING)
/* The types no variable of this FMU has: a call with references names the mismatch. */
GET_AND_SET(Float32, 0, VALUES_FLOAT64)
GET_AND_SET(Int8, 0, VALUES_INT32)
GET_AND_SET(UInt8, 0, VALUES_INT32)
GET_AND_SET(Int16, 0, VALUES_INT32)
GET_AND_SET(UInt16, 0, VALUES_INT32)
GET_AND_SET(UInt32, 0, VALUES_INT32)
GET_AND_SET(UInt64, 0, VALUES_INT64)

fmi3Status fmi3GetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues)
{
    (void)valueSizes;
    return (fmi3Status)instance_get_values(ENTER(PHASES_GET), 0, VALUES_STRING, vr, nvr, values, nValues);
}

fmi3Status fmi3SetBinary(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues)
{
    (void)valueSizes;
    return (fmi3Status)instance_set_values(ENTER(PHASES_SET), 0, VALUES_STRING, vr, nvr, values, nValues);
}

fmi3Status fmi3GetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, fmi3Clock values[])
{
    return (fmi3Status)instance_get_values(ENTER(PHASES_GET), 0, VALUES_BOOL, vr, nvr, values, nvr);
}

fmi3Status fmi3SetClock(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr, const fmi3Clock values[])
{
    return (fmi3Status)instance_set_values(ENTER(PHASES_SET), 0, VALUES_BOOL, vr, nvr, values, nvr);
}

/* ---- FMU states ---- */

fmi3Status fmi3GetFMUState(fmi3Instance c, fmi3FMUState *FMUState)
{
    return (fmi3Status)instance_get_state(ENTER(ANY_PHASE), FMUState);
}

fmi3Status fmi3SetFMUState(fmi3Instance c, fmi3FMUState FMUState)
{
    return (fmi3Status)instance_set_state(ENTER(ANY_PHASE), FMUState);
}

fmi3Status fmi3FreeFMUState(fmi3Instance c, fmi3FMUState *FMUState)
{
    return (fmi3Status)instance_free_state(ENTER(ANY_PHASE), FMUState);
}

fmi3Status fmi3SerializedFMUStateSize(fmi3Instance c, fmi3FMUState FMUState, size_t *size)
{
    return (fmi3Status)instance_serialized_state_size(ENTER(ANY_PHASE), FMUState, size);
}

fmi3Status fmi3SerializeFMUState(fmi3Instance c, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size)
{
    return (fmi3Status)instance_serialize_state(ENTER(ANY_PHASE), FMUState, serializedState, size);
}

fmi3Status fmi3DeserializeFMUState(fmi3Instance c, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState)
{
    return (fmi3Status)instance_deserialize_state(ENTER(ANY_PHASE), serializedState, size, FMUState);
}

/* ---- Model Exchange ---- */

fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance c)
{
    return (fmi3Status)instance_to_phase(ENTER_ME(PHASE_EVENT), PHASE_CONTINUOUS_TIME);
}

/* The instance if a call may write its ``outputs`` (all non-NULL), else NULL (logged). */
static Instance *with_outputs(Instance *instance, int outputs)
{
    if (instance && !outputs) {
        instance_null_argument(instance, "an output argument");
        return NULL;
    }
    return instance;
}

fmi3Status fmi3CompletedIntegratorStep(fmi3Instance c, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation)
{
    Instance *instance = with_outputs(ENTER_ME(PHASE_CONTINUOUS_TIME), enterEventMode && terminateSimulation);
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi3Error;
    *enterEventMode = *terminateSimulation = fmi3False; /* no state events, no time events */
    return fmi3OK;
}

fmi3Status fmi3SetTime(fmi3Instance c, fmi3Float64 time)
{
    return (fmi3Status)instance_set_time(ENTER_ME(PHASES_EXCHANGE), time);
}

/* The instance of a state-vector call, with the phase, the count and the pointer checked; else NULL. */
static Instance *enter_states(fmi3Instance c, const char *function, unsigned phases, const void *vector,
                              size_t count, const char *vector_name)
{
    Instance *instance = instance_enter_as(c, function, INTERFACE_MODEL_EXCHANGE, phases);
    return instance_check_states(instance, vector, count, "nContinuousStates", vector_name) == STATUS_OK
               ? instance
               : NULL;
}

#define ENTER_STATES(phases, vector, count) enter_states(c, __func__, (phases), (vector), (count), #vector)

fmi3Status fmi3SetContinuousStates(fmi3Instance c, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates)
{
    Instance *instance = ENTER_STATES(PHASE_CONTINUOUS_TIME, continuousStates, nContinuousStates);
    return instance ? (fmi3Status)instance_set_continuous_states(instance, continuousStates) : fmi3Error;
}

fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance c, fmi3Float64 derivatives[],
                                             size_t nContinuousStates)
{
    Instance *instance = ENTER_STATES(PHASES_EXCHANGE | PHASE_TERMINATED, derivatives, nContinuousStates);
    return instance ? (fmi3Status)instance_get_derivatives(instance, derivatives) : fmi3Error;
}

fmi3Status fmi3GetContinuousStates(fmi3Instance c, fmi3Float64 continuousStates[], size_t nContinuousStates)
{
    Instance *instance = ENTER_STATES(PHASES_STATES, continuousStates, nContinuousStates);
    return instance ? (fmi3Status)instance_get_continuous_states(instance, continuousStates) : fmi3Error;
}

fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance c, fmi3Float64 nominals[], size_t nContinuousStates)
{
    size_t i;
    if (!ENTER_STATES(ANY_PHASE, nominals, nContinuousStates))
        return fmi3Error;
    for (i = 0; i < CONTINUOUS_STATE_COUNT; i++)
        nominals[i] = 1.0; /* slips and slip angles are of order one */
    return fmi3OK;
}

fmi3Status fmi3GetEventIndicators(fmi3Instance c, fmi3Float64 eventIndicators[], size_t nEventIndicators)
{
    Instance *instance = ENTER_ME(PHASES_STATES);
    (void)eventIndicators;
    if (!instance)
        return fmi3Error;
    return nEventIndicators == 0
               ? fmi3OK
               : (fmi3Status)instance_wrong_size(instance, "nEventIndicators", nEventIndicators, 0);
}

/* The answer ``count`` of a query of a number. */
static fmi3Status number_of(Instance *instance, size_t *answer, size_t count)
{
    if (!with_outputs(instance, answer != NULL))
        return fmi3Error;
    *answer = count;
    return fmi3OK;
}

fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance c, size_t *nEventIndicators)
{
    return number_of(ENTER(ANY_PHASE), nEventIndicators, 0);
}

fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance c, size_t *nContinuousStates)
{
    return number_of(ENTER(ANY_PHASE), nContinuousStates, CONTINUOUS_STATE_COUNT);
}

/* Event mode in Model Exchange: the unit has no discrete states, so an update changes nothing. */
fmi3Status fmi3UpdateDiscreteStates(fmi3Instance c, fmi3Boolean *discreteStatesNeedUpdate,
                                    fmi3Boolean *terminateSimulation,
                                    fmi3Boolean *nominalsOfContinuousStatesChanged,
                                    fmi3Boolean *valuesOfContinuousStatesChanged,
                                    fmi3Boolean *nextEventTimeDefined, fmi3Float64 *nextEventTime)
{
    Instance *instance = with_outputs(ENTER_ME(PHASE_EVENT), discreteStatesNeedUpdate && terminateSimulation
                                                                 && nominalsOfContinuousStatesChanged
                                                                 && valuesOfContinuousStatesChanged
                                                                 && nextEventTimeDefined && nextEventTime);
    if (!instance)
        return fmi3Error;
    *discreteStatesNeedUpdate = *terminateSimulation = fmi3False;
    *nominalsOfContinuousStatesChanged = *valuesOfContinuousStatesChanged = fmi3False;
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
    Instance *instance =
        with_outputs(instance_enter_as(c, __func__, INTERFACE_CO_SIMULATION, PHASE_STEP),
                     eventHandlingNeeded && terminateSimulation && earlyReturn && lastSuccessfulTime);
    fmi3Status status;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!instance)
        return fmi3Error;
    *eventHandlingNeeded = *terminateSimulation = *earlyReturn = fmi3False;
    status = (fmi3Status)instance_do_step(instance, currentCommunicationPoint, communicationStepSize);
    *lastSuccessfulTime = status == fmi3OK ? instance->time : currentCommunicationPoint;
    return status;
}

/* ---- Capabilities the modelDescription does not declare ---- */

#define UNSUPPORTED(capability) (fmi3Status) instance_unsupported(ENTER(ANY_PHASE), capability)

fmi3Status fmi3EnterStepMode(fmi3Instance c)
{
    return UNSUPPORTED("hasEventMode is false: co-simulation never leaves step mode");
}

fmi3Status fmi3GetOutputDerivatives(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues)
{
    (void)vr, (void)nvr, (void)orders, (void)values, (void)nValues;
    return UNSUPPORTED("maxOutputDerivativeOrder is 0");
}

fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance c, fmi3ValueReference valueReference,
                                               size_t *nDependencies)
{
    (void)valueReference, (void)nDependencies;
    return UNSUPPORTED("providesPerElementDependencies is false");
}

fmi3Status fmi3GetVariableDependencies(fmi3Instance c, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[],
                                       fmi3DependencyKind dependencyKinds[], size_t nDependencies)
{
    (void)dependent, (void)elementIndicesOfDependent, (void)independents, (void)elementIndicesOfIndependents;
    (void)dependencyKinds, (void)nDependencies;
    return UNSUPPORTED("providesPerElementDependencies is false");
}

fmi3Status fmi3GetDirectionalDerivative(fmi3Instance c, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                        const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity)
{
    (void)unknowns, (void)nUnknowns, (void)knowns, (void)nKnowns, (void)seed, (void)nSeed, (void)sensitivity;
    (void)nSensitivity;
    return UNSUPPORTED("providesDirectionalDerivatives is false");
}

fmi3Status fmi3GetAdjointDerivative(fmi3Instance c, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns,
                                    const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                    size_t nSensitivity)
{
    (void)unknowns, (void)nUnknowns, (void)knowns, (void)nKnowns, (void)seed, (void)nSeed, (void)sensitivity;
    (void)nSensitivity;
    return UNSUPPORTED("providesAdjointDerivatives is false");
}

fmi3Status fmi3EnterConfigurationMode(fmi3Instance c)
{
    return UNSUPPORTED("the FMU has no structural parameters");
}

fmi3Status fmi3ExitConfigurationMode(fmi3Instance c)
{
    return UNSUPPORTED("the FMU has no structural parameters");
}

fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance c)
{
    return UNSUPPORTED("providesEvaluateDiscreteStates is false");
}

#define NO_CLOCKS "the FMU has no clocks"

fmi3Status fmi3GetIntervalDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                  fmi3Float64 intervals[], fmi3IntervalQualifier qualifiers[])
{
    (void)vr, (void)nvr, (void)intervals, (void)qualifiers;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3GetIntervalFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[],
                                   fmi3IntervalQualifier qualifiers[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions, (void)qualifiers;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3GetShiftDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               fmi3Float64 shifts[])
{
    (void)vr, (void)nvr, (void)shifts;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3GetShiftFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3SetIntervalDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[])
{
    (void)vr, (void)nvr, (void)intervals;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3SetIntervalFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3SetShiftDecimal(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[])
{
    (void)vr, (void)nvr, (void)shifts;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3SetShiftFraction(fmi3Instance c, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[])
{
    (void)vr, (void)nvr, (void)counters, (void)resolutions;
    return UNSUPPORTED(NO_CLOCKS);
}

fmi3Status fmi3ActivateModelPartition(fmi3Instance c, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime)
{
    (void)clockReference, (void)activationTime;
    return UNSUPPORTED("Scheduled Execution is not supported");
}
