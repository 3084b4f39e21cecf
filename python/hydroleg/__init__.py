"""hydroleg from Python: run scenarios, read results as numpy arrays, script studies.

The simulation is hydroleg's C++ core (Simbody), the same code the ``hydroleg`` command runs.
A run releases the GIL while it integrates, so runs in Python threads go in parallel.

>>> import hydroleg
>>> sc = hydroleg.load_scenario("scenarios/side_to_side_switching.yaml", {"motion.frequency_hz": 0.4})
>>> run = hydroleg.run(sc, duration=6.0)
>>> run.summary["worst_max_abs_error_rad"], run.trajectory["l_knee_pitch_pos"].shape
"""
from __future__ import annotations

import json
import math
import os
import signal as _signal
import tempfile
from collections import namedtuple
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Union

import numpy as np

from . import _hydroleg
from ._hydroleg import Scenario

__all__ = [
    "InputError", "Scenario", "Run", "load_scenario", "run", "load_run", "sweep", "SweepCells",
    "lqr", "dlqr", "LqrResult", "solve_qp", "QpResult", "torque_rate", "zmp_from_wrenches", "preview_gains", "PreviewGains",
    "model", "joint_names", "DEFAULT_MODEL", "Env", "Box", "controllers",
]

from ._paths import SOURCE_DIR

#: The robot model the shipped scenarios use, in the source tree this module was built from.
DEFAULT_MODEL = os.path.join(SOURCE_DIR, "models", "hydroleg_humanoid.yaml")

InputError = _hydroleg.InputError
InputError.__doc__ = """Bad input: a scenario or model file, a key, a value, a run folder.

Its text is the CLI's (``FILE:LINE:COLUMN: KEY: message``); ``file``, ``line``, ``column`` and
``key`` give its parts (``line`` and ``column`` are None where the input has no place in a file,
such as an override), ``message`` the rest."""

for _name in ("file", "line", "column", "key", "message"):
    setattr(InputError, _name, None)  # the C++ error sets its own; one raised here sets what it knows


def _input_error(message: str, file: Optional[str] = None, line: Optional[int] = None,
                 column: Optional[int] = None) -> InputError:
    """An InputError raised by the package itself, with its parts, in the C++ one's form."""
    where = "".join([file or "", f":{line}" if line else "", f":{column}" if line and column else ""])
    err = InputError(f"{where}: {message}" if file else message)
    err.file, err.line, err.column, err.message = file, line, column, message
    return err


class Run:
    """A finished run: ``trajectory`` (numpy arrays by CSV column name), ``summary`` (the dict of
    summary.json), and its verdicts ``fell``, ``interrupted``, ``diverged``."""

    def __init__(self, trajectory: Dict[str, np.ndarray], summary: Dict[str, Any], out: Optional[str] = None):
        self.trajectory = trajectory
        self.summary = summary
        self.out = out

    @property
    def fell(self) -> bool:
        return bool(self.summary.get("fell"))

    @property
    def interrupted(self) -> bool:
        return bool(self.summary.get("interrupted"))

    @property
    def diverged(self) -> bool:
        return bool(self.summary.get("diverged"))

    @property
    def columns(self) -> List[str]:
        """The trajectory's column names, in the CSV's order."""
        return list(self.trajectory)

    def to_pandas(self):
        """The trajectory as a pandas DataFrame indexed by time (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:  # pragma: no cover - depends on the machine
            raise ImportError("Run.to_pandas needs pandas (apt-get install python3-pandas)") from e
        return pd.DataFrame(self.trajectory).set_index("time", drop=False)

    def __repr__(self) -> str:
        s = self.summary
        verdict = "fell" if self.fell else "diverged" if self.diverged else "interrupted" if self.interrupted else "ran"
        return (f"<hydroleg.Run {s.get('scenario')}: {verdict} {s.get('duration_s', 0):.2f} s, "
                f"{len(self.trajectory.get('time', []))} rows, worst max {s.get('worst_max_abs_error_rad')}>")


def _yaml_value(v: Any) -> str:
    """A Python value as the YAML text `sweep --set` takes."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, (int, np.integer)):
        return str(int(v))
    if isinstance(v, (float, np.floating)):
        if not math.isfinite(v):
            raise ValueError(f"not a finite number: {v}")
        return repr(float(v))  # the shortest text that reads back to the same double
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_yaml_value(x) for x in v) + "]"
    raise TypeError(f"cannot write {type(v).__name__} as a scenario value")


def load_scenario(path: Union[str, os.PathLike], overrides: Optional[Mapping[str, Any]] = None) -> Scenario:
    """The scenario file, checked by the same strict loader as ``hydroleg run``, with keys
    overridden by dotted path (``{"motion.frequency_hz": 0.4}``, as ``sweep --set``). Raises
    :class:`InputError` naming the file, line and key."""
    kv = [(k, _yaml_value(v)) for k, v in (overrides or {}).items()]
    return _hydroleg.load_scenario(os.fspath(path), kv)


def _scenario(s: Union[Scenario, str, os.PathLike]) -> Scenario:
    return s if isinstance(s, Scenario) else load_scenario(s)


def run(scenario: Union[Scenario, str, os.PathLike], duration: Optional[float] = None, render: bool = False,
        out: Optional[Union[str, os.PathLike]] = None, controller: Any = None) -> Run:
    """Runs a scenario in process and returns its :class:`Run`.

    ``duration`` overrides the file's (settle included); ``render`` draws frames (needs ``out``);
    ``out`` writes what ``hydroleg run --out`` writes (trajectory.csv, summary.json, the replay's
    record, frames). The arrays hold the run's doubles; the CSV has them to nine digits.
    Ctrl-C stops the run at its next tick and raises KeyboardInterrupt, whose ``run`` attribute is
    the run so far (its folder keeps complete CSV rows and a summary with ``"interrupted": true``,
    as ``hydroleg run`` keeps them); SIGTERM stops it likewise, then ends the process as Python's
    own handler would.

    ``controller``: an object whose ``step(t, readings)`` returns the 14 valve commands [D/A
    units, before saturation] at each control tick, in place of the scenario's ``controller.type``
    (docs/python.md). It sees the sensors' readings only (``readings.angle``, ``.rate``,
    ``.torque``, the motion's ``.target``, the scheduler's ``.blend``, the plan's ``.plan_torque``
    and ``.plan_rate``, and ``.tick``, ``.zmp_valid``, ``.zmp_y``, ``.zmp_D``); an optional
    ``start(info)`` gets the gain rows first. An exception it raises ends the run at that tick and
    is raised here, its ``run`` attribute the run so far (files kept as after an interrupt); a
    wrong shape or a non-finite command is an :class:`InputError` naming the tick.
    """
    sc = _scenario(scenario)
    if render and out is None:
        raise _input_error("render=True needs out= (the frames are files)")
    target = os.fspath(out) if out is not None else None
    summary_json, header, columns, sig, write_error, raised = _hydroleg.run(sc, duration, render, target, controller)
    result = Run(dict(zip(header, columns)), json.loads(summary_json), target)
    if raised is not None:
        raised.run = result
        raise raised
    if sig == _signal.SIGINT:
        # a plain KeyboardInterrupt, so an uncaught one ends Python by SIGINT (exit 130) as the CLI
        stop = KeyboardInterrupt(f"run interrupted at t = {result.summary.get('duration_s', float('nan')):.3f} s")
        stop.run = result
        raise stop
    if sig == _signal.SIGTERM:
        os.kill(os.getpid(), _signal.SIGTERM)  # Python's own handler again: the process ends as asked
    if write_error:
        raise OSError(write_error)
    return result


def load_run(directory: Union[str, os.PathLike]) -> Run:
    """A finished run's folder (``hydroleg run``'s or ``run(out=...)``'s) as a :class:`Run`: the
    arrays from trajectory.csv (nine digits) or trajectory.h5 (full precision; ``output.format:
    hdf5``), the summary from summary.json."""
    d = os.fspath(directory)
    summ = os.path.join(d, "summary.json")
    has_traj = any(os.path.isfile(os.path.join(d, f)) for f in ("trajectory.csv", "trajectory.h5"))
    if not has_traj and not os.path.isfile(summ):
        raise _input_error("no run here (no trajectory.csv, trajectory.h5 or summary.json)", d)
    if not os.path.isfile(summ):
        raise _input_error("missing (the run did not finish writing it)", summ)
    header, columns = _hydroleg.read_run_table(d, "trajectory")
    try:
        with open(summ) as f:
            summary = json.load(f)
    except json.JSONDecodeError as e:
        raise _input_error(f"not JSON ({e.msg})", summ, e.lineno, e.colno) from None
    return Run(dict(zip(header, columns)), summary, d)


def sweep(scenarios: Union[str, os.PathLike, Sequence[Union[str, os.PathLike]]],
          set: Optional[Mapping[str, Union[Iterable[Any], str]]] = None, threads: Optional[int] = None,
          duration: Optional[float] = None, samples: int = 0, seed: int = 1, vary: Optional[Mapping[str, str]] = None,
          keep_runs: Optional[Union[str, os.PathLike]] = None) -> "SweepCells":
    """Every scenario at every combination of the keys' values (``set={"motion.frequency_hz":
    [0.3, 0.5]}``, or a ``"START:STOP:N"`` string), run in process on ``threads`` threads (default:
    every core), as ``hydroleg sweep``: the cells of its sweep.json, as a list of dicts. ``samples``,
    ``seed`` and ``vary`` (``{"plant.mass_scale": "normal:1:0.05"}``) make it a Monte Carlo
    sweep, whose statistics (sweep.json's ``monte_carlo`` block: the fall rate and its Wilson
    interval, percentiles, what the falls follow) are the list's ``monte_carlo``;
    ``keep_runs=DIR`` keeps each cell's run in DIR/runs/NNNN."""
    paths = [os.fspath(scenarios)] if isinstance(scenarios, (str, os.PathLike)) else [os.fspath(s) for s in scenarios]
    sets = []
    for key, values in (set or {}).items():
        if isinstance(values, str):
            sets.append(f"{key}={values}")
        else:
            sets.append(f"{key}=" + ",".join(_yaml_value(v) for v in values))
    varied = [f"{k}={v}" for k, v in (vary or {}).items()]
    n = threads if threads is not None else (os.cpu_count() or 1)
    with tempfile.TemporaryDirectory(prefix="hydroleg_sweep_") as cells:
        text = _hydroleg.sweep(paths, sets, os.path.join(cells, "cells"), int(n), duration, int(samples), int(seed),
                               varied, os.fspath(keep_runs) if keep_runs is not None else "")
    j = json.loads(text)
    return SweepCells(j["cells"], j.get("monte_carlo"))


class SweepCells(list):
    """A sweep's cells (a list of dicts, as sweep.json's ``cells``), and for a Monte Carlo sweep
    its ``monte_carlo`` block (None otherwise)."""

    def __init__(self, cells: Iterable[Dict[str, Any]], monte_carlo: Optional[Dict[str, Any]] = None):
        super().__init__(cells)
        self.monte_carlo = monte_carlo


LqrResult = namedtuple("LqrResult", ["K", "P", "poles", "relative_residual"])
LqrResult.__doc__ = "An LQR design: u = −K x, the Riccati solution P, the closed-loop poles, the residual."


def lqr(A, B, Q, R) -> LqrResult:
    """Continuous-time LQR: the stabilising P of A'P + PA − PBR⁻¹B'P + Q = 0 and K = R⁻¹B'P
    (the design of the paper's eq. 5, src/control/lqr.cpp)."""
    return LqrResult(*_hydroleg.lqr(_matrix(A), _matrix(B), _matrix(Q), _matrix(R)))


def dlqr(A, B, Q, R) -> LqrResult:
    """Discrete-time LQR: the stabilising P of A'PA − P − A'PB(R + B'PB)⁻¹B'PA + Q = 0 and
    K = (R + B'PB)⁻¹B'PA (the MIMO controller's design)."""
    return LqrResult(*_hydroleg.dlqr(_matrix(A), _matrix(B), _matrix(Q), _matrix(R)))


QpResult = namedtuple("QpResult", ["status", "x", "lambda_eq", "lambda_in", "cost", "iterations"])
QpResult.__doc__ = ("A QP's answer: status 'solved', 'infeasible' or 'iteration limit', the minimiser, the "
                    "multipliers (H x + g = A_eq' l_eq + A_in' l_in, l_in >= 0), the cost, the active-set steps.")


def solve_qp(H, g, A_eq=None, b_eq=None, A_in=None, b_in=None) -> QpResult:
    """min ½ x'Hx + g'x subject to A_eq x = b_eq and A_in x >= b_in, H positive definite: the dense
    dual active-set solver of the walk's step adjustment (src/control/qp_solver.cpp)."""
    H = _matrix(H)
    n = H.shape[0]
    def rows(A, b):
        if A is None:
            return np.zeros((0, n)), np.zeros(0)
        return np.atleast_2d(np.asarray(A, dtype=float)).reshape(-1, n), np.atleast_1d(np.asarray(b, dtype=float))
    A_eq, b_eq = rows(A_eq, b_eq)
    A_in, b_in = rows(A_in, b_in)
    return QpResult(*_hydroleg.solve_qp(H, np.asarray(g, dtype=float).reshape(n), A_eq, b_eq, A_in, b_in))


def _matrix(M) -> np.ndarray:
    a = np.atleast_2d(np.asarray(M, dtype=float))
    return a


def torque_rate(params: Mapping[str, float], theta, theta_dot, tau, u):
    """The actuator law τ̇ = −C(θ)²·a·θ̇ − b·τ + C(θ)·c·sat(u), C(θ) = arm_c0 + arm_c1·θ, for
    ``params`` with keys a, b, c (and u_max, arm_c0, arm_c1); numpy arrays broadcast. A joint's
    parameters are ``hydroleg.model()["joints"][name]["actuator"]``."""
    return _hydroleg.torque_rate(dict(params), theta, theta_dot, tau, u)


def zmp_from_wrenches(left, right, ground_z: float = 0.0, min_load_N: float = 1.0):
    """The ZMP (centre of pressure of both soles) on the plane z = ground_z, from each sole
    sensor's wrench in world axes: a dict with ``origin``, ``force``, ``moment`` (or a tuple in
    that order). None when the vertical load is under ``min_load_N``."""
    p = _hydroleg.zmp_from_wrenches(left, right, float(ground_z), float(min_load_N))
    return None if p is None else np.asarray(p)


PreviewGains = namedtuple("PreviewGains", ["A", "B", "C", "K", "f", "relative_residual"])
PreviewGains.__doc__ = "Kajita's cart-table model (A, B, C) and its preview controller's gains K and f."


def preview_gains(com_height_m: float, gravity_mps2: float = 9.81, sample_s: float = 0.005, q_error: float = 1.0,
                  r_jerk: float = 1e-6, preview_samples: int = 400) -> PreviewGains:
    """The ZMP preview controller's gains (Kajita et al. 2003) for a cart-table of this height,
    as the walk plans with them (src/control/preview_control.cpp)."""
    return PreviewGains(*_hydroleg.preview_gains(com_height_m, gravity_mps2, sample_s, q_error, r_jerk,
                                                 int(preview_samples)))


def model(path: Optional[Union[str, os.PathLike]] = None) -> Dict[str, Any]:
    """The robot model's numbers as dicts: links (mass, mass centre, inertia), joints (actuator
    a, b, c, gain rows and their sources), LQR weights, feet and contact. ``path``: a model YAML
    (default: the shipped one)."""
    p = os.fspath(path) if path is not None else DEFAULT_MODEL
    return _hydroleg.model(p)


def joint_names() -> List[str]:
    """The 14 joints in hydroleg's order (docs/architecture.md)."""
    return list(_hydroleg.joint_names())


from . import controllers  # noqa: E402 - controllers written in Python (hydroleg.controllers.Eq5)
from .env import Box, Env  # noqa: E402 - a scenario as a Gymnasium-style environment
