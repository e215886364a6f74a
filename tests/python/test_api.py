"""The Python API against the CLI and against bad arrays (docs/python.md)."""
import os
import threading
import time

import numpy as np
import pytest

import ricciquad as rq
from conftest import EXAMPLES, SHARED_MESHES, run_cli_quad

PAPER_ROWS = [
    ("rect-holes-1.json", None), ("rect-holes-2.json", None), ("rect-holes-4.json", None),
    ("rect-holes-12.json", None), ("eight.obj", "eight-4.cones.json"), ("eight.obj", "eight-8.cones.json"),
]


def assert_same_quads(result, cli_report, cli_obj):
    """Same counts and singularities as the CLI's report, and the very mesh its OBJ holds."""
    ours = result.report["quad_mesh"]
    theirs = cli_report["quad_mesh"]
    for key in ("faces", "vertices", "singularities", "boundary_singularities", "valence_interior",
                "valence_boundary", "inverted"):
        assert ours[key] == theirs[key], key
    V, Q = rq.read_mesh(cli_obj)
    np.testing.assert_array_equal(result.Q, Q)
    np.testing.assert_allclose(result.V, V, rtol=0, atol=1e-12 * np.ptp(V, axis=0).max())
    # The singular vertices are the interior cones and the boundary corners.
    assert len(result.singular) == sum(theirs["singularities"].values()) + sum(theirs["boundary_singularities"].values())


@pytest.mark.parametrize("source,cones", PAPER_ROWS)
def test_paper_rows_match_the_cli(cli, tmp_path, source, cones):
    source_path = os.path.join(EXAMPLES, source)
    cones_path = os.path.join(EXAMPLES, cones) if cones else None
    report = run_cli_quad(cli, source_path, str(tmp_path), cones=cones_path)
    result = rq.quad(rq.load(source_path), cones=cones_path)
    assert_same_quads(result, report, str(tmp_path / "quad.obj"))
    assert result.report["quad_mesh"]["conforming"]


@pytest.mark.parametrize("mesh", ["eight.off", "torus.obj", "3holes.off", "mouth.obj"])
def test_shared_meshes_with_automatic_cones_match_the_cli(cli, tmp_path, mesh):
    path = os.path.join(SHARED_MESHES, mesh)
    report = run_cli_quad(cli, path, str(tmp_path), faces=1000)
    V, F = rq.read_mesh(path)
    result = rq.quad(V, F, faces=1000)
    assert_same_quads(result, report, str(tmp_path / "quad.obj"))


def eight():
    return rq.read_mesh(os.path.join(SHARED_MESHES, "eight.off"))


def test_dtypes_and_memory_orders_give_the_same_quads():
    V, F = eight()
    reference = rq.quad(V, F, faces=400)
    for V2, F2 in [(V, F.astype(np.int64)), (np.asfortranarray(V), np.asfortranarray(F)), (V.tolist(), F.tolist())]:
        other = rq.quad(V2, F2, faces=400)
        np.testing.assert_array_equal(other.Q, reference.Q)
        np.testing.assert_array_equal(other.V, reference.V)
    # float32 positions are widened exactly: the same quads as the widened array passed directly.
    V32 = V.astype(np.float32)
    narrow, widened = rq.quad(V32, F, faces=400), rq.quad(V32.astype(np.float64), F, faces=400)
    np.testing.assert_array_equal(narrow.Q, widened.Q)
    np.testing.assert_array_equal(narrow.V, widened.V)


@pytest.mark.parametrize("make,message", [
    (lambda V, F: (V[:, :2], F), "n×3"),
    (lambda V, F: (V, F[:, :2]), "k ≥ 3"),
    (lambda V, F: (V, F + len(V)), "outside [0, 315)"),
    (lambda V, F: (V, -F - 1), "outside [0, 315)"),
    (lambda V, F: (V, F.astype(np.float64)), "integers"),
    (lambda V, F: (np.where(np.arange(len(V))[:, None] == 7, np.nan, V), F), "vertex 7 has a NaN"),
    (lambda V, F: (V.astype(str), F), "real numbers"),
    (lambda V, F: (V, np.vstack([F, F[:1]])), "edge"),
])
def test_bad_arrays_raise_input_error_with_the_message(make, message):
    V, F = make(*eight())
    with pytest.raises(rq.InputError, match=message.replace("[", r"\[").replace(")", r"\)")):
        rq.quad(V, F, faces=200)


def test_a_non_manifold_mesh_is_refused_with_the_validators_message():
    V, F = rq.read_mesh(os.path.join(SHARED_MESHES, "cow_nonmanifold.obj"))
    with pytest.raises(rq.InputError, match="non-manifold"):
        rq.quad(V, F)


def test_options_are_checked():
    V, F = eight()
    for kwargs in [dict(faces=10, size=0.1), dict(faces=0), dict(faces=2.5), dict(size=-1.0), dict(size=float("nan")),
                   dict(align="normal"), dict(max_spread=0), dict(cones=3), dict(features=0),
                   dict(features=180), dict(features="35"), dict(features=True), dict(features=float("nan"))]:
        with pytest.raises(rq.InputError):
            rq.quad(V, F, **kwargs)
    with pytest.raises(rq.InputError, match="faces F are missing"):
        rq.quad(V)
    with pytest.raises(rq.InputError, match="layout"):
        rq.flatten(V, F, layout="conformal")


def test_errors_are_one_hierarchy_named_in_the_package():
    assert issubclass(rq.InputError, rq.Error) and issubclass(rq.NumericalError, rq.Error)
    assert issubclass(rq.Error, RuntimeError)
    assert rq.InputError.__module__ == "ricciquad"


def test_the_gil_is_released_while_the_pipeline_runs():
    V, F = rq.read_mesh(os.path.join(SHARED_MESHES, "bunny.off"))
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    counter = threading.Thread(target=count)
    counter.start()
    start = time.perf_counter()
    rq.quad(V, F, faces=3000)
    end = time.perf_counter()
    stop.set()
    counter.join()
    middle = [t for t in ticks if start + 0.25 * (end - start) < t < end - 0.25 * (end - start)]
    # The counter ticks every millisecond or so while it can run; holding the GIL would starve it.
    assert end - start > 0.2
    assert len(middle) > 0.1 * 1000 * 0.5 * (end - start)


def test_progress_lines_arrive_and_a_failing_callback_stops_the_run():
    V, F = eight()
    lines = []
    rq.quad(V, F, faces=200, progress=lines.append)
    assert any("ricci" in line.lower() or "flow" in line.lower() for line in lines), lines

    def fail(line):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        rq.quad(V, F, faces=200, progress=fail)


def test_automatic_cones_fed_back_give_the_same_quads():
    V, F = eight()
    spec = rq.cones(V, F, faces=400)
    assert len(spec["cones"]) == 8 and all(c["valence"] == 5 for c in spec["cones"])
    automatic = rq.quad(V, F, faces=400)
    given = rq.quad(V, F, cones=spec, faces=400)
    assert given.report["quad_mesh"]["singularities"] == automatic.report["quad_mesh"]["singularities"]
    assert given.report["cones_source"] == "python"


def box():
    """A box [-1, 1]^3 with 4x4 squares per side, two triangles each."""
    index, V, F = {}, [], []
    def vertex(p):
        if p not in index:
            index[p] = len(V)
            V.append([2.0 * c / 4 - 1 for c in p])
        return index[p]
    for axis in range(3):
        for side in (0, 4):
            a1, a2 = (axis + 1) % 3, (axis + 2) % 3
            for i in range(4):
                for j in range(4):
                    def at(s, t):
                        c = [0, 0, 0]
                        c[axis], c[a1], c[a2] = side, (s if side else t), (t if side else s)
                        return vertex(tuple(c))
                    p00, p10, p01, p11 = at(i, j), at(i + 1, j), at(i, j + 1), at(i + 1, j + 1)
                    F += [[p00, p10, p11], [p00, p11, p01]]
    return np.array(V), np.array(F, dtype=np.int32)


def test_features_put_the_boxs_edges_on_quad_edges_and_reach_the_cone_spec():
    V, F = box()
    q = rq.quad(V, F, features=35)
    assert q.report["features"]["edges"] == 48
    assert q.report["quad_mesh"]["singularities"] == {"3": 8}
    assert q.report["quad_mesh"]["inverted"] == 0
    assert rq.flatten(V, F, features=None).report["features"]["edges"] == 0
    spec = rq.cones(V, F, features=35)
    assert len(spec["features"]) == 48
    assert rq.flatten(V, F, cones=spec).report["features"]["edges"] == 48


def test_flatten_gives_per_corner_uv_with_the_requested_cones():
    V, F = eight()
    flat = rq.flatten(V, F, cones=os.path.join(EXAMPLES, "eight-8.cones.json"))
    assert flat.uv.shape == (3 * len(flat.F), 2) and np.all(np.isfinite(flat.uv))
    assert len(flat.report["cones"]) == 8


def test_domains_from_a_dict_carry_their_cones():
    spec = {"outer": {"polygon": [[0, 0], [3, 0], [3, 1], [0, 1]]}, "holes": [{"circle": {"center": [1.5, 0.5], "radius": 0.25}}],
            "target_vertices": 600}
    domain = rq.domain(spec)
    assert domain.from_domain and domain.V.shape[1] == 3 and np.all(domain.V[:, 2] == 0)
    result = rq.quad(domain, faces=300)
    assert result.report["quad_mesh"]["conforming"] and result.report["quad_mesh"]["boundary_loops"] == 2
    with pytest.raises(rq.InputError, match="unknown key"):
        rq.domain({"outer": {"polygon": [[0, 0], [1, 0], [1, 1]]}, "vertices": 5})


def test_info_reports_findings_without_raising():
    V, F = rq.read_mesh(os.path.join(SHARED_MESHES, "cow_nonmanifold.obj"))
    report = rq.info(V, F)
    assert report["valid"] is False and report["findings"]
    good = rq.info(*eight())
    assert good["valid"] and good["genus"] == 2


def test_mixed_polygons_read_and_validate():
    V = np.array([[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 1, 0], [1, 1, 0], [2, 1, 0], [1.5, 1.5, 0]], dtype=float)
    faces = [[0, 1, 4, 3], [1, 2, 5, 4], [4, 5, 6]]
    report = rq.info(V, faces)
    assert report["valid"] and report["faces"] == 5    # counted after triangulation, as the CLI does
    assert any("triangulated 2 quads" in finding["message"] for finding in report["findings"])
    # Polygons go through the same validation as files: the two quads become four triangles.
    flat_input = rq._core.load_arrays(V, *rq._arrays.face_arrays(faces, len(V)))
    assert flat_input.F.shape == (5, 3)


def test_write_and_read_round_trip(tmp_path):
    V, F = eight()
    result = rq.quad(V, F, faces=300)
    for extension in ("obj", "off", "ply"):
        path = tmp_path / f"q.{extension}"
        rq.write_mesh(path, result.V, result.Q)
        V2, Q2 = rq.read_mesh(path)
        np.testing.assert_array_equal(Q2, result.Q)
        np.testing.assert_allclose(V2, result.V, rtol=0, atol=1e-15)
    with pytest.raises(rq.InputError):
        rq.write_mesh(tmp_path / "q.xyz", result.V, result.Q)
    assert not (tmp_path / "q.xyz").exists()
    with pytest.raises(rq.InputError, match="m×3 or m×4"):
        rq.write_mesh(tmp_path / "q.obj", result.V, result.Q[:, :2])


def test_the_package_ships_type_stubs():
    folder = os.path.dirname(rq.__file__)
    assert os.path.exists(os.path.join(folder, "_core.pyi"))
    assert os.path.exists(os.path.join(folder, "py.typed"))
    with open(os.path.join(folder, "_core.pyi")) as f:
        stubs = f.read()
    for name in ("def quad(", "def flatten(", "class Input", "class InputError"):
        assert name in stubs, name


def test_what_the_reader_skips_comes_as_a_python_warning(tmp_path):
    path = tmp_path / "tri.obj"
    path.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nxyz 1 2 3\nf 1 2 3\n")
    with pytest.warns(UserWarning, match="ignored unknown OBJ record"):
        V, F = rq.read_mesh(path)
    assert V.shape == (3, 3) and F.tolist() == [[0, 1, 2]]
