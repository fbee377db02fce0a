# naowbc regression baseline: the suite, per-metric tolerances and stored results.
# Rewrite the results with: naowbc regress --baseline <this file> --update
suite:
- scenario: ../scenarios/balance_left.yaml
  duration: 3.0
- scenario: ../scenarios/push_cp_20N.yaml
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp+cam
  duration: 3.0
- scenario: ../scenarios/kick.yaml
  duration: 4.0
- scenario: ../scenarios/kick.yaml
  variant: spl_ball
  duration: 4.0
- scenario: ../scenarios/emulated_balance.yaml
  variant: ekf
  duration: 3.0
- scenario: ../scenarios/emulated_balance.yaml
  variant: onboard_angles
  duration: 3.0
- scenario: ../scenarios/emulated_kick.yaml
  variant: ekf
  duration: 6.0
- scenario: ../scenarios/emulated_balance.yaml
  variant: v6
  duration: 2.0
tolerances:
  default:
    abs: 0.0001
    rel: 0.02
  fall_time_s:
    abs: 0.02
    rel: 0.0
  max_torso_tilt_deg:
    abs: 0.2
    rel: 0.02
results:
  balance_left:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 7.505160783365875e-06
    rms_cp_error_m: 1.470364864375028e-06
    max_com_height_error_m: 9.80336334199805e-06
    max_torso_tilt_deg: 0.009091605465985485
    rms_cam: 4.999854915529327e-06
    peak_cam: 4.292883512540231e-05
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  push_cp_20n:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.05541476057203549
    rms_cp_error_m: 0.014805440989314068
    max_com_height_error_m: 0.0041961372797375
    max_torso_tilt_deg: 9.845349184259108
    rms_cam: 0.0323293168901513
    peak_cam: 0.11102715687263104
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  push_15n_20n:cp:
    status: fell
    fell: true
    fall_time_s: 2.23
    max_cp_error_m: 0.20518694598410753
    rms_cp_error_m: 0.05604873253909146
    max_com_height_error_m: 0.037218911336693944
    max_torso_tilt_deg: 45.25869215972712
    rms_cam: 0.12905676775911215
    peak_cam: 0.43459396665574856
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  push_15n_20n:cp+cam:
    status: fell
    fell: true
    fall_time_s: 2.123
    max_cp_error_m: 0.21190795379682442
    rms_cp_error_m: 0.0711353253356358
    max_com_height_error_m: 0.05793160381276172
    max_torso_tilt_deg: 31.199583838525417
    rms_cam: 0.049217347626677156
    peak_cam: 0.12368044527891092
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
  kick:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.022175304207051744
    rms_cp_error_m: 0.009102804756322158
    max_com_height_error_m: 0.005947109756711644
    max_torso_tilt_deg: 23.25228333534152
    rms_cam: 0.011324096845863926
    peak_cam: 0.10288606220278423
    swing_foot_rms_m: 0.02119225112916087
    ball_distance_m: 2.576344195244885
    ball_speed_mps: 3.606833960254778
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.1944976181308007
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.022175304207051744
    rms_cp_error_m: 0.009160087296007095
    max_com_height_error_m: 0.005241729132496653
    max_torso_tilt_deg: 23.026531452258816
    rms_cam: 0.011085281589796122
    peak_cam: 0.10716772645959782
    swing_foot_rms_m: 0.020518105084231828
    ball_distance_m: 2.7105596890080705
    ball_speed_mps: 3.7805443684703053
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.1944976181308007
  emulated_balance:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0002885274017579177
    rms_cp_error_m: 5.9160766835168474e-05
    max_com_height_error_m: 4.3628066637158014e-05
    max_torso_tilt_deg: 0.02611224327924846
    rms_cam: 0.00010640486452273684
    peak_cam: 0.0008842679274144924
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.025106723129178606
    joint_tracking_rms_rad: 0.000411805345653546
    switch_torque_jump_nm: null
  emulated_balance:onboard_angles:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.00037941304440331696
    rms_cp_error_m: 0.00024781032703166824
    max_com_height_error_m: 3.753534388312163e-05
    max_torso_tilt_deg: 0.03085527791588273
    rms_cam: 0.0001195416344601745
    peak_cam: 0.0008842675904887634
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.06971604543051452
    joint_tracking_rms_rad: 0.00046418862556906176
    switch_torque_jump_nm: null
  emulated_kick:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.02182985097311503
    rms_cp_error_m: 0.004359933887919855
    max_com_height_error_m: 0.001027337454446109
    max_torso_tilt_deg: 14.682295079673786
    rms_cam: 0.024866604933414884
    peak_cam: 0.12443685536844624
    swing_foot_rms_m: 0.004841132872830116
    ball_distance_m: 1.6087798210840485
    ball_speed_mps: 1.0905634670386288
    orientation_rms_deg: 0.0963958816505606
    joint_tracking_rms_rad: 0.0073742850762830055
    switch_torque_jump_nm: 0.5988959609841612
  emulated_balance:v6:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.00029347411771128815
    rms_cp_error_m: 6.406856979440488e-05
    max_com_height_error_m: 4.359110195700788e-05
    max_torso_tilt_deg: 0.025910924688906198
    rms_cam: 0.00012968216753179914
    peak_cam: 0.0008993700324225682
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.027853666091700233
    joint_tracking_rms_rad: 0.0004072758709648047
    switch_torque_jump_nm: null
