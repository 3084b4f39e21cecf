"""Shared fixtures: the source tree, the CLI next to the module, and one CLI run to compare with."""
import os
import subprocess

import pytest

SOURCE = os.environ.get("HYDROLEG_SOURCE") or os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("HYDROLEG") or os.path.join(SOURCE, "build", "hydroleg")
SIDE = os.path.join(SOURCE, "scenarios", "side_to_side_switching.yaml")
WALK = os.path.join(SOURCE, "scenarios", "walking_ground.yaml")


@pytest.fixture(scope="session")
def cli_run(tmp_path_factory):
    """`hydroleg run` of 3 s of side to side, its folder."""
    out = tmp_path_factory.mktemp("cli") / "side"
    subprocess.run([CLI, "run", SIDE, "--duration", "3", "--no-render", "--quiet", "--out", str(out)], check=True,
                   stdout=subprocess.DEVNULL)
    return out
