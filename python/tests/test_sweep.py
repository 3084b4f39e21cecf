"""hydroleg.sweep gives the cells `hydroleg sweep` writes."""
import json
import os
import subprocess

import hydroleg
from conftest import CLI, SIDE


def test_the_same_cells_as_the_cli(tmp_path):
    fixed = os.path.join(os.path.dirname(SIDE), "side_to_side_fixed.yaml")
    py = hydroleg.sweep([SIDE, fixed], set={"motion.frequency_hz": [0.3, 0.5]}, duration=3, threads=2)
    subprocess.run([CLI, "sweep", SIDE, fixed, "--set", "motion.frequency_hz=0.3,0.5", "--duration", "3",
                    "--out", str(tmp_path)], check=True, stdout=subprocess.DEVNULL)
    cli = json.load(open(tmp_path / "sweep.json"))["cells"]
    assert len(py) == len(cli) == 4
    for a, b in zip(py, cli):
        a.pop("real_time_factor"), b.pop("real_time_factor")
        assert a == b
    assert [c["set"]["motion.frequency_hz"] for c in py] == [0.3, 0.5, 0.3, 0.5]


def test_a_range_and_kept_runs(tmp_path):
    cells = hydroleg.sweep(SIDE, set={"motion.peak_to_peak_m": "0.08:0.12:2"}, duration=2, keep_runs=tmp_path)
    assert [c["set"]["motion.peak_to_peak_m"] for c in cells] == [0.08, 0.12]
    run = hydroleg.load_run(sorted((tmp_path / "runs").iterdir())[1])  # runs/1: a whole run folder
    assert run.summary["worst_max_abs_error_rad"] == cells[1]["worst_max_abs_error_rad"]
