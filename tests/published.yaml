# The figures behind what README and docs/ publish of the shipped trials (trials.md, walking.md), as
# summary.json paths, checked by tests/test_trials.cpp: every trial run full length, each number
# within `tolerance` (relative) of the value here, counts (touchdowns, bounces, blend
# crossings) and verdicts (fell) exact. Written by `scripts/update-published.py build` from the
# build of the commit that last changed them; rerun it only when a result is meant to move.
tolerance: 0.01
trials:
  in_air_walking:
    fell: false
    worst_max_abs_error_rad: 0.00994851
    worst_mean_abs_error_rad: 0.00240299
  in_air_walking_paper_gains:
    fell: false
    worst_max_abs_error_rad: 0.0299752
    worst_mean_abs_error_rad: 0.0141721
  side_to_side_double_support:
    fell: false
    worst_max_abs_error_rad: 0.00144582
    worst_mean_abs_error_rad: 0.000796359
    zmp_y_range_m.0: -0.0370238
    zmp_y_range_m.1: 0.0362432
    blend_crossings.left: 0
    blend_crossings.right: 0
  side_to_side_fixed:
    fell: false
    worst_max_abs_error_rad: 0.0134022
    worst_mean_abs_error_rad: 0.00420619
    zmp_y_range_m.0: -0.133402
    zmp_y_range_m.1: 0.133308
    blend_crossings.left: 0
    blend_crossings.right: 0
  side_to_side_fixed_soft_ground:
    fell: true
    fall_time_s: 5.837
    worst_max_abs_error_rad: 0.018754
    worst_mean_abs_error_rad: 0.00575085
    zmp_y_range_m.0: -0.132541
    zmp_y_range_m.1: 0.131691
    blend_crossings.left: 0
    blend_crossings.right: 0
  side_to_side_switching:
    fell: false
    worst_max_abs_error_rad: 0.00268436
    worst_mean_abs_error_rad: 0.000966935
    zmp_y_range_m.0: -0.110805
    zmp_y_range_m.1: 0.11009
    blend_crossings.left: 8
    blend_crossings.right: 8
  side_to_side_switching_fast:
    fell: false
    worst_max_abs_error_rad: 0.00293109
    worst_mean_abs_error_rad: 0.00107113
    zmp_y_range_m.0: -0.115244
    zmp_y_range_m.1: 0.111873
    blend_crossings.left: 10
    blend_crossings.right: 10
  side_to_side_switching_lossless_soles:
    fell: false
    worst_max_abs_error_rad: 0.00421839
    worst_mean_abs_error_rad: 0.00120136
    zmp_y_range_m.0: -0.118347
    zmp_y_range_m.1: 0.130729
    blend_crossings.left: 22
    blend_crossings.right: 22
  side_to_side_switching_slow:
    fell: false
    worst_max_abs_error_rad: 0.00145087
    worst_mean_abs_error_rad: 0.000655807
    zmp_y_range_m.0: -0.0444726
    zmp_y_range_m.1: 0.0443582
    blend_crossings.left: 3
    blend_crossings.right: 3
  side_to_side_switching_soft_ground:
    fell: false
    worst_max_abs_error_rad: 0.00281528
    worst_mean_abs_error_rad: 0.00122859
    zmp_y_range_m.0: -0.115407
    zmp_y_range_m.1: 0.105776
    blend_crossings.left: 8
    blend_crossings.right: 8
  up_down:
    fell: false
    worst_max_abs_error_rad: 0.00465956
    worst_mean_abs_error_rad: 0.00260542
    zmp_y_range_m.0: -6.0243e-14
    zmp_y_range_m.1: 6.70446e-14
    blend_crossings.left: 0
    blend_crossings.right: 0
  walking_ground:
    fell: false
    worst_max_abs_error_rad: 0.0049587
    worst_mean_abs_error_rad: 0.00108303
    zmp_y_range_m.0: -0.2515
    zmp_y_range_m.1: 0.250661
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 10
    walking.bounces: 8
    walking.distance_m: 2.11502
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0299844
    walking.max_foot_slip_m: 0.000303398
    walking.peak_foot_fz_N: 833.344
    walking.stance_max_abs_error_rad: 0.0049587
    walking.stance_worst_mean_abs_error_rad: 0.00235274
    walking.swing_max_abs_error_rad: 0.00351172
  walking_ground_eq5:
    fell: false
    worst_max_abs_error_rad: 0.0157898
    worst_mean_abs_error_rad: 0.00362047
    zmp_y_range_m.0: -0.234573
    zmp_y_range_m.1: 0.22568
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 10
    walking.bounces: 5
    walking.distance_m: 2.21615
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 3.41149e-05
    walking.max_foot_slip_m: 0.00425136
    walking.peak_foot_fz_N: 945.001
    walking.stance_max_abs_error_rad: 0.0125079
    walking.stance_worst_mean_abs_error_rad: 0.00625028
    walking.swing_max_abs_error_rad: 0.0157898
  walking_ground_eq5_fixed:
    fell: false
    worst_max_abs_error_rad: 0.0266423
    worst_mean_abs_error_rad: 0.00636689
    zmp_y_range_m.0: -0.207271
    zmp_y_range_m.1: 0.214203
    blend_crossings.left: 0
    blend_crossings.right: 0
    walking.touchdowns: 10
    walking.bounces: 12
    walking.distance_m: 2.09798
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0060619
    walking.max_foot_slip_m: 0.00208029
    walking.peak_foot_fz_N: 874.329
    walking.stance_max_abs_error_rad: 0.0235057
    walking.stance_worst_mean_abs_error_rad: 0.0141594
    walking.swing_max_abs_error_rad: 0.0266423
  walking_ground_fixed:
    fell: false
    worst_max_abs_error_rad: 0.00622408
    worst_mean_abs_error_rad: 0.00115414
    zmp_y_range_m.0: -0.25723
    zmp_y_range_m.1: 0.256434
    blend_crossings.left: 0
    blend_crossings.right: 0
    walking.touchdowns: 10
    walking.bounces: 1
    walking.distance_m: 2.1193
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0301861
    walking.max_foot_slip_m: 0.000289931
    walking.peak_foot_fz_N: 828.605
    walking.stance_max_abs_error_rad: 0.00622408
    walking.stance_worst_mean_abs_error_rad: 0.00281603
    walking.swing_max_abs_error_rad: 0.00348387
  zmp_control:
    fell: false
    worst_max_abs_error_rad: 0.00138182
    worst_mean_abs_error_rad: 0.000587167
    zmp_y_range_m.0: -0.0515137
    zmp_y_range_m.1: 0.0623426
    blend_crossings.left: 1
    blend_crossings.right: 1
    zmp_steps.0.mean_abs_error_last_1s_m: 0.000178332
    zmp_steps.0.opposite_swing_m: 0.0130672
    zmp_steps.1.mean_abs_error_last_1s_m: 0.000356354
    zmp_steps.1.opposite_swing_m: 0.0223426
    zmp_steps.2.mean_abs_error_last_1s_m: 0.000156301
    zmp_steps.2.opposite_swing_m: 0.0115137
  zmp_control_fixed_gains:
    fell: false
    worst_max_abs_error_rad: 0.00281648
    worst_mean_abs_error_rad: 0.00115158
    zmp_y_range_m.0: -0.0523122
    zmp_y_range_m.1: 0.0640122
    blend_crossings.left: 0
    blend_crossings.right: 0
    zmp_steps.0.mean_abs_error_last_1s_m: 0.000113317
    zmp_steps.0.opposite_swing_m: 0.012382
    zmp_steps.1.mean_abs_error_last_1s_m: 0.000226166
    zmp_steps.1.opposite_swing_m: 0.0240122
    zmp_steps.2.mean_abs_error_last_1s_m: 0.00011263
    zmp_steps.2.opposite_swing_m: 0.0123122
  zmp_identify:
    fell: false
    worst_max_abs_error_rad: 0.00173856
    worst_mean_abs_error_rad: 0.000434568
    zmp_y_range_m.0: -0.0479358
    zmp_y_range_m.1: 0.075003
    blend_crossings.left: 3
    blend_crossings.right: 3
  zmp_identify_fixed_gains:
    fell: false
    worst_max_abs_error_rad: 0.00288287
    worst_mean_abs_error_rad: 0.000742046
    zmp_y_range_m.0: -0.0538507
    zmp_y_range_m.1: 0.0749481
    blend_crossings.left: 0
    blend_crossings.right: 0
  zmp_identify_lossless_soles:
    fell: false
    worst_max_abs_error_rad: 0.00237901
    worst_mean_abs_error_rad: 0.000841337
    zmp_y_range_m.0: -0.0804155
    zmp_y_range_m.1: 0.0882994
    blend_crossings.left: 10
    blend_crossings.right: 10
