"""End-to-end `python -m ricciquad.batch` (docs/batch.md): real runs on a local cluster and on a
`dask scheduler` / `dask worker` pair; statuses, complete outputs, resume, gallery, bad arguments.

Times measured on the 2-core test machine (ricciquad.load + quad at --faces 600, one process):
eight.off 0.1 s, torus.obj 0.2 s, 3holes.off 0.9 s, the small square spec below under 0.5 s
(under 2 s each inside the batch with both workers busy; a build competing for the cores made
a 2.5 s mesh take over 5 s), while the domain spec of 300,000 target vertices (SLOW_SPEC) took
107 s and one of 100,000 took 34 s. A limit of 15 s leaves a factor of about 7 on both sides:
the fast meshes certainly finish and SLOW_SPEC certainly times out.
"""
from __future__ import annotations

import csv
import json
import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest

import ricciquad

MESHES = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data", "meshes")
TIMEOUT = "15"
FACES = "600"
# A square with two interior cones (valence 5 and 3) and its four corners: Gauss–Bonnet holds.
SQUARE_SPEC = {"outer": {"polygon": [[0, 0], [2, 0], [2, 2], [0, 2]]}, "mesh_size": 0.15,
               "cones": [{"position": [0.6, 1.0], "valence": 5}, {"position": [1.4, 1.0], "valence": 3}]}
SLOW_SPEC = {"outer": {"polygon": [[0, 0], [4, 0], [4, 2], [0, 2]]},
             "holes": [{"circle": {"center": [1, 1], "radius": 0.4}}], "target_vertices": 300000}
NASTY_NAME = "x&<y>.off"
EXPECTED = {"3holes.off": "ok", "bad.obj": "input_error", "eight.off": "ok", "slow.json": "timeout",
            "square.json": "ok", "torus.obj": "ok", NASTY_NAME: "input_error"}
OK_KEYS = ("3holes", "eight", "square", "torus")


def run_batch(*args, env=None):
    """Runs the batch module in a fresh interpreter, as a user would; returns the CompletedProcess."""
    return subprocess.run([sys.executable, "-m", "ricciquad.batch", *args], capture_output=True, text=True,
                          env=env, timeout=300)


def summary_rows(out_dir):
    with open(os.path.join(out_dir, "summary.csv"), newline="", encoding="utf-8") as f:
        return {row["input"]: row for row in csv.DictReader(f)}


def status_record(out_dir, key):
    with open(os.path.join(out_dir, f"{key}.status.json"), encoding="utf-8") as f:
        return json.load(f)


def input_folder(root):
    """INPUT_DIR of the local-cluster runs: four small inputs, two corrupt files, one too slow."""
    folder = os.path.join(root, "in")
    os.makedirs(folder)
    for name in ("eight.off", "torus.obj", "3holes.off"):
        shutil.copy(os.path.join(MESHES, name), folder)
    for name, spec in (("square.json", SQUARE_SPEC), ("slow.json", SLOW_SPEC)):
        with open(os.path.join(folder, name), "w", encoding="utf-8") as f:
            json.dump(spec, f)
    garbage = np.random.default_rng(7).integers(0, 256, 4000, dtype=np.uint8).tobytes()
    for name in ("bad.obj", NASTY_NAME):
        with open(os.path.join(folder, name), "wb") as f:
            f.write(garbage)
    with open(os.path.join(folder, "notes.txt"), "w", encoding="utf-8") as f:
        f.write("not an input\n")
    return folder


@pytest.fixture(scope="module")
def first_run(tmp_path_factory):
    """The first run over input_folder, with what it left captured before any later run changes it."""
    root = str(tmp_path_factory.mktemp("batch"))
    in_dir, out_dir = input_folder(root), os.path.join(root, "out")
    start = time.monotonic()
    done = run_batch(in_dir, out_dir, "--workers", "2", "--faces", FACES, "--timeout", TIMEOUT)
    return {"in": in_dir, "out": out_dir, "done": done, "seconds": time.monotonic() - start,
            "files": sorted(os.listdir(out_dir)), "rows": summary_rows(out_dir),
            "records": {k: status_record(out_dir, k) for k in ("3holes", "bad", "eight", "slow", "square", "torus")}}


def test_first_run_lists_every_input_with_its_status(first_run):
    done = first_run["done"]
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "7 meshes: 4 ok, 2 input_error, 1 timeout; skipped 0 finished earlier"
    assert "Traceback" not in done.stderr
    assert "7/7" in done.stderr, "the progress bar is on stderr"
    rows = first_run["rows"]
    assert {name: row["status"] for name, row in rows.items()} == EXPECTED
    assert list(rows) == sorted(EXPECTED), "sorted by name"
    assert "15 s" in rows["slow.json"]["message"]
    assert rows["bad.obj"]["message"] and rows[NASTY_NAME]["message"]
    assert all(rows[name]["finished_earlier"] == "False" for name in EXPECTED)


def test_ok_meshes_have_complete_outputs(first_run):
    out_dir, rows = first_run["out"], first_run["rows"]
    for key in OK_KEYS:
        record = first_run["records"][key]
        V, Q = ricciquad.read_mesh(os.path.join(out_dir, f"{key}.obj"))
        assert isinstance(Q, np.ndarray) and Q.shape[1] == 4, f"{key}: every face a quad"
        assert len(Q) == record["quads"] > 0 and len(V) == record["vertices"]
        assert Q.min() >= 0 and Q.max() < len(V)
        with open(os.path.join(out_dir, f"{key}.report.json"), encoding="utf-8") as f:
            report = json.load(f)
        assert report["quad_mesh"]["faces"] == len(Q) and report["quad_mesh"]["vertices"] == len(V)
        assert record["min_scaled_jacobian"] == report["quad_mesh"]["min_scaled_jacobian"] > 0
        assert record["hausdorff_percent"] == report["hausdorff"]["percent_of_diagonal"]
        row = next(r for r in rows.values() if r["mesh"] == f"{key}.obj")
        assert int(row["quads"]) == len(Q) and int(row["singular"]) == record["singular"]
        if ricciquad.has_pictures():
            with open(os.path.join(out_dir, f"{key}.png"), "rb") as f:
                assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    square = first_run["records"]["square"]
    assert square["singular"] >= 2, "the two interior cones are singular vertices"


def test_only_the_promised_files_remain(first_run):
    """No temporary file, nothing for a failed mesh but its status record."""
    outputs = {f"{key}.{ext}" for key in OK_KEYS for ext in ("obj", "report.json", "status.json")}
    if ricciquad.has_pictures():
        outputs |= {f"{key}.png" for key in OK_KEYS}
    outputs |= {"bad.status.json", "slow.status.json", "x&<y>.status.json", "summary.csv", "index.html"}
    assert set(first_run["files"]) == outputs


def test_gallery_shows_every_mesh_escaped(first_run):
    with open(os.path.join(first_run["out"], "index.html"), encoding="utf-8") as f:
        page = f.read()
    for name in EXPECTED:
        if name != NASTY_NAME:
            assert f"<b>{name}</b>" in page
    assert "<b>x&amp;&lt;y&gt;.off</b>" in page and "<y>" not in page
    assert "did not finish within 15 s" in page
    for key in OK_KEYS:
        assert (f'src="{key}.png"' in page) == ricciquad.has_pictures()
    assert page.count('class="card ') == len(EXPECTED)


def test_rerun_skips_finished_meshes_and_retries_failures(first_run):
    """Same arguments again, after touching torus.obj: the three unchanged ok meshes are kept."""
    in_dir, out_dir = first_run["in"], first_run["out"]
    torus = os.path.join(in_dir, "torus.obj")
    mtime = os.stat(torus).st_mtime_ns
    os.utime(torus, ns=(mtime + 10**9, mtime + 10**9))
    done = run_batch(in_dir, out_dir, "--workers", "2", "--faces", FACES, "--timeout", TIMEOUT, "--quiet")
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "7 meshes: 4 ok, 2 input_error, 1 timeout; skipped 3 finished earlier"
    assert "%|" not in done.stderr, "--quiet: no progress bar"
    before = first_run["records"]
    for key, kept in (("eight", True), ("3holes", True), ("square", True), ("torus", False), ("bad", False),
                      ("slow", False)):
        record = status_record(out_dir, key)
        assert (record["finished"] == before[key]["finished"]) == kept, key
        assert record["status"] == before[key]["status"]
    rows = summary_rows(out_dir)
    assert {name for name, row in rows.items() if row["finished_earlier"] == "True"} == {
        "eight.off", "3holes.off", "square.json"}
    assert {name: row["status"] for name, row in rows.items()} == EXPECTED


@pytest.mark.parametrize("case", ["missing input folder", "no inputs", "same folders", "unknown scheduler form",
                                  "no scheduler there"])
def test_bad_arguments_exit_3_with_a_message(tmp_path, case):
    empty, mesh_dir = tmp_path / "empty", tmp_path / "meshes"
    empty.mkdir()
    mesh_dir.mkdir()
    shutil.copy(os.path.join(MESHES, "eight.off"), mesh_dir)
    (empty / "readme.txt").write_text("no mesh here\n")
    env = dict(os.environ, DASK_DISTRIBUTED__COMM__TIMEOUTS__CONNECT="2s")   # refused connections retry until then
    args, words = {
        "missing input folder": ([str(tmp_path / "nowhere"), str(tmp_path / "out")], "does not exist"),
        "no inputs": ([str(empty), str(tmp_path / "out")], "no inputs"),
        "same folders": ([str(mesh_dir), str(mesh_dir)], "must differ"),
        "unknown scheduler form": ([str(mesh_dir), str(tmp_path / "out"), "--scheduler", "nonsense"], "scheduler"),
        "no scheduler there": ([str(mesh_dir), str(tmp_path / "out"), "--scheduler", "tcp://127.0.0.1:1"],
                               "tcp://127.0.0.1:1"),
    }[case]
    done = run_batch(*args, env=env)
    assert done.returncode == 3, done.stderr
    assert done.stderr.startswith("ricciquad batch: error: ") and words in done.stderr, done.stderr
    assert "Traceback" not in done.stderr and done.stdout == ""


@pytest.mark.parametrize("options", [["--faces", "0"], ["--faces", "100", "--size", "0.1"],
                                     ["--workers", "2", "--scheduler", "tcp://127.0.0.1:8786"],
                                     ["--format", "stl"], ["--timeout", "nan"]])
def test_usage_errors_exit_2(tmp_path, options):
    done = run_batch(str(tmp_path), str(tmp_path / "out"), *options)
    assert done.returncode == 2 and "usage: ricciquad batch" in done.stderr, done.stderr
    assert "Traceback" not in done.stderr


@pytest.fixture
def scheduler(tmp_path):
    """A `dask scheduler` on a free port and one single-threaded `dask worker`; yields the address."""
    scheduler_file = tmp_path / "scheduler.json"
    dask = [sys.executable, "-m", "dask"]
    processes = [subprocess.Popen(dask + ["scheduler", "--port", "0", "--no-dashboard", "--scheduler-file",
                                          str(scheduler_file)], stderr=subprocess.DEVNULL)]
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        processes.append(subprocess.Popen(dask + ["worker", "--scheduler-file", str(scheduler_file), "--nworkers", "1",
                                                  "--nthreads", "1", "--no-dashboard"], stderr=subprocess.DEVNULL))
        yield address
    finally:
        for process in reversed(processes):
            process.terminate()
            process.wait(timeout=30)


def test_recursive_batch_on_a_running_scheduler(tmp_path, scheduler):
    """--recursive on `dask scheduler`: inputs sharing a name keep their extension, subfolders are
    mirrored, OUT_DIR inside INPUT_DIR is not read back as input on the rerun."""
    in_dir = tmp_path / "in"
    (in_dir / "sub").mkdir(parents=True)
    shutil.copy(os.path.join(MESHES, "eight.off"), in_dir)
    ricciquad.write_mesh(in_dir / "eight.obj", *ricciquad.read_mesh(os.path.join(MESHES, "eight.off")))
    shutil.copy(os.path.join(MESHES, "torus.obj"), in_dir / "sub")
    out_dir = in_dir / "out"
    args = [str(in_dir), str(out_dir), "--scheduler", scheduler, "--faces", "400", "--format", "off", "--recursive"]
    done = run_batch(*args)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "3 meshes: 3 ok; skipped 0 finished earlier"
    assert {name: row["mesh"] for name, row in summary_rows(out_dir).items()} == {
        "eight.obj": "eight.obj.off", "eight.off": "eight.off.off", "sub/torus.obj": "sub/torus.off"}
    for mesh in ("eight.obj.off", "eight.off.off", "sub/torus.off"):
        _V, Q = ricciquad.read_mesh(out_dir / mesh)
        assert Q.shape[1] == 4
    again = run_batch(*args)
    assert again.returncode == 0, again.stderr
    assert again.stdout.strip() == "3 meshes: 3 ok; skipped 3 finished earlier"
