"""hydroleg.run and hydroleg.load_run against the CLI's own files."""
import json
import math
import os
import threading
import time

import numpy as np
import pytest

import hydroleg
from conftest import SIDE, WALK

TIMING = {"wall_time_s", "real_time_factor", "simulation_real_time_factor", "render_wall_time_s"}


def csv_text(path):
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0].split(",")
    cols = list(zip(*[line.split(",") for line in lines[1:]]))
    return header, cols


def nine(x):
    """A double as the CSV writes it: nine significant digits (C's %.9g)."""
    return "%.9g" % x


def test_arrays_equal_the_csv_to_the_last_digit(tmp_path):
    r = hydroleg.run(SIDE, duration=3, out=tmp_path / "py")
    header, cols = csv_text(tmp_path / "py" / "trajectory.csv")
    assert list(r.trajectory) == header
    assert len(r.trajectory["time"]) == 3000 == r.summary["csv_rows"]
    for name, text in zip(header, cols):
        a = r.trajectory[name]
        got = [nine(v) if not math.isnan(v) else "nan" for v in a]
        want = [t.lstrip("-") if t.lstrip("-") == "nan" else t for t in text]
        assert got == want, name


def test_arrays_are_handed_over_without_a_copy():
    r = hydroleg.run(SIDE, duration=1.6)
    a = r.trajectory["l_knee_pitch_pos"]
    assert a.dtype == np.float64 and a.flags["C_CONTIGUOUS"]
    assert not a.flags["OWNDATA"] and a.base is not None  # numpy views the C++ vector's buffer


def test_load_run_of_a_cli_run_equals_run_of_the_same_scenario(cli_run):
    cli = hydroleg.load_run(cli_run)
    py = hydroleg.run(SIDE, duration=3)
    assert list(cli.trajectory) == list(py.trajectory)
    for name, a in py.trajectory.items():
        b = cli.trajectory[name]
        # the CLI's file has nine digits: the run's doubles, rounded so, are its numbers exactly
        rounded = np.array([float(nine(v)) for v in a])
        assert np.array_equal(rounded, b, equal_nan=True), name
    s_cli = {k: v for k, v in cli.summary.items() if k not in TIMING}
    s_py = {k: v for k, v in py.summary.items() if k not in TIMING}
    assert s_cli == s_py
    assert not py.fell and not py.interrupted and not py.diverged


def test_a_run_that_falls_says_so():
    r = hydroleg.run(os.path.join(os.path.dirname(SIDE), "side_to_side_fixed_soft_ground.yaml"))
    assert r.fell and r.summary["fall_time_s"] == pytest.approx(5.84, abs=0.01)
    assert r.trajectory["time"][-1] == pytest.approx(r.summary["fall_time_s"], abs=2e-3)


def test_two_threads_run_at_once_and_agree_with_one_after_the_other():
    def one():
        return hydroleg.run(SIDE, duration=4)

    t0 = time.perf_counter()
    alone = [one(), one()]
    sequential = time.perf_counter() - t0
    spans, results = {}, {}

    def worker(k):
        start = time.perf_counter()
        results[k] = one()
        spans[k] = (start, time.perf_counter())

    threads = [threading.Thread(target=worker, args=(k,)) for k in range(2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    together = time.perf_counter() - t0
    overlap = min(e for _, e in spans.values()) - max(s for s, _ in spans.values())
    shortest = min(e - s for s, e in spans.values())
    assert overlap > 0.5 * shortest, f"the runs overlapped {overlap:.3f} s of {shortest:.3f} s"
    print(f"two 4 s runs: {sequential:.2f} s one after the other, {together:.2f} s in two threads")
    for k in range(2):
        for name, a in alone[k].trajectory.items():
            assert np.array_equal(a, results[k].trajectory[name], equal_nan=True), name


def test_to_pandas():
    pd = pytest.importorskip("pandas")
    r = hydroleg.run(SIDE, duration=1.6)
    df = r.to_pandas()
    assert isinstance(df, pd.DataFrame) and len(df) == 1600 and "l_blend" in df


def test_load_run_bad_input(tmp_path):
    with pytest.raises(hydroleg.InputError, match="no run here"):
        hydroleg.load_run(tmp_path)
    (tmp_path / "summary.json").write_text("{\n  \"fell\": fals\n}\n")
    (tmp_path / "trajectory.csv").write_text("time,a\n0,1\n0.001\n")
    with pytest.raises(hydroleg.InputError) as e:
        hydroleg.load_run(tmp_path)
    assert e.value.file == str(tmp_path / "trajectory.csv") and e.value.line == 3


def test_load_run_of_an_hdf5_run_is_the_run_at_full_precision(tmp_path):
    """output.format: hdf5 — load_run reads trajectory.h5's columns, the run's own doubles, and
    h5py reads the same file without hydroleg (docs/outputs.md's two lines)."""
    sc = hydroleg.load_scenario(SIDE, {"output.format": "hdf5"})
    r = hydroleg.run(sc, duration=2.5, out=tmp_path / "h5")
    assert (tmp_path / "h5" / "trajectory.h5").is_file() and not (tmp_path / "h5" / "trajectory.csv").exists()
    back = hydroleg.load_run(tmp_path / "h5")
    assert list(back.trajectory) == list(r.trajectory)
    for name, a in r.trajectory.items():
        assert np.array_equal(a, back.trajectory[name], equal_nan=True), name  # bit for bit, not nine digits
    assert back.summary["output_format"] == "hdf5" and back.summary["csv_rows"] == 2500
    import h5py  # Debian's python3-h5py (scripts/install-deps.sh): never skipped
    import pandas as pd
    with h5py.File(tmp_path / "h5" / "trajectory.h5", "r") as f:
        df = pd.DataFrame({n: f["trajectory"][n][:] for n in f["trajectory"].attrs["columns"]})
        assert f["trajectory"]["l_knee_pitch_pos"].attrs["unit"] == "rad"
        assert json.loads(f.attrs["summary_json"]) == back.summary
    assert list(df.columns) == list(r.trajectory)
    assert np.array_equal(df["l_knee_pitch_pos"].to_numpy(), r.trajectory["l_knee_pitch_pos"])
