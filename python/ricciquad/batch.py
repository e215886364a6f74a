"""Quad meshes for every input of a folder on Dask (docs/batch.md).

``python -m ricciquad.batch INPUT_DIR OUT_DIR [--scheduler tcp://HOST:PORT | --workers K]
[--faces N | --size H] [--format obj] [--timeout S] [--recursive] [--quiet]``

One Dask task per input; each runs the mesh in a child process (:mod:`ricciquad._batch_task`),
so a crash or hang costs one mesh. A rerun skips the inputs finished earlier. Writes one set of
outputs per input, ``summary.csv`` and the gallery ``index.html`` into OUT_DIR.
Exit codes: 0 when the batch ran (whatever each mesh gave), 2 usage error, 3 bad arguments.
"""
from __future__ import annotations

import argparse
import csv
import html
import io
import logging
import os
import signal
import sys
import time
import urllib.parse
from collections import Counter
from contextlib import ExitStack, contextmanager
from typing import Callable, Iterable, Iterator, List, Optional

from ._batch_task import STATUSES, Job, failure_record, read_record, run_task, write_record, write_text_atomically

INPUT_EXTENSIONS = (".obj", ".off", ".ply", ".stl", ".json")
FORMATS = ("obj", "off", "ply", "msh", "vtk", "vtu", "inp")
DEFAULT_TIMEOUT_SECONDS = 3600.0
REFRESH_SECONDS = 5.0          # summary.csv and index.html are rewritten at most this often during a run
CSV_COLUMNS = ("input", "status", "message", "seconds", "quads", "vertices", "singular", "min_scaled_jacobian",
               "mean_scaled_jacobian", "hausdorff_percent", "mesh", "report", "png", "finished_earlier")
EXIT_OK, EXIT_BAD_ARGUMENTS, EXIT_INTERRUPTED = 0, 3, 130


class BadArguments(Exception):
    """Arguments that parse but cannot be run (exit 3): a missing folder, no inputs, no scheduler."""


def main(argv: Optional[List[str]] = None) -> int:
    """The command: runs the batch and returns the exit code."""
    args = _parser().parse_args(argv)
    signal.signal(signal.SIGTERM, _raise_interrupt)   # so the cluster is closed on `kill` too
    try:
        return run_batch(args)
    except BadArguments as error:
        print(f"ricciquad batch: error: {error}", file=sys.stderr)
        return EXIT_BAD_ARGUMENTS
    except KeyboardInterrupt:
        print("ricciquad batch: interrupted; run it again to resume", file=sys.stderr)
        return EXIT_INTERRUPTED


def run_batch(args: argparse.Namespace) -> int:
    """Lists the inputs, runs those not finished earlier, writes summary.csv and index.html."""
    input_dir, out_dir = _checked_folders(args.input_dir, args.out_dir)
    jobs = make_jobs(find_inputs(input_dir, out_dir, args.recursive), input_dir, out_dir, args)
    earlier = {job.key: record for job in jobs if (record := finished_record(job)) is not None}
    records = dict(earlier)
    pending = [job for job in jobs if job.key not in earlier]
    if pending:
        _run_pending(args, pending, records, refresh=lambda: write_summaries(out_dir, jobs, records, earlier))
    write_summaries(out_dir, jobs, records, earlier)
    print(summary_line([records[job.key] for job in jobs], len(earlier)))
    return EXIT_OK


def _run_pending(args: argparse.Namespace, pending: List[Job], records: dict, refresh: Callable[[], None]) -> None:
    """Runs the jobs on Dask, adding each record to ``records`` as it arrives and calling ``refresh()``
    at most every REFRESH_SECONDS; the cluster or client is closed however this ends."""
    for folder in {os.path.dirname(job.path("status")) for job in pending}:
        os.makedirs(folder, exist_ok=True)   # OUT_DIR's subfolders under --recursive
    with ExitStack() as stack:
        client = _client(stack, args.scheduler, args.workers)
        last_refresh = time.monotonic()
        for job, record in run_jobs(client, pending, args.quiet):
            records[job.key] = record
            if time.monotonic() - last_refresh > REFRESH_SECONDS:
                refresh()
                last_refresh = time.monotonic()


def find_inputs(input_dir: str, out_dir: str, recursive: bool) -> List[str]:
    """The input files' paths relative to INPUT_DIR, sorted; OUT_DIR's files are never inputs."""
    try:
        names = (_files_under(input_dir, out_dir) if recursive
                 else [entry.name for entry in os.scandir(input_dir) if entry.is_file()])
    except OSError as error:
        raise BadArguments(f"cannot read INPUT_DIR {input_dir}: {error.strerror}") from None
    inputs = sorted(n for n in names if os.path.splitext(n)[1].lower() in INPUT_EXTENSIONS)
    if not inputs:
        raise BadArguments(f"no inputs in {input_dir}: expected files ending in {' '.join(INPUT_EXTENSIONS)}"
                           + ("" if recursive else " (--recursive also reads subfolders)"))
    return inputs


def _files_under(input_dir: str, out_dir: str) -> List[str]:
    """Every file in INPUT_DIR and its subfolders except OUT_DIR's, relative to INPUT_DIR."""
    names = []
    for folder, subfolders, files in os.walk(input_dir):
        subfolders[:] = [s for s in subfolders if os.path.realpath(os.path.join(folder, s)) != out_dir]
        relative = os.path.relpath(folder, input_dir)
        names += [os.path.normpath(os.path.join(relative, f)) for f in files]
    return names


def make_jobs(names: List[str], input_dir: str, out_dir: str, args: argparse.Namespace) -> List[Job]:
    """One job per input. Outputs are named by the input's path without extension, or with it when
    two inputs would share a name (a.obj and a.off give a.obj.obj and a.off.obj)."""
    stems = Counter(os.path.splitext(name)[0] for name in names)
    jobs = []
    for name in names:
        path = os.path.join(input_dir, name)
        stat = os.stat(path)
        stem = os.path.splitext(name)[0]
        jobs.append(Job(input=path, name=name, key=stem if stems[stem] == 1 else name, out_dir=out_dir,
                        format=args.format, faces=args.faces, size=args.size, timeout=args.timeout,
                        input_size=stat.st_size, input_mtime_ns=stat.st_mtime_ns))
    return jobs


def finished_record(job: Job) -> Optional[dict]:
    """The record of an earlier run to keep: "ok", same input file (name, size, mtime), same options, mesh there."""
    record = read_record(job)
    if record is None or record.get("status") != "ok" or record.get("input") != job.name:
        return None
    same_input = (record.get("input_size"), record.get("input_mtime_ns")) == (job.input_size, job.input_mtime_ns)
    if not same_input or record.get("options") != job.options() or not os.path.isfile(job.path("mesh")):
        return None
    return record


def run_jobs(client, jobs: List[Job], quiet: bool) -> Iterator[tuple]:
    """Submits one task per job and yields (job, record) as they finish, with a progress bar on stderr.

    A task that fails in Dask itself (its worker died, the module is missing on a remote worker)
    is recorded as a crash, so it never stops the batch.
    """
    from distributed import as_completed
    from tqdm import tqdm

    futures = {client.submit(run_task, job, pure=False): job for job in jobs}
    with tqdm(total=len(jobs), file=sys.stderr, disable=quiet, unit="mesh", dynamic_ncols=True) as bar:
        for future in as_completed(futures):
            job = futures[future]
            try:
                record = future.result()
            except Exception as error:   # whatever Dask raises, the mesh is recorded and the batch goes on
                record = failure_record(job, "crash", f"the Dask task failed: {type(error).__name__}: {error}", 0.0)
                write_record(job, record)
            bar.set_postfix_str(f"{job.name}: {record['status']}", refresh=False)
            bar.update()
            yield job, record


def write_summaries(out_dir: str, jobs: List[Job], records: dict, earlier: dict) -> None:
    """Writes summary.csv and index.html atomically; inputs still running are listed as "pending"."""
    rows = [records.get(job.key) or failure_record(job, "pending", "", 0.0) for job in jobs]
    earlier_names = {record["input"] for record in earlier.values()}
    write_text_atomically(os.path.join(out_dir, "summary.csv"), summary_csv(rows, earlier_names))
    write_text_atomically(os.path.join(out_dir, "index.html"),
                          gallery_html(rows, summary_line(rows, len(earlier))))


def summary_csv(records: List[dict], earlier_names: set) -> str:
    """One row per input: status, message, metrics and output files (relative to OUT_DIR)."""
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow(CSV_COLUMNS)
    for record in records:
        outputs = record.get("outputs", {})
        values = {**record, **{k: outputs.get(k) for k in ("mesh", "report", "png")},
                  "finished_earlier": record["input"] in earlier_names}
        writer.writerow(["" if values.get(c) is None else values[c] for c in CSV_COLUMNS])
    return text.getvalue()


def summary_line(records: List[dict], skipped: int) -> str:
    """E.g. "12 meshes: 10 ok, 1 input_error, 1 timeout; skipped 0 finished earlier"."""
    counts = Counter(record["status"] for record in records)
    order = list(STATUSES) + sorted(set(counts) - set(STATUSES))
    parts = ", ".join(f"{counts[s]} {s}" for s in order if counts[s])
    noun = "mesh" if len(records) == 1 else "meshes"
    return f"{len(records)} {noun}: {parts}; skipped {skipped} finished earlier"


def gallery_html(records: List[dict], title_line: str) -> str:
    """index.html: one card per input with its thumbnail, status, metrics and message, all escaped."""
    cards = "\n".join(_card(record) for record in records)
    return f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>ricciquad batch</title>
<style>
body {{ font-family: sans-serif; margin: 1.5em; background: #f6f6f4; color: #222; }}
.cards {{ display: grid; grid-template-columns: repeat(auto-fill, minmax(260px, 1fr)); gap: 1em; }}
.card {{ background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 0.6em; overflow-wrap: anywhere; }}
.card img, .card .nopicture {{ width: 100%; aspect-ratio: 4 / 3; object-fit: contain; background: #fafafa; }}
.card .nopicture {{ display: flex; align-items: center; justify-content: center; color: #999; }}
.status {{ font-weight: bold; padding: 0 0.3em; border-radius: 3px; color: #fff; background: #b03030; }}
.status-ok .status {{ background: #2e7d32; }} .status-pending .status {{ background: #888; }}
dl {{ display: grid; grid-template-columns: auto 1fr; gap: 0 0.8em; margin: 0.4em 0; font-size: 0.9em; }}
dt {{ color: #666; }} dd {{ margin: 0; }} .message {{ font-size: 0.85em; white-space: pre-wrap; }}
</style></head><body>
<h1>ricciquad batch</h1>
<p>{html.escape(title_line)} · <a href="summary.csv">summary.csv</a></p>
<div class="cards">
{cards}
</div>
</body></html>
"""


def _card(record: dict) -> str:
    """One gallery card; every file name and message is HTML-escaped, every link URL-quoted."""
    outputs = record.get("outputs", {})
    name, status = html.escape(record["input"]), html.escape(record["status"])
    picture = (f'<img src="{_href(outputs["png"])}" alt="{name}" loading="lazy">' if outputs.get("png")
               else '<div class="nopicture">no picture</div>')
    links = " · ".join(f'<a href="{_href(outputs[k])}">{k}</a>' for k in ("mesh", "report") if outputs.get(k))
    facts = "".join(f"<dt>{label}</dt><dd>{html.escape(value)}</dd>" for label, value in _card_facts(record))
    notes = [record.get("message") or ""] + list(record.get("warnings", []))
    message = "\n".join(html.escape(n) for n in notes if n)
    return (f'<div class="card status-{status}">{picture}\n<div><b>{name}</b> <span class="status">{status}</span>'
            f'</div>\n<dl>{facts}</dl>' + (f'\n<p class="message">{message}</p>' if message else "")
            + (f"\n<div>{links}</div>" if links else "") + "</div>")


def _card_facts(record: dict) -> Iterable[tuple]:
    """The metrics a card shows, as (label, text); metrics a failed mesh has not are left out."""
    def number(key: str, form: str) -> Optional[str]:
        return None if record.get(key) is None else format(record[key], form)

    facts = [("quads", number("quads", "d")), ("singular vertices", number("singular", "d")),
             ("min scaled Jacobian", number("min_scaled_jacobian", ".3f")),
             ("Hausdorff", None if record.get("hausdorff_percent") is None
              else f"{record['hausdorff_percent']:.2f} % of the diagonal"),
             ("time", None if record["status"] == "pending" else f"{record['seconds']:.1f} s")]
    return [(label, text) for label, text in facts if text is not None]


def _href(relative: str) -> str:
    """A relative link to an output, URL-quoted and HTML-escaped for an attribute."""
    return html.escape(urllib.parse.quote(relative), quote=True)


def _checked_folders(input_dir: str, out_dir: str) -> tuple:
    """INPUT_DIR must be a folder and OUT_DIR another one (created if missing); both made absolute."""
    input_dir, out_dir = os.path.realpath(input_dir), os.path.realpath(out_dir)
    if not os.path.isdir(input_dir):
        what = "is not a folder" if os.path.exists(input_dir) else "does not exist"
        raise BadArguments(f"INPUT_DIR {input_dir} {what}")
    if out_dir == input_dir:
        raise BadArguments("OUT_DIR must differ from INPUT_DIR: the quad meshes written there would be read as "
                           "inputs by the next run")
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as error:
        raise BadArguments(f"cannot create OUT_DIR {out_dir}: {error.strerror}") from None
    return input_dir, out_dir


def _client(stack: ExitStack, scheduler: Optional[str], workers: Optional[int]):
    """A Dask client of the scheduler at ``scheduler``, or of a new local cluster of ``workers``
    single-threaded processes (default: one per core); ``stack`` closes both."""
    from distributed import Client, LocalCluster

    if scheduler is None:
        with _interrupts_ignored():
            cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
        stack.enter_context(cluster)
        return stack.enter_context(Client(cluster))
    try:
        client = Client(scheduler)
    except (OSError, ValueError, TypeError) as error:
        raise BadArguments(f"cannot connect to the Dask scheduler at {scheduler}: {error} (start one with "
                           "`dask scheduler` and give the address it prints, tcp://HOST:PORT)") from None
    return stack.enter_context(client)


@contextmanager
def _interrupts_ignored() -> Iterator[None]:
    """Ignores Ctrl-C while the local workers start, so that they inherit it: Ctrl-C in a terminal reaches the
    whole process group, and only this process is to act on it, by closing the cluster (which ends the rest)."""
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def _raise_interrupt(_signal_number, _frame) -> None:
    """SIGTERM handler: ends the batch as Ctrl-C does."""
    raise KeyboardInterrupt


def _positive(kind):
    """An argparse type: a number of ``kind`` greater than zero."""
    def parse(text: str):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a {kind.__name__}, got {text!r}") from None
        if not 0 < value < float("inf"):   # also refuses nan
            raise argparse.ArgumentTypeError(f"must be positive and finite, got {text}")
        return value
    return parse


def _parser() -> argparse.ArgumentParser:
    """The command line of docs/batch.md; argparse exits 2 on usage errors."""
    parser = argparse.ArgumentParser(
        prog="ricciquad batch",
        description="Quad meshes for every mesh (.obj .off .ply .stl) and domain spec (.json) in INPUT_DIR, "
                    "one Dask task each, run in a child process with a time limit. A rerun skips the inputs "
                    "finished earlier and retries the failed ones. See docs/batch.md.")
    parser.add_argument("input_dir", metavar="INPUT_DIR", help="folder of inputs")
    parser.add_argument("out_dir", metavar="OUT_DIR",
                        help="folder for the outputs, summary.csv and index.html (created if missing)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="a running Dask scheduler (`dask scheduler`)")
    where.add_argument("--workers", metavar="K", type=_positive(int),   # default None: argparse sees a conflict
                       help="worker processes of the local cluster, one thread each (default: the number of "
                            f"cores, {os.cpu_count()})")
    spacing = parser.add_mutually_exclusive_group()
    spacing.add_argument("--faces", metavar="N", type=_positive(int), help="about N quads per mesh")
    spacing.add_argument("--size", metavar="H", type=_positive(float), help="quad edge length in input units")
    parser.add_argument("--format", choices=FORMATS, default="obj", help="quad mesh format (default: obj)")
    parser.add_argument("--timeout", metavar="S", type=_positive(float), default=DEFAULT_TIMEOUT_SECONDS,
                        help="seconds per mesh before it is killed and recorded as timeout (default: %(default)g)")
    parser.add_argument("--recursive", action="store_true", help="also read the subfolders of INPUT_DIR")
    parser.add_argument("-q", "--quiet", action="store_true", help="no progress bar")
    return parser


if __name__ == "__main__":
    sys.exit(main())
