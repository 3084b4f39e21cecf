#!/usr/bin/env bash
# Regenerates renders/gallery/: one frame of each trial and the main plots, from fresh runs.
# Usage: make gallery  (or: bash scripts/gallery.sh [build-dir])
set -euo pipefail
BIN="${1:-build}/hydroleg"
OUT=renders/gallery
mkdir -p "$OUT"

# trial  frame-time [s]  what the frame shows
shots=(
  "in_air_walking 4.30 mid-swing of the left leg, pelvis fixed in the air"
  "up_down 4.00 the low point of the up-down motion"
  "side_to_side_switching 5.00 the load on the right foot: right leg high (red), left low (blue)"
  "side_to_side_fixed 5.00 the same moment with middle gains fixed on both legs"
  "side_to_side_fixed_soft_ground 5.6 on the softer ground, middle gains fixed: falling"
  "zmp_control 4.00 ZMP control holding the ZMP 4 cm left, gain switching on"
  "walking_ground 9.00 walking: footprints, the ZMP's trail, stance leg high, swing leg low"
)
for shot in "${shots[@]}"; do
  read -r name t _ <<<"$shot"
  "$BIN" run "scenarios/$name.yaml" --out "renders/$name" --quiet > /dev/null
  n=$(python3 -c "print(round($t * 30) + 1)")  # the scenarios render at 30 frames/s
  cp "renders/$name/$(printf 'frame_%05d.png' "$n")" "$OUT/$name.png"
  "$BIN" plot "renders/$name" > /dev/null
  echo "gallery: $OUT/$name.png (t = $t s)"
done
cp renders/in_air_walking/fig_joints_left.png "$OUT/in_air_walking_joints_left.png"
cp renders/in_air_walking/fig_errors.png "$OUT/in_air_walking_errors.png"
cp renders/side_to_side_switching/fig_zmp.png "$OUT/side_to_side_switching_zmp.png"
cp renders/side_to_side_switching/fig_errors.png "$OUT/side_to_side_switching_errors.png"
cp renders/side_to_side_fixed/fig_zmp.png "$OUT/side_to_side_fixed_zmp.png"
cp renders/zmp_control/fig_zmp_control.png "$OUT/zmp_control_fig10.png"
cp renders/walking_ground/fig_walking.png "$OUT/walking_ground_fig.png"
cp renders/walking_ground/frame_00130.png "$OUT/walking_ground_4.3.png"  # t = 4.30 s, beside the replay's
# the soles before and after the rubber pads: the pelvis step and side to side on lossless soles
for name in zmp_identify zmp_identify_lossless_soles side_to_side_switching_lossless_soles; do
  "$BIN" run "scenarios/$name.yaml" --out "renders/$name" --no-render --quiet > /dev/null
  "$BIN" plot "renders/$name" > /dev/null
done
cp renders/zmp_identify/fig_zmp_control.png "$OUT/zmp_identify_step.png"
cp renders/zmp_identify_lossless_soles/fig_zmp_control.png "$OUT/zmp_identify_step_lossless_soles.png"
cp renders/side_to_side_switching_lossless_soles/fig_zmp.png "$OUT/side_to_side_switching_zmp_lossless_soles.png"
"$BIN" bode --joint l_hip_pitch --out renders/bode_l_hip_pitch > /dev/null
cp renders/bode_l_hip_pitch/fig_bode.png "$OUT/bode_l_hip_pitch.png"
# the robustness map: sole stiffness x motion frequency, switching against fixed middle gains
"$BIN" sweep scenarios/side_to_side_switching.yaml scenarios/side_to_side_fixed.yaml \
  --set ground.stiffness_N_per_m=4e4:2e5:5 --set motion.frequency_hz=0.3:0.7:5 \
  --out renders/sweep_stiffness_frequency > /dev/null
"$BIN" plot renders/sweep_stiffness_frequency > /dev/null
cp renders/sweep_stiffness_frequency/fig_sweep_map.png "$OUT/sweep_stiffness_frequency.png"
# the sensing eq. (5) needs: the joint torque sensors' bandwidth x the readings' delay, on ideal
# sensors otherwise (docs/sensors.md)
"$BIN" sweep scenarios/in_air_walking.yaml scenarios/side_to_side_switching.yaml scenarios/side_to_side_fixed.yaml \
  --set sensors.actuator_force.bandwidth_hz=100,200,500,1000,2000,5000 --set sensors.delay_ticks=0,1,2 \
  --out renders/sweep_sensing > /dev/null
"$BIN" plot renders/sweep_sensing > /dev/null
cp renders/sweep_sensing/fig_sweep_map.png "$OUT/sweep_sensing.png"
# robustness: the walk's 30 N·s lateral push at mid single support (the red arrow), and how hard a
# push the standing robot survives by heading (docs/robustness.md)
"$BIN" run scenarios/robustness/walk_push_lateral.yaml --out renders/walk_push_lateral --quiet > /dev/null
cp renders/walk_push_lateral/frame_00181.png "$OUT/walk_push_lateral.png"  # t = 6.00 s
"$BIN" push-recovery scenarios/robustness/standing_switching.yaml --directions 8 --at 4.0 \
  --out renders/push_recovery_standing_switching > /dev/null
cp renders/push_recovery_standing_switching/fig_push_recovery.png "$OUT/push_recovery_standing_switching.png"
# the browser replay at the same instant, as make test-view's Chromium screenshots it
SHOT_DIR="$OUT" bash scripts/test-view.sh "$(dirname "$BIN")"
echo "gallery: plots copied into $OUT"
