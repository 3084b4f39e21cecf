# Standing in double support, eq. (5) with the ZMP gain switching: side_to_side_switching.yaml with no
# sway (peak to peak 0), the robot at rest on both feet — what `hydroleg push-recovery` pushes for
# the standing row of docs/robustness.md. At rest its blends never cross, so it equals its fixed
# twin; standing_push_switching.yaml is the trial pushed, where switching shows.
name: standing_switching
model: ../../models/hydroleg_humanoid.yaml
duration_s: 8.0
settle_s: 1.5                  # settle the double-support stance first
support: ground
motion:
  type: side_to_side
  peak_to_peak_m: 0.0            # no sway: standing
  frequency_hz: 0.5
  leg_height_m: 0.70
  ramp_s: 2.0
controller:
  rate_hz: 1000
  gain_switching: true
  fixed_mode: middle
integrator:
  type: heun                   # two evaluations a 1 ms step, hydroleg's stepper (docs/performance.md: within 0.6 % of RK-Merson 1e-6)
  accuracy: 1.0e-2
output:
  log_every: 1
  render:                      # frames frame_00001.png … (off with --no-render)
    enabled: true
    fps: 30
    width: 640
    height: 480
    camera: {azimuth_deg: -20, elevation_deg: 14, distance_m: 2.8}   # from the front, where the lateral sway shows
