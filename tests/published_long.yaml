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
      monte_carlo.scenarios.2.worst_max_abs_error_rad.p5: 0.00471892
      monte_carlo.scenarios.2.worst_max_abs_error_rad.p50: 0.00514266
      monte_carlo.scenarios.2.worst_max_abs_error_rad.p95: 0.0186042
      monte_carlo.scenarios.3.falls: 4
      monte_carlo.scenarios.3.fall_rate: 0.02
      monte_carlo.scenarios.3.fall_rate_wilson95.0: 0.00780443
      monte_carlo.scenarios.3.fall_rate_wilson95.1: 0.0502871
      monte_carlo.scenarios.3.worst_max_abs_error_rad.p5: 0.00471638
      monte_carlo.scenarios.3.worst_max_abs_error_rad.p50: 0.00513329
      monte_carlo.scenarios.3.worst_max_abs_error_rad.p95: 0.0177684
      monte_carlo.scenarios.3.falls_follow.3.correlation_with_falling: -0.202411
  monte_carlo_local_loops:
    command: sweep scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml --samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 --vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 --vary plant.actuator_c_scale=uniform:0.8:1.2 --set controller.local_rate_hz=5000
    file: sweep.json
    figures:
      monte_carlo.scenarios.0.falls: 0
      monte_carlo.scenarios.0.fall_rate_wilson95.1: 0.0188453
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p5: 0.00456038
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p50: 0.00499515
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p95: 0.00565561
      monte_carlo.scenarios.1.falls: 0
      monte_carlo.scenarios.1.fall_rate_wilson95.1: 0.0188453
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p5: 0.00456019
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p50: 0.00499514
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p95: 0.00565445
  monte_carlo_delay_as_read:
    command: sweep scenarios/realistic/walking_ground.yaml scenarios/realistic/walking_adaptive.yaml --samples 200 --seed 2025 --vary plant.mass_scale=normal:1:0.05 --vary plant.actuator_a_scale=uniform:0.8:1.2 --vary plant.actuator_b_scale=uniform:0.8:1.2 --vary plant.actuator_c_scale=uniform:0.8:1.2 --set controller.predict_delay_ticks=0
    file: sweep.json
    figures:
      monte_carlo.scenarios.0.falls: 65
      monte_carlo.scenarios.0.fall_rate: 0.325
      monte_carlo.scenarios.0.fall_rate_wilson95.0: 0.263916
      monte_carlo.scenarios.0.fall_rate_wilson95.1: 0.39268
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p5: 0.0049194
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p50: 0.00545738
      monte_carlo.scenarios.0.worst_max_abs_error_rad.p95: 0.0115687
      monte_carlo.scenarios.0.falls_follow.1.correlation_with_falling: -0.628391
      monte_carlo.scenarios.0.falls_follow.3.correlation_with_falling: 0.534184
      monte_carlo.scenarios.1.falls: 66
      monte_carlo.scenarios.1.fall_rate: 0.33
      monte_carlo.scenarios.1.fall_rate_wilson95.0: 0.268574
      monte_carlo.scenarios.1.fall_rate_wilson95.1: 0.397833
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p5: 0.00490693
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p50: 0.00545492
      monte_carlo.scenarios.1.worst_max_abs_error_rad.p95: 0.0120858
      monte_carlo.scenarios.1.falls_follow.1.correlation_with_falling: -0.628484
      monte_carlo.scenarios.1.falls_follow.3.correlation_with_falling: 0.539979
