"""hydroleg.load_scenario: the strict loader, with overrides; InputError's file, line and key."""
import os

import pytest

import hydroleg
from conftest import SIDE


def test_overrides_change_the_scenario():
    sc = hydroleg.load_scenario(SIDE, {"duration_s": 4.5, "output.replay_hz": 0})
    assert sc.duration_s == 4.5 and sc.replay_hz == 0 and sc.name == "side_to_side_switching"
    assert hydroleg.load_scenario(SIDE).duration_s == 10


def test_a_bad_value_in_the_file_names_file_line_and_key(tmp_path):
    text = open(SIDE).read().splitlines()
    line = next(i for i, t in enumerate(text) if t.startswith("duration_s:"))
    text[line] = "duration_s: -1"
    model = next(i for i, t in enumerate(text) if t.startswith("model:"))
    text[model] = "model: " + os.path.normpath(os.path.join(os.path.dirname(SIDE), text[model].split()[1]))
    bad = tmp_path / "bad.yaml"
    bad.write_text("\n".join(text) + "\n")
    with pytest.raises(hydroleg.InputError) as e:
        hydroleg.load_scenario(bad)
    err = e.value
    assert isinstance(err, ValueError)
    assert (err.file, err.line, err.key) == (str(bad), line + 1, "duration_s")
    assert err.column == 13 and err.message
    assert str(err).startswith(f"{bad}:{line + 1}:13: duration_s: ")


def test_a_bad_override_names_the_file_and_key_but_no_line():
    with pytest.raises(hydroleg.InputError) as e:
        hydroleg.load_scenario(SIDE, {"motion.frequency_hz": "fast"})
    assert (e.value.file, e.value.line, e.value.key) == (SIDE, None, "motion.frequency_hz")
    with pytest.raises(hydroleg.InputError) as e:
        hydroleg.load_scenario(SIDE, {"motion.no_such_key": 1})
    assert e.value.file == SIDE and "no_such_key" in str(e.value)


def test_a_missing_file():
    with pytest.raises(hydroleg.InputError, match="cannot open"):
        hydroleg.load_scenario("/nonexistent/x.yaml")
