"""The accuracy and speed of the native model's elementary-function kernels against libm.

    python benchmarks/bench_vector_math.py [--count 100000000]

Compiles tests/c/vector_math_ulp.c with fmu_src/native/model/vector_math.c
(the shipped flags: -O2, no -march, no -ffast-math) and runs it: for each of
atan, atan2, sin and tan, two domains of ``--count`` pseudo-random arguments
each (the domain where the model calls the function, and a wide one), the
largest and the mean error in units in the last place of glibc's result, the
argument of the largest, and ns per value of the kernel (in batches of six,
as the step calls it) and of libm (one call per value), in CPU time.
"""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
NATIVE = ROOT / "fmu_src" / "native"
PROGRAM = ROOT / "tests" / "c" / "vector_math_ulp.c"


def compile_program(folder):
    """The ulp program of tests/c, compiled into ``folder``."""
    program = Path(folder) / "vector_math_ulp"
    subprocess.run(
        ["gcc", "-std=c99", "-O2", "-Wall", "-Wextra", "-Werror", "-I",
         str(NATIVE), "-o", str(program), str(PROGRAM), str(NATIVE / "model" / "vector_math.c"), "-lm"],
        check=True,
    )  # fmt: skip
    return program


def measured(program, count):
    """{(name, domain): {"max_ulp": ..., "mean_ulp": ..., ...}} from one run over ``count`` per domain."""
    done = subprocess.run([str(program), str(count)], capture_output=True, text=True, check=True)
    rows = {}
    for line in done.stdout.splitlines():
        name, domain, *fields = line.split()
        values, key = {}, None
        for field in fields:
            try:
                values.setdefault(key, []).append(float(field))
            except ValueError:
                key = field
        rows[name, domain] = {key: value[0] if len(value) == 1 else value for key, value in values.items()}
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--count", type=int, default=100_000_000, help="arguments per function and domain")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as folder:
        rows = measured(compile_program(folder), args.count)
    print(f"{args.count:.0e} arguments per domain; error in ulp of glibc's result; ns per value, CPU time")
    header = ("function", "domain", "max ulp", "mean ulp", "kernel ns", "libm ns")
    print("  {:8s} {:16s} {:>8s} {:>9s} {:>10s} {:>8s}".format(*header))
    for (name, domain), row in rows.items():
        print(
            f"  {name:8s} {domain:16s} {row['max_ulp']:8.0f} {row['mean_ulp']:9.4f} "
            f"{row['ns_per_value']:10.2f} {row['libm']:8.2f}"
        )


if __name__ == "__main__":
    sys.exit(main())
