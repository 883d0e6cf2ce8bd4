/* The co-simulation unit of cosim.h, following combined_slip/fmi/cosim.py
 * function by function; the messages have the Python wording, with values
 * formatted as Python's repr. */
#include "fmi/cosim.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "comparison/baselines.h"
#include "conventions.h"
#include "fmi/file_uri.h"
#include "fmi/python_repr.h"
#include "model/relaxation.h"
#include "pure_slip/tir_tire.h"

#define MESSAGE_SIZE 2048
#define TIR_ERROR_SIZE 1024

static char *copy_string(const char *text)
{
    size_t length = strlen(text);
    char *copy = malloc(length + 1);
    if (copy)
        memcpy(copy, text, length + 1);
    return copy;
}

/* ---- Messages ---- */

static void tire_log(const Tire *tire, UnitStatus status, const char *format, ...)
{
    char message[MESSAGE_SIZE];
    va_list arguments;
    if (!tire->log)
        return;
    va_start(arguments, format);
    vsnprintf(message, sizeof message, format, arguments);
    va_end(arguments);
    tire->log(tire->log_context, status, message);
}

/* The problems of parameter_problems, joined by "; " as the Python joins them. */
typedef struct {
    char text[MESSAGE_SIZE];
    size_t length;
} Problems;

static void add_problem(Problems *problems, const char *format, ...)
{
    va_list arguments;
    size_t room;
    int written;
    if (problems->length > 0 && problems->length + 2 < sizeof problems->text) {
        memcpy(problems->text + problems->length, "; ", 3);
        problems->length += 2;
    }
    room = sizeof problems->text - problems->length;
    va_start(arguments, format);
    written = vsnprintf(problems->text + problems->length, room, format, arguments);
    va_end(arguments);
    if (written > 0)
        problems->length += (size_t)written < room ? (size_t)written : room - 1;
}

/* Whether a Real value satisfies a bound rule; NaN and +-inf never do. */
static int within_bound(Rule rule, double bound, double x)
{
    switch (rule) {
    case RULE_ABOVE:
        return isfinite(x) && x > bound;
    case RULE_AT_LEAST:
        return isfinite(x) && x >= bound;
    case RULE_BELOW:
        return isfinite(x) && x < bound;
    case RULE_AT_MOST:
        return isfinite(x) && x <= bound;
    default:
        return 1;
    }
}

static void bound_problem(Problems *problems, const TireValues *values, ValueReference vr)
{
    char number[40];
    format_real(values->real[vr], number, sizeof number);
    add_problem(problems, "parameter %s = %s %s", VARIABLE_INFO[vr].name, number,
                VARIABLE_INFO[vr].requirement);
}

/* The rule of an Integer, Enumeration or Boolean variable: one of its items, between its min and max, or
 * 0 or 1. The one check of every integer value, whichever way it came in: set (checked at initialisation),
 * restored from a state or deserialised. ``what`` leads the message: "parameter" or "state value". */
static void integer_rule(Problems *problems, const char *what, const TireValues *values, ValueReference vr)
{
    const VariableInfo *info = &VARIABLE_INFO[vr];
    int value = values->integer[vr];
    if (info->kind == KIND_ENUMERATION) {
        const EnumerationInfo *type = &ENUMERATION_INFO[info->enumeration];
        char allowed[128] = "";
        size_t i, length = 0;
        for (i = 0; i < type->count; i++)
            if (value == type->values[i])
                return;
        for (i = 0; i < type->count && length < sizeof allowed; i++)
            length += (size_t)snprintf(allowed + length, sizeof allowed - length, "%s%d", i ? ", " : "",
                                       type->values[i]);
        add_problem(problems, "%s %s = %d must be one of [%s]", what, info->name, value, allowed);
    } else if (info->kind == KIND_BOOLEAN) {
        if (value != 0 && value != 1)
            add_problem(problems, "%s %s = %d must be 0 or 1", what, info->name, value);
    } else if (info->rule == RULE_BETWEEN && !(value >= info->min && value <= info->max)) {
        add_problem(problems, "%s %s = %d %s", what, info->name, value, info->requirement);
    }
}

/* Every integer value of a state that breaks its rule; 0 if none does. */
static size_t integer_problems(const TireValues *values, Problems *problems)
{
    size_t vr;
    problems->length = 0;
    problems->text[0] = '\0';
    for (vr = 0; vr < VARIABLE_COUNT; vr++)
        if (VARIABLE_INFO[vr].kind != KIND_REAL && VARIABLE_INFO[vr].kind != KIND_STRING)
            integer_rule(problems, "state value", values, (ValueReference)vr);
    return problems->length;
}

/* parameter_problems: the rule of each parameter that has one, in interface order. 0 if none is broken. */
static size_t parameter_problems(const TireValues *values, Problems *problems)
{
    size_t i;
    problems->length = 0;
    problems->text[0] = '\0';
    for (i = 0; i < RULED_PARAMETER_COUNT; i++) {
        ValueReference vr = RULED_PARAMETERS[i];
        const VariableInfo *info = &VARIABLE_INFO[vr];
        if (info->kind != KIND_REAL)
            integer_rule(problems, "parameter", values, vr);
        else if (!within_bound(info->rule, info->bound, values->real[vr]))
            bound_problem(problems, values, vr);
    }
    if (values->integer[VR_tir_resource] && values->string[VR_tir_file][0] != '\0') {
        add_problem(
            problems,
            "parameters tir_file = '%s' and tir_resource = %d both choose a .tir file; set one of them",
            values->string[VR_tir_file], values->integer[VR_tir_resource]);
    }
    return problems->length;
}

/* ---- Values ---- */

void tire_values_free(TireValues *values)
{
    size_t vr;
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        free(values->string[vr]);
        values->string[vr] = NULL;
    }
}

/* Copies the strings of ``values`` into ``copy``, whose other fields are set. */
static int copy_strings(TireValues *copy, const TireValues *values)
{
    size_t vr;
    for (vr = 0; vr < VARIABLE_COUNT; vr++)
        copy->string[vr] = NULL;
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        if (values->string[vr] && !(copy->string[vr] = copy_string(values->string[vr]))) {
            tire_values_free(copy);
            return -1;
        }
    }
    return 0;
}

int tire_values_copy(TireValues *copy, const TireValues *values)
{
    *copy = *values;
    return copy_strings(copy, values);
}

static int start_values(TireValues *values)
{
    size_t vr;
    memset(values, 0, sizeof *values); /* no lag state, nothing saturated */
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        const VariableInfo *info = &VARIABLE_INFO[vr];
        values->real[vr] = info->start_real;
        values->integer[vr] = info->start_integer;
        if (info->kind == KIND_STRING && !(values->string[vr] = copy_string(info->start_string))) {
            tire_values_free(values);
            return -1;
        }
    }
    return 0;
}

static void note_change(Tire *tire, ValueReference vr)
{
    if (VARIABLE_INFO[vr].causality == CAUSALITY_PARAMETER)
        tire->parameters_changed = 1;
}

void tire_set_real(Tire *tire, ValueReference vr, double value)
{
    tire->values.real[vr] = value;
    note_change(tire, vr);
}

void tire_set_integer(Tire *tire, ValueReference vr, int value)
{
    tire->values.integer[vr] = value;
    note_change(tire, vr);
}

int tire_set_string(Tire *tire, ValueReference vr, const char *value)
{
    char *copy = copy_string(value);
    if (!copy)
        return -1;
    free(tire->values.string[vr]);
    tire->values.string[vr] = copy;
    note_change(tire, vr);
    return 0;
}

static void drop_tir(Tire *tire)
{
    free(tire->tir);
    free(tire->tir_name);
    free(tire->tir_base);
    tire->tir = NULL;
    tire->tir_name = NULL;
    tire->tir_base = NULL;
}

/* resolve_tir_path: file: URIs and absolute paths as given, else in the resources. */
static char *resolve_tir_path(const char *name, const char *resources, int *has_nul)
{
    char *path;
    if (strncmp(name, "file:", 5) == 0)
        return path_from_file_uri(name, has_nul);
    if (name[0] == '/' || !resources)
        return copy_string(name);
    path = malloc(strlen(resources) + strlen(name) + 2);
    if (path)
        sprintf(path, "%s/%s", resources, name);
    return path;
}

/* Loads the .tir file ``name`` into the tire, replacing any loaded one. 0, or nonzero with ``message``,
 * which names the parameter that chose the file. */
static int load_tir(Tire *tire, const char *name, char *message, size_t size)
{
    char error[TIR_ERROR_SIZE];
    /* the parameter that chose the file, named in every message as Python's build_model names it */
    char *chosen_by = malloc(strlen(name) + 32);
    int has_nul = 0;
    char *path = resolve_tir_path(name, tire->resources, &has_nul);
    TirModel *tir = malloc(sizeof *tir);
    char *copy = copy_string(name);
    const char *base = path ? strrchr(path, '/') : NULL;
    char *base_copy = path ? copy_string(base ? base + 1 : path) : NULL;
    if (chosen_by && tire->values.integer[VR_tir_resource])
        sprintf(chosen_by, "tir_resource = %d", tire->values.integer[VR_tir_resource]);
    else if (chosen_by)
        sprintf(chosen_by, "tir_file = '%s'", name);
    if (!chosen_by || !path || !tir || !copy || !base_copy) {
        snprintf(message, size, "parameter tir_file: out of memory");
    } else if (has_nul) {
        snprintf(message, size, "parameter %s: the file name contains a NUL character", chosen_by);
    } else if (tir_load(path, 1, tir, error, sizeof error) != 0) {
        snprintf(message, size, "parameter %s (%s): %s", chosen_by, path, error);
    } else {
        drop_tir(tire);
        tire->tir = tir;
        tire->tir_name = copy;
        tire->tir_base = base_copy;
        if (tir->warning[0])
            tire_log(tire, UNIT_WARNING, "parameter %s: %s", chosen_by, tir->warning);
        free(chosen_by);
        free(path);
        return 0;
    }
    free(chosen_by);
    free(path);
    free(tir);
    free(copy);
    free(base_copy);
    return 1;
}

/* tir_name: tir_file, or the shipped file tir_resource numbers; "" for none. */
static const char *tir_name(const TireValues *values)
{
    int number = values->integer[VR_tir_resource];
    return number ? TIR_RESOURCES[number - 1] : values->string[VR_tir_file];
}

/* ---- The model ---- */

/* model_choice: the Integer mirror <name>_code when it is not 0, else the Enumeration. */
static int model_choice(const TireValues *values, ValueReference enumeration, ValueReference mirror)
{
    return values->integer[mirror] ? values->integer[mirror] : values->integer[enumeration];
}

static EquivalentSlip adhesion_slip(int value)
{
    return value == AdhesionModel_region ? SLIP_REGION : SLIP_DEFORMATION;
}

static EquivalentSlip sliding_slip(int value)
{
    switch (value) {
    case SlidingModel_deformation:
        return SLIP_DEFORMATION;
    case SlidingModel_region:
        return SLIP_REGION;
    case SlidingModel_velocity:
        return SLIP_VELOCITY;
    default:
        return SLIP_VELOCITY_COMPONENT;
    }
}

static DrivingCorrection driving_correction(int value)
{
    switch (value) {
    case DrivingCorrection_on:
        return DRIVING_CORRECTION_ON;
    case DrivingCorrection_off:
        return DRIVING_CORRECTION_OFF;
    default:
        return DRIVING_CORRECTION_AUTO;
    }
}

static FrictionModel friction_model(int value)
{
    switch (value) {
    case FrictionModel_collinear:
        return FRICTION_COLLINEAR;
    case FrictionModel_projection:
        return FRICTION_PROJECTION;
    default:
        return FRICTION_MDR;
    }
}

static MagicFormula channel(const double *real, ValueReference B, ValueReference C, ValueReference D,
                            ValueReference E)
{
    MagicFormula mf = {real[B], real[C], real[D], real[E]};
    return mf;
}

/* build_model on checked parameters, with the .tir curves already loaded. 0, or nonzero with ``message``. */
static int configure_model(Tire *tire, char *message, size_t size)
{
    const TireValues *v = &tire->values;
    CombinedSlip *model = &tire->model;
    char reason[512]; /* the model's messages are one short sentence */
    tire->magic_formula.x = channel(v->real, VR_Bx, VR_Cx, VR_Dx, VR_Ex);
    tire->magic_formula.y = channel(v->real, VR_By, VR_Cy, VR_Dy, VR_Ey);
    tire->magic_formula.z = channel(v->real, VR_Bz, VR_Cz, VR_Dz, VR_Ez);
    model->pure_slip = tire->tir ? tir_pure_slip(tire->tir) : magic_formula_pure_slip(&tire->magic_formula);
    model->adhesion = adhesion_slip(model_choice(v, VR_adhesion, VR_adhesion_code));
    model->sliding = sliding_slip(model_choice(v, VR_sliding, VR_sliding_code));
    model->friction = friction_model(model_choice(v, VR_friction, VR_friction_code));
    model->rho_x = v->real[VR_rho_x];
    model->rho_y = v->real[VR_rho_y];
    model->v0 = v->real[VR_v0];
    model->driving_correction = uses_driving_correction(
        &model->pure_slip,
        driving_correction(model_choice(v, VR_driving_correction, VR_driving_correction_code)));
    model->carcass_compensation = v->integer[VR_carcass_compensation] != 0;
    model->limit_slip_x = v->real[VR_limit_slip_x];
    model->limit_slip_y = v->real[VR_limit_slip_y];
    tire->friction_ellipse =
        model_choice(v, VR_combination, VR_combination_code) == CombinationModel_friction_ellipse;
    if (tire->friction_ellipse || combined_slip_check(model, reason, sizeof reason) == 0)
        return 0;
    snprintf(message, size, "parameters {'adhesion': '%s', 'sliding': '%s', 'friction': '%s'}: %s",
             equivalent_slip_name(model->adhesion), equivalent_slip_name(model->sliding),
             friction_model_name(model->friction), reason);
    return 1;
}

/* _model_for_step: the model of the current parameters, checked and configured when one has changed.
 * At initialisation (``load``) tir_file is read and the model always prepared; steps keep the curves
 * loaded then. A failure leaves the parameters marked as changed, so every step checks them again. */
static int prepare_model(Tire *tire, int load, char *message, size_t size)
{
    Problems problems;
    const char *tir_file;
    if (!load && !tire->parameters_changed)
        return 0;
    if (parameter_problems(&tire->values, &problems)) {
        snprintf(message, size, "%s", problems.text);
        return 1;
    }
    tir_file = tir_name(&tire->values);
    if (load) {
        if (tir_file[0] == '\0')
            drop_tir(tire);
        else if (load_tir(tire, tir_file, message, size))
            return 1;
    }
    if (configure_model(tire, message, size))
        return 1;
    tire->parameters_changed = 0;
    return 0;
}

/* The inputs after saturation, by value reference */
typedef struct {
    double value[VARIABLE_COUNT];
} Inputs;

static int saturation_index(ValueReference vr)
{
    int i;
    for (i = 0; i < SATURATED_INPUT_COUNT; i++)
        if (SATURATED_INPUTS[i] == vr)
            return i;
    return -1;
}

/* _conditioned_inputs: saturation, warned of once per input. 0, or nonzero with ``message``. */
static int condition_inputs(Tire *tire, Inputs *inputs, char *message, size_t size)
{
    size_t i;
    for (i = 0; i < INPUT_COUNT; i++) {
        ValueReference vr = INPUT_REFERENCES[i];
        const VariableInfo *info = &VARIABLE_INFO[vr];
        double value = tire->values.real[vr];
        int k = saturation_index(vr);
        char text[40];
        if (!isfinite(value)) {
            format_real(value, text, sizeof text);
            snprintf(message, size, "input %s = %s is not finite", info->name, text);
            return 1;
        }
        if (k >= 0) {
            double clipped = fmin(fmax(value, info->min), info->max);
            int outside = clipped != value;
            if (outside && !tire->values.saturated[k]) {
                char low[40], high[40], result[40];
                format_real(value, text, sizeof text);
                format_real(info->min, low, sizeof low);
                format_real(info->max, high, sizeof high);
                format_real(clipped, result, sizeof result);
                tire_log(tire, UNIT_WARNING, "input %s = %s outside [%s, %s]; saturated to %s", info->name,
                         text, low, high, result);
                tire->values.saturated[k] = 1; /* warned: once per input and instance */
            }
            value = clipped;
        }
        inputs->value[vr] = value;
    }
    return 0;
}

/* _evaluate's LoadRangeWarning: a load outside the tir_file's range, once per instance. */
static void warn_outside_load_range(Tire *tire, double Fz)
{
    double low, high;
    char load[40], shown_low[40], shown_high[40];
    if (tire->values.load_range_warned || !tire->tir)
        return;
    tir_load_range(tire->tir, &low, &high);
    if (!(Fz > 0.0 && (Fz < low || Fz > high)))
        return;
    tire->values.load_range_warned = 1;
    format_real(Fz, load, sizeof load);
    format_real(low, shown_low, sizeof shown_low);
    format_real(high, shown_high, sizeof shown_high);
    tire_log(tire, UNIT_WARNING,
             "Fz = %s N is outside the load range [%s, %s] N of %s; its curves are read at the nearest end "
             "and the forces scaled by Fz/Fz_clamped",
             load, shown_low, shown_high, tire->tir_base);
}

/* The friction ellipse's forces, every other output 0 (FrictionEllipseTire). */
static int evaluate_ellipse(const Tire *tire, double lam, double alpha, double Fz, CombinedSlipResult *r,
                            char *message, size_t size)
{
    char lam_text[40], alpha_text[40];
    memset(r, 0, sizeof *r);
    friction_ellipse(&tire->model.pure_slip, lam, alpha, Fz, &r->Fx, &r->Fy);
    if (isfinite(r->Fx) && isfinite(r->Fy))
        return 0;
    format_real(lam, lam_text, sizeof lam_text);
    format_real(alpha, alpha_text, sizeof alpha_text);
    snprintf(message, size, "friction-ellipse forces not finite at lambda=%s, alpha=%s", lam_text,
             alpha_text);
    return 1;
}

/* _evaluate: outputs at slips in the axes of the axes parameter, as CombinedSlip.evaluate maps them. */
static int evaluate(Tire *tire, double lam, double alpha, const Inputs *inputs, char *message, size_t size)
{
    CombinedSlipResult r;
    double *real = tire->values.real;
    int iso = model_choice(&tire->values, VR_axes, VR_axes_code) == Axes_iso;
    double model_lam = iso ? -lam : lam, model_alpha = iso ? -alpha : alpha; /* in the report's axes */
    warn_outside_load_range(tire, inputs->value[VR_Fz]);
    if (tire->friction_ellipse) {
        if (evaluate_ellipse(tire, model_lam, model_alpha, inputs->value[VR_Fz], &r, message, size))
            return 1;
    } else if (combined_slip_evaluate(&tire->model, model_lam, model_alpha, inputs->value[VR_v],
                                      inputs->value[VR_Fz], &r, message, size))
        return 1;
    if (iso)
        result_to_iso(&r);
    real[VR_Fx] = r.Fx;
    real[VR_Fy] = r.Fy;
    real[VR_Mz] = r.Mz;
    real[VR_Fx_adhesion] = r.Fx_adhesion;
    real[VR_Fx_sliding] = r.Fx_sliding;
    real[VR_Fy_adhesion] = r.Fy_adhesion;
    real[VR_Fy_sliding] = r.Fy_sliding;
    real[VR_Mz_lateral] = r.Mz_lateral;
    real[VR_Mz_deformation] = r.Mz_deformation;
    real[VR_psi] = r.psi;
    return 0;
}

/* ---- The unit ---- */

int tire_create(Tire *tire, const char *resources, UnitLogger log, void *log_context)
{
    memset(tire, 0, sizeof *tire);
    tire->log = log;
    tire->log_context = log_context;
    if (resources && !(tire->resources = copy_string(resources)))
        return -1;
    tire->parameters_changed = 1;
    if (start_values(&tire->values)) {
        free(tire->resources);
        return -1;
    }
    return 0;
}

void tire_destroy(Tire *tire)
{
    tire_values_free(&tire->values);
    drop_tir(tire);
    free(tire->resources);
    tire->resources = NULL;
}

int tire_reset(Tire *tire)
{
    TireValues fresh;
    if (start_values(&fresh))
        return -1;
    tire_values_free(&tire->values);
    tire->values = fresh;
    tire->parameters_changed = 1;
    drop_tir(tire);
    return 0;
}

UnitStatus tire_initialize(Tire *tire)
{
    char message[MESSAGE_SIZE];
    Inputs inputs;
    if (prepare_model(tire, 1, message, sizeof message)
        || condition_inputs(tire, &inputs, message, sizeof message)
        || evaluate(tire, inputs.value[VR_lambda], inputs.value[VR_alpha], &inputs, message,
                    sizeof message)) {
        tire_log(tire, UNIT_ERROR, "initialisation failed: %s", message);
        return UNIT_ERROR;
    }
    tire->values.lagged_lambda = inputs.value[VR_lambda];
    tire->values.lagged_alpha = inputs.value[VR_alpha];
    tire->values.initialized = 1;
    return UNIT_OK;
}

UnitStatus tire_step(Tire *tire, double step_size)
{
    char message[MESSAGE_SIZE];
    char number[40];
    Inputs inputs;
    double lam, alpha;
    const double *real = tire->values.real;
    if (prepare_model(tire, 0, message, sizeof message)
        || condition_inputs(tire, &inputs, message, sizeof message)) {
        tire_log(tire, UNIT_ERROR, "step rejected: %s", message);
        return UNIT_ERROR;
    }
    if (!(isfinite(step_size) && step_size >= 0.0)) {
        format_real(step_size, number, sizeof number);
        tire_log(tire, UNIT_ERROR, "step rejected: step size %s must be finite and >= 0", number);
        return UNIT_ERROR;
    }
    lam = relaxed_slip(tire->values.lagged_lambda, inputs.value[VR_lambda], inputs.value[VR_v], step_size,
                       real[VR_relaxation_length_x]);
    alpha = relaxed_slip(tire->values.lagged_alpha, inputs.value[VR_alpha], inputs.value[VR_v], step_size,
                         real[VR_relaxation_length_y]);
    if (evaluate(tire, lam, alpha, &inputs, message, sizeof message)) {
        tire_log(tire, UNIT_ERROR, "step rejected: %s", message);
        return UNIT_ERROR;
    }
    tire->values.lagged_lambda = lam;
    tire->values.lagged_alpha = alpha;
    return UNIT_OK;
}

UnitStatus tire_evaluate_continuous(Tire *tire)
{
    char message[MESSAGE_SIZE];
    Inputs inputs;
    const double *real = tire->values.real;
    double lam, alpha;
    if (!tire->values.initialized) {
        tire_log(tire, UNIT_DISCARD,
                 "evaluation rejected: initialisation did not complete (see the error logged)");
        return UNIT_DISCARD;
    }
    if (prepare_model(tire, 0, message, sizeof message)
        || condition_inputs(tire, &inputs, message, sizeof message)) {
        tire_log(tire, UNIT_DISCARD, "evaluation rejected: %s", message);
        return UNIT_DISCARD;
    }
    lam = real[VR_relaxation_length_x] > 0.0 ? tire->values.lagged_lambda : inputs.value[VR_lambda];
    alpha = real[VR_relaxation_length_y] > 0.0 ? tire->values.lagged_alpha : inputs.value[VR_alpha];
    if (evaluate(tire, lam, alpha, &inputs, message, sizeof message)) {
        tire_log(tire, UNIT_DISCARD, "evaluation rejected: %s", message);
        return UNIT_DISCARD;
    }
    return UNIT_OK;
}

UnitStatus tire_derivatives(const Tire *tire, double derivatives[2])
{
    static const ValueReference slips[] = {VR_lambda, VR_alpha, VR_v};
    const double *real = tire->values.real;
    double input[3];
    size_t i;
    for (i = 0; i < 3; i++) {
        const VariableInfo *info = &VARIABLE_INFO[slips[i]];
        char text[40];
        if (!isfinite(real[slips[i]])) {
            format_real(real[slips[i]], text, sizeof text);
            tire_log(tire, UNIT_DISCARD, "derivatives rejected: input %s = %s is not finite", info->name,
                     text);
            return UNIT_DISCARD;
        }
        input[i] = fmin(fmax(real[slips[i]], info->min), info->max);
    }
    derivatives[0] =
        relaxation_rate(tire->values.lagged_lambda, input[0], input[2], real[VR_relaxation_length_x]);
    derivatives[1] =
        relaxation_rate(tire->values.lagged_alpha, input[1], input[2], real[VR_relaxation_length_y]);
    return UNIT_OK;
}

UnitStatus tire_restore(Tire *tire, const TireValues *values)
{
    char message[MESSAGE_SIZE];
    Problems problems;
    TireValues copy;
    const char *tir_file;
    if (integer_problems(values, &problems)) { /* tir_resource numbers a table entry */
        tire_log(tire, UNIT_ERROR, "restoring the FMU state failed: %s", problems.text);
        return UNIT_ERROR;
    }
    tir_file = tir_name(values);
    if (tire_values_copy(&copy, values)) {
        tire_log(tire, UNIT_ERROR, "restoring the FMU state failed: out of memory");
        return UNIT_ERROR;
    }
    if (copy.initialized && tir_file[0] != '\0' && !(tire->tir_name && strcmp(tire->tir_name, tir_file) == 0)
        && load_tir(tire, tir_file, message, sizeof message)) {
        tire_values_free(&copy);
        tire_log(tire, UNIT_ERROR, "restoring the FMU state failed: %s", message);
        return UNIT_ERROR;
    }
    if (tir_file[0] == '\0')
        drop_tir(tire);
    tire_values_free(&tire->values);
    tire->values = copy;
    tire->parameters_changed = 1;
    return UNIT_OK;
}

/* ---- Serialised values: each variable by kind (double, int, or length and
 * bytes), then the lag state, in native byte order. ---- */

typedef struct {
    unsigned char *at;
} Writer;

static void put(Writer *w, const void *data, size_t size)
{
    memcpy(w->at, data, size);
    w->at += size;
}

typedef struct {
    const unsigned char *at;
    size_t left;
} Reader;

static int take(Reader *r, void *data, size_t size)
{
    if (r->left < size)
        return 1;
    memcpy(data, r->at, size);
    r->at += size;
    r->left -= size;
    return 0;
}

size_t tire_values_serialized_size(const TireValues *values)
{
    size_t vr, size = sizeof values->initialized + 2 * sizeof(double) + sizeof values->saturated
                      + sizeof values->load_range_warned;
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        switch (VARIABLE_INFO[vr].kind) {
        case KIND_REAL:
            size += sizeof(double);
            break;
        case KIND_STRING:
            size += sizeof(unsigned) + strlen(values->string[vr]);
            break;
        default:
            size += sizeof(int);
            break;
        }
    }
    return size;
}

void tire_values_serialize(const TireValues *values, unsigned char *bytes)
{
    Writer w = {bytes};
    size_t vr;
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        switch (VARIABLE_INFO[vr].kind) {
        case KIND_REAL:
            put(&w, &values->real[vr], sizeof(double));
            break;
        case KIND_STRING: {
            unsigned length = (unsigned)strlen(values->string[vr]);
            put(&w, &length, sizeof length);
            put(&w, values->string[vr], length);
            break;
        }
        default:
            put(&w, &values->integer[vr], sizeof(int));
            break;
        }
    }
    put(&w, &values->initialized, sizeof values->initialized);
    put(&w, &values->lagged_lambda, sizeof(double));
    put(&w, &values->lagged_alpha, sizeof(double));
    put(&w, values->saturated, sizeof values->saturated);
    put(&w, &values->load_range_warned, sizeof values->load_range_warned);
}

static int is_flag(int value) { return value == 0 || value == 1; }

/* checked_state: a non-finite real, an integer value outside its rule or a lagged slip outside |λ'| <= 1,
 * |α'| <= π/2. 0, or nonzero with the reason in ``message``. */
static int state_problem(const TireValues *values, char *message, size_t size)
{
    char number[40];
    Problems problems;
    size_t vr;
    if (integer_problems(values, &problems)) {
        snprintf(message, size, "%s", problems.text);
        return 1;
    }
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        if (VARIABLE_INFO[vr].kind == KIND_REAL && !isfinite(values->real[vr])) {
            format_real(values->real[vr], number, sizeof number);
            snprintf(message, size, "state value %s = %s is not finite", VARIABLE_INFO[vr].name, number);
            return 1;
        }
    }
    if (values->initialized) {
        const double lagged[2] = {values->lagged_lambda, values->lagged_alpha};
        const ValueReference inputs[2] = {VR_lambda, VR_alpha};
        for (vr = 0; vr < 2; vr++) {
            const VariableInfo *info = &VARIABLE_INFO[inputs[vr]];
            if (!(info->min <= lagged[vr] && lagged[vr] <= info->max)) {
                char low[40], high[40];
                format_real(lagged[vr], number, sizeof number);
                format_real(info->min, low, sizeof low);
                format_real(info->max, high, sizeof high);
                snprintf(message, size, "state lagged %s = %s is outside [%s, %s]", info->name, number, low,
                         high);
                return 1;
            }
        }
    }
    return 0;
}

static int read_string(Reader *r, char **string)
{
    unsigned length;
    if (take(r, &length, sizeof length) || length > r->left || memchr(r->at, '\0', length))
        return 1;
    if (!(*string = malloc((size_t)length + 1)))
        return 1;
    take(r, *string, length);
    (*string)[length] = '\0';
    return 0;
}

static int read_variables(Reader *r, TireValues *values)
{
    size_t vr;
    for (vr = 0; vr < VARIABLE_COUNT; vr++) {
        switch (VARIABLE_INFO[vr].kind) {
        case KIND_REAL:
            if (take(r, &values->real[vr], sizeof(double)))
                return 1;
            break;
        case KIND_STRING:
            if (read_string(r, &values->string[vr]))
                return 1;
            break;
        default:
            if (take(r, &values->integer[vr], sizeof(int)))
                return 1;
            break;
        }
    }
    return 0;
}

int tire_values_deserialize(TireValues *values, const unsigned char *bytes, size_t size, char *message,
                            size_t message_size)
{
    Reader r = {bytes, size};
    size_t i;
    int valid;
    memset(values, 0, sizeof *values);
    valid = read_variables(&r, values) == 0 && take(&r, &values->initialized, sizeof values->initialized) == 0
            && take(&r, &values->lagged_lambda, sizeof(double)) == 0
            && take(&r, &values->lagged_alpha, sizeof(double)) == 0
            && take(&r, values->saturated, sizeof values->saturated) == 0
            && take(&r, &values->load_range_warned, sizeof values->load_range_warned) == 0
            && is_flag(values->initialized) && is_flag(values->load_range_warned) && r.left == 0;
    for (i = 0; valid && i < SATURATED_INPUT_COUNT; i++)
        valid = is_flag(values->saturated[i]);
    if (!valid) {
        tire_values_free(values);
        snprintf(message, message_size, "the serialized state is truncated, too long or out of range");
        return 1;
    }
    if (state_problem(values, message, message_size)) {
        tire_values_free(values);
        return 1;
    }
    return 0;
}
