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


def test_a_monte_carlo_sweep_carries_the_cli_s_statistics(tmp_path):
    # eight samples of side to side with the actuators' c scaled, short: the cells and the
    # monte_carlo block (fall rate, Wilson interval, percentiles, what the falls follow) equal
    # the CLI's sweep.json for the same seed; a plain sweep has none
    vary = {"plant.actuator_c_scale": "uniform:0.6:1.4"}
    py = hydroleg.sweep(SIDE, samples=8, seed=3, vary=vary, duration=3, threads=2)
    subprocess.run([CLI, "sweep", SIDE, "--samples", "8", "--seed", "3", "--vary", "plant.actuator_c_scale=uniform:0.6:1.4",
                    "--duration", "3", "--out", str(tmp_path)], check=True, stdout=subprocess.DEVNULL)
    cli = json.load(open(tmp_path / "sweep.json"))
    assert isinstance(py, list) and len(py) == 8
    assert py.monte_carlo is not None
    (mc,) = py.monte_carlo["scenarios"]
    (want,) = cli["monte_carlo"]["scenarios"]
    assert mc["samples"] == want["samples"] == 8
    assert mc["falls"] == want["falls"]
    assert mc["fall_rate_wilson95"] == want["fall_rate_wilson95"]
    assert mc["worst_max_abs_error_rad"] == want["worst_max_abs_error_rad"]
    assert mc["falls_follow"] == want["falls_follow"]
    assert py.monte_carlo["seed"] == cli["monte_carlo"]["seed"] == 3
    assert hydroleg.sweep(SIDE, set={"motion.frequency_hz": [0.5]}, duration=2).monte_carlo is None
