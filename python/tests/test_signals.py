"""A signal to a Python run behaves as the CLI's: the run stops at a tick with complete rows and its
summary, and the process ends as the signal asks."""
import json
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import CLI, WALK

SCRIPT = """
import sys, hydroleg
try:
    hydroleg.run(sys.argv[1], out=sys.argv[2])
except KeyboardInterrupt as e:
    print("interrupted at", e.run.summary["duration_s"], "rows", len(e.run.trajectory["time"]), flush=True)
    raise
"""


def wait_for_rows(csv, rows=500, timeout=60):
    end = time.time() + timeout
    while time.time() < end:
        if os.path.exists(csv) and os.path.getsize(csv) > rows * 3000:
            return
        time.sleep(0.05)
    raise AssertionError(f"{csv} did not grow")


def check_kept(out, rows_seen=None):
    summary = json.load(open(os.path.join(out, "summary.json")))
    assert summary["interrupted"] is True and summary["duration_s"] < 15.5
    lines = open(os.path.join(out, "trajectory.csv")).read().split("\n")
    assert lines[-1] == ""  # ends on a whole row
    width = lines[0].count(",")
    assert all(line.count(",") == width for line in lines[1:-1])
    assert len(lines) - 2 == summary["csv_rows"]
    if rows_seen is not None:
        assert rows_seen == summary["csv_rows"]
    return summary


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_stops_a_python_run_as_it_stops_the_cli(tmp_path, sig):
    env = dict(os.environ)
    py_out, cli_out = str(tmp_path / "py"), str(tmp_path / "cli")
    p = subprocess.Popen([sys.executable, "-c", SCRIPT, WALK, py_out], env=env, stdout=subprocess.PIPE, text=True)
    wait_for_rows(os.path.join(py_out, "trajectory.csv"))
    p.send_signal(sig)
    stdout, _ = p.communicate(timeout=60)
    c = subprocess.Popen([CLI, "run", WALK, "--no-render", "--quiet", "--out", cli_out], stdout=subprocess.DEVNULL)
    wait_for_rows(os.path.join(cli_out, "trajectory.csv"))
    c.send_signal(sig)
    c.wait(timeout=60)
    assert c.returncode == 128 + sig  # the CLI: 130 / 143
    assert p.returncode in (-sig, 128 + sig)  # Python ends by the same signal (the shell shows 130 / 143)
    check_kept(cli_out)
    if sig == signal.SIGINT:
        seen = stdout.split()
        assert seen[0] == "interrupted"
        check_kept(py_out, rows_seen=int(seen[-1]))
    else:
        check_kept(py_out)
