/* One tire as a co-simulation unit: the C twin of
 * combined_slip.fmi.cosim.TireCoSimulation. It holds the variable values,
 * checks parameters, conditions the inputs, keeps the slip lag and steps
 * the model, with the messages of the Python contract (see cosim.py).
 * tire_unit.c offers it to the FMI layer through unit.h; the FMI layer only
 * moves values and statuses across the boundary. */
#ifndef COMBINED_SLIP_COSIM_H
#define COMBINED_SLIP_COSIM_H

#include <stddef.h>

#include "fmi/unit.h"
#include "fmi/variables.h"
#include "model/combined.h"
#include "pure_slip/magic_formula.h"
#include "pure_slip/tir_file.h"

/* Everything a rollback needs, TireCoSimulation.state(). */
typedef struct {
    double real[VARIABLE_COUNT];  /* Real variables, by value reference */
    int integer[VARIABLE_COUNT];  /* Integer, Enumeration and Boolean variables */
    char *string[VARIABLE_COUNT]; /* String variables, owned; NULL for the other kinds */
    int initialized;              /* initialisation has ended: the lag state exists */
    double lagged_lambda, lagged_alpha;
    int saturated[SATURATED_INPUT_COUNT]; /* SATURATED_INPUTS[i] was saturated, and warned of, before */
    int load_range_warned;                /* a load outside the tir_file's range has been reported */
} TireValues;

typedef struct {
    TireValues values;
    char *resources; /* folder relative tir_file names resolve in, or NULL */
    UnitLogger log;
    void *log_context;
    MagicFormulaTire magic_formula; /* the coefficients' curves, when tir_file is empty */
    TirModel *tir;                  /* the loaded tir_file, or NULL */
    char *tir_name;                 /* the tir_file value ``tir`` was loaded from */
    char *tir_base;                 /* the base name of the file it was read from, for messages */
    CombinedSlip model;
    int friction_ellipse;   /* combination is the friction ellipse: ``model`` lends it its curves only */
    int parameters_changed; /* a parameter was set since ``model`` was last checked and configured */
} Tire;

/* Start values and no lag state; ``resources`` may be NULL. 0, or -1 when out of memory. */
int tire_create(Tire *tire, const char *resources, UnitLogger log, void *log_context);
void tire_destroy(Tire *tire);
/* Back to the start values, TireCoSimulation.reset(). 0, or -1 when out of memory. */
int tire_reset(Tire *tire);

/* Set a variable. Setting a parameter has the model checked and configured again before the next
 * step; the steps in between skip both, as TireCoSimulation._model_for_step does. */
void tire_set_real(Tire *tire, ValueReference vr, double value);
void tire_set_integer(Tire *tire, ValueReference vr, int value);
/* Copies ``value`` into a String variable. 0, or -1 when out of memory. */
int tire_set_string(Tire *tire, ValueReference vr, const char *value);

/* End of initialisation: check parameters, load tir_file, start the lag at
 * the inputs, compute the outputs. UNIT_OK or UNIT_ERROR (logged). */
UnitStatus tire_initialize(Tire *tire);

/* One step with the inputs held. UNIT_OK, or UNIT_ERROR (logged) with
 * outputs and lag unchanged. */
UnitStatus tire_step(Tire *tire, double step_size);

/* Model Exchange: the outputs at the inputs and the lagged slips, which the
 * importer integrates; a zero relaxation length uses the input instead.
 * UNIT_OK, or UNIT_DISCARD (logged) with the outputs unchanged. */
UnitStatus tire_evaluate_continuous(Tire *tire);

/* The lag's derivatives (11) at the inputs, saturated, and the lagged slips.
 * UNIT_OK, or UNIT_DISCARD (logged) if an input is not finite. */
UnitStatus tire_derivatives(const Tire *tire, double derivatives[2]);

/* Deep copies of the values for FMU states. 0, or -1 when out of memory. */
int tire_values_copy(TireValues *copy, const TireValues *values);
void tire_values_free(TireValues *values);

/* Returns to a saved state, loading its tir_file if it is not the loaded
 * one. UNIT_OK, or UNIT_ERROR (logged) with the tire unchanged. */
UnitStatus tire_restore(Tire *tire, const TireValues *values);

/* A flat byte form of TireValues for fmi2SerializeFMUstate. */
size_t tire_values_serialized_size(const TireValues *values);
void tire_values_serialize(const TireValues *values, unsigned char *bytes);
/* Reads exactly ``size`` bytes; 0, or nonzero with the reason in ``message``. */
int tire_values_deserialize(TireValues *values, const unsigned char *bytes, size_t size, char *message,
                            size_t message_size);

#endif
