#include "model/relaxation.h"

#include <math.h>

double relaxed_slip(double previous, double target, double speed, double step, double relaxation_length)
{
    double decay;
    if (relaxation_length <= 0.0)
        return target;
    decay = exp(-speed * step / relaxation_length);
    return target + (previous - target) * decay;
}

double relaxation_rate(double lagged, double target, double speed, double relaxation_length)
{
    if (relaxation_length <= 0.0)
        return 0.0 * (target - lagged);
    return speed * (target - lagged) / relaxation_length;
}
