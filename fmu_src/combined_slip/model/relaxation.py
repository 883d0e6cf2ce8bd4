"""The first-order slip lag (11) of the FMUs, in plain floats.

The co-simulation step's exact discretisation and the Model Exchange rate,
for the pythonfmu FMU (which runs without numpy) and the C twins in
``fmu_src/native/model/slips.c``; the stored vectors pin both.
"""

import math


def relaxed_slip(previous, target, speed, step, relaxation_length):
    """First-order slip lag over one step, discretised exactly, after (11).

    Solves (σ/v)·dλ'/dt + λ' = λ with λ and v held over the step:
    λ'(t + h) = λ + (λ'(t) − λ)·exp(−v·h/σ). Stable for any h and v ≥ 0; at
    v = 0 the lagged slip holds, and σ = 0 means no lag. The wheel-centre
    speed v stands in for the circumferential speed vc of (11), which is zero
    at wheel lock and would freeze the lag there.
    """
    if relaxation_length <= 0.0:
        return target
    decay = math.exp(-speed * step / relaxation_length)
    return target + (previous - target) * decay


def relaxation_rate(lagged, target, speed, relaxation_length):
    """Rate of the first-order slip lag (11), dλ'/dt = v·(λ − λ')/σ.

    The continuous-time form of :func:`relaxed_slip`, for Model Exchange,
    where the integrator owns the lagged slip λ'. σ = 0 means no lag: the
    rate is 0 and the model sees λ itself.
    """
    if relaxation_length <= 0.0:
        return 0.0 * (target - lagged)
    return speed * (target - lagged) / relaxation_length
