"""Controllers written in Python (hydroleg.run(..., controller=obj)) through the C++ seam: eq. (5)
in numpy against the built-in controller's trajectory, the readings handed over, and how a
controller's failure ends a run."""
import json

import numpy as np
import pytest

import hydroleg
import hydroleg.controllers
from conftest import SIDE, WALK

NAMES = hydroleg.joint_names()


class Eq5(hydroleg.controllers.Eq5):
    """The package's eq. (5), its gains scaled (1.0: as the built-in controller)."""

    def __init__(self, scale=1.0):
        super().__init__()
        self.scale = scale

    def start(self, info):
        assert info["joint_names"] == NAMES
        super().start(info)
        assert self.gains.shape == (14, 3, 4)
        self.gains = self.gains * self.scale


def worst_angle_difference(a, b):
    return max(float(np.max(np.abs(a.trajectory[n + "_pos"] - b.trajectory[n + "_pos"]))) for n in NAMES)


def test_eq5_in_numpy_reproduces_the_built_in_controller_to_1e_9_rad():
    """Side to side with gain switching: the blends cross, so the scheduler's blends reach the
    Python controller; a controller 5 % off in every gain is far outside the tolerance."""
    builtin = hydroleg.run(SIDE, duration=3)
    mine = hydroleg.run(SIDE, duration=3, controller=Eq5())
    assert worst_angle_difference(builtin, mine) <= 1e-9
    assert np.array_equal(builtin.trajectory["l_blend"], mine.trajectory["l_blend"])
    assert mine.summary["controller_error"] is None and not mine.fell
    off = hydroleg.run(SIDE, duration=3, controller=Eq5(scale=1.05))
    assert worst_angle_difference(builtin, off) > 1e-6


def test_the_readings_are_one_object_of_read_only_views_for_the_whole_run():
    seen = []

    class Probe(Eq5):
        def step(self, t, r):
            seen.append((t, r.tick, id(r), id(r.angle), r.angle.flags.writeable, r.angle[3], r.zmp_valid))
            return super().step(t, r)

    run = hydroleg.run(SIDE, duration=1.6, controller=Probe())
    assert len(seen) == 1600  # one call a control tick (1 kHz)
    assert [s[1] for s in seen] == list(range(1600))
    assert len({s[2] for s in seen}) == 1 and len({s[3] for s in seen}) == 1  # no new objects a tick
    assert not any(s[4] for s in seen)
    assert seen[1][0] == pytest.approx(1e-3)
    # the reading at tick k is the angle the sensor gave then: the CSV's row k (ideal sensors)
    assert np.array_equal([s[5] for s in seen], run.trajectory[NAMES[3] + "_pos"])
    assert all(s[6] for s in seen)  # standing on the ground: the sole sensors give a ZMP


def test_an_exception_in_step_ends_the_run_at_that_tick_and_reaches_the_caller(tmp_path):
    class Fails(Eq5):
        def step(self, t, r):
            if r.tick == 500:
                raise ZeroDivisionError("the controller's own bug")
            return super().step(t, r)

    with pytest.raises(ZeroDivisionError, match="the controller's own bug") as e:
        hydroleg.run(SIDE, duration=3, controller=Fails(), out=tmp_path / "run")
    run = e.value.run
    assert "tick 500" in run.summary["controller_error"] and "ZeroDivisionError" in run.summary["controller_error"]
    assert run.summary["duration_s"] == pytest.approx(0.5, abs=2e-3)
    assert len(run.trajectory["time"]) == 500  # the ticks before it, whole
    on_disk = hydroleg.load_run(tmp_path / "run")  # the files are kept, as after an interrupt
    assert len(on_disk.trajectory["time"]) == 500
    assert json.loads((tmp_path / "run" / "summary.json").read_text())["controller_error"] == run.summary["controller_error"]


@pytest.mark.parametrize("answer, message", [
    (lambda r: np.zeros(13), r"tick 7 \(t = 0.007000 s\): the controller's step returned \(13,\)"),
    (lambda r: "open", r"tick 7 .*returned"),
    (lambda r: np.where(np.arange(14) == 2, np.nan, 0.0), r"tick 7 .*valve command for l_hip_pitch is nan"),
])
def test_a_wrong_answer_is_input_error_naming_the_tick(answer, message):
    class Wrong(Eq5):
        def step(self, t, r):
            return answer(r) if r.tick == 7 else super().step(t, r)

    with pytest.raises(hydroleg.InputError, match=message):
        hydroleg.run(SIDE, duration=1.6, controller=Wrong())


def test_the_plan_s_feed_forward_reaches_a_controller_that_asks_for_it():
    got = []

    class Planned(Eq5):
        wants_plan = True

        def step(self, t, r):
            got.append((r.planned, float(np.max(np.abs(r.plan_torque)))))
            return super().step(t, r)

    hydroleg.run(WALK, duration=2.0, controller=Planned())
    assert any(p for p, _ in got) and max(m for _, m in got) > 10  # the stance leg's N·m
    assert hydroleg.run(SIDE, duration=1.6, controller=Eq5()).summary["controller_error"] is None


def test_an_object_without_step_is_input_error():
    with pytest.raises(hydroleg.InputError, match="no step"):
        hydroleg.run(SIDE, duration=1.6, controller=object())
