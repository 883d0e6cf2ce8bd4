/* The declared rules of a vehicle unit's parameters, checked from its generated variable table. */
#ifndef COMBINED_SLIP_PARAMETER_RULES_H
#define COMBINED_SLIP_PARAMETER_RULES_H

#include <stddef.h>

/* 0 if every parameter of VARIABLE_INFO keeps its rule; else -1 with the first one that breaks it, its
 * value and the rule in ``message``. ``integer`` may be NULL for a unit without Integer variables. */
int parameter_rules_check(const double real[], const int integer[], char *message, size_t message_size);

#endif
