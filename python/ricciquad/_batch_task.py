"""One mesh of a batch (docs/batch.md): the Dask task and the child process it runs.

:func:`run_task` runs on a Dask worker. It starts ``python -m ricciquad._batch_task JOB`` and waits
at most the job's timeout, so a mesh that crashes the interpreter (a segfault) or hangs costs only
that mesh: the worker records it as "crash" or "timeout" and stays up. The child (:func:`main`)
loads the input, runs :func:`ricciquad.quad` and writes the quad mesh, the report, the thumbnail
and, last, the status record, each atomically (a temporary name in OUT_DIR, then ``os.replace``).
"""
from __future__ import annotations

import glob
import json
import os
import secrets
import signal
import subprocess
import sys
import threading
import time
from dataclasses import asdict, dataclass
from typing import Callable, Optional

import ricciquad

STATUSES = ("ok", "input_error", "numerical_error", "internal_error", "timeout", "crash")
# The child's exit code per status; any other exit without a record is a crash.
_EXIT_CODES = {"ok": 0, "internal_error": 1, "input_error": 3, "numerical_error": 4}
_METRICS = ("quads", "vertices", "singular", "min_scaled_jacobian", "mean_scaled_jacobian", "hausdorff_percent")
_ORPHAN_POLL_SECONDS = 1.0


@dataclass(frozen=True)
class Job:
    """What one task needs: the input, where its outputs go, the quad options and the time limit."""

    input: str              # absolute path of the input file
    name: str               # the input's path relative to INPUT_DIR (what summary.csv lists)
    key: str                # the outputs' path relative to OUT_DIR, without extension
    out_dir: str            # absolute path of OUT_DIR
    format: str             # extension of the quad mesh: obj off ply msh vtk vtu inp
    faces: Optional[int]
    size: Optional[float]
    timeout: float          # seconds
    input_size: int         # the input's size and mtime when the batch listed it (for resuming)
    input_mtime_ns: int

    def options(self) -> dict:
        """The options that change the result: a finished record is reused only under the same ones."""
        return {"faces": self.faces, "size": self.size, "format": self.format}

    def outputs(self) -> dict:
        """The output files, relative to OUT_DIR: quad mesh, report, thumbnail and status record."""
        return {"mesh": f"{self.key}.{self.format}", "report": f"{self.key}.report.json",
                "png": f"{self.key}.png", "status": f"{self.key}.status.json"}

    def path(self, output: str) -> str:
        """Absolute path of one of :meth:`outputs`."""
        return os.path.join(self.out_dir, self.outputs()[output])


def failure_record(job: Job, status: str, message: str, seconds: float) -> dict:
    """The status record of a mesh that gave no quad mesh: no metrics, no outputs."""
    return _record(job, status, message, seconds, dict.fromkeys(_METRICS), {}, [])


def read_record(job: Job) -> Optional[dict]:
    """The job's status record in OUT_DIR, or None when there is none or it cannot be read."""
    try:
        with open(job.path("status"), encoding="utf-8") as f:
            record = json.load(f)
    except (OSError, ValueError):
        return None
    return record if isinstance(record, dict) else None


def write_record(job: Job, record: dict) -> None:
    """Writes the status record atomically (the last file a task writes)."""
    write_text_atomically(job.path("status"), json.dumps(record, indent=2, allow_nan=False) + "\n")


def write_text_atomically(path: str, text: str) -> None:
    """Writes a UTF-8 text file: it appears complete or not at all."""
    def write(temporary: str) -> None:
        with open(temporary, "x", encoding="utf-8", newline="") as f:
            f.write(text)
    replace_atomically(path, write)


def replace_atomically(path: str, write: Callable[[str], None]) -> None:
    """Calls ``write(temporary)`` on a fresh name next to ``path``, then renames it onto ``path``.

    The temporary name is ``.<file name>.tmp-<pid>-<random>``, as the C++ writers name theirs
    (src/io/write_file_atomically.cpp), so :func:`remove_temporaries` finds both.
    """
    folder, base = os.path.split(path)
    temporary = os.path.join(folder, f".{base}.tmp-{os.getpid()}-{secrets.token_hex(4)}")
    try:
        write(temporary)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.remove(temporary)
        raise


def remove_temporaries(job: Job) -> None:
    """Removes what a killed child may have left half-written: the temporaries of the job's outputs."""
    for relative in job.outputs().values():
        folder, base = os.path.split(os.path.join(job.out_dir, relative))
        for temporary in glob.glob(os.path.join(glob.escape(folder), glob.escape(f".{base}.tmp-") + "*")):
            os.remove(temporary)


def remove_outputs(job: Job) -> None:
    """Removes the job's outputs of an earlier run, so a retried mesh leaves only what this run wrote."""
    remove_temporaries(job)
    for output in job.outputs():
        if os.path.exists(job.path(output)):
            os.remove(job.path(output))


def run_task(job: Job) -> dict:
    """The Dask task: runs the child process with the job's timeout and returns the status record.

    The child writes the record itself; a child killed on timeout, or one that exits without a
    record (a crash), gets one written here.
    """
    remove_outputs(job)
    command = [sys.executable, "-m", "ricciquad._batch_task", json.dumps(asdict(job))]
    start = time.perf_counter()
    try:
        child = subprocess.run(command, stdin=subprocess.DEVNULL, capture_output=True, text=True,
                               errors="replace", timeout=job.timeout)
    except subprocess.TimeoutExpired:
        return _record_after_kill(job, "timeout", f"did not finish within {job.timeout:g} s; the process was killed",
                                  time.perf_counter() - start)
    return read_record(job) or _record_after_kill(job, "crash", _crash_message(child), time.perf_counter() - start)


def _record_after_kill(job: Job, status: str, message: str, seconds: float) -> dict:
    """Writes the record of a child that could not write its own, after removing its half-written files."""
    remove_temporaries(job)
    record = failure_record(job, status, message, seconds)
    write_record(job, record)
    return record


def _crash_message(child: subprocess.CompletedProcess) -> str:
    """Why a child left no status record: the signal or exit code, and its last line on stderr."""
    if child.returncode < 0:
        how = f"the process was killed by {signal.Signals(-child.returncode).name}"
    else:
        how = f"the process exited with code {child.returncode} without a status record"
    lines = child.stderr.strip().splitlines()
    return f"{how}; its last line on stderr: {lines[-1]}" if lines else how


def _record(job: Job, status: str, message: str, seconds: float, metrics: dict, outputs: dict,
            warnings: list) -> dict:
    """A status record (docs/batch.md): the outcome, the metrics and what resuming compares."""
    return {"input": job.name, "status": status, "message": message, "seconds": seconds, **metrics,
            "outputs": outputs, "warnings": warnings, "options": job.options(), "input_size": job.input_size,
            "input_mtime_ns": job.input_mtime_ns, "finished": time.time()}


def _quad_and_write(job: Job, start: float) -> dict:
    """Loads the input, makes the quad mesh and writes its outputs; returns the "ok" record."""
    result = ricciquad.quad(ricciquad.load(job.input), faces=job.faces, size=job.size)
    ricciquad.write_mesh(job.path("mesh"), result.V, result.Q)
    write_text_atomically(job.path("report"), json.dumps(result.report, indent=2, allow_nan=False) + "\n")
    outputs = {"mesh": job.outputs()["mesh"], "report": job.outputs()["report"]}
    if ricciquad.has_pictures():
        replace_atomically(job.path("png"), lambda temporary: ricciquad.sketch_png(
            temporary, result.V, result.Q, marked=result.singular, width=480))
        outputs["png"] = job.outputs()["png"]
    quad_mesh = result.report["quad_mesh"]
    metrics = {"quads": int(len(result.Q)), "vertices": int(len(result.V)), "singular": int(len(result.singular)),
               "min_scaled_jacobian": quad_mesh["min_scaled_jacobian"],
               "mean_scaled_jacobian": quad_mesh["mean_scaled_jacobian"],
               "hausdorff_percent": result.report["hausdorff"]["percent_of_diagonal"]}
    return _record(job, "ok", "", time.perf_counter() - start, metrics, outputs, list(result.warnings))


def _failure(job: Job, error: BaseException, start: float) -> dict:
    """The record of an exception from :func:`_quad_and_write`, by the exit-code classes of docs/cli.md."""
    seconds = time.perf_counter() - start
    if isinstance(error, ricciquad.InputError):
        return failure_record(job, "input_error", str(error), seconds)
    if isinstance(error, ricciquad.NumericalError):
        return failure_record(job, "numerical_error", str(error), seconds)
    if isinstance(error, OSError):   # an output that cannot be written, as the CLI's exit 3
        return failure_record(job, "input_error", f"cannot write the outputs: {error}", seconds)
    return failure_record(job, "internal_error", f"internal error: {type(error).__name__}: {error} "
                                                 "(please report this input)", seconds)


def _exit_when_orphaned() -> None:
    """Ends the child when its worker goes away (the batch stopped), instead of computing for nobody."""
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(_ORPHAN_POLL_SECONDS)
        os._exit(_EXIT_CODES["internal_error"])

    threading.Thread(target=watch, daemon=True).start()


def main(argv: Optional[list] = None) -> int:
    """The child process: ``python -m ricciquad._batch_task JOB_JSON``; exit code as the CLI's."""
    argv = sys.argv[1:] if argv is None else argv
    job = Job(**json.loads(argv[0]))
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:   # not when the batch ignores Ctrl-C
        signal.signal(signal.SIGINT, signal.SIG_DFL)   # Ctrl-C stops the C++ pipeline at once, not after it
    _exit_when_orphaned()
    start = time.perf_counter()
    try:
        record = _quad_and_write(job, start)
    except Exception as error:   # every failure becomes the mesh's record; the batch goes on
        record = _failure(job, error, start)
    write_record(job, record)
    return _EXIT_CODES[record["status"]]


if __name__ == "__main__":
    sys.exit(main())
