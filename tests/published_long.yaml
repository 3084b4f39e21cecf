# The figures of the studies too long for `make test`, held by `make test-long`
# (tests/test_studies.cpp's long studies): `hydroleg COMMAND --out DIR` from the source folder,
# the figures read from DIR/FILE, within `tolerance`. Written by
# `scripts/update-published.py build --long`; rerun it only when a result is meant to move.
tolerance: 0.01
studies:
  monte_carlo_realistic:
    command: sweep scenarios/realistic/side_to_side_switching.yaml scenarios/realistic/side_to_side_fixed.yaml scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml --samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 --vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 --vary plant.actuator_c_scale=uniform:0.8:1.2
    file: sweep.json
    figures:
      monte_carlo.scenarios.0.falls: 0
      monte_carlo.scenarios.0.fall_rate_wilson95.1: 0.0188453
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p5: 0.00327162
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p50: 0.00515811
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p95: 0.0164836
      monte_carlo.scenarios.1.falls: 172
      monte_carlo.scenarios.1.fall_rate: 0.86
      monte_carlo.scenarios.1.fall_rate_wilson95.0: 0.805101
      monte_carlo.scenarios.1.fall_rate_wilson95.1: 0.90133
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p5: 0.00821548
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p50: 0.00839641
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p95: 0.00865882
      monte_carlo.scenarios.1.falls_follow.0.correlation_with_falling: -0.637335
      monte_carlo.scenarios.2.falls: 3
      monte_carlo.scenarios.2.fall_rate: 0.015
      monte_carlo.scenarios.2.fall_rate_wilson95.0: 0.00511424
      monte_carlo.scenarios.2.fall_rate_wilson95.1: 0.0431657
      monte_carlo.scenarios.2.worst_max_abs_error_rad.p5: 0.00472668
      monte_carlo.scenarios.2.worst_max_abs_error_rad.p50: 0.00514045
      monte_carlo.scenarios.2.worst_max_abs_error_rad.p95: 0.0200803
      monte_carlo.scenarios.3.falls: 3
      monte_carlo.scenarios.3.fall_rate: 0.015
      monte_carlo.scenarios.3.fall_rate_wilson95.0: 0.00511424
      monte_carlo.scenarios.3.fall_rate_wilson95.1: 0.0431657
      monte_carlo.scenarios.3.worst_max_abs_error_rad.p5: 0.00471662
      monte_carlo.scenarios.3.worst_max_abs_error_rad.p50: 0.00513714
      monte_carlo.scenarios.3.worst_max_abs_error_rad.p95: 0.0193323
  monte_carlo_local_loops:
    command: sweep scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml --samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 --vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 --vary plant.actuator_c_scale=uniform:0.8:1.2 --set controller.local_rate_hz=5000
    file: sweep.json
    figures:
      monte_carlo.scenarios.0.falls: 0
      monte_carlo.scenarios.0.fall_rate_wilson95.1: 0.0188453
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p5: 0.004562
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p50: 0.00499234
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p95: 0.00565803
      monte_carlo.scenarios.1.falls: 0
      monte_carlo.scenarios.1.fall_rate_wilson95.1: 0.0188453
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p5: 0.00456109
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p50: 0.00499448
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p95: 0.00565634
  monte_carlo_delay_as_read:
    command: sweep scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml --samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 --vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 --vary plant.actuator_c_scale=uniform:0.8:1.2 --set controller.predict_delay_ticks=0
    file: sweep.json
    figures:
      monte_carlo.scenarios.0.falls: 66
      monte_carlo.scenarios.0.fall_rate: 0.33
      monte_carlo.scenarios.0.fall_rate_wilson95.0: 0.268574
      monte_carlo.scenarios.0.fall_rate_wilson95.1: 0.397833
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p5: 0.00492462
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p50: 0.00543911
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p95: 0.0114173
      monte_carlo.scenarios.0.falls_follow.1.correlation_with_falling: -0.628484
      monte_carlo.scenarios.0.falls_follow.3.correlation_with_falling: 0.539979
      monte_carlo.scenarios.1.falls: 65
      monte_carlo.scenarios.1.fall_rate: 0.325
      monte_carlo.scenarios.1.fall_rate_wilson95.0: 0.263916
      monte_carlo.scenarios.1.fall_rate_wilson95.1: 0.39268
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p5: 0.00490974
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p50: 0.0054099
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p95: 0.0116824
      monte_carlo.scenarios.1.falls_follow.1.correlation_with_falling: -0.621473
      monte_carlo.scenarios.1.falls_follow.3.correlation_with_falling: 0.542733
