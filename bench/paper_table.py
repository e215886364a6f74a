#!/usr/bin/env python3
"""The paper's timing table (Chen et al. 2017, Table 1) against `ricciquad quad`.

Runs the release CLI once per experiment row (examples/), reads the per-stage seconds from its
report and prints a Markdown table with the paper's time and the ratio paper / ours.
Usage: bench/paper_table.py [--binary build/ricciquad] [--repeat N]  (the best of N runs is kept)
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# (row, input, cone spec or None, the paper's vertex count and milliseconds)
ROWS = [
    ("rect-holes-1", "examples/rect-holes-1.json", None, 10529, 30936),
    ("rect-holes-2", "examples/rect-holes-2.json", None, 10675, 40753),
    ("rect-holes-4", "examples/rect-holes-4.json", None, 10641, 24510),
    ("rect-holes-12", "examples/rect-holes-12.json", None, 10668, 18733),
    ("eight-4", "examples/eight.obj", "examples/eight-4.cones.json", 16000, 14988),
    ("eight-8", "examples/eight.obj", "examples/eight-8.cones.json", 16000, 12427),
]
STAGES = ["load", "conformal", "seamless", "skeleton", "quantize", "extract", "metrics"]


def run(binary, source, cones, workdir):
    report = os.path.join(workdir, "report.json")
    command = [binary, "quad", source, "-o", os.path.join(workdir, "quad.obj"), "--report", report, "-q"]
    if cones:
        command += ["--cones", cones]
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    if done.returncode != 0:
        return None, done.stderr.strip().splitlines()[-1] if done.stderr.strip() else f"exit {done.returncode}"
    with open(report) as f:
        return json.load(f), None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "ricciquad"))
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args()
    header = ["experiment", "vertices", "quads"] + STAGES + ["total", "paper", "paper / ours"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    with tempfile.TemporaryDirectory() as workdir:
        for name, source, cones, _, paper_ms in ROWS:
            best, error = None, None
            for _ in range(max(1, args.repeat)):
                report, error = run(args.binary, source, cones, workdir)
                if report is None:
                    break
                if best is None or report["seconds"]["total"] < best["seconds"]["total"]:
                    best = report
            if best is None:
                print(f"| {name} | | | " + " | ".join("" for _ in STAGES) + f" | failed: {error} | {paper_ms} ms | |")
                continue
            seconds = best["seconds"]
            other = seconds["total"] - sum(seconds.get(s, 0) for s in STAGES)
            cells = [name, str(best["input"]["vertices"]), str(best["quad_mesh"]["faces"])]
            cells += [f"{1000 * seconds.get(s, 0):.0f}" for s in STAGES]
            total_ms = 1000 * seconds["total"]
            cells += [f"{total_ms:.0f} ms", f"{paper_ms} ms", f"{paper_ms / total_ms:.1f}×"]
            print("| " + " | ".join(cells) + " |", flush=True)
            if other > 0.05 * seconds["total"]:
                print(f"<!-- {name}: {1000 * other:.0f} ms in stages not listed (cones, cut, layout, holonomy) -->")
    return 0


if __name__ == "__main__":
    sys.exit(main())
