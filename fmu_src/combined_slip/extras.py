"""The optional dependencies, by the extra of pyproject.toml that installs each, and what to say when one
is missing: one line with the pip command, not an import traceback.

    require("the pythonfmu FMU", "pythonfmu")   # MissingExtra unless pythonfmu is importable
    with command_line("python -m combined_slip.sweep"):
        ...                                     # a MissingExtra here: its line on stderr, exit status 2
"""

import contextlib
import importlib.util
import sys

# The importable name of each optional dependency and the extra that installs it.
EXTRA_OF_MODULE = {
    "pythonfmu": "fmu",
    "fmpy": "fmu",
    "libcosimpy": "ssp",
    "matplotlib": "examples",
    "dask": "sweep",
    "distributed": "sweep",
    "pandas": "sweep",
    "pyarrow": "sweep",
    "zarr": "sweep",
    "ziglang": "cross",
}
# The exit status of a command line that cannot run for a missing extra, as argparse's for a usage error.
MISSING_EXTRA_STATUS = 2


class MissingExtra(ModuleNotFoundError):
    """An optional dependency is not installed; the message says which, and the pip command that adds it."""


def install_command(modules):
    """``pip install 'combined-slip[EXTRA,...]'`` for the extras that install ``modules``."""
    extras = ",".join(sorted({EXTRA_OF_MODULE[module] for module in modules}))
    return f"pip install 'combined-slip[{extras}]'"


def require(purpose, *modules):
    """Raise :class:`MissingExtra` unless every one of ``modules`` can be imported.

    ``purpose`` names what needs them, as the message's subject: "the pythonfmu FMU needs pythonfmu: pip
    install 'combined-slip[fmu]'". Only looks for the modules; it imports none.
    """
    absent = [module for module in modules if importlib.util.find_spec(module) is None]
    if absent:
        message = f"{purpose} needs {' and '.join(absent)}, not installed: {install_command(absent)}"
        raise MissingExtra(message, name=absent[0])


@contextlib.contextmanager
def command_line(program):
    """A command line's body: a :class:`MissingExtra` raised in it prints ``program: message`` on stderr and
    exits with :data:`MISSING_EXTRA_STATUS`, without a traceback."""
    try:
        yield
    except MissingExtra as missing:
        print(f"{program}: {missing}", file=sys.stderr)
        raise SystemExit(MISSING_EXTRA_STATUS) from None
