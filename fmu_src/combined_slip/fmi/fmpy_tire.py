"""A tire FMU as a unit of a master loop, driven through fmpy.

:class:`FmuTire` (co-simulation) and :class:`ExchangeTire` (FMI 2.0 Model Exchange) have the three methods of
:class:`~combined_slip.vehicle.quarter_car.TireUnit`, so the quarter-car loop
runs an FMU exactly as it runs the library. fmpy is imported only when an FMU
is opened.
"""

import itertools
import os

from ..extras import require


class FmuTire:
    """A co-simulation FMU, FMI 2.0 or 3.0, run through fmpy's FMU2Slave or
    FMU3Slave, one doStep per communication step.

    ``fmu_path`` is an ``.fmu`` file, extracted here and removed on close, or
    a folder that an FMU was extracted to, used as it is and kept, so that
    many instances share one extraction; ``description``, the FMU's
    model description as fmpy read it, saves reading it again. Parameters are
    set in initialisation mode. ``logger``, if given, receives (status,
    category, message) of every FMU log message, with debug logging on.
    """

    def __init__(self, fmu_path, parameters=None, instance_name="tire", logger=None, description=None):
        require("FmuTire", "fmpy")
        from fmpy import extract, read_model_description

        self.description = description or read_model_description(fmu_path)
        self._owns_extraction = not os.path.isdir(fmu_path)
        self.unzipped = extract(fmu_path) if self._owns_extraction else os.fspath(fmu_path)
        self.refs = {v.name: v for v in self.description.modelVariables}
        self.fmi3 = self.description.fmiVersion.startswith("3")
        if self.fmi3:
            from fmpy.fmi3 import FMU3Slave as Slave
        else:
            from fmpy.fmi2 import FMU2Slave as Slave
        self.slave = Slave(
            guid=self.description.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.description.coSimulation.modelIdentifier,
            instanceName=instance_name,
        )
        self._callbacks, self._logger_number = None, None
        if self.fmi3:
            if logger is not None:
                self._callbacks = _fmi3_log_message(logger)
            self.slave.instantiate(loggingOn=logger is not None, logMessage=self._callbacks)
        else:
            if logger is not None:
                self._callbacks, self._logger_number = logging_callbacks(logger)
            self.slave.instantiate(loggingOn=logger is not None, callbacks=self._callbacks)
        if logger is not None:
            self.slave.setDebugLogging(True, [])
        self._enter_initialization()
        self.set_parameters(parameters or {})
        self._inputs = [self.refs[name].valueReference for name in ("lambda", "alpha", "v", "Fz")]
        self._outputs = [self.refs[name].valueReference for name in ("Fx", "Fy", "Mz")]
        self._set_real = self.slave.setFloat64 if self.fmi3 else self.slave.setReal
        self._get_real = self.slave.getFloat64 if self.fmi3 else self.slave.getReal

    def _enter_initialization(self):
        if self.fmi3:
            self.slave.enterInitializationMode(startTime=0.0)
        else:
            self.slave.setupExperiment(startTime=0.0)
            self.slave.enterInitializationMode()

    def restart(self):
        """Reset to the start values and enter initialisation mode again."""
        self.slave.reset()
        self._enter_initialization()

    def set_parameters(self, parameters):
        """Set variables by name, with the FMI call that matches each type."""
        set_by_name(self.slave, self.refs, parameters, self.fmi3)

    def get(self, *names):
        """Real values by name."""
        return self._get_real([self.refs[name].valueReference for name in names])

    def initialize(self, lam, alpha, v, Fz):
        self._set_real(self._inputs, [lam, alpha, v, Fz])
        self.slave.exitInitializationMode()

    def step(self, time, h, lam, alpha, v, Fz):
        self._set_real(self._inputs, [lam, alpha, v, Fz])
        self.slave.doStep(currentCommunicationPoint=time, communicationStepSize=h)
        return tuple(self._get_real(self._outputs))

    def close(self):
        """Terminate and free the instance (also after a failed call), then remove an own extraction."""
        import shutil

        try:
            self.slave.terminate()
        finally:
            self.slave.freeInstance()
            release_logging_callbacks(self._logger_number)
            if self._owns_extraction:
                shutil.rmtree(self.unzipped, ignore_errors=True)


class ExchangeTire:
    """The native FMU's Model Exchange interface as a unit of a master loop, through fmpy's FMU2Model.

    Over each communication step the inputs are held and the lagged slips
    (the continuous states) are integrated by ``substeps`` classical
    Runge–Kutta steps; without relaxation lengths the states stand still and
    the outputs are the algebraic model at the inputs, as in co-simulation.
    """

    def __init__(self, fmu_path, parameters=None, instance_name="tire", substeps=4):
        require("ExchangeTire", "fmpy")
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Model

        self.description = read_model_description(fmu_path)
        self.unzipped = extract(fmu_path)
        self.refs = {v.name: v for v in self.description.modelVariables}
        self.model = FMU2Model(
            guid=self.description.guid,
            unzipDirectory=self.unzipped,
            modelIdentifier=self.description.modelExchange.modelIdentifier,
            instanceName=instance_name,
        )
        self.substeps = substeps
        self.count = self.description.numberOfContinuousStates
        self.model.instantiate()
        self.model.setupExperiment(startTime=0.0)
        self.model.enterInitializationMode()
        set_by_name(self.model, self.refs, parameters or {}, fmi3=False)
        self._inputs = [self.refs[name].valueReference for name in ("lambda", "alpha", "v", "Fz")]
        self._outputs = [self.refs[name].valueReference for name in ("Fx", "Fy", "Mz")]

    def get(self, *names):
        """Real values by name."""
        return self.model.getReal([self.refs[name].valueReference for name in names])

    def initialize(self, lam, alpha, v, Fz):
        self.model.setReal(self._inputs, [lam, alpha, v, Fz])
        self.model.exitInitializationMode()
        self.model.newDiscreteStates()
        self.model.enterContinuousTimeMode()

    def _rate(self, time, x):
        import numpy as np

        self.model.setTime(time)
        self.model.setContinuousStates(np.ctypeslib.as_ctypes(np.ascontiguousarray(x)), self.count)
        rate = np.zeros(self.count)
        self.model.getDerivatives(np.ctypeslib.as_ctypes(rate), self.count)
        return rate

    def step(self, time, h, lam, alpha, v, Fz):
        import numpy as np

        self.model.setReal(self._inputs, [lam, alpha, v, Fz])
        x = np.zeros(self.count)
        self.model.getContinuousStates(np.ctypeslib.as_ctypes(x), self.count)
        dt = h / self.substeps
        for k in range(self.substeps):
            t = time + k * dt
            k1 = self._rate(t, x)
            k2 = self._rate(t + dt / 2, x + dt / 2 * k1)
            k3 = self._rate(t + dt / 2, x + dt / 2 * k2)
            k4 = self._rate(t + dt, x + dt * k3)
            x = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        self.model.setTime(time + h)
        self.model.setContinuousStates(np.ctypeslib.as_ctypes(x), self.count)
        self.model.completedIntegratorStep()
        return tuple(self.model.getReal(self._outputs))

    def close(self):
        import shutil

        self.model.terminate()
        self.model.freeInstance()
        shutil.rmtree(self.unzipped, ignore_errors=True)


def set_by_name(fmu, refs, values, fmi3):
    """Set the variables named in ``values`` on the fmpy instance ``fmu``, with the call of each type."""
    for name, value in values.items():
        variable = refs[name]
        reference = [variable.valueReference]
        if variable.type in ("Real", "Float64"):
            (fmu.setFloat64 if fmi3 else fmu.setReal)(reference, [float(value)])
        elif variable.type in ("Integer", "Int32"):
            (fmu.setInt32 if fmi3 else fmu.setInteger)(reference, [int(value)])
        elif variable.type == "Enumeration":
            (fmu.setInt64 if fmi3 else fmu.setInteger)(reference, [int(value)])
        elif variable.type == "Boolean":
            fmu.setBoolean(reference, [bool(value)])
        else:
            fmu.setString(reference, [str(value)])


def _fmi3_log_message(logger):
    """An fmi3LogMessageCallback body that hands each message to ``logger(status, category, message)``."""

    def text(value):
        return "" if value is None else value.decode("utf-8", "replace")

    def receive(environment, status, category, message):
        logger(status, text(category), text(message))

    return receive


_loggers = {}  # componentEnvironment number -> logger of a live FmuTire
_instance_numbers = itertools.count(1)
_dispatcher = []  # the one Python logger that fmpy's logger proxy forwards to, kept alive for good


def _dispatching_logger():
    """fmpy's logger proxy, pointed at the one dispatcher that hands each message to its instance's logger.

    The proxy (which formats the printf-style messages of C FMUs) forwards
    the messages of every FMU in the process to one function, the last one
    registered with it. A logger registered per instance would leave the
    other instances, and fmpy's default callbacks, calling a freed function
    once that instance is gone; so the proxy forwards to a dispatcher that
    lives for good and routes by the componentEnvironment of each instance's
    callbacks, and it is pointed at the dispatcher again for every new
    instance, in case other code has registered (and freed) its own since.
    Messages of instances without a logger go to fmpy's default printer.
    """
    from ctypes import byref

    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
    from fmpy.logging import addLoggerProxy

    if not _dispatcher:

        def text(value):
            return "" if value is None else value.decode("utf-8", "replace")

        def dispatch(environment, instance, status, category, message):
            logger = _loggers.get(environment)
            if logger is None:
                printLogMessage(environment, instance, status, category, message)
            else:
                logger(status, text(category), text(message))

        _dispatcher.append(fmi2CallbackLoggerTYPE(dispatch))
    registration = fmi2CallbackFunctions()
    registration.logger = _dispatcher[0]
    addLoggerProxy(byref(registration))  # registration.logger is now the proxy
    return registration.logger


def logging_callbacks(logger):
    """(fmi2CallbackFunctions, number): callbacks whose messages reach ``logger(status, category, message)``.

    For any fmpy FMU2Slave; pass the number to :func:`release_logging_callbacks`
    once the instance is freed.
    """
    require("logging_callbacks", "fmpy")
    from fmpy import calloc, free
    from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE, fmi2CallbackFunctions

    number = next(_instance_numbers)
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = _dispatching_logger()
    callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    callbacks.componentEnvironment = number
    _loggers[number] = logger
    return callbacks, number


def release_logging_callbacks(number):
    """Forget the logger of :func:`logging_callbacks` ``number``, whose instance has been freed."""
    _loggers.pop(number, None)
