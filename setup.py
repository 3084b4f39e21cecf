"""`pip install .` for the Python module (docs/python.md): Debian's scikit-build drives CMake, which
builds hydroleg's core and the module against the (position-independent) Simbody that
scripts/build-simbody.sh builds once per machine (cached). With `--no-build-isolation`, in a
`python3 -m venv --system-site-packages` environment: the package index cannot be reached."""
import os
import subprocess
import sys

from skbuild import setup

ROOT = os.path.dirname(os.path.abspath(__file__))
subprocess.run(["bash", os.path.join(ROOT, "scripts", "build-simbody.sh")], check=True)

setup(
    name="hydroleg",
    version="0.1.0",
    description="Joint position control of a hydraulic humanoid's legs, simulated in Simbody",
    packages=["hydroleg"],
    package_dir={"": "python"},
    package_data={"hydroleg": ["py.typed", "__init__.pyi"]},
    python_requires=">=3.9",
    install_requires=["numpy"],
    cmake_install_dir="python",
    cmake_args=[
        "-DCMAKE_BUILD_TYPE=Release",
        "-DHYDROLEG_SIMBODY_PREFIX=" + os.path.join(ROOT, ".deps", "simbody"),
        "-DPython_EXECUTABLE=" + sys.executable,
    ],
)
