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
    worst_max_abs_error_rad: 0.00268433
    worst_mean_abs_error_rad: 0.000966881
    zmp_y_range_m.0: -0.110805
    zmp_y_range_m.1: 0.11009
    blend_crossings.left: 8
    blend_crossings.right: 8
  side_to_side_switching_fast:
    fell: false
    worst_max_abs_error_rad: 0.00293103
    worst_mean_abs_error_rad: 0.00107107
    zmp_y_range_m.0: -0.115243
    zmp_y_range_m.1: 0.111871
    blend_crossings.left: 10
    blend_crossings.right: 10
  side_to_side_switching_lossless_soles:
    fell: false
    worst_max_abs_error_rad: 0.00421668
    worst_mean_abs_error_rad: 0.0012006
    zmp_y_range_m.0: -0.118353
    zmp_y_range_m.1: 0.130708
    blend_crossings.left: 22
    blend_crossings.right: 22
  side_to_side_switching_slow:
    fell: false
    worst_max_abs_error_rad: 0.00145087
    worst_mean_abs_error_rad: 0.000655805
    zmp_y_range_m.0: -0.0444728
    zmp_y_range_m.1: 0.0443584
    blend_crossings.left: 3
    blend_crossings.right: 3
  side_to_side_switching_soft_ground:
    fell: false
    worst_max_abs_error_rad: 0.0028151
    worst_mean_abs_error_rad: 0.00122848
    zmp_y_range_m.0: -0.115405
    zmp_y_range_m.1: 0.105776
    blend_crossings.left: 8
    blend_crossings.right: 8
  up_down:
    fell: false
    worst_max_abs_error_rad: 0.00465956
    worst_mean_abs_error_rad: 0.00260542
    blend_crossings.left: 0
    blend_crossings.right: 0
  walking_ground:
    fell: false
    worst_max_abs_error_rad: 0.00496166
    worst_mean_abs_error_rad: 0.00108647
    zmp_y_range_m.0: -0.251346
    zmp_y_range_m.1: 0.250457
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 10
    walking.bounces: 8
    walking.distance_m: 2.11364
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0300963
    walking.max_foot_slip_m: 0.000304663
    walking.peak_foot_fz_N: 833.068
    walking.stance_max_abs_error_rad: 0.00496166
    walking.stance_worst_mean_abs_error_rad: 0.00235459
    walking.swing_max_abs_error_rad: 0.00352033
  walking_ground_eq5:
    fell: false
    worst_max_abs_error_rad: 0.0159586
    worst_mean_abs_error_rad: 0.00359283
    zmp_y_range_m.0: -0.235026
    zmp_y_range_m.1: 0.225369
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 10
    walking.bounces: 5
    walking.distance_m: 2.21636
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 3.6281e-05
    walking.max_foot_slip_m: 0.00418068
    walking.peak_foot_fz_N: 944.182
    walking.stance_max_abs_error_rad: 0.012565
    walking.stance_worst_mean_abs_error_rad: 0.00634918
    walking.swing_max_abs_error_rad: 0.0159586
  walking_ground_eq5_fixed:
    fell: false
    worst_max_abs_error_rad: 0.026653
    worst_mean_abs_error_rad: 0.00630368
    zmp_y_range_m.0: -0.206703
    zmp_y_range_m.1: 0.213872
    blend_crossings.left: 0
    blend_crossings.right: 0
    walking.touchdowns: 10
    walking.bounces: 12
    walking.distance_m: 2.09668
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0058889
    walking.max_foot_slip_m: 0.00235678
    walking.peak_foot_fz_N: 875.375
    walking.stance_max_abs_error_rad: 0.0234874
    walking.stance_worst_mean_abs_error_rad: 0.0141603
    walking.swing_max_abs_error_rad: 0.026653
  walking_ground_fixed:
    fell: false
    worst_max_abs_error_rad: 0.00623127
    worst_mean_abs_error_rad: 0.00115665
    zmp_y_range_m.0: -0.257097
    zmp_y_range_m.1: 0.256291
    blend_crossings.left: 0
    blend_crossings.right: 0
    walking.touchdowns: 10
    walking.bounces: 1
    walking.distance_m: 2.11846
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0302959
    walking.max_foot_slip_m: 0.000291272
    walking.peak_foot_fz_N: 829.297
    walking.stance_max_abs_error_rad: 0.00623127
    walking.stance_worst_mean_abs_error_rad: 0.00281759
    walking.swing_max_abs_error_rad: 0.0034783
  zmp_control:
    fell: false
    worst_max_abs_error_rad: 0.00138181
    worst_mean_abs_error_rad: 0.000587166
    zmp_y_range_m.0: -0.0515134
    zmp_y_range_m.1: 0.0623422
    blend_crossings.left: 1
    blend_crossings.right: 1
    zmp_steps.0.mean_abs_error_last_1s_m: 0.00017835
    zmp_steps.0.opposite_swing_m: 0.0130667
    zmp_steps.1.mean_abs_error_last_1s_m: 0.000356348
    zmp_steps.1.opposite_swing_m: 0.0223422
    zmp_steps.2.mean_abs_error_last_1s_m: 0.00015627
    zmp_steps.2.opposite_swing_m: 0.0115134
  zmp_control_fixed_gains:
    fell: false
    worst_max_abs_error_rad: 0.00281649
    worst_mean_abs_error_rad: 0.00115159
    zmp_y_range_m.0: -0.0523123
    zmp_y_range_m.1: 0.0640124
    blend_crossings.left: 0
    blend_crossings.right: 0
    zmp_steps.0.mean_abs_error_last_1s_m: 0.000113339
    zmp_steps.0.opposite_swing_m: 0.0123821
    zmp_steps.1.mean_abs_error_last_1s_m: 0.000226179
    zmp_steps.1.opposite_swing_m: 0.0240124
    zmp_steps.2.mean_abs_error_last_1s_m: 0.000112602
    zmp_steps.2.opposite_swing_m: 0.0123123
  zmp_identify:
    fell: false
    worst_max_abs_error_rad: 0.00173857
    worst_mean_abs_error_rad: 0.000434514
    zmp_y_range_m.0: -0.0479346
    zmp_y_range_m.1: 0.0750047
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
    worst_max_abs_error_rad: 0.00237857
    worst_mean_abs_error_rad: 0.000841271
    zmp_y_range_m.0: -0.0804117
    zmp_y_range_m.1: 0.0882928
    blend_crossings.left: 10
    blend_crossings.right: 10
  mimo/in_air_walking:
    fell: false
    worst_max_abs_error_rad: 0.0232358
    worst_mean_abs_error_rad: 0.00694215
  mimo/side_to_side_switching:
    fell: false
    worst_max_abs_error_rad: 0.0115948
    worst_mean_abs_error_rad: 0.00427684
    zmp_y_range_m.0: -0.100268
    zmp_y_range_m.1: 0.112696
    blend_crossings.left: 7
    blend_crossings.right: 7
  mimo/up_down:
    fell: false
    worst_max_abs_error_rad: 0.0147217
    worst_mean_abs_error_rad: 0.00778648
    blend_crossings.left: 0
    blend_crossings.right: 0
  mimo/walking_ground:
    fell: false
    worst_max_abs_error_rad: 0.0467306
    worst_mean_abs_error_rad: 0.00984148
    zmp_y_range_m.0: -0.237974
    zmp_y_range_m.1: 0.244132
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 10
    walking.bounces: 0
    walking.distance_m: 1.9205
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0232512
    walking.max_foot_slip_m: 0.00198298
    walking.peak_foot_fz_N: 893.729
    walking.stance_max_abs_error_rad: 0.0225523
    walking.stance_worst_mean_abs_error_rad: 0.0060787
    walking.swing_max_abs_error_rad: 0.0441608
  mimo/zmp_control:
    fell: false
    worst_max_abs_error_rad: 0.00777322
    worst_mean_abs_error_rad: 0.00166205
    zmp_y_range_m.0: -0.0517044
    zmp_y_range_m.1: 0.0560055
    blend_crossings.left: 1
    blend_crossings.right: 1
    zmp_steps.0.mean_abs_error_last_1s_m: 0.00325866
    zmp_steps.0.opposite_swing_m: 0.00798799
    zmp_steps.1.mean_abs_error_last_1s_m: 0.00632314
    zmp_steps.1.opposite_swing_m: 0.0160055
    zmp_steps.2.mean_abs_error_last_1s_m: 0.00289999
    zmp_steps.2.opposite_swing_m: 0.00883216
  robustness/side_to_side_mismatch:
    fell: false
    worst_max_abs_error_rad: 0.00331723
    worst_mean_abs_error_rad: 0.00130848
    zmp_y_range_m.0: -0.111686
    zmp_y_range_m.1: 0.119004
    blend_crossings.left: 10
    blend_crossings.right: 10
  robustness/standing_fixed:
    fell: false
    worst_max_abs_error_rad: 0.00014098
    worst_mean_abs_error_rad: 6.52648e-05
    blend_crossings.left: 0
    blend_crossings.right: 0
  robustness/standing_mimo:
    fell: false
    worst_max_abs_error_rad: 0.000130119
    worst_mean_abs_error_rad: 4.67462e-05
    blend_crossings.left: 0
    blend_crossings.right: 0
  robustness/standing_switching:
    fell: false
    worst_max_abs_error_rad: 0.00014098
    worst_mean_abs_error_rad: 6.52646e-05
    blend_crossings.left: 0
    blend_crossings.right: 0
  robustness/walk_push_lateral:
    fell: true
    fall_time_s: 8.006
    worst_max_abs_error_rad: 0.0967969
    worst_mean_abs_error_rad: 0.00550232
    zmp_y_range_m.0: -0.251346
    zmp_y_range_m.1: 0.249101
    blend_crossings.left: 6
    blend_crossings.right: 6
    walking.touchdowns: 5
    walking.bounces: 4
    walking.distance_m: 1.33004
    walking.zmp_inside_share: 0.977241
    walking.min_zmp_margin_m: -0.0208016
    walking.max_foot_slip_m: 0.0796619
    walking.peak_foot_fz_N: 1090.19
    walking.stance_max_abs_error_rad: 0.0326398
    walking.stance_worst_mean_abs_error_rad: 0.00565544
    walking.swing_max_abs_error_rad: 0.0967969
  robustness/walk_slope:
    fell: false
    worst_max_abs_error_rad: 0.00990156
    worst_mean_abs_error_rad: 0.00130439
    zmp_y_range_m.0: -0.260528
    zmp_y_range_m.1: 0.290279
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 10
    walking.bounces: 3
    walking.distance_m: 2.05232
    walking.zmp_inside_share: 1.0
    walking.min_zmp_margin_m: 0.0138447
    walking.max_foot_slip_m: 0.00119844
    walking.peak_foot_fz_N: 890.768
    walking.stance_max_abs_error_rad: 0.00520992
    walking.stance_worst_mean_abs_error_rad: 0.00197451
    walking.swing_max_abs_error_rad: 0.00719566
  robustness/walk_step_down:
    fell: true
    fall_time_s: 10.179
    worst_max_abs_error_rad: 0.0500289
    worst_mean_abs_error_rad: 0.00238905
    zmp_y_range_m.0: -0.307836
    zmp_y_range_m.1: 0.282517
    blend_crossings.left: 9
    blend_crossings.right: 9
    walking.touchdowns: 7
    walking.bounces: 8
    walking.distance_m: 1.31068
    walking.zmp_inside_share: 0.882033
    walking.min_zmp_margin_m: -0.0113001
    walking.max_foot_slip_m: 0.0306686
    walking.peak_foot_fz_N: 1784.68
    walking.stance_max_abs_error_rad: 0.0500289
    walking.stance_worst_mean_abs_error_rad: 0.00476742
    walking.swing_max_abs_error_rad: 0.0254332
  robustness/walk_step_up:
    fell: true
    fall_time_s: 10.536
    worst_max_abs_error_rad: 0.0771791
    worst_mean_abs_error_rad: 0.00498141
    zmp_y_range_m.0: -0.276171
    zmp_y_range_m.1: 0.282003
    blend_crossings.left: 10
    blend_crossings.right: 10
    walking.touchdowns: 7
    walking.bounces: 5
    walking.distance_m: 1.99946
    walking.zmp_inside_share: 0.939997
    walking.min_zmp_margin_m: -0.00663801
    walking.max_foot_slip_m: 0.0521229
    walking.peak_foot_fz_N: 1427.76
    walking.stance_max_abs_error_rad: 0.0466101
    walking.stance_worst_mean_abs_error_rad: 0.00597317
    walking.swing_max_abs_error_rad: 0.0771791
  pid/in_air_walking:
    fell: false
    worst_max_abs_error_rad: 0.270242
    worst_mean_abs_error_rad: 0.0920236
  pid/side_to_side:
    fell: true
    fall_time_s: 4.947
    worst_max_abs_error_rad: 0.0722888
    worst_mean_abs_error_rad: 0.0263458
    zmp_y_range_m.0: -0.136279
    zmp_y_range_m.1: 0.137903
    blend_crossings.left: 0
    blend_crossings.right: 0
