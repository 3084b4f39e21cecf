"""A run from Python against `hydroleg run --no-render` of the same scenario, alternating (docs/python.md).

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench-python.py [SCENARIO] [PAIRS]

Each pair times the CLI as a process (start-up, model load, run, files) and then
hydroleg.run(..., out=DIR) inside this process (the same work but the start-up), and reads
each run's own integration time (summary.json's wall_time_s). Prints the medians and ratios.
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import hydroleg

root = os.path.join(os.path.dirname(hydroleg.DEFAULT_MODEL), "..")
scenario = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "scenarios", "walking_ground.yaml")
pairs = int(sys.argv[2]) if len(sys.argv) > 2 else 7
cli = os.environ.get("HYDROLEG") or os.path.join(root, "build", "hydroleg")
rows = {"cli": [], "py": [], "cli_sim": [], "py_sim": []}
with tempfile.TemporaryDirectory() as tmp:
    hydroleg.run(scenario)  # warm the module and the file cache
    for k in range(pairs):
        out = os.path.join(tmp, f"cli{k}")
        t0 = time.perf_counter()
        subprocess.run([cli, "run", scenario, "--no-render", "--quiet", "--out", out], check=True, stdout=subprocess.DEVNULL)
        rows["cli"].append(time.perf_counter() - t0)
        rows["cli_sim"].append(json.load(open(os.path.join(out, "summary.json")))["wall_time_s"])
        out = os.path.join(tmp, f"py{k}")
        t0 = time.perf_counter()
        r = hydroleg.run(scenario, out=out)
        rows["py"].append(time.perf_counter() - t0)
        rows["py_sim"].append(r.summary["wall_time_s"])
m = {k: statistics.median(v) for k, v in rows.items()}
print(f"{os.path.basename(scenario)}, {pairs} alternating pairs, medians:")
print(f"  whole:       CLI process {m['cli']:.3f} s, Python run() {m['py']:.3f} s: ratio {m['py'] / m['cli']:.3f}")
print(f"  integration: CLI {m['cli_sim']:.3f} s, Python {m['py_sim']:.3f} s: ratio {m['py_sim'] / m['cli_sim']:.3f}")
