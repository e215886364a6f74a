"""The finite-element outputs of a planar domain, read back by meshio (docs/formats.md)."""
import os

import meshio
import numpy as np
import pytest

import ricciquad as rq
from conftest import EXAMPLES


@pytest.fixture(scope="module")
def two_holes():
    return rq.quad(rq.load(os.path.join(EXAMPLES, "rect-holes-2.json")), faces=2000)


def boundary_edge_count(Q):
    edges = np.sort(np.stack([Q, np.roll(Q, -1, axis=1)], axis=2).reshape(-1, 2), axis=1)
    _, counts = np.unique(edges, axis=0, return_counts=True)
    return int(np.sum(counts == 1))


def test_msh_has_the_quads_and_one_physical_group_per_loop(two_holes, tmp_path):
    path = tmp_path / "part.msh"
    rq.write_mesh(path, two_holes.V, two_holes.Q)
    mesh = meshio.read(path)
    quads = sum(len(block.data) for block in mesh.cells if block.type == "quad")
    lines = sum(len(block.data) for block in mesh.cells if block.type == "line")
    assert quads == len(two_holes.Q)
    assert lines == boundary_edge_count(two_holes.Q)
    assert len(mesh.points) == len(two_holes.V)
    names = set(mesh.field_data)
    assert {"outer", "hole_1", "hole_2", "domain"} <= names
    assert mesh.field_data["domain"][1] == 2 and mesh.field_data["outer"][1] == 1


def test_vtu_has_the_quads_and_boundary_ids(two_holes, tmp_path):
    path = tmp_path / "part.vtu"
    rq.write_mesh(path, two_holes.V, two_holes.Q)
    mesh = meshio.read(path)
    quads = [block for block in mesh.cells if block.type == "quad"]
    assert sum(len(block.data) for block in quads) == len(two_holes.Q)
    np.testing.assert_array_equal(np.concatenate([b.data for b in quads]), two_holes.Q)
    ids = np.concatenate(mesh.cell_data["boundary_id"])
    assert set(np.unique(ids)) == {0, 1, 2, 3}
    assert int(np.sum(ids == 0)) == len(two_holes.Q)


def test_inp_has_plane_stress_quads_and_named_sets(two_holes, tmp_path):
    path = tmp_path / "part.inp"
    rq.write_mesh(path, two_holes.V, two_holes.Q)
    mesh = meshio.read(path)
    assert sum(len(block.data) for block in mesh.cells if block.type == "quad") == len(two_holes.Q)
    assert {"outer", "hole_1", "hole_2"} <= {name.lower() for name in mesh.point_sets}
    cell_sets = {name.lower() for name in mesh.cell_sets}
    assert {"domain", "outer", "hole_1", "hole_2"} <= cell_sets
    with open(path) as f:
        assert "CPS4" in f.read()
