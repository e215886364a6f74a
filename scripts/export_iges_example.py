#!/usr/bin/env python3
"""Writes examples/bracket.igs from examples/bracket.step with Gmsh from PyPI.

Debian's Gmsh 4.8, which the product links, has no IGES writer; the `gmsh` wheel on PyPI (4.15)
has OpenCASCADE's. The IGES file is committed, so neither scripts/setup nor scripts/test needs
this. The file's two timestamps are fixed so that a rerun writes the same bytes.

    python3 -m venv /tmp/gmsh-venv && /tmp/gmsh-venv/bin/pip install gmsh
    /tmp/gmsh-venv/bin/python scripts/export_iges_example.py
"""
import os
import re

import gmsh

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SOURCE = os.path.join(ROOT, "examples", "bracket.step")
TARGET = os.path.join(ROOT, "examples", "bracket.igs")

gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.occ.importShapes(SOURCE)
gmsh.model.occ.synchronize()
gmsh.write(TARGET)
gmsh.finalize()
with open(TARGET) as f:
    text = f.read()
# 15H + YYYYMMDD.HHNNSS, the same width, so the fixed-column global section keeps its layout.
text = re.sub(r"15H\d{8}\.\d{6}", "15H20261223.000000", text)
with open(TARGET, "w") as f:
    f.write(text)
print("wrote", TARGET)
