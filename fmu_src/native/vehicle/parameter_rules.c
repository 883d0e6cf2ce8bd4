/* The declared rules of a vehicle unit's parameters; see parameter_rules.h. */
#include "vehicle/parameter_rules.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "fmi/variables.h"

/* Whether a Real keeps its rule; NaN and +-inf keep none. RULE_BETWEEN on a Real is an interval. */
static int real_holds(const VariableInfo *info, double x)
{
    if (!isfinite(x))
        return 0;
    switch (info->rule) {
    case RULE_ABOVE:
        return x > info->bound;
    case RULE_AT_LEAST:
        return x >= info->bound;
    case RULE_BELOW:
        return x < info->bound;
    case RULE_AT_MOST:
        return x <= info->bound;
    case RULE_BETWEEN:
        return info->min <= x && x <= info->max;
    default:
        return 1;
    }
}

/* The shortest of %.15g, %.17g that reads back as ``x``, so that the message shows the value set. */
static void format_value(double x, char *text, size_t size)
{
    snprintf(text, size, "%.15g", x);
    if (strtod(text, NULL) != x)
        snprintf(text, size, "%.17g", x);
}

int parameter_rules_check(const double real[], const int integer[], char *message, size_t message_size)
{
    char number[40];
    for (int vr = 0; vr < VARIABLE_COUNT; vr++) {
        const VariableInfo *info = &VARIABLE_INFO[vr];
        if (info->causality != CAUSALITY_PARAMETER || info->rule == RULE_NONE)
            continue;
        if (info->kind == KIND_INTEGER) {
            if (integer && !(integer[vr] >= info->min && integer[vr] <= info->max)) {
                snprintf(message, message_size, "parameter %s = %d %s", info->name, integer[vr],
                         info->requirement);
                return -1;
            }
        } else if (!real_holds(info, real[vr])) {
            format_value(real[vr], number, sizeof number);
            snprintf(message, message_size, "parameter %s = %s %s", info->name, number, info->requirement);
            return -1;
        }
    }
    return 0;
}
