#!/usr/bin/env bash
# make test-view: shipped runs written with --html (the 15.5 s walk, 60 s of side to side) and a
# small kept-runs sweep's index, then opened in Debian's Chromium by web/browser/ (playwright-core):
# offline, the scene against trajectory.csv, the clock, the screenshot, the index, bad input.
# SHOT_DIR=renders/gallery keeps the 4.3 s screenshot there (make gallery does).
set -euo pipefail
BUILD="${1:-build}"
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
HYDROLEG="$(cd "$BUILD" && pwd)/hydroleg"
OUT="$(mktemp -d /tmp/hydroleg-view.XXXXXX)"
trap 'rm -rf "$OUT"' EXIT
cd "$ROOT"
"$HYDROLEG" run scenarios/walking_ground.yaml --no-render --quiet --html --out "$OUT/walk" > /dev/null
"$HYDROLEG" run scenarios/side_to_side_switching.yaml --duration 60 --no-render --quiet --html --out "$OUT/side60" > /dev/null
"$HYDROLEG" sweep scenarios/side_to_side_switching.yaml scenarios/side_to_side_fixed.yaml \
  --set motion.frequency_hz=0.3,0.5 --set motion.peak_to_peak_m=0.08,0.12 --duration 6 --keep-runs \
  --out "$OUT/sweep" > /dev/null
"$HYDROLEG" view "$OUT/sweep" > /dev/null
ls -l "$OUT/walk/replay.html" "$OUT/side60/replay.html" | awk '{printf "  %s: %.2f MB\n", $NF, $5 / 1e6}'
HYDROLEG="$HYDROLEG" HYDROLEG_VIEW_DIR="$OUT" node --test --test-concurrency=1 web/browser/
if [ -n "${SHOT_DIR:-}" ]; then
  cp "$OUT/replay_walking_ground_4.3.png" "$OUT/replay_sweep_index.png" "$SHOT_DIR/"
  echo "  kept $SHOT_DIR/replay_walking_ground_4.3.png and replay_sweep_index.png"
fi
