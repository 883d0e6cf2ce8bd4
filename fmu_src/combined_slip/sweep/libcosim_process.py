"""libcosim cases in a child process, so that a case that kills libcosim's process is only a failed case.

libcosim ends its whole process on some errors: an FMU that rejects its
parameters during initialisation makes a ``cosim::error`` escape a worker
thread, and the C++ runtime aborts. A sweep's worker must survive that, so
each process of the sweep keeps one child process (:class:`LibcosimProcess`)
that runs its libcosim cases one at a time. Requests and replies travel on
two pipes of their own (libcosim writes its log to the child's stdout, which
goes to a log file); a child that dies or overruns its case's time limit is
replaced by a fresh one for the next case, and the case gets the reason as
its error, with the errors libcosim logged.

    python -m combined_slip.sweep.libcosim_process REQUEST_FD REPLY_FD FOLDER

is the child's side (:func:`serve`).
"""

import atexit
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import zipfile
from multiprocessing.connection import Connection
from pathlib import Path

# A libcosim log line: "[date time] [thread] [level]   message".
_LOG_LINE = re.compile(r"^\[[^\]]*\] \[[^\]]*\] \[(\w+)\]\s*(.*)$")


def case_archive(ssp, resources, folder):
    """A copy of the archive ``ssp`` in ``folder`` with the files ``resources`` (name -> text) added."""
    path = Path(folder) / "case.ssp"
    shutil.copyfile(ssp, path)
    if resources:
        with zipfile.ZipFile(path, "a", zipfile.ZIP_DEFLATED) as archive:
            for name, text in resources.items():
                archive.writestr(f"resources/{name}", text)
    return path


def run_request(request, folder):
    """The reply to one request: ("ok", time, signals, wall time) of run_libcosim, or ("error", message)."""
    from ..vehicle import masters

    try:
        ssp = case_archive(request["ssp"], request["resources"], folder)
        trajectory = masters.run_libcosim(
            ssp,
            request["stop_time"],
            step_size=request["step_size"],
            parameter_sets=request["parameter_sets"],
            signals=request["signals"],
        )
    except Exception as error:
        return ("error", f"{type(error).__name__}: {error}")
    return ("ok", trajectory.time, trajectory.signals, trajectory.wall_time)


def serve(requests, replies, folder):
    """Answer requests, with the case archives in ``folder``, until the parent closes the request pipe."""
    from ..vehicle import masters  # noqa: F401  (imported before the first case, not during it)

    while True:
        try:
            request = requests.recv()
        except EOFError:
            return
        replies.send(run_request(request, folder))


def logged_errors(text, count=3):
    """The last ``count`` error messages of a libcosim log (and the C++ runtime's ``what():``)."""
    messages = []
    for line in text.splitlines():
        match = _LOG_LINE.match(line)
        if match and match.group(1) == "error":
            messages.append(match.group(2).strip())
        elif line.strip().startswith("what():"):
            messages.append(line.strip())
    return "; ".join(dict.fromkeys(messages[-count:]))


def _ending(returncode):
    if returncode < 0:
        try:
            return f"signal {signal.Signals(-returncode).name}"
        except ValueError:
            return f"signal {-returncode}"
    return f"exit code {returncode}"


class LibcosimProcess:
    """A child process that runs libcosim requests one at a time; replaced when it dies or overruns."""

    def __init__(self):
        self._lock = threading.Lock()
        self._process = None
        self._log = None
        self._folder = None
        self.started = 0  # children started so far: 1 unless cases killed their process

    def _start(self):
        request_read, request_write = os.pipe()
        reply_read, reply_write = os.pipe()
        # Appended to by the child, emptied per case; it lives as long as the child.
        self._log = tempfile.TemporaryFile(mode="a+b")  # noqa: SIM115
        # The child's folder, and libcosim's temporary files in it, are removed here: a child that
        # aborts cleans up nothing.
        self._folder = tempfile.mkdtemp(prefix="combined-slip-libcosim-")
        self._process = subprocess.Popen(
            [sys.executable, "-m", __name__, str(request_read), str(reply_write), self._folder],
            pass_fds=(request_read, reply_write),
            stdin=subprocess.DEVNULL,
            stdout=self._log,
            stderr=subprocess.STDOUT,
            env=os.environ | {"TMPDIR": self._folder},
        )
        os.close(request_read)
        os.close(reply_write)
        self._requests = Connection(request_write, readable=False)
        self._replies = Connection(reply_read, writable=False)
        self.started += 1

    def _log_text(self):
        self._log.seek(0)
        return self._log.read().decode("utf-8", "replace")

    def _failure(self, what):
        """("error", message) for a child that ended or was ended, with the errors it logged."""
        self._process.wait()
        logged = logged_errors(self._log_text())
        self.close()
        return ("error", f"{what}; libcosim logged: {logged}" if logged else what)

    def run(self, request, timeout):
        """The child's reply to ``request``; ("error", why) if the child died or took over ``timeout`` s."""
        with self._lock:
            if self._process is not None and self._process.poll() is not None:
                self.close()  # it ended between cases (killed from outside): not this case's failure
            if self._process is None:
                self._start()
            self._log.truncate(0)
            self._requests.send(request)
            if not self._replies.poll(timeout):
                self._process.kill()
                return self._failure(
                    f"the case took more than its time limit of {timeout:g} s and was stopped"
                )
            try:
                return self._replies.recv()
            except EOFError:
                ending = _ending(self._process.wait())
                return self._failure(f"libcosim ended its process ({ending}) during the case")

    def close(self):
        """End the child (it exits when its request pipe closes) and forget it."""
        if self._process is None:
            return
        self._requests.close()
        self._replies.close()
        try:
            self._process.wait(timeout=10.0)
        except subprocess.TimeoutExpired:
            self._process.kill()
            self._process.wait()
        self._log.close()
        shutil.rmtree(self._folder, ignore_errors=True)
        self._process = None


_shared = None


def shared_process():
    """This process's :class:`LibcosimProcess`, started with the first case and ended at exit."""
    global _shared
    if _shared is None:
        _shared = LibcosimProcess()
        atexit.register(_shared.close)
    return _shared


if __name__ == "__main__":
    serve(
        Connection(int(sys.argv[1]), writable=False),
        Connection(int(sys.argv[2]), readable=False),
        sys.argv[3],
    )
