#!/usr/bin/env python3
"""ricciquad with automatic cones against Instant Meshes and QuadriFlow at the same quad count.

What: for every input mesh (by default every mesh in /work/shared/data/meshes except
cow_nonmanifold.obj, which is non-manifold) and every tool, one row: quads, non-quad faces,
singular vertices, scaled Jacobian, inverted quads and wall time, as a Markdown table on stdout
and in OUT/results.md (all numbers, the full error lines and the report cross-check in
OUT/results.json).

How:
- ricciquad: `build/ricciquad quad MESH -o OUT.obj --faces N --report R.json --quiet` with no cone
  file (its automatic cone placement). A nonzero exit is a row with the exit code and the
  error line of stderr (a build without automatic cones fails Gauss–Bonnet on most meshes).
  `--ricciquad-args "ARGS"` appends ARGS (split as a shell would, shlex) to that command line,
  e.g. `--ricciquad-args "--features 35"` for quads that follow the sharp edges (dihedral angle
  above 35°); the script's own -o, --report and --faces cannot be overridden. Without it the
  command is as above (ricciquad's default, no feature curves). When a ricciquad report gives
  a nonzero feature edge count (`features.edges`), the table gets a "feature edges" column
  (blank for the peers and for reports without the key); results.json has it per row
  (`features`, the report's whole `features` object) either way.
- Instant Meshes: the `pyinstantmeshes` PyPI binding (Instant Meshes' C++ code), its
  `remesh_file`, which writes Instant Meshes' own OBJ with its polygons (the binding's array API
  returns triangles). Options as the Instant Meshes command line's defaults (extrinsic, pure
  quad, 2 smoothing iterations) plus align-to-boundaries and deterministic mode. Pure quad output
  subdivides a quad-dominant mesh once (every k-gon into k quads), so it is asked for N/4 faces
  to end near N quads: Instant Meshes' count is approximate (it sets a target edge length from
  the surface area). `--im-dominant` takes the quad-dominant mesh (N faces) instead.
- QuadriFlow: bench/.peers/bin/quadriflow `-i IN.obj -o OUT.obj -f N` (plus `-boundary`), built
  from its public source by bench/build_quadriflow.sh (single-threaded, no OpenMP/TBB).
- Peers read a triangle OBJ written here from the input (polygons fan-triangulated; QuadriFlow
  reads OBJ triangles/quads only); ricciquad reads the input file itself.
- Every tool runs as a subprocess, Instant Meshes too (a `python -c` child that imports the
  binding, so its wall time includes interpreter start and imports, ≈ 0.1–0.2 s; the call's own
  seconds are in results.json). Wall time is the whole process, start to exit; CPU time (user +
  sys of that process) and peak RSS come from wait4. Instant Meshes uses all cores (TBB),
  QuadriFlow one, ricciquad one plus OpenBLAS threads.
- Quality is computed by the same code below for every tool, from the OBJ each one writes;
  ricciquad's report (`quad_mesh`) is compared with it as a sanity check (the report signs its
  Jacobians against the input surface's normal, not the quad's own, so small differences in
  the Jacobians are expected; a mismatch is noted in the row).

Definitions (faces are first cleaned of consecutive repeated vertices):
- quads: faces with 4 vertices; non-quad faces: all others (triangles, pentagons, ...).
- singular vertices: interior vertices with valence (edges at the vertex) ≠ 4; boundary
  singular vertices, counted separately: boundary vertices with valence ≠ 3 (a regular boundary
  vertex has 2 boundary edges and 1 interior edge; a 90° corner, valence 2, counts). A boundary
  vertex is one on an edge with a single face. Unreferenced vertices are ignored.
- scaled Jacobian of a quad (Verdict): the minimum over its 4 corners of
  (e_next × e_prev) · n / (|e_next| |e_prev|), n the unit normal of the quad's own best-fit
  plane (the vector-area normal, (p2 − p0) × (p3 − p1), which is Newell's normal of the quad);
  0 for a quad with a zero-length edge or zero area. min and mean are over the quads; inverted
  quads have scaled Jacobian ≤ 0. A quad wound against its neighbours is not detected by its own
  normal.

Timing etiquette: `--check-load` refuses to time (times are blanked and the rows marked) when
the 1-minute load average is above 1.5 at start or a compiler (ninja, cc1plus) is running.

Usage (after bench/build_quadriflow.sh):
  bench/.peers/venv/bin/python bench/auto_cones_peers.py [--faces 5000] [--meshes a.off b.obj]
      [--tools ricciquad,instant-meshes,quadriflow] [--out bench/out/auto_cones] [--check-load]
      [--ricciquad-args "--features 35"]
"""
import argparse
import json
import os
import shlex
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

try:
    import numpy as np
except ImportError:
    sys.exit("auto_cones_peers.py: no numpy here: run it with bench/.peers/venv/bin/python "
             "(bench/build_quadriflow.sh creates that venv)")

ROOT = Path(__file__).resolve().parent.parent
PEERS = ROOT / "bench" / ".peers"
MESH_DIR = Path("/work/shared/data/meshes")
EXCLUDED = {"cow_nonmanifold.obj"}  # non-manifold: none of the three tools takes it
MESH_SUFFIXES = {".obj", ".off"}
TOOLS = ("ricciquad", "instant-meshes", "quadriflow")
LOAD_LIMIT = 1.5
SECONDS_MARK = "AUTO_CONES_PEERS_SECONDS="

# The Instant Meshes child: argv = input, output, target faces, pure quad (0/1); prints the call's seconds.
INSTANT_MESHES_CHILD = """
import sys, time
import pyinstantmeshes
src, dst, faces, pure = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4] == "1"
start = time.perf_counter()
pyinstantmeshes.remesh_file(src, dst, target_face_count=faces, pure_quad=pure, extrinsic=True,
                            align_to_boundaries=True, smooth_iterations=2, deterministic=True)
print("%s%%.6f" %% (time.perf_counter() - start), flush=True)
""" % SECONDS_MARK


# ---------------------------------------------------------------- mesh input and output

def read_obj(path):
    """Vertices (n×3) and faces (lists of 0-based indices) of an OBJ; texture/normal indices ignored."""
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            if parts[0] == "v":
                vertices.append([float(x) for x in parts[1:4]])
            elif parts[0] == "f":
                n = len(vertices)
                ids = [int(p.split("/")[0]) for p in parts[1:]]
                faces.append([i - 1 if i > 0 else n + i for i in ids])
    return np.array(vertices, dtype=float).reshape(-1, 3), faces


def read_off(path):
    """Vertices and faces of an OFF file (comments after '#' ignored)."""
    with open(path) as f:
        tokens = [t for line in f for t in line.split("#")[0].split()]
    if not tokens[0].endswith("OFF"):
        raise ValueError(f"{path}: not an OFF file")
    nv, nf = int(tokens[1]), int(tokens[2])
    at = 4
    vertices = np.array(tokens[at:at + 3 * nv], dtype=float).reshape(nv, 3)
    at += 3 * nv
    faces = []
    for _ in range(nf):
        k = int(tokens[at])
        faces.append([int(t) for t in tokens[at + 1:at + 1 + k]])
        at += 1 + k
    return vertices, faces


def read_mesh(path):
    path = Path(path)
    if path.suffix.lower() == ".off":
        return read_off(path)
    if path.suffix.lower() == ".obj":
        return read_obj(path)
    raise ValueError(f"{path}: only .obj and .off are read here")


def write_triangle_obj(vertices, faces, path):
    """OBJ of the mesh with every polygon fan-triangulated (what the peers read)."""
    with open(path, "w") as f:
        f.writelines(f"v {x:.17g} {y:.17g} {z:.17g}\n" for x, y, z in vertices)
        for face in faces:
            f.writelines(f"f {face[0] + 1} {face[i] + 1} {face[i + 1] + 1}\n" for i in range(1, len(face) - 1))


# ---------------------------------------------------------------- quality

def clean_face(face):
    """The face without consecutive (cyclically) repeated vertices."""
    out = [v for i, v in enumerate(face) if v != face[i - 1]]
    return out if out else face[:1]


def edge_face_counts(faces):
    """Unique undirected edges (m×2) and the number of faces on each."""
    pairs = [(f[i], f[(i + 1) % len(f)]) for f in faces if len(f) >= 2 for i in range(len(f))]
    edges = np.sort(np.array(pairs, dtype=np.int64).reshape(-1, 2), axis=1)
    return np.unique(edges, axis=0, return_counts=True)


def singular_counts(num_vertices, faces):
    """(interior vertices with valence ≠ 4, boundary vertices with valence ≠ 3, non-manifold edges)."""
    edges, counts = edge_face_counts(faces)
    if len(edges) == 0:
        return 0, 0, 0
    valence = np.bincount(edges.ravel(), minlength=num_vertices)
    boundary = np.zeros(num_vertices, dtype=bool)
    boundary[edges[counts == 1].ravel()] = True
    referenced = valence > 0
    interior_singular = int(np.sum(referenced & ~boundary & (valence != 4)))
    boundary_singular = int(np.sum(boundary & (valence != 3)))
    return interior_singular, boundary_singular, int(np.sum(counts > 2))


def scaled_jacobians(vertices, quads):
    """Per-quad scaled Jacobian (min over the corners), signed against the quad's own normal."""
    if len(quads) == 0:
        return np.zeros(0)
    p = vertices[quads]                                   # q×4×3
    normal = np.cross(p[:, 2] - p[:, 0], p[:, 3] - p[:, 1])
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    unit = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    to_next = np.roll(p, -1, axis=1) - p
    to_prev = np.roll(p, 1, axis=1) - p
    lengths = np.linalg.norm(to_next, axis=2) * np.linalg.norm(to_prev, axis=2)
    signed = np.einsum("qck,qk->qc", np.cross(to_next, to_prev), unit)
    corner = np.divide(signed, lengths, out=np.zeros_like(signed), where=lengths > 0)
    per_quad = np.clip(corner.min(axis=1), -1.0, 1.0)
    per_quad[(length[:, 0] == 0) | (lengths == 0).any(axis=1)] = 0.0
    return per_quad


def quality(vertices, faces):
    """The row's mesh numbers for one output mesh."""
    faces = [clean_face(list(f)) for f in faces]
    quads = np.array([f for f in faces if len(f) == 4], dtype=np.int64).reshape(-1, 4)
    interior, boundary, nonmanifold = singular_counts(len(vertices), faces)
    sj = scaled_jacobians(vertices, quads)
    return {
        "quads": len(quads),
        "non_quads": len(faces) - len(quads),
        "singular": interior,
        "boundary_singular": boundary,
        "nonmanifold_edges": nonmanifold,
        "min_sj": float(sj.min()) if len(sj) else None,
        "mean_sj": float(sj.mean()) if len(sj) else None,
        "inverted": int(np.sum(sj <= 0)),
    }


# ---------------------------------------------------------------- running a tool

@dataclass
class Process:
    exit_code: int
    wall: float
    cpu: float
    max_rss_mb: float
    stdout: str
    stderr: str


def run_process(command, timeout):
    """Runs command to exit, timing the whole process (wall) and reading its rusage (wait4)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        start = time.perf_counter()
        child = subprocess.Popen(command, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
        killer = threading.Timer(timeout, child.kill)
        killer.start()
        _, status, usage = os.wait4(child.pid, 0)
        wall = time.perf_counter() - start
        child.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
        killer.cancel()
        out.seek(0)
        err.seek(0)
        return Process(child.returncode, wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0,
                       out.read(), err.read())


def error_line(process, timeout):
    """One line saying why a process failed: its error line, else its last line of output."""
    if process.exit_code < 0:
        timed_out = process.exit_code == -signal.SIGKILL and process.wall >= timeout
        return f"timed out after {timeout:g} s" if timed_out else f"killed by {signal.Signals(-process.exit_code).name}"
    lines = [l.strip() for l in (process.stderr + "\n" + process.stdout).splitlines() if l.strip()]
    errors = [l for l in lines if "error" in l.lower() or "exception" in l.lower()]
    return (errors or lines or [f"exit {process.exit_code}"])[-1]


@dataclass
class Row:
    mesh: str
    tool: str
    ok: bool = False
    exit_code: int = None
    error: str = ""
    wall: float = None
    cpu: float = None
    max_rss_mb: float = None
    tool_seconds: float = None
    numbers: dict = field(default_factory=dict)
    notes: list = field(default_factory=list)
    report: dict = None
    features: dict = None
    output: str = ""


def finish_row(row, process, output, timeout):
    """Fills the row from a finished process and the mesh it wrote."""
    row.exit_code, row.wall, row.cpu, row.max_rss_mb = process.exit_code, process.wall, process.cpu, process.max_rss_mb
    row.output = str(output)
    if process.exit_code != 0:
        row.error = error_line(process, timeout)
    elif not output.exists():
        row.error = "exit 0 but no output mesh"
    else:
        row.numbers = quality(*read_mesh(output))
        row.ok = True
    return row


def run_ricciquad(binary, mesh, out_dir, faces, timeout, extra_args=()):
    row = Row(mesh.name, "ricciquad")
    output, report = out_dir / "ricciquad.obj", out_dir / "ricciquad.report.json"
    for stale in (output, report):
        stale.unlink(missing_ok=True)
    process = run_process([str(binary), "quad", str(mesh), "-o", str(output), "--faces", str(faces),
                           "--report", str(report), "--quiet", *extra_args], timeout)
    finish_row(row, process, output, timeout)
    if row.ok and report.exists():
        full = json.loads(report.read_text())
        row.report = full.get("quad_mesh")
        row.tool_seconds = full.get("seconds", {}).get("total")
        row.features = full.get("features")
        row.notes += cross_check(row.numbers, row.report)
    return row


def run_instant_meshes(python, name, triangles, out_dir, faces, dominant, timeout):
    row = Row(name, "instant-meshes")
    output = out_dir / "instant-meshes.obj"
    output.unlink(missing_ok=True)
    target = faces if dominant else max(1, round(faces / 4))
    process = run_process([str(python), "-c", INSTANT_MESHES_CHILD, str(triangles), str(output), str(target),
                           "0" if dominant else "1"], timeout)
    marks = [l for l in process.stdout.splitlines() if l.startswith(SECONDS_MARK)]
    row.tool_seconds = float(marks[-1][len(SECONDS_MARK):]) if marks else None
    return finish_row(row, process, output, timeout)


def run_quadriflow(binary, name, triangles, out_dir, faces, timeout):
    row = Row(name, "quadriflow")
    output = out_dir / "quadriflow.obj"
    output.unlink(missing_ok=True)
    process = run_process([str(binary), "-i", str(triangles), "-o", str(output), "-f", str(faces), "-boundary"],
                          timeout)
    return finish_row(row, process, output, timeout)


def cross_check(numbers, report):
    """Notes where ricciquad's report (quad_mesh) disagrees with our numbers for the OBJ it wrote.

    Counts must agree exactly. The report's Jacobians are signed against the input surface's
    normal, ours against the quad's own, so they are noted only beyond a tolerance.
    """
    if not report:
        return ["no quad_mesh in the report"]
    counts = {"quads": report.get("faces"),
              "singular": sum(report.get("singularities", {}).values()),
              "boundary_singular": sum(report.get("boundary_singularities", {}).values())}
    notes = [f"report {key} {value} ≠ OBJ {numbers[key]}" for key, value in counts.items()
             if value is not None and value != numbers[key]]
    jacobians = {"min_sj": (report.get("min_scaled_jacobian"), 0.05),
                 "mean_sj": (report.get("mean_scaled_jacobian"), 0.02),
                 "inverted": (report.get("inverted"), 0)}
    if any(value is not None and numbers[key] is not None and abs(value - numbers[key]) > tolerance
           for key, (value, tolerance) in jacobians.items()):
        min_sj, mean_sj, inverted = (jacobians[k][0] for k in ("min_sj", "mean_sj", "inverted"))
        notes.append(f"report (input-surface normals): min SJ {min_sj:.3f}, mean {mean_sj:.3f}, inverted {inverted}")
    return notes


# ---------------------------------------------------------------- the table

COLUMNS = ["mesh", "tool", "quads", "non-quad", "singular", "bnd singular", "min SJ", "mean SJ", "inverted",
           "wall s", "CPU s", "note"]
FEATURES_COLUMN = "feature edges"  # after "inverted", only when a report has feature edges


def feature_edges(row):
    """The report's feature edge count (features.edges), or None (peers, old reports, failed runs)."""
    return (row.features or {}).get("edges")


def with_features(rows):
    """Whether the table shows the feature edges column: some ricciquad report has a nonzero count."""
    return any(feature_edges(r) for r in rows)


def failure(row, width=120):
    """The row's failure for the table: exit code and error line, shortened (results.json has it whole)."""
    text = row.error if row.exit_code is None else f"exit {row.exit_code}: {row.error}"
    return text if len(text) <= width else text[:width - 1] + "…"


def columns(features):
    at = COLUMNS.index("inverted") + 1
    return COLUMNS[:at] + [FEATURES_COLUMN] + COLUMNS[at:] if features else COLUMNS


def cells(row, features=False):
    n = row.numbers
    fmt = lambda v, spec: "" if v is None else format(v, spec)
    note = "; ".join(([failure(row)] if not row.ok else []) + row.notes)
    if not row.ok:
        out = [row.mesh, row.tool, "", "", "", "", "", "", "", fmt(row.wall, ".2f"), fmt(row.cpu, ".2f"), note]
    else:
        out = [row.mesh, row.tool, str(n["quads"]), str(n["non_quads"]), str(n["singular"]),
               str(n["boundary_singular"]), fmt(n["min_sj"], ".3f"), fmt(n["mean_sj"], ".3f"), str(n["inverted"]),
               fmt(row.wall, ".2f"), fmt(row.cpu, ".2f"), note]
    if features:
        out.insert(COLUMNS.index("inverted") + 1, fmt(feature_edges(row), "d"))
    return out


def markdown(rows):
    escape = lambda s: s.replace("|", "\\|")
    features = with_features(rows)
    names = columns(features)
    lines = ["| " + " | ".join(names) + " |", "|" + "---|" * len(names)]
    lines += ["| " + " | ".join(escape(c) for c in cells(r, features)) + " |" for r in rows]
    return "\n".join(lines)


# ---------------------------------------------------------------- load guard

def busy_reason():
    """Why the machine is too busy to time on (load above the limit or a compiler running), or None."""
    load = os.getloadavg()[0]
    if load > LOAD_LIMIT:
        return f"load average {load:.2f} > {LOAD_LIMIT}"
    builds = subprocess.run(["pgrep", "-f", "ninja|cc1plus"], capture_output=True, text=True).stdout.split()
    return f"a build is running ({len(builds)} processes)" if builds else None


def untime(row, reason):
    row.wall = row.cpu = row.tool_seconds = None
    row.notes.append(f"untimed: {reason}")


# ---------------------------------------------------------------- main

def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--faces", type=int, default=5000, help="target quad count N (default 5000)")
    parser.add_argument("--meshes", nargs="+", help=f"mesh names in {MESH_DIR} or paths (default: all but "
                        + ", ".join(sorted(EXCLUDED)) + ")")
    parser.add_argument("--mesh-dir", type=Path, default=MESH_DIR)
    parser.add_argument("--tools", default=",".join(TOOLS), help="comma-separated subset of " + ",".join(TOOLS))
    parser.add_argument("--out", type=Path, default=ROOT / "bench" / "out" / "auto_cones")
    parser.add_argument("--ricciquad", type=Path, default=ROOT / "build" / "ricciquad")
    parser.add_argument("--quadriflow", type=Path, default=PEERS / "bin" / "quadriflow")
    parser.add_argument("--python", type=Path, default=Path(sys.executable),
                        help="Python with pyinstantmeshes (default: this one)")
    parser.add_argument("--im-dominant", action="store_true",
                        help="Instant Meshes' quad-dominant mesh (N faces) instead of its pure quad one")
    parser.add_argument("--timeout", type=float, default=1800, help="seconds per tool run")
    parser.add_argument("--ricciquad-args", default="", metavar="ARGS",
                        help='extra arguments for `ricciquad quad`, one string split like a shell (shlex), '
                             'e.g. --ricciquad-args "--features 35" (default: none)')
    parser.add_argument("--check-load", action="store_true",
                        help=f"refuse to time when the load average is > {LOAD_LIMIT} (or a build runs) at start")
    args = parser.parse_args()
    args.tools = [t.strip() for t in args.tools.split(",") if t.strip()]
    try:
        args.ricciquad_extra = shlex.split(args.ricciquad_args)
    except ValueError as e:
        parser.error(f"--ricciquad-args: {e}")
    owned = {"-o", "--output", "--report", "--faces"}
    clash = [a for a in args.ricciquad_extra if a.split("=")[0] in owned]
    if clash:
        parser.error(f"--ricciquad-args: {clash} are set by the script itself")
    unknown = set(args.tools) - set(TOOLS)
    if unknown:
        parser.error(f"unknown tools {sorted(unknown)}; choose from {TOOLS}")
    return args


def mesh_paths(args):
    if args.meshes:
        return [Path(m) if Path(m).exists() else args.mesh_dir / m for m in args.meshes]
    return sorted(p for p in args.mesh_dir.iterdir() if p.suffix.lower() in MESH_SUFFIXES and p.name not in EXCLUDED)


def missing_tool(tool, args):
    """Why a tool cannot run here, or None."""
    if tool == "ricciquad" and not args.ricciquad.exists():
        return f"{args.ricciquad} not built"
    if tool == "quadriflow" and not args.quadriflow.exists():
        return f"{args.quadriflow} missing: run bench/build_quadriflow.sh"
    if tool == "instant-meshes":
        probe = subprocess.run([str(args.python), "-c", "import pyinstantmeshes"], capture_output=True)
        if probe.returncode != 0:
            return f"{args.python} has no pyinstantmeshes: run bench/build_quadriflow.sh, use bench/.peers/venv/bin/python"
    return None


def run_tool(tool, mesh, triangles, out_dir, args):
    if tool == "ricciquad":
        return run_ricciquad(args.ricciquad, mesh, out_dir, args.faces, args.timeout, args.ricciquad_extra)
    if tool == "instant-meshes":
        return run_instant_meshes(args.python, mesh.name, triangles, out_dir, args.faces, args.im_dominant,
                                  args.timeout)
    return run_quadriflow(args.quadriflow, mesh.name, triangles, out_dir, args.faces, args.timeout)


def run_mesh(mesh, args, missing, busy):
    """All the tools' rows for one input mesh."""
    out_dir = args.out / mesh.name
    out_dir.mkdir(parents=True, exist_ok=True)
    triangles = out_dir / (mesh.name + ".tri.obj")
    write_triangle_obj(*read_mesh(mesh), triangles)
    rows = []
    for tool in args.tools:
        if missing[tool]:
            row = Row(mesh.name, tool, error="not run: " + missing[tool])
        else:
            row = run_tool(tool, mesh, triangles, out_dir, args)
        if busy:
            untime(row, busy)
        progress = cells(row)[:11] + ([f"features.edges {feature_edges(row)}"] if feature_edges(row) else [])
        print("  " + "  ".join(progress) + ("  " + row.error if row.error else ""), file=sys.stderr, flush=True)
        rows.append(row)
    return rows


def header(args, busy, load_start, load_end):
    lines = [f"# ricciquad (automatic cones) vs Instant Meshes and QuadriFlow, N = {args.faces} quads", "",
             f"Load average (1 min) {load_start:.2f} at start, {load_end:.2f} at end; {os.cpu_count()} cores."]
    if args.ricciquad_extra:
        lines.append(f"ricciquad quad extra arguments: `{shlex.join(args.ricciquad_extra)}`.")
    if busy:
        lines.append(f"**Untimed**: {busy} at start (--check-load).")
    lines.append("Definitions and how each tool runs: bench/auto_cones_peers.py's docstring.")
    return "\n".join(lines) + "\n\n"


def main():
    args = parse_args()
    load_start = os.getloadavg()[0]
    busy = busy_reason() if args.check_load else None
    if busy:
        print(f"warning: {busy}: not timing (rows are marked untimed)", file=sys.stderr)
    missing = {tool: missing_tool(tool, args) for tool in args.tools}
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    for mesh in mesh_paths(args):
        print(mesh.name, file=sys.stderr, flush=True)
        rows += run_mesh(mesh, args, missing, busy)
    text = header(args, busy, load_start, os.getloadavg()[0]) + markdown(rows) + "\n"
    (args.out / "results.md").write_text(text)
    (args.out / "results.json").write_text(json.dumps([asdict(r) for r in rows], indent=2) + "\n")
    print(text, end="")


if __name__ == "__main__":
    main()
