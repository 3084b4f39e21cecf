#!/usr/bin/env bash
# make test-pip (docs/python.md): `pip install . --no-build-isolation` into a fresh
# `python3 -m venv --system-site-packages` (Debian's numpy and scikit-build seen, no package
# index), `import hydroleg` from another folder and a short run; then `python3 -m build
# --no-isolation --wheel`, the wheel installed into a second venv with --no-index, and run there.
# Usage: scripts/test-pip.sh [PYTHON]
set -euo pipefail
cd "$(dirname "$0")/.."
python=${1:-/usr/bin/python3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
check() {  # VENV: the package from that venv, run from a folder that is not the source tree
  (cd "$work" && "$1/bin/python" - "$PWD" <<'PY'
import os, sys
import hydroleg
where = os.path.dirname(hydroleg.__file__)
assert where.startswith(sys.prefix), f"hydroleg came from {where}, not the venv {sys.prefix}"
run = hydroleg.run(os.path.join(hydroleg.SOURCE_DIR, "scenarios", "up_down.yaml"), duration=2.0)
assert run.summary["csv_rows"] == 2000 and not run.fell, run.summary
env = hydroleg.Env(os.path.join(hydroleg.SOURCE_DIR, "scenarios", "side_to_side_switching.yaml"), duration=1.6)
obs, info = env.reset(seed=1)
obs, reward, terminated, truncated, info = env.step(obs[42:56])
assert reward > 0.99 and not terminated
env.close()
print(f"test-pip: hydroleg from {where}: a run of {run.summary['csv_rows']} rows and an Env step")
PY
  )
}
"$python" -m venv --system-site-packages "$work/venv"
"$work/venv/bin/pip" install --no-index --no-build-isolation . > "$work/pip.log" 2>&1 || { tail -40 "$work/pip.log"; exit 1; }
check "$work/venv"
rm -rf dist
"$python" -m build --no-isolation --wheel --outdir "$work/dist" . > "$work/build.log" 2>&1 || { tail -40 "$work/build.log"; exit 1; }
"$python" -m venv --system-site-packages "$work/venv2"
"$work/venv2/bin/pip" install --no-index "$work"/dist/hydroleg-*.whl > "$work/pip2.log" 2>&1 || { tail -20 "$work/pip2.log"; exit 1; }
check "$work/venv2"
ls -l "$work"/dist/*.whl | awk '{ print "test-pip: wheel " $NF " (" $5 " bytes)" }'
