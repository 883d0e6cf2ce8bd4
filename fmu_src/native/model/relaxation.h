/* The first-order slip lag (11) of the FMUs: twin of combined_slip/model/relaxation.py. */
#ifndef COMBINED_SLIP_RELAXATION_H
#define COMBINED_SLIP_RELAXATION_H

/* The slip lag (11) over one step, discretised exactly with the target and the speed held. */
double relaxed_slip(double previous, double target, double speed, double step, double relaxation_length);
/* The rate of the slip lag (11), dlambda'/dt; 0 without a lag (relaxation_length = 0). */
double relaxation_rate(double lagged, double target, double speed, double relaxation_length);

#endif
