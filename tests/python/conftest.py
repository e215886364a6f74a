"""Paths the Python tests share: the repository, the shared meshes and the CLI they compare against."""
import os
import subprocess
import json

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SHARED_MESHES = os.path.join(os.path.dirname(ROOT), "shared", "data", "meshes")
EXAMPLES = os.path.join(ROOT, "examples")
CLI = os.environ.get("RICCIQUAD_CLI", os.path.join(ROOT, "build", "ricciquad"))


@pytest.fixture(scope="session")
def cli():
    """The release CLI built by scripts/setup; the comparisons need it, so its absence fails."""
    assert os.access(CLI, os.X_OK), f"{CLI} is missing: run scripts/setup"
    return CLI


def run_cli_quad(cli, source, workdir, cones=None, faces=None):
    """Runs `ricciquad quad` and returns its JSON report."""
    report = os.path.join(workdir, "report.json")
    command = [cli, "quad", source, "-o", os.path.join(workdir, "quad.obj"), "--report", report, "-q"]
    if cones:
        command += ["--cones", cones]
    if faces:
        command += ["--faces", str(faces)]
    done = subprocess.run(command, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    with open(report) as f:
        return json.load(f)
