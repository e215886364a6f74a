#!/usr/bin/env python3
"""ricciquad against Gmsh's own quad meshers on the paper's rectangle with two holes, at one quad count.

Usage:
  bench/gmsh_peers.py [--spec examples/rect-holes-2.json] [--quads 10000] [--repeat 3]
                      [--tools ricciquad,gmsh-qqs,gmsh-blossom] [--out bench/out/gmsh_peers]

Run it with any Python 3 (3.8 or later, nothing else needed): it creates bench/.peers/gmsh-venv
(git-ignored) and pip-installs gmsh==4.15.2 there when either is missing, then re-executes itself
with that venv's Python; the product's .venv is not touched. ricciquad must already be built
(build/ricciquad). It prints a Markdown table on stdout and writes it, with every number, to
OUT/results.md and OUT/results.json; the meshes stay in OUT.

The tools (all on the geometry read from the spec: its outer polygon minus its holes):
- ricciquad: `build/ricciquad quad SPEC -o OUT.obj --report R.json --faces N -q` (the spec's cones;
  the Gmsh peers place their singularities themselves and ignore them).
- gmsh-qqs: Gmsh's quasi-structured quad mesher, Mesh.Algorithm = 11, its companion options at
  Gmsh 4.15's defaults (read back and printed): Mesh.QuadqsSizemapMethod = 3 (sizes from the
  background triangulation, here uniform h), Mesh.QuadqsTopologyOptimizationMethods = 0 (all
  topology optimisations). It needs no Mesh.RecombineAll and makes only quads.
- gmsh-blossom: Frontal-Delaunay for quads (Mesh.Algorithm = 8), Mesh.RecombineAll = 1,
  Mesh.RecombinationAlgorithm = 3 (Blossom full-quad: Gmsh meshes coarser, recombines with
  Blossom and subdivides, so the mesh is all quads without Mesh.SubdivisionAlgorithm).
Gmsh builds the geometry with its OpenCASCADE kernel: a plane surface bounded by the outer polygon,
minus a disk (occ.addDisk) or polygon surface per hole (occ.cut). Its mesh size is uniform,
Mesh.MeshSizeMin = Mesh.MeshSizeMax = h; every other option is Gmsh's default (restored before
each run, so nothing leaks from one peer to the next; General.NumThreads = 1).

Matching the quad count N (--quads): the first size comes from the domain's area A, h = sqrt(A/N)
for Blossom, 2·sqrt(A/N) for the quasi-structured mesher (it subdivides every quad into 4 at the
end), and N itself for ricciquad's --faces; then at most two measured, untimed re-runs correct
it (h·sqrt(quads/N), --faces·N/quads) until the count is within --tolerance (3%). The measured run
closest to N is kept; a count off by more than 10% is flagged in the table.

Every run of every tool is a fresh process, so each pays its own first-call costs alike: for
Gmsh a `python -c` under the venv's Python that imports gmsh and this module, builds the
geometry, meshes it and writes the mesh as .msh (as ricciquad's CLI writes its OBJ and report).
Timing, wall clock, best of --repeat runs, after the calibration runs:
- in-call s (startup excluded): Gmsh: gmsh.model.mesh.generate(2), timed inside that process
  (recombination, subdivision, smoothing and the quasi-structured optimisations are all inside
  it); no interpreter start, import, geometry or file output. ricciquad: its report's
  seconds.total, which includes reading the spec and triangulating the domain (with Gmsh) but not
  process startup or writing the output.
- process s (startup included): the whole process, start to exit, for all three.
- ratios are the tool's time divided by ricciquad's in the same column: above 1 is slower.
The mesh measured is the last timed run's (Gmsh's .msh, read back in this process). The
quasi-structured mesher's count can differ by a few quads from run to run; the row says so.
The 1-minute load average is printed at start and at end, next to the table: the machine has 2
cores and other work may run, so compare only runs made at low load.

Definitions, computed by the same code for all three from the output meshes (Gmsh's through
gmsh.model.mesh.getNodes/getElements, ricciquad's from its OBJ); unreferenced vertices are ignored:
- quads, vertices: 4-node faces, and vertices used by a face. all-quad: no face of another kind.
- corners: vertices of the spec's polygons (outer and polygon holes) where the boundary turns
  (interior angle differs from 180° by more than 1°); here the rectangle's 4 corners, circles have
  none. The mesh vertex at each corner (nearest, within 1e-6 of the diagonal) is found; its
  valence is shown in "corner val." and it is left out of the singular count, because the regular
  valence there depends on the mesher's choice (2 if the corner is kept as a quad corner; ricciquad
  with "corners": "none", as this spec asks, puts it on a straight side, valence 3).
- singular = interior vertices of valence (number of edges) ≠ 4 plus boundary vertices (on an edge
  with one face) other than corners of valence ≠ 3; shown as "total (interior + boundary)".
- scaled Jacobian of a planar quad: the minimum over its 4 corners of the z-component of the cross
  product of the unit vectors along its two edges at that corner (next × previous, faces in their
  stored order, the whole mesh flipped first if its total signed area is negative): 1 for a
  rectangle, ≤ 0 for an inverted or degenerate corner. min and mean are over the quads.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time
import venv
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BENCH = ROOT / "bench"
VENV = BENCH / ".peers" / "gmsh-venv"
GMSH_REQUIREMENT = "gmsh==4.15.2"
GMSH_VERSION = GMSH_REQUIREMENT.split("==")[1]
TOOLS = ("ricciquad", "gmsh-qqs", "gmsh-blossom")
FLAG_OFF = 0.10          # a count off by more than this fraction of N is flagged
MAX_CALIBRATION_RUNS = 3  # the first estimate and at most two corrections
QUAD, TRIANGLE = 3, 2     # Gmsh element types

# Gmsh options set per peer (Mesh.MeshSizeMin/Max are set per run from the calibrated h); all
# others keep Gmsh's defaults (gmsh.option.restoreDefaults before each run).
GMSH_PEERS = {
    "gmsh-qqs": {"Mesh.Algorithm": 11},
    "gmsh-blossom": {"Mesh.Algorithm": 8, "Mesh.RecombineAll": 1, "Mesh.RecombinationAlgorithm": 3},
}
# Default options that matter to a peer, read back from Gmsh after its runs and reported.
GMSH_DEFAULTS_SHOWN = {
    "gmsh-qqs": ["Mesh.QuadqsSizemapMethod", "Mesh.QuadqsTopologyOptimizationMethods",
                 "Mesh.QuadqsRemeshingBoldness", "Mesh.QuadqsScalingOnTriangulation", "General.NumThreads"],
    "gmsh-blossom": ["Mesh.SubdivisionAlgorithm", "Mesh.Smoothing", "General.NumThreads"],
}
# First size h = factor·sqrt(A/N): the quasi-structured mesher's quads come out about h/2 on a
# side (its pipeline ends with a midpoint subdivision), so it starts at 2·sqrt(A/N) (at sqrt(A/N)
# a first calibration run makes 4 N quads and takes minutes); Blossom full-quad does its own
# coarsening and lands near N at sqrt(A/N).
FIRST_SIZE_FACTOR = {"gmsh-qqs": 2.0, "gmsh-blossom": 1.0}

# A Gmsh run, one fresh process: argv = spec, peer, h, output .msh; prints a JSON line (gmsh_process_child).
GMSH_PROCESS_CHILD = (
    "import sys; sys.path.insert(0, %r); import gmsh_peers; gmsh_peers.gmsh_process_child(*sys.argv[1:])"
    % str(BENCH))


def load1():
    """The 1-minute load average."""
    return os.getloadavg()[0]


# ---------------------------------------------------------------- the venv with gmsh

class SetupError(Exception):
    """The venv could not be created or gmsh could not be installed in it."""


def venv_python():
    """The venv's interpreter (it may not exist yet)."""
    return VENV / "bin" / "python"


def installed_gmsh_version(python):
    """The gmsh distribution's version in that Python, or None if it has none (or cannot run)."""
    probe = subprocess.run([str(python), "-c", "import importlib.metadata as m; print(m.version('gmsh'))"],
                           capture_output=True, text=True)
    return probe.stdout.strip() if probe.returncode == 0 else None


def tail(text, lines=15):
    """The last lines of a tool's output, for an error message."""
    return "\n".join(text.strip().splitlines()[-lines:])


def ensure_gmsh_venv():
    """Creates VENV and installs GMSH_REQUIREMENT in it when missing; returns its Python. Idempotent."""
    python = venv_python()
    if not python.exists():
        print(f"gmsh_peers: creating {VENV}", file=sys.stderr, flush=True)
        try:
            venv.EnvBuilder(with_pip=True, clear=True).create(VENV)
        except Exception as error:  # venv raises CalledProcessError, OSError, ... depending on the step
            raise SetupError(f"cannot create the venv {VENV}: {error}\n(is Python's venv/ensurepip "
                             "available? on Debian: apt-get install python3-venv)") from error
        if not python.exists():
            raise SetupError(f"created {VENV} but it has no {python}")
    if installed_gmsh_version(python) != GMSH_VERSION:
        print(f"gmsh_peers: pip install {GMSH_REQUIREMENT} into {VENV}", file=sys.stderr, flush=True)
        pip = subprocess.run([str(python), "-m", "pip", "install", "--disable-pip-version-check", "-q",
                              GMSH_REQUIREMENT], capture_output=True, text=True)
        if pip.returncode != 0:
            raise SetupError(f"pip could not install {GMSH_REQUIREMENT} into {VENV} (exit {pip.returncode}; "
                             f"delete {VENV} to have it created anew):\n" + tail(pip.stderr + pip.stdout))
        found = installed_gmsh_version(python)
        if found != GMSH_VERSION:
            raise SetupError(f"after pip install, {python} has gmsh {found}, not {GMSH_VERSION}")
    return python


def in_gmsh_venv():
    """Whether this interpreter is the venv's (then the script does the work, else it bootstraps)."""
    return Path(sys.prefix).resolve() == VENV.resolve()


def reexec_in_venv():
    """Makes sure of the venv, then replaces this process by the same script under the venv's Python."""
    parse_args()  # --help and bad arguments answer here, before any venv work
    print(f"load average (1 min) at script start: {load1():.2f}", file=sys.stderr, flush=True)
    try:
        python = ensure_gmsh_venv()
    except SetupError as error:
        sys.exit(f"gmsh_peers: {error}")
    os.execv(str(python), [str(python), str(Path(__file__).resolve())] + sys.argv[1:])


# ---------------------------------------------------------------- the geometry

def read_spec(path):
    """The spec's outer polygon and holes, as read from its JSON (docs/formats.md, planar domain)."""
    spec = json.loads(Path(path).read_text())
    try:
        outer = [tuple(map(float, p)) for p in spec["outer"]["polygon"]]
    except (KeyError, TypeError) as error:
        raise ValueError(f"{path}: no outer polygon") from error
    holes = []
    for hole in spec.get("holes", []):
        if "circle" in hole:
            c = hole["circle"]
            holes.append(("circle", (float(c["center"][0]), float(c["center"][1])), float(c["radius"])))
        elif "polygon" in hole:
            holes.append(("polygon", [tuple(map(float, p)) for p in hole["polygon"]]))
        else:
            raise ValueError(f"{path}: a hole that is neither a circle nor a polygon: {hole}")
    return outer, holes


def signed_area(points):
    """Shoelace area, positive for a counter-clockwise polygon."""
    return sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1])) / 2


def polygon_area(points):
    """Unsigned area."""
    return abs(signed_area(points))


def domain_area(outer, holes):
    """The outer polygon's area less the holes'."""
    return polygon_area(outer) - sum(math.pi * h[2] ** 2 if h[0] == "circle" else polygon_area(h[1])
                                     for h in holes)


def polygon_corners(points, tolerance_degrees=1.0):
    """The polygon's vertices where the boundary turns, with their interior angles in degrees."""
    orientation = 1.0 if signed_area(points) > 0 else -1.0
    corners = []
    for i, (x, y) in enumerate(points):
        (px, py), (nx, ny) = points[i - 1], points[(i + 1) % len(points)]
        turn = math.atan2((x - px) * (ny - y) - (y - py) * (nx - x), (x - px) * (nx - x) + (y - py) * (ny - y))
        interior = 180.0 - math.degrees(turn) * orientation
        if abs(interior - 180.0) > tolerance_degrees:
            corners.append(((x, y), interior))
    return corners


def spec_corners(outer, holes):
    """Every corner of the domain's boundary (outer polygon and polygon holes); circles have none."""
    corners = [c for c, _ in polygon_corners(outer)]
    for hole in holes:
        if hole[0] == "polygon":
            corners += [c for c, _ in polygon_corners(hole[1])]
    return corners


def gmsh_polygon_surface(occ, points):
    """An OCC plane surface bounded by the polygon."""
    tags = [occ.addPoint(x, y, 0) for x, y in points]
    lines = [occ.addLine(tags[i], tags[(i + 1) % len(tags)]) for i in range(len(tags))]
    return occ.addPlaneSurface([occ.addCurveLoop(lines)])


def build_gmsh_geometry(gmsh, outer, holes):
    """The domain in a new Gmsh model: the outer polygon's surface minus each hole (OCC cut)."""
    gmsh.clear()
    gmsh.model.add("domain")
    occ = gmsh.model.occ
    surface = gmsh_polygon_surface(occ, outer)
    tools = []
    for hole in holes:
        if hole[0] == "circle":
            (cx, cy), r = hole[1], hole[2]
            tools.append(occ.addDisk(cx, cy, 0, r, r))
        else:
            tools.append(gmsh_polygon_surface(occ, hole[1]))
    if tools:
        occ.cut([(2, surface)], [(2, t) for t in tools])
    occ.synchronize()


def set_gmsh_options(gmsh, peer, h):
    """Gmsh's default options (nothing left from another peer's run), then the peer's and size h."""
    gmsh.option.restoreDefaults()
    gmsh.option.setNumber("General.Terminal", 0)
    for name, value in GMSH_PEERS[peer].items():
        gmsh.option.setNumber(name, value)
    gmsh.option.setNumber("Mesh.MeshSizeMin", h)
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)


def gmsh_quad_count(gmsh):
    """Quads in the current model's mesh."""
    element_tags, _ = gmsh.model.mesh.getElementsByType(QUAD)
    return len(element_tags)


def gmsh_process_child(spec, peer, h, output):
    """The body of a Gmsh run (a fresh `python -c` child): geometry, generate(2) timed, .msh file.

    Prints one JSON line: the seconds of generate(2), the quad count, the defaults that matter to
    the peer as Gmsh had them, and Gmsh's warnings and errors; exits 1 if generate(2) fails.
    """
    import gmsh
    gmsh.initialize(readConfigFiles=False)
    set_gmsh_options(gmsh, peer, float(h))
    build_gmsh_geometry(gmsh, *read_spec(spec))
    gmsh.logger.start()
    start = time.perf_counter()
    try:
        gmsh.model.mesh.generate(2)
    except Exception as error:
        said = [m for m in gmsh.logger.get() if m.startswith(("Error", "Warning"))][-5:]
        sys.exit(f"generate(2) failed: {error}; Gmsh said: " + " | ".join(said))
    seconds = time.perf_counter() - start
    said = [m for m in gmsh.logger.get() if m.startswith(("Error", "Warning"))]
    gmsh.write(output)
    print(json.dumps({"seconds": seconds, "quads": gmsh_quad_count(gmsh), "warnings": said[-5:],
                      "defaults": {n: gmsh.option.getNumber(n) for n in GMSH_DEFAULTS_SHOWN[peer]}}))
    gmsh.finalize()


# ---------------------------------------------------------------- mesh measures

def orient_counterclockwise(vertices, faces):
    """The faces, all reversed if the mesh's total signed area is negative."""
    area = sum(signed_area([vertices[i] for i in f]) for f in faces)
    return faces if area >= 0 else [f[::-1] for f in faces]


def scaled_jacobian(points):
    """Min over the quad's corners of (unit next edge) × (unit previous edge), z-component."""
    worst = 1.0
    for i, (x, y) in enumerate(points):
        (nx, ny), (px, py) = points[(i + 1) % 4], points[i - 1]
        ax, ay, bx, by = nx - x, ny - y, px - x, py - y
        lengths = math.hypot(ax, ay) * math.hypot(bx, by)
        worst = min(worst, (ax * by - ay * bx) / lengths if lengths > 0 else 0.0)
    return worst


def valences_and_boundary(faces):
    """Per vertex: number of distinct edges, and whether it lies on an edge with a single face."""
    edge_faces = Counter(tuple(sorted((f[i], f[(i + 1) % len(f)]))) for f in faces for i in range(len(f)))
    valence, boundary = Counter(), set()
    for (a, b), count in edge_faces.items():
        valence[a] += 1
        valence[b] += 1
        if count == 1:
            boundary.update((a, b))
    return valence, boundary


def nearest_vertex(vertices, point, used):
    """The used vertex nearest to point, and its distance."""
    best = min(used, key=lambda i: (vertices[i][0] - point[0]) ** 2 + (vertices[i][1] - point[1]) ** 2)
    return best, math.dist(vertices[best], point)


def measure(vertices, faces, corners, diagonal):
    """The table's mesh numbers for one output mesh (vertices: (x, y) pairs; faces: index lists)."""
    faces = orient_counterclockwise(vertices, [list(f) for f in faces])
    quads = [f for f in faces if len(f) == 4]
    valence, boundary = valences_and_boundary(faces)
    used = set(valence)
    corner_vertices, corner_valences = set(), []
    for point in corners:
        index, distance = nearest_vertex(vertices, point, used)
        if distance > 1e-6 * diagonal:
            corner_valences.append("missing")
        else:
            corner_vertices.add(index)
            corner_valences.append(str(valence[index]))
    interior = sum(1 for v in used if v not in boundary and valence[v] != 4)
    on_boundary = sum(1 for v in boundary if v not in corner_vertices and valence[v] != 3)
    jacobians = [scaled_jacobian([vertices[i] for i in q]) for q in quads]
    return {"quads": len(quads), "vertices": len(used), "non_quads": len(faces) - len(quads),
            "non_quad_kinds": dict(Counter(len(f) for f in faces if len(f) != 4)),
            "singular_interior": interior, "singular_boundary": on_boundary,
            "corner_valences": corner_valences,
            "min_sj": min(jacobians) if jacobians else None,
            "mean_sj": sum(jacobians) / len(jacobians) if jacobians else None,
            "inverted": sum(1 for j in jacobians if j <= 0)}


def gmsh_mesh(gmsh):
    """The current 2D mesh as (x, y) vertices and faces of 0-based indices (triangles and quads)."""
    tags, coords, _ = gmsh.model.mesh.getNodes()
    coords = list(coords)
    index = {int(t): i for i, t in enumerate(tags)}
    vertices = [(coords[3 * i], coords[3 * i + 1]) for i in range(len(tags))]
    faces = []
    types, _, node_tags = gmsh.model.mesh.getElements(dim=2)
    for kind, nodes in zip(types, node_tags):
        n = {QUAD: 4, TRIANGLE: 3}.get(int(kind))
        if n is None:
            raise RuntimeError(f"Gmsh made 2D elements of type {kind} (not linear triangles or quads)")
        nodes = [index[int(t)] for t in nodes]
        faces += [nodes[k:k + n] for k in range(0, len(nodes), n)]
    return vertices, faces


def read_obj(path):
    """(x, y) vertices and 0-based faces of an OBJ."""
    vertices, faces = [], []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if parts and parts[0] == "v":
                vertices.append((float(parts[1]), float(parts[2])))
            elif parts and parts[0] == "f":
                faces.append([int(p.split("/")[0]) - 1 for p in parts[1:]])
    return vertices, faces


# ---------------------------------------------------------------- running the tools

def timed_process(command):
    """(wall seconds, CompletedProcess) of one whole process."""
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    return time.perf_counter() - start, done


def failure_text(done):
    """Exit code and last line of output of a failed process."""
    lines = [l for l in (done.stderr + "\n" + done.stdout).splitlines() if l.strip()]
    return f"exit {done.returncode}: " + (lines[-1].strip() if lines else "no output")


def calibrate(run, start, correct, target, tolerance):
    """Measured (untimed) runs from `start`, corrected by `correct(value, quads)`, closest kept.

    run(value) returns the quad count (or raises); returns (best value, its count, the trail).
    """
    trail, value = [], start
    for _ in range(MAX_CALIBRATION_RUNS):
        quads = run(value)
        trail.append((value, quads))
        if quads and abs(quads / target - 1) <= tolerance:
            break
        value = correct(value, quads)
    best = min(trail, key=lambda vq: abs(vq[1] - target))
    return best[0], best[1], trail


def gmsh_run(spec, peer, h, output):
    """One fresh Gmsh process at size h: (its wall seconds, the child's JSON line as a dict)."""
    seconds, done = timed_process([sys.executable, "-c", GMSH_PROCESS_CHILD, str(spec), peer, repr(h),
                                   str(output)])
    if done.returncode != 0:
        raise RuntimeError(f"Gmsh run at h = {h:.5f} failed, " + failure_text(done))
    return seconds, json.loads(done.stdout.strip().splitlines()[-1])


def read_gmsh_mesh(gmsh, path):
    """The mesh of a .msh file, exported through gmsh.model.mesh.getNodes/getElements."""
    gmsh.clear()
    gmsh.open(str(path))
    return gmsh_mesh(gmsh)


def run_gmsh_peer(gmsh, peer, outer, holes, args, out_dir):
    """The row for one Gmsh peer: calibration, timed runs (fresh processes), measures of the last mesh."""
    row = {"tool": peer, "options": dict(GMSH_PEERS[peer])}
    output = out_dir / f"{peer}.msh"
    try:
        first = FIRST_SIZE_FACTOR[peer] * math.sqrt(domain_area(outer, holes) / args.quads)
        h, _, trail = calibrate(lambda h: gmsh_run(args.spec, peer, h, output)[1]["quads"], first,
                                lambda h, q: h * math.sqrt(q / args.quads) if q else h / 2,
                                args.quads, args.tolerance)
        row.update(size=h, calibration=[{"h": v, "quads": q} for v, q in trail])
        runs = [gmsh_run(args.spec, peer, h, output) for _ in range(args.repeat)]
        row["process"] = min(wall for wall, _ in runs)
        row["in_call"] = min(child["seconds"] for _, child in runs)
        row["warnings"], row["defaults"] = runs[-1][1]["warnings"], runs[-1][1]["defaults"]
        row["measures"] = measure(*read_gmsh_mesh(gmsh, output), spec_corners(outer, holes), args.diagonal)
        counts = sorted({child["quads"] for _, child in runs} | {q for v, q in trail if v == h})
        if len(counts) > 1:
            row.setdefault("notes", []).append(f"runs at this h made {counts} quads (last one measured)")
    except Exception as error:
        row["error"] = str(error)
    return row


def ricciquad_run(args, faces, out_dir):
    """One ricciquad CLI run: (wall seconds, report dict, OBJ path); raises on failure."""
    output, report = out_dir / "ricciquad.obj", out_dir / "ricciquad.report.json"
    report.unlink(missing_ok=True)
    seconds, done = timed_process([str(args.ricciquad), "quad", str(args.spec), "-o", str(output),
                                   "--report", str(report), "--faces", str(faces), "-q"])
    if done.returncode != 0 or not report.exists():
        raise RuntimeError("ricciquad failed, " + failure_text(done))
    return seconds, json.loads(report.read_text()), output


def run_ricciquad(args, outer, holes, out_dir):
    """The row for ricciquad: --faces calibration, timed CLI runs, measures of its OBJ."""
    row = {"tool": "ricciquad"}
    try:
        count = lambda faces: ricciquad_run(args, faces, out_dir)[1]["quad_mesh"]["faces"]
        faces, _, trail = calibrate(count, args.quads, lambda n, q: max(1, round(n * args.quads / q)) if q else n * 2,
                                    args.quads, args.tolerance)
        row.update(faces_option=faces, calibration=[{"faces": v, "quads": q} for v, q in trail])
        runs = [ricciquad_run(args, faces, out_dir) for _ in range(args.repeat)]
        row["process"] = min(s for s, _, _ in runs)
        row["in_call"] = min(r["seconds"]["total"] for _, r, _ in runs)
        row["measures"] = measure(*read_obj(runs[-1][2]), spec_corners(outer, holes), args.diagonal)
        reported = runs[-1][1]["quad_mesh"]
        if reported.get("faces") != row["measures"]["quads"]:
            row.setdefault("notes", []).append(f"report says {reported.get('faces')} quads")
    except Exception as error:
        row["error"] = str(error)
    return row


# ---------------------------------------------------------------- the table

COLUMNS = ["tool", "quads", "vertices", "all-quad", "singular (int + bnd)", "corner val.", "min SJ", "mean SJ",
           "in-call s", "process s", "in-call ratio", "process ratio", "note"]


def ratio(row, reference, key):
    """The row's time over ricciquad's in the same column, as text ("" when either is missing)."""
    if reference is None or row.get(key) is None or reference.get(key) in (None, 0):
        return ""
    return f"{row[key] / reference[key]:.2f}"


def row_cells(row, reference, target):
    """The table cells of one row (a failed tool shows its error in the note)."""
    if "error" in row:
        return [row["tool"]] + [""] * (len(COLUMNS) - 2) + [row["error"]]
    m = row["measures"]
    notes = list(row.get("notes", []))
    if abs(m["quads"] / target - 1) > FLAG_OFF:
        notes.insert(0, f"quad count off N by more than {FLAG_OFF:.0%}")
    if m["inverted"]:
        notes.append(f"{m['inverted']} inverted quads")
    all_quad = "yes" if m["non_quads"] == 0 else "no (" + ", ".join(
        f"{n} {k}-gons" for k, n in sorted(m["non_quad_kinds"].items())) + ")"
    singular = f"{m['singular_interior'] + m['singular_boundary']} ({m['singular_interior']} + {m['singular_boundary']})"
    fmt = lambda v, spec: "" if v is None else format(v, spec)
    return [row["tool"], str(m["quads"]), str(m["vertices"]), all_quad, singular, " ".join(m["corner_valences"]),
            fmt(m["min_sj"], ".3f"), fmt(m["mean_sj"], ".4f"), fmt(row.get("in_call"), ".3f"),
            fmt(row.get("process"), ".3f"), ratio(row, reference, "in_call"), ratio(row, reference, "process"),
            "; ".join(notes)]


def markdown(rows, target):
    """The Markdown table of all rows, ratios against ricciquad's row."""
    reference = next((r for r in rows if r["tool"] == "ricciquad" and "error" not in r), None)
    lines = ["| " + " | ".join(COLUMNS) + " |", "|" + "---|" * len(COLUMNS)]
    lines += ["| " + " | ".join(c.replace("|", "\\|") for c in row_cells(r, reference, target)) + " |" for r in rows]
    return "\n".join(lines)


def settings(rows):
    """One line per tool: the size or --faces it ran at, with the calibration trail."""
    lines = []
    for row in rows:
        if "faces_option" in row:
            trail = ", ".join(f"{c['faces']} → {c['quads']}" for c in row["calibration"])
            lines.append(f"- ricciquad: --faces {row['faces_option']} (calibration --faces → quads: {trail})")
        elif "size" in row:
            trail = ", ".join(f"{c['h']:.5f} → {c['quads']}" for c in row["calibration"])
            options = ", ".join(f"{k} = {v}" for k, v in row["options"].items())
            defaults = ", ".join(f"{k} = {v:g}" for k, v in row.get("defaults", {}).items())
            lines.append(f"- {row['tool']}: {options}, Mesh.MeshSizeMin = Mesh.MeshSizeMax = h = {row['size']:.5f} "
                         f"(calibration h → quads: {trail}); Gmsh defaults kept: {defaults}")
            if row.get("warnings"):
                lines.append(f"  - Gmsh warnings: {' | '.join(row['warnings'])}")
    return "\n".join(lines)


def report(args, rows, load_start, load_end, gmsh_version):
    """The whole Markdown output: load averages, table, column notes, settings."""
    return "\n".join([
        f"# ricciquad vs Gmsh {gmsh_version} quad meshers: {args.spec.name}, N = {args.quads} quads",
        "",
        f"Load average (1 min): {load_start:.2f} at start, {load_end:.2f} at end; {os.cpu_count()} cores; "
        f"best of {args.repeat} runs.",
        "",
        markdown(rows, args.quads),
        "",
        "in-call s (startup excluded): Gmsh's generate(2), timed inside its process / ricciquad's report "
        "seconds.total; process s (startup included): the whole process, every run a fresh one (Gmsh: a "
        "`python -c` that imports gmsh, builds the geometry, meshes and writes .msh). Ratios: time / "
        "ricciquad's. Singular excludes the corners (their valences are shown). Definitions: "
        "bench/gmsh_peers.py's docstring.",
        "",
        settings(rows),
        "",
    ])


# ---------------------------------------------------------------- main

def parse_args():
    """The command line, checked (also in the bootstrap, so errors come before any install)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, default=ROOT / "examples" / "rect-holes-2.json",
                        help="planar domain spec (JSON) with its cones (default: examples/rect-holes-2.json)")
    parser.add_argument("--quads", type=int, default=10000, help="target quad count N (default 10000)")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs per tool, best kept (default 3)")
    parser.add_argument("--tolerance", type=float, default=0.03,
                        help="calibration stops when the count is within this fraction of N (default 0.03)")
    parser.add_argument("--tools", default=",".join(TOOLS), help="comma-separated subset of " + ",".join(TOOLS))
    parser.add_argument("--ricciquad", type=Path, default=ROOT / "build" / "ricciquad")
    parser.add_argument("--out", type=Path, default=BENCH / "out" / "gmsh_peers")
    args = parser.parse_args()
    args.tools = [t.strip() for t in args.tools.split(",") if t.strip()]
    if set(args.tools) - set(TOOLS):
        parser.error(f"unknown tools {sorted(set(args.tools) - set(TOOLS))}; choose from {', '.join(TOOLS)}")
    if args.quads < 1 or args.repeat < 1:
        parser.error("--quads and --repeat must be positive")
    if "ricciquad" in args.tools and not args.ricciquad.exists():
        parser.error(f"{args.ricciquad} is not built")
    args.spec = args.spec.resolve()
    return args


def main():
    """In the venv: run the tools, print the report and write OUT/results.md and .json."""
    args = parse_args()
    import gmsh
    outer, holes = read_spec(args.spec)
    xs, ys = [p[0] for p in outer], [p[1] for p in outer]
    args.diagonal = math.hypot(max(xs) - min(xs), max(ys) - min(ys))
    args.out.mkdir(parents=True, exist_ok=True)
    load_start = load1()
    print(f"load average (1 min) at start of the runs: {load_start:.2f}", file=sys.stderr, flush=True)
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    rows = []
    for tool in args.tools:
        print(f"gmsh_peers: {tool} ...", file=sys.stderr, flush=True)
        if tool == "ricciquad":
            rows.append(run_ricciquad(args, outer, holes, args.out))
        else:
            rows.append(run_gmsh_peer(gmsh, tool, outer, holes, args, args.out))
    gmsh_version = gmsh.option.getString("General.Version")
    gmsh.finalize()
    text = report(args, rows, load_start, load1(), gmsh_version)
    (args.out / "results.md").write_text(text)
    (args.out / "results.json").write_text(json.dumps(rows, indent=2) + "\n")
    print(text, end="")


if __name__ == "__main__":
    if in_gmsh_venv():
        main()
    else:
        reexec_in_venv()
