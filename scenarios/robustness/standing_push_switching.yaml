# Standing in double support pushed sideways: standing_switching.yaml with a 40 N·s push to the left
# (+y) on the pelvis over 0.1 s at 4.0 s, below what both eq. (5) trials survive there (switching
# 44.4, middle fixed 41.9 N·s: docs/robustness.md). The push takes the ZMP to the left sole, and the
# blends with it: the trial where switching and fixed gains differ, so that a broken scheduler shows.
name: standing_push_switching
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
disturbances:
  - {type: push, body: pelvis, force_N: [0, 400, 0], start_s: 4.0, duration_s: 0.1}   # 40 N·s
