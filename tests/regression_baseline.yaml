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
    rms_cp_error_m: 0.009102805061275119
    max_com_height_error_m: 0.0059471291937573945
    max_torso_tilt_deg: 23.252093848414113
    rms_cam: 0.011324111220067344
    peak_cam: 0.10288605173249621
    swing_foot_rms_m: 0.021192260252305917
    ball_distance_m: 2.576150976706705
    ball_speed_mps: 3.6068323134210902
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.1944976181308007
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.022175304207051744
    rms_cp_error_m: 0.00916008674764316
    max_com_height_error_m: 0.005241733094532963
    max_torso_tilt_deg: 23.026534540315
    rms_cam: 0.011085279033256902
    peak_cam: 0.10716777477277954
    swing_foot_rms_m: 0.020518110805645987
    ball_distance_m: 2.7103550013440536
    ball_speed_mps: 3.7805437720182953
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.1944976181308007
  emulated_balance:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.00028852740175807197
    rms_cp_error_m: 5.916076683496335e-05
    max_com_height_error_m: 4.3628066637158014e-05
    max_torso_tilt_deg: 0.02611224327924846
    rms_cam: 0.00010640486452273338
    peak_cam: 0.000884267927413406
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.025106723129176618
    joint_tracking_rms_rad: 0.0004118053456536781
    switch_torque_jump_nm: null
  emulated_balance:onboard_angles:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0003794130444035116
    rms_cp_error_m: 0.0002478103270317567
    max_com_height_error_m: 3.753534388317714e-05
    max_torso_tilt_deg: 0.0308552779276948
    rms_cam: 0.0001195416344603585
    peak_cam: 0.0008842675904885358
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.06971604543053246
    joint_tracking_rms_rad: 0.00046418862556920097
    switch_torque_jump_nm: null
  emulated_kick:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.05798295847233238
    rms_cp_error_m: 0.012042998558372025
    max_com_height_error_m: 0.00183042630928415
    max_torso_tilt_deg: 15.823687814074475
    rms_cam: 0.029018596345525494
    peak_cam: 0.14939417772731822
    swing_foot_rms_m: 0.016398202503699166
    ball_distance_m: 1.7413163307408965
    ball_speed_mps: 1.1740757787923275
    orientation_rms_deg: 0.2025429107363054
    joint_tracking_rms_rad: 0.010795439695409265
    switch_torque_jump_nm: 0.5984629915654136
  emulated_balance:v6:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0002934741177116441
    rms_cp_error_m: 6.406856979444737e-05
    max_com_height_error_m: 4.359110195700788e-05
    max_torso_tilt_deg: 0.025910924688906198
    rms_cam: 0.00012968216753183248
    peak_cam: 0.0008993700324238467
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    orientation_rms_deg: 0.027853666091694502
    joint_tracking_rms_rad: 0.00040727587096482567
    switch_torque_jump_nm: null
