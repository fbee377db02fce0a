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
      - 0.0006822033042769431
      - 0.0006822033042771968
      max_com_height_error_m:
      - 0.0003858233336793693
      - 0.0003858233336793693
      max_torso_tilt_deg:
      - 0.3489045955105437
      - 0.3489045955105437
      rms_cam:
      - 0.0017508363597355551
      - 0.0017508363597357381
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
      - 0.06366633881241784
      - 0.06366633881242564
      joint_tracking_rms_rad:
      - 0.0015514069652524012
      - 0.0015514069652526612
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
      - 0.000732384135856871
      - 0.0007323841358570185
      max_com_height_error_m:
      - 0.0003924484517333626
      - 0.00039244845173341814
      max_torso_tilt_deg:
      - 0.344056916956958
      - 0.344056916956958
      rms_cam:
      - 0.0017062433800570358
      - 0.001706243380057185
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
      - 0.07251349998012514
      - 0.07251349998013666
      joint_tracking_rms_rad:
      - 0.0015433699794880295
      - 0.0015433699794883441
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
      - 0.0007667911404796882
      - 0.0007667911404797293
      max_com_height_error_m:
      - 0.000399881988545181
      - 0.000399881988545292
      max_torso_tilt_deg:
      - 0.3671556143226194
      - 0.3671556143226194
      rms_cam:
      - 0.0022214478813143146
      - 0.0022214478813144096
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
      - 0.04568635383811434
      - 0.04568635383814556
      joint_tracking_rms_rad:
      - 0.0014167844267204677
      - 0.0014167844267209194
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
      - 0.037930940624376144
      - 0.03793094062793869
      rms_cp_error_m:
      - 0.009333903673852955
      - 0.009333903674505104
      max_com_height_error_m:
      - 0.0023341922504571677
      - 0.002334192250561251
      max_torso_tilt_deg:
      - 14.543852124446804
      - 14.543852125327964
      rms_cam:
      - 0.030986103011795812
      - 0.030986103011874613
      peak_cam:
      - 0.1846387275172438
      - 0.1846387275182549
      swing_foot_rms_m:
      - 0.01346553413746791
      - 0.013465534138234356
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.1537686902132624
      - 1.1537686902294446
      ball_at_rest:
      - false
      orientation_rms_deg:
      - 0.20013643213914198
      - 0.200136432566866
      joint_tracking_rms_rad:
      - 0.00989182926317289
      - 0.009891829263602426
      switch_torque_jump_nm:
      - 0.5816671139721921
      - 0.581667113990316
      peak_speed_ratio:
      - 1.1463817428763086
      - 1.1463817428842042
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
      - 0.026069193520395058
      - 0.026069193521037527
      max_com_height_error_m:
      - 0.0046415036707389
      - 0.0046415036828647005
      max_torso_tilt_deg:
      - 24.207149218325405
      - 24.207149224730745
      rms_cam:
      - 0.013114516486253978
      - 0.013114516509076503
      peak_cam:
      - 0.06631483933343586
      - 0.06631483964260872
      swing_foot_rms_m:
      - 0.012982793733574234
      - 0.012982793735404329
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
      - 1.1260089882293371
      - 1.1260089882293505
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
      - 0.025725530587447958
      - 0.025725530587449846
      max_com_height_error_m:
      - 0.005513935414435234
      - 0.005513935414441007
      max_torso_tilt_deg:
      - 28.36630613147146
      - 28.36630613149717
      rms_cam:
      - 0.01779964517090907
      - 0.01779964517092468
      peak_cam:
      - 0.11936314489189627
      - 0.11936314489192335
      swing_foot_rms_m:
      - 0.013222994128405155
      - 0.013222994128409861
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
      - 1.4018042534758806
      - 1.4018042535347315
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
      - 0.02608707788504196
      - 0.02608707788507345
      max_com_height_error_m:
      - 0.0038323725434083467
      - 0.0038323725437958145
      max_torso_tilt_deg:
      - 20.539791886392305
      - 20.53979188656298
      rms_cam:
      - 0.011653094142941236
      - 0.011653094143020902
      peak_cam:
      - 0.05572103178472812
      - 0.05572103178574906
      swing_foot_rms_m:
      - 0.012761438322876779
      - 0.012761438322897806
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.5579670476418563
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
      - 1.1345118582022773
      - 1.134511858202288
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
      - 0.023719987575536998
      - 0.023719987575620202
      max_com_height_error_m:
      - 0.004999041287166994
      - 0.004999041287266692
      max_torso_tilt_deg:
      - 11.467980843615154
      - 11.467980843786643
      rms_cam:
      - 0.043511424333269454
      - 0.043511424334048886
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
      - ok
      fell:
      - false
      fall_time_s:
      - null
      max_cp_error_m:
      - 0.34024971211773236
      - 0.34024972277866905
      rms_cp_error_m:
      - 0.10159342827168387
      - 0.10159342841578864
      max_com_height_error_m:
      - 0.04400091733699049
      - 0.0440009184372008
      max_torso_tilt_deg:
      - 28.191901969533227
      - 28.191901969678863
      rms_cam:
      - 0.09969928923239388
      - 0.09969928959400245
      peak_cam:
      - 0.35466160759982046
      - 0.3546616129738488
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
      - 3.6514239750591897
      - 3.651423975330711
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.07202501169880043
      - 0.07202501169880073
      pre_push.rms_cp_error_m:
      - 0.012185719224987918
      - 0.012185719224987974
      pre_push.max_com_height_error_m:
      - 0.0007774671960125712
      - 0.0007774671960127377
      pre_push.max_torso_tilt_deg:
      - 4.06580440502203
      - 4.06580440502212
      pre_push.rms_cam:
      - 0.021884211780547787
      - 0.021884211780547887
      pre_push.peak_cam:
      - 0.09228829468989087
      - 0.0922882946898913
      pre_push.peak_speed_ratio:
      - 1.0359494098647226
      - 1.0359494098647253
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
    rms_cp_error_m: 0.023719987575615453
    max_com_height_error_m: 0.004999041287261086
    max_torso_tilt_deg: 11.467980843624623
    rms_cam: 0.04351142433331285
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
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.34024972277866905
    rms_cp_error_m: 0.10159342827168387
    max_com_height_error_m: 0.04400091733699049
    max_torso_tilt_deg: 28.191901969678863
    rms_cam: 0.09969928959400245
    peak_cam: 0.35466160759982046
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 3.6514239750591897
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.0720250116988005
    pre_push.rms_cp_error_m: 0.012185719224987937
    pre_push.max_com_height_error_m: 0.0007774671960125712
    pre_push.max_torso_tilt_deg: 4.06580440502203
    pre_push.rms_cam: 0.021884211780547787
    pre_push.peak_cam: 0.09228829468989119
    pre_push.peak_speed_ratio: 1.0359494098647253
    pre_push.peak_envelope_excess_nm: 0.0
  kick:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.046563670713101524
    rms_cp_error_m: 0.026069193520395058
    max_com_height_error_m: 0.0046415036828647005
    max_torso_tilt_deg: 24.20714922449185
    rms_cam: 0.013114516509076503
    peak_cam: 0.06631483964260872
    swing_foot_rms_m: 0.012982793733574234
    ball_distance_m: null
    ball_speed_mps: 1.529922747725546
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0798531304012331
    peak_speed_ratio: 1.1260089882293371
    peak_envelope_excess_nm: 0.0
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.046563670713101524
    rms_cp_error_m: 0.02608707788507345
    max_com_height_error_m: 0.0038323725437958145
    max_torso_tilt_deg: 20.539791886535404
    rms_cam: 0.011653094142941236
    peak_cam: 0.05572103178472812
    swing_foot_rms_m: 0.012761438322897806
    ball_distance_m: null
    ball_speed_mps: 1.5579670476418577
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0798531304012331
    peak_speed_ratio: 1.134511858202278
    peak_envelope_excess_nm: 0.0
  emulated_balance:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.002612826780858711
    rms_cp_error_m: 0.0006822033042771968
    max_com_height_error_m: 0.0003858233336793693
    max_torso_tilt_deg: 0.3489045955105437
    rms_cam: 0.0017508363597357381
    peak_cam: 0.010847448995775605
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: 0.06366633881241784
    joint_tracking_rms_rad: 0.0015514069652524012
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.09736163079626277
    peak_envelope_excess_nm: 0.0
  emulated_balance:onboard_angles:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0025607605957020415
    rms_cp_error_m: 0.0007323841358570185
    max_com_height_error_m: 0.00039244845173341814
    max_torso_tilt_deg: 0.344056916956958
    rms_cam: 0.0017062433800570358
    peak_cam: 0.010847448995775605
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: 0.07251349998013029
    joint_tracking_rms_rad: 0.0015433699794880574
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.09736163079626277
    peak_envelope_excess_nm: 0.0
  emulated_kick:ekf:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.037930940625117704
    rms_cp_error_m: 0.009333903674138683
    max_com_height_error_m: 0.0023341922505351054
    max_torso_tilt_deg: 14.543852125016166
    rms_cam: 0.030986103011795812
    peak_cam: 0.18463872751801644
    swing_foot_rms_m: 0.013465534138011699
    ball_distance_m: null
    ball_speed_mps: 1.153768690213664
    ball_at_rest: false
    orientation_rms_deg: 0.20013643245104204
    joint_tracking_rms_rad: 0.009891829263180293
    switch_torque_jump_nm: 0.5816671139722227
    peak_speed_ratio: 1.1463817428771896
    peak_envelope_excess_nm: 0.0
  emulated_balance:v6:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.0027188145470212715
    rms_cp_error_m: 0.0007667911404796991
    max_com_height_error_m: 0.000399881988545181
    max_torso_tilt_deg: 0.3671556143226194
    rms_cam: 0.0022214478813143146
    peak_cam: 0.01175639521335851
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: 0.04568635383811786
    joint_tracking_rms_rad: 0.0014167844267204677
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
    rms_cp_error_m: 0.025725530587447958
    max_com_height_error_m: 0.005513935414441007
    max_torso_tilt_deg: 28.36630613149717
    rms_cam: 0.017799645170920125
    peak_cam: 0.11936314489189627
    swing_foot_rms_m: 0.013222994128409861
    ball_distance_m: null
    ball_speed_mps: 1.5488722355132574
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0823332544808815
    peak_speed_ratio: 1.4018042535347315
    peak_envelope_excess_nm: 0.0
