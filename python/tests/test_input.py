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


def test_the_parts_are_the_cpp_error_s_own_not_its_text_read_back(tmp_path):
    """A folder named like a place in a file ("x:12:3: y") cannot fool the parts: they come from
    the C++ InputError's own fields, and an error that knows no line says None."""
    text = open(SIDE).read().replace("duration_s: 10.0", "duration_s: -1")
    model = next(t for t in text.splitlines() if t.startswith("model:"))
    text = text.replace(model, "model: " + os.path.normpath(os.path.join(os.path.dirname(SIDE), model.split()[1])))
    odd = tmp_path / "x:12:3: y"
    odd.mkdir()
    bad = odd / "bad.yaml"
    bad.write_text(text)
    with pytest.raises(hydroleg.InputError) as e:
        hydroleg.load_scenario(bad)
    assert e.value.file == str(bad) and e.value.key == "duration_s" and e.value.line > 1
    assert e.value.message.startswith("value -1 out of range")
    (odd / "run").mkdir()
    (odd / "run" / "summary.json").write_text("{}\n")
    (odd / "run" / "trajectory.csv").write_text("")
    with pytest.raises(hydroleg.InputError) as e:  # the CSV reader's: a file, no line
        hydroleg.load_run(odd / "run")
    assert e.value.file == str(odd / "run" / "trajectory.csv") and e.value.line is None and e.value.key is None
