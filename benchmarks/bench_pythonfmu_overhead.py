"""Time per doStep of the pythonfmu tire FMU against a trivial pythonfmu FMU, in one fmpy loop.

    python benchmarks/bench_pythonfmu_overhead.py [--fmu dist/CombinedSlipTire.fmu] [--steps 5000]

The trivial FMU has the same four inputs and three outputs and copies them
through, so the ratio is what the tire model adds to pythonfmu's own cost of
a step. Each step sets the four inputs, calls doStep and reads Fx, Fy, Mz.
"""

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

ROOT = Path(__file__).resolve().parents[1]

TRIVIAL_SLAVE = '''
from pythonfmu import Fmi2Causality, Fmi2Slave, Real


class PassThroughTire(Fmi2Slave):
    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.lam = self.alpha = self.v = self.Fz = 0.0
        self.Fx = self.Fy = self.Mz = 0.0
        for name in ("lam", "alpha", "v", "Fz"):
            self.register_variable(Real(name, causality=Fmi2Causality.input))
        for name in ("Fx", "Fy", "Mz"):
            self.register_variable(Real(name, causality=Fmi2Causality.output))

    def do_step(self, current_time, step_size):
        self.Fx, self.Fy, self.Mz = -self.lam * self.Fz, -self.alpha * self.Fz, self.v
        return True
'''


def build_trivial(folder):
    from pythonfmu import FmuBuilder

    script = Path(folder) / "PassThroughTire.py"
    script.write_text(TRIVIAL_SLAVE)
    return Path(FmuBuilder.build_FMU(script, dest=folder))


def time_per_step(fmu_path, inputs, outputs, steps):
    """Seconds per (setReal, doStep, getReal) in an FMU2Slave loop; best of three runs."""
    description = read_model_description(str(fmu_path))
    refs = {v.name: v.valueReference for v in description.modelVariables}
    unzipped = extract(str(fmu_path))
    slave = FMU2Slave(guid=description.guid, unzipDirectory=unzipped,
                      modelIdentifier=description.coSimulation.modelIdentifier, instanceName="bench")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    input_refs = [refs[name] for name in inputs]
    output_refs = [refs[name] for name in outputs]
    rng = np.random.default_rng(0)
    values = np.column_stack([rng.uniform(-0.5, 0.5, steps), rng.uniform(-0.2, 0.2, steps),
                              rng.uniform(1.0, 40.0, steps), rng.uniform(1000.0, 8000.0, steps)]).tolist()
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        for k, row in enumerate(values):
            slave.setReal(input_refs, row)
            slave.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
            slave.getReal(output_refs)
        best = min(best, (time.perf_counter() - start) / steps)
    slave.terminate()
    slave.freeInstance()
    return best


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", type=Path, default=ROOT / "dist" / "CombinedSlipTire.fmu")
    parser.add_argument("--steps", type=int, default=5000)
    args = parser.parse_args(argv)
    if not args.fmu.exists():
        parser.error(f"{args.fmu} not found; build it with `python build_fmu.py --python`")
    with tempfile.TemporaryDirectory() as folder:
        trivial = build_trivial(folder)
        tire = time_per_step(args.fmu, ("lambda", "alpha", "v", "Fz"), ("Fx", "Fy", "Mz"), args.steps)
        passthrough = time_per_step(trivial, ("lam", "alpha", "v", "Fz"), ("Fx", "Fy", "Mz"), args.steps)
    print(f"pythonfmu tire FMU, fmpy loop:         {tire * 1e6:8.1f} µs per doStep")
    print(f"trivial pythonfmu FMU, same loop:      {passthrough * 1e6:8.1f} µs per doStep")
    print(f"ratio tire / trivial:                  {tire / passthrough:8.1f}")


if __name__ == "__main__":
    main()
