# naowbc regression baseline: the suite, per-metric tolerances, the spread of every metric
# across OpenBLAS kernels (measured by hand) and the stored results.
# Rewrite the results:  naowbc regress --baseline <this file> --update
# Re-measure the spread (one command per kernel, the variable set by hand, never in CI):
#   for k in Haswell SkylakeX Prescott Sandybridge Nehalem; do
#     OPENBLAS_CORETYPE=$k naowbc regress --baseline <this file> --save-run /tmp/$k.json; done
#   naowbc regress --baseline <this file> --spread /tmp/*.json
suite:
- scenario: ../scenarios/balance_left.yaml
  duration: 3.0
- scenario: ../scenarios/push_cp_20N.yaml
  duration: 3.0
- scenario: ../scenarios/push_cp_20N.yaml
  variant: ideal
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp+cam
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp+flywheel
  duration: 3.0
- scenario: ../scenarios/push_15N_20N.yaml
  variant: cp+flywheel_ideal
  duration: 3.0
- scenario: ../scenarios/kick.yaml
  duration: 4.0
- scenario: ../scenarios/kick.yaml
  variant: spl_ball
  duration: 4.0
- scenario: ../scenarios/kick.yaml
  variant: rotors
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
spread:
  kernels:
  - Haswell
  - Katmai
  - Nehalem
  - Katmai
  - Sandybridge
  - SkylakeX
  margin: 1.0
  runs:
    balance_left:base:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.0006486025853157367
      - 0.0006486025853158291
      rms_cp_error_m:
      - 0.00028031932162452726
      - 0.0002803193216247363
      max_com_height_error_m:
      - 0.0001338129863615034
      - 0.00013381298636166994
      max_torso_tilt_deg:
      - 0.06129563756606182
      - 0.06129563756606182
      rms_cam:
      - 0.00013858401099806363
      - 0.00013858401099813342
      peak_cam:
      - 0.0026256328124887617
      - 0.0026256328124887843
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 0.3926469904756059
      - 0.3926469904756076
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    emulated_balance:ekf:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.0026128267808583944
      - 0.0026128267808587136
      rms_cp_error_m:
      - 0.0006825718547430312
      - 0.0006825718547433751
      max_com_height_error_m:
      - 0.0003858233336793693
      - 0.0003858233336793693
      max_torso_tilt_deg:
      - 0.3489045955105437
      - 0.3489045955105437
      rms_cam:
      - 0.001750653130566237
      - 0.001750653130566373
      peak_cam:
      - 0.010847448995775307
      - 0.010847448995775605
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - 0.06399504343829435
      - 0.06399504343832373
      joint_tracking_rms_rad:
      - 0.0015511366884161137
      - 0.0015511366884163609
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 0.09736163079625974
      - 0.09736163079626277
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    emulated_balance:onboard_angles:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.0025607605957020415
      - 0.0025607605957022514
      rms_cp_error_m:
      - 0.0007317221010689441
      - 0.0007317221010690531
      max_com_height_error_m:
      - 0.0003924484517333626
      - 0.00039244845173341814
      max_torso_tilt_deg:
      - 0.344056916956958
      - 0.344056916956958
      rms_cam:
      - 0.0017057072109804047
      - 0.0017057072109804994
      peak_cam:
      - 0.010847448995775307
      - 0.010847448995775605
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - 0.07235944569787006
      - 0.07235944569787432
      joint_tracking_rms_rad:
      - 0.0015463862878470802
      - 0.0015463862878473764
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 0.09736163079625974
      - 0.09736163079626277
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    emulated_balance:v6:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.002718814547021205
      - 0.0027188145470213084
      rms_cp_error_m:
      - 0.000766689740810193
      - 0.0007666897408102284
      max_com_height_error_m:
      - 0.000399881988545181
      - 0.000399881988545292
      max_torso_tilt_deg:
      - 0.3671556143226194
      - 0.3671556143226194
      rms_cam:
      - 0.002221540683187092
      - 0.0022215406831871693
      peak_cam:
      - 0.011756395213358466
      - 0.011756395213358578
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - 0.04567773247257822
      - 0.0456777324726142
      joint_tracking_rms_rad:
      - 0.001416822346040168
      - 0.0014168223460405956
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 0.09333220956992701
      - 0.09333220956992937
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    emulated_kick:ekf:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.03671490887064046
      - 0.036714908874099034
      rms_cp_error_m:
      - 0.009051545483749247
      - 0.009051545484177635
      max_com_height_error_m:
      - 0.0022846575166757255
      - 0.002284657516814448
      max_torso_tilt_deg:
      - 14.764163560428193
      - 14.764163561285658
      rms_cam:
      - 0.03080695274096013
      - 0.030806952741083297
      peak_cam:
      - 0.1807920356660104
      - 0.18079203566827376
      swing_foot_rms_m:
      - 0.012493486763701862
      - 0.012493486763976066
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.1604662946967348
      - 1.1604662947097815
      ball_at_rest:
      - false
      orientation_rms_deg:
      - 0.17716054737065046
      - 0.17716054781804125
      joint_tracking_rms_rad:
      - 0.009895837113116512
      - 0.00989583711338299
      switch_torque_jump_nm:
      - 0.579529852913846
      - 0.5795298529278194
      peak_speed_ratio:
      - 1.1488003089019476
      - 1.1488003089026522
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    kick:base:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.04656367071310136
      - 0.04656367071310176
      rms_cp_error_m:
      - 0.026075268955537616
      - 0.02607526895681798
      max_com_height_error_m:
      - 0.004700379904250318
      - 0.004700379906801444
      max_torso_tilt_deg:
      - 24.283105826432877
      - 24.283105842492898
      rms_cam:
      - 0.013126055289348218
      - 0.013126055300742838
      peak_cam:
      - 0.06629769740163306
      - 0.06629769756028035
      swing_foot_rms_m:
      - 0.012991136438982259
      - 0.012991136440472062
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.5299227477255186
      - 1.529922747725546
      ball_at_rest:
      - false
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - 0.07985313040120134
      - 0.0798531304012331
      peak_speed_ratio:
      - 1.5539909160406271
      - 1.5539909164138277
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    kick:rotors:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.0455651659687791
      - 0.04556516596878033
      rms_cp_error_m:
      - 0.025720422659529885
      - 0.025720422659532557
      max_com_height_error_m:
      - 0.005519730812995005
      - 0.005519730813004886
      max_torso_tilt_deg:
      - 28.369051878222106
      - 28.369051878252698
      rms_cam:
      - 0.017801150433931594
      - 0.01780115043394033
      peak_cam:
      - 0.11936452408360188
      - 0.1193645240836329
      swing_foot_rms_m:
      - 0.013227689689760957
      - 0.013227689689779401
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.5488722355132574
      - 1.5488722355132585
      ball_at_rest:
      - false
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - 0.0823332544808815
      - 0.08233325448088741
      peak_speed_ratio:
      - 1.4060508432565462
      - 1.4060508433182106
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    kick:spl_ball:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.04656367071310136
      - 0.04656367071310176
      rms_cp_error_m:
      - 0.02607096440900079
      - 0.026070964409031634
      max_com_height_error_m:
      - 0.004543375298513508
      - 0.004543375298530272
      max_torso_tilt_deg:
      - 23.28824639150518
      - 23.28824639166353
      rms_cam:
      - 0.012601554004846773
      - 0.012601554004891704
      peak_cam:
      - 0.05567253505006234
      - 0.05567253505065272
      swing_foot_rms_m:
      - 0.012821311034691186
      - 0.012821311034707883
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.5579670476418577
      - 1.5579670476418577
      ball_at_rest:
      - false
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - 0.07985313040120134
      - 0.0798531304012331
      peak_speed_ratio:
      - 1.1808170505059674
      - 1.180817051066678
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_15n_20n:cp:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.06706392610569649
      - 0.06706392610569913
      rms_cp_error_m:
      - 0.023729496041307127
      - 0.023729496041389547
      max_com_height_error_m:
      - 0.005023171898684731
      - 0.005023171898771994
      max_torso_tilt_deg:
      - 11.456605223524507
      - 11.456605223540967
      rms_cam:
      - 0.043520043392159334
      - 0.043520043392597206
      peak_cam:
      - 0.15476344282629773
      - 0.15476344282630092
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 1.0262722282494412
      - 1.0262722282496668
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.06704526013550308
      - 0.06704526013550617
      pre_push.rms_cp_error_m:
      - 0.011695735893030116
      - 0.01169573589303016
      pre_push.max_com_height_error_m:
      - 0.001102951565060184
      - 0.0011029515650606836
      pre_push.max_torso_tilt_deg:
      - 5.446880778872181
      - 5.446880778872383
      pre_push.rms_cam:
      - 0.03122696313400962
      - 0.031226963134010095
      pre_push.peak_cam:
      - 0.15476344282629773
      - 0.15476344282630092
      pre_push.peak_speed_ratio:
      - 1.0262722282494412
      - 1.0262722282496668
      pre_push.peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_15n_20n:cp+cam:
      status:
      - fell
      fell:
      - true
      fall_time_s:
      - 2.745
      - 2.746
      max_cp_error_m:
      - 0.2615344647474564
      - 0.2712522807019975
      rms_cp_error_m:
      - 0.07935042220438704
      - 0.07981246983669237
      max_com_height_error_m:
      - 0.0661484592716283
      - 0.0676211302853478
      max_torso_tilt_deg:
      - 45.05090378166912
      - 45.20909178943188
      rms_cam:
      - 0.09370340996350592
      - 0.09521107985773031
      peak_cam:
      - 0.5102426731000129
      - 0.525984243338404
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 1.6700294508537017
      - 2.021385819245988
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.07203322722088364
      - 0.07203322722088389
      pre_push.rms_cp_error_m:
      - 0.012185799868370603
      - 0.012185799868370657
      pre_push.max_com_height_error_m:
      - 0.0007774671960125712
      - 0.0007774671960127377
      pre_push.max_torso_tilt_deg:
      - 4.065408398856259
      - 4.0654083988563485
      pre_push.rms_cam:
      - 0.021882881524842582
      - 0.021882881524842687
      pre_push.peak_cam:
      - 0.09228829468989087
      - 0.0922882946898913
      pre_push.peak_speed_ratio:
      - 1.0360747903947907
      - 1.0360747903947929
      pre_push.peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_15n_20n:cp+flywheel:
      status:
      - fell
      fell:
      - true
      fall_time_s:
      - 1.594
      - 1.594
      max_cp_error_m:
      - 0.06395225316579355
      - 0.06395225316579377
      rms_cp_error_m:
      - 0.029240924210399317
      - 0.029240924210399498
      max_com_height_error_m:
      - 0.0027452760949817634
      - 0.0027452760949818744
      max_torso_tilt_deg:
      - 45.05752802880151
      - 45.057528028803105
      rms_cam:
      - 0.10086161809929266
      - 0.10086161809929582
      peak_cam:
      - 0.24616007859927583
      - 0.24616007859929034
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 0.9973166956787762
      - 0.9973166956787799
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.06395225316579355
      - 0.06395225316579377
      pre_push.rms_cp_error_m:
      - 0.011455403784050838
      - 0.0114554037840509
      pre_push.max_com_height_error_m:
      - 0.0016128086099422845
      - 0.0016128086099425065
      pre_push.max_torso_tilt_deg:
      - 4.733830898682607
      - 4.733830898682607
      pre_push.rms_cam:
      - 0.028461770323059726
      - 0.028461770323059892
      pre_push.peak_cam:
      - 0.16830669252247463
      - 0.1683066925224757
      pre_push.peak_speed_ratio:
      - 0.9973166956787762
      - 0.9973166956787799
      pre_push.peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_15n_20n:cp+flywheel_ideal:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.0655498671834674
      - 0.06554986718346753
      rms_cp_error_m:
      - 0.0167089433002441
      - 0.016708943300244156
      max_com_height_error_m:
      - 0.0004054216825275514
      - 0.00040542168252771793
      max_torso_tilt_deg:
      - 33.344253189004405
      - 33.34425318900468
      rms_cam:
      - 0.0532550482565865
      - 0.053255048256586876
      peak_cam:
      - 0.1953286113813942
      - 0.1953286113813955
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 1.246752217776745
      - 1.2467522177767474
      peak_envelope_excess_nm:
      - 0.34034596264360606
      - 0.34034596264361316
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.0655498671834674
      - 0.06554986718346753
      pre_push.rms_cp_error_m:
      - 0.011850915711949227
      - 0.011850915711949251
      pre_push.max_com_height_error_m:
      - 0.0004049010896511329
      - 0.00040490108965129945
      pre_push.max_torso_tilt_deg:
      - 3.9126388452754277
      - 3.9126388452755214
      pre_push.rms_cam:
      - 0.02864760338765564
      - 0.028647603387655738
      pre_push.peak_cam:
      - 0.17207371031922802
      - 0.1720737103192287
      pre_push.peak_speed_ratio:
      - 1.246752217776745
      - 1.2467522177767474
      pre_push.peak_envelope_excess_nm:
      - 0.34034596264360606
      - 0.34034596264361316
    push_cp_20n:base:
      status:
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.0528586629349568
      - 0.052858662934957154
      rms_cp_error_m:
      - 0.014748666701965873
      - 0.014748666701966073
      max_com_height_error_m:
      - 0.003350925377660796
      - 0.0033509253776617953
      max_torso_tilt_deg:
      - 10.006817564461098
      - 10.006817564461427
      rms_cam:
      - 0.02341520141738792
      - 0.023415201417388405
      peak_cam:
      - 0.11111448574571034
      - 0.11111448574571307
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 1.114378694069795
      - 1.1143786940698293
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.0528586629349568
      - 0.052858662934957154
      pre_push.rms_cp_error_m:
      - 0.009429472553641656
      - 0.009429472553641715
      pre_push.max_com_height_error_m:
      - 0.0014598354917609857
      - 0.0014598354917611522
      pre_push.max_torso_tilt_deg:
      - 4.8416607722958585
      - 4.8416607722960086
      pre_push.rms_cam:
      - 0.02214536900396476
      - 0.022145369003965517
      pre_push.peak_cam:
      - 0.11111448574571034
      - 0.11111448574571307
      pre_push.peak_speed_ratio:
      - 1.0400975114560918
      - 1.0400975114560962
      pre_push.peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_cp_20n:ideal:
      status:
      - fell
      fell:
      - true
      fall_time_s:
      - 1.601
      - 2.085
      max_cp_error_m:
      - 0.08448624765617221
      - 0.49888890549257126
      rms_cp_error_m:
      - 0.027478698018303705
      - 0.15931405949318703
      max_com_height_error_m:
      - 0.03291080713755126
      - 0.10506722757905201
      max_torso_tilt_deg:
      - 34.749476838695664
      - 45.13061223670066
      rms_cam:
      - 0.15017257351361038
      - 0.20741945357320038
      peak_cam:
      - 0.5460385731982375
      - 0.7952087684669322
      swing_foot_rms_m:
      - null
      ball_distance_m:
      - null
      ball_speed_mps:
      - null
      ball_at_rest:
      - null
      orientation_rms_deg:
      - null
      joint_tracking_rms_rad:
      - null
      switch_torque_jump_nm:
      - null
      peak_speed_ratio:
      - 30.54872356285623
      - 71.6913122411228
      peak_envelope_excess_nm:
      - 361.0512352025233
      - 782.9051097437887
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.05541476057203527
      - 0.05541476057203565
      pre_push.rms_cp_error_m:
      - 0.009895731757189594
      - 0.009895731757189616
      pre_push.max_com_height_error_m:
      - 0.00041791172914196206
      - 0.0004179117291420731
      pre_push.max_torso_tilt_deg:
      - 4.401220064284843
      - 4.401220064285258
      pre_push.rms_cam:
      - 0.021908429223993497
      - 0.02190842922399471
      pre_push.peak_cam:
      - 0.11102715687262639
      - 0.11102715687263215
      pre_push.peak_speed_ratio:
      - 1.3057660808542269
      - 1.305766080854235
      pre_push.peak_envelope_excess_nm:
      - 0.5538119696153819
      - 0.5538119696154435
results:
  balance_left:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0006486025853157682
    rms_cp_error_m: 0.00028031932162452726
    max_com_height_error_m: 0.00013381298636166994
    max_torso_tilt_deg: 0.06129563756606182
    rms_cam: 0.00013858401099806363
    peak_cam: 0.0026256328124887626
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.3926469904756076
    peak_envelope_excess_nm: 0.0
  push_cp_20n:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0528586629349568
    rms_cp_error_m: 0.014748666701966052
    max_com_height_error_m: 0.0033509253776613512
    max_torso_tilt_deg: 10.006817564461134
    rms_cam: 0.023415201417388048
    peak_cam: 0.11111448574571119
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 1.114378694069809
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.0528586629349568
    pre_push.rms_cp_error_m: 0.009429472553641656
    pre_push.max_com_height_error_m: 0.0014598354917609857
    pre_push.max_torso_tilt_deg: 4.8416607722958585
    pre_push.rms_cam: 0.022145369003965094
    pre_push.peak_cam: 0.11111448574571119
    pre_push.peak_speed_ratio: 1.040097511456095
    pre_push.peak_envelope_excess_nm: 0.0
  push_15n_20n:cp:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0670639261056968
    rms_cp_error_m: 0.023729496041383896
    max_com_height_error_m: 0.005023171898690171
    max_torso_tilt_deg: 11.456605223525788
    rms_cam: 0.04352004339218792
    peak_cam: 0.15476344282629773
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 1.0262722282494678
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.06704526013550358
    pre_push.rms_cp_error_m: 0.011695735893030124
    pre_push.max_com_height_error_m: 0.001102951565060184
    pre_push.max_torso_tilt_deg: 5.446880778872248
    pre_push.rms_cam: 0.03122696313400962
    pre_push.peak_cam: 0.15476344282629773
    pre_push.peak_speed_ratio: 1.0262722282494678
    pre_push.peak_envelope_excess_nm: 0.0
  push_15n_20n:cp+cam:
    status: fell
    fell: true
    fall_time_s: 2.745
    max_cp_error_m: 0.2644846746567201
    rms_cp_error_m: 0.07935042220438704
    max_com_height_error_m: 0.0661484592716283
    max_torso_tilt_deg: 45.11896163177181
    rms_cam: 0.09435634403248565
    peak_cam: 0.5207387616119655
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 1.6700294508537017
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.07203322722088369
    pre_push.rms_cp_error_m: 0.012185799868370619
    pre_push.max_com_height_error_m: 0.0007774671960125712
    pre_push.max_torso_tilt_deg: 4.065408398856259
    pre_push.rms_cam: 0.021882881524842582
    pre_push.peak_cam: 0.09228829468989119
    pre_push.peak_speed_ratio: 1.0360747903947929
    pre_push.peak_envelope_excess_nm: 0.0
  kick:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.046563670713101524
    rms_cp_error_m: 0.026075268956598903
    max_com_height_error_m: 0.004700379906796448
    max_torso_tilt_deg: 24.283105841700397
    rms_cam: 0.013126055300255192
    peak_cam: 0.06629769753886747
    swing_foot_rms_m: 0.012991136440472062
    ball_distance_m: null
    ball_speed_mps: 1.529922747725546
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0798531304012331
    peak_speed_ratio: 1.5539909163838659
    peak_envelope_excess_nm: 0.0
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.046563670713101524
    rms_cp_error_m: 0.026070964409031634
    max_com_height_error_m: 0.004543375298530272
    max_torso_tilt_deg: 23.28824639166353
    rms_cam: 0.01260155400487161
    peak_cam: 0.05567253505020112
    swing_foot_rms_m: 0.012821311034691186
    ball_distance_m: null
    ball_speed_mps: 1.5579670476418577
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0798531304012331
    peak_speed_ratio: 1.1808170505059674
    peak_envelope_excess_nm: 0.0
  emulated_balance:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.002612826780858711
    rms_cp_error_m: 0.0006825718547433751
    max_com_height_error_m: 0.0003858233336793693
    max_torso_tilt_deg: 0.3489045955105437
    rms_cam: 0.0017506531305663587
    peak_cam: 0.010847448995775605
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: 0.06399504343829435
    joint_tracking_rms_rad: 0.0015511366884161384
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.09736163079626277
    peak_envelope_excess_nm: 0.0
  emulated_balance:onboard_angles:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0025607605957020415
    rms_cp_error_m: 0.0007317221010690429
    max_com_height_error_m: 0.00039244845173341814
    max_torso_tilt_deg: 0.344056916956958
    rms_cam: 0.0017057072109804047
    peak_cam: 0.010847448995775605
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: 0.07235944569787035
    joint_tracking_rms_rad: 0.0015463862878470802
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.09736163079626277
    peak_envelope_excess_nm: 0.0
  emulated_kick:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.03671490887135246
    rms_cp_error_m: 0.009051545483921753
    max_com_height_error_m: 0.0022846575167841388
    max_torso_tilt_deg: 14.764163560998952
    rms_cam: 0.030806952741026437
    peak_cam: 0.1807920356678591
    swing_foot_rms_m: 0.012493486763888733
    ball_distance_m: null
    ball_speed_mps: 1.1604662946969475
    ball_at_rest: false
    orientation_rms_deg: 0.17716054769385045
    joint_tracking_rms_rad: 0.009895837113116512
    switch_torque_jump_nm: 0.579529852913846
    peak_speed_ratio: 1.1488003089025618
    peak_envelope_excess_nm: 0.0
  emulated_balance:v6:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0027188145470212715
    rms_cp_error_m: 0.000766689740810193
    max_com_height_error_m: 0.000399881988545181
    max_torso_tilt_deg: 0.3671556143226194
    rms_cam: 0.002221540683187092
    peak_cam: 0.01175639521335851
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: 0.04567773247259748
    joint_tracking_rms_rad: 0.001416822346040168
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.09333220956992937
    peak_envelope_excess_nm: 0.0
  push_15n_20n:cp+flywheel:
    status: fell
    fell: true
    fall_time_s: 1.594
    max_cp_error_m: 0.06395225316579373
    rms_cp_error_m: 0.02924092421039947
    max_com_height_error_m: 0.002745276094981819
    max_torso_tilt_deg: 45.057528028802665
    rms_cam: 0.10086161809929482
    peak_cam: 0.24616007859928654
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.9973166956787776
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.06395225316579373
    pre_push.rms_cp_error_m: 0.011455403784050886
    pre_push.max_com_height_error_m: 0.00161280860994234
    pre_push.max_torso_tilt_deg: 4.733830898682607
    pre_push.rms_cam: 0.028461770323059868
    pre_push.peak_cam: 0.16830669252247535
    pre_push.peak_speed_ratio: 0.9973166956787776
    pre_push.peak_envelope_excess_nm: 0.0
  push_15n_20n:cp+flywheel_ideal:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.06554986718346749
    rms_cp_error_m: 0.01670894330024411
    max_com_height_error_m: 0.0004054216825275514
    max_torso_tilt_deg: 33.344253189004405
    rms_cam: 0.05325504825658662
    peak_cam: 0.1953286113813942
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 1.2467522177767458
    peak_envelope_excess_nm: 0.34034596264360994
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.06554986718346749
    pre_push.rms_cp_error_m: 0.011850915711949243
    pre_push.max_com_height_error_m: 0.0004049010896511329
    pre_push.max_torso_tilt_deg: 3.9126388452755214
    pre_push.rms_cam: 0.02864760338765566
    pre_push.peak_cam: 0.1720737103192281
    pre_push.peak_speed_ratio: 1.2467522177767458
    pre_push.peak_envelope_excess_nm: 0.34034596264360994
  push_cp_20n:ideal:
    status: fell
    fell: true
    fall_time_s: 1.601
    max_cp_error_m: 0.08614721294146382
    rms_cp_error_m: 0.03285358974161814
    max_com_height_error_m: 0.06317443782273754
    max_torso_tilt_deg: 45.09767879431079
    rms_cam: 0.20741945357320038
    peak_cam: 0.7952087684669322
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 44.224227416030665
    peak_envelope_excess_nm: 424.68728392382354
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.055414760572035406
    pre_push.rms_cp_error_m: 0.0098957317571896
    pre_push.max_com_height_error_m: 0.00041791172914196206
    pre_push.max_torso_tilt_deg: 4.401220064284843
    pre_push.rms_cam: 0.021908429223993497
    pre_push.peak_cam: 0.11102715687262639
    pre_push.peak_speed_ratio: 1.3057660808542277
    pre_push.peak_envelope_excess_nm: 0.5538119696153884
  kick:rotors:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0455651659687791
    rms_cp_error_m: 0.025720422659529885
    max_com_height_error_m: 0.005519730813004886
    max_torso_tilt_deg: 28.369051878252698
    rms_cam: 0.01780115043394033
    peak_cam: 0.11936452408362141
    swing_foot_rms_m: 0.01322768968977444
    ball_distance_m: null
    ball_speed_mps: 1.5488722355132585
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0823332544808815
    peak_speed_ratio: 1.4060508433182106
    peak_envelope_excess_nm: 0.0
