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
      - 0.026155836513078214
      - 0.026155836514151487
      max_com_height_error_m:
      - 0.002413381413274074
      - 0.0024133814132742404
      max_torso_tilt_deg:
      - 19.444994396511486
      - 19.44499440890842
      rms_cam:
      - 0.010945418891005943
      - 0.010945418896486179
      peak_cam:
      - 0.042622588702608294
      - 0.042622588702652876
      swing_foot_rms_m:
      - 0.012483654806285353
      - 0.012483654807592625
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.499257225177948
      - 1.4992572251807375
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
      - 2.560982638586744
      - 2.5609826390980226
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
      - 0.025717946299700197
      - 0.025717946300040116
      max_com_height_error_m:
      - 0.0035608882572589207
      - 0.0035608882633801353
      max_torso_tilt_deg:
      - 22.211488310111037
      - 22.211488314297647
      rms_cam:
      - 0.013752750353102769
      - 0.013752750353870106
      peak_cam:
      - 0.08019636110510911
      - 0.08019636110517048
      swing_foot_rms_m:
      - 0.012702697716786076
      - 0.012702697716902057
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.4654357639273043
      - 1.465435763927306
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
      - 1.1753843194868974
      - 1.1753843194881883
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
      - 0.02611064362061106
      - 0.026110643620826077
      max_com_height_error_m:
      - 0.002413381413274074
      - 0.0024133814132742404
      max_torso_tilt_deg:
      - 18.34322833479923
      - 18.343228339763833
      rms_cam:
      - 0.010671791772555294
      - 0.010671791772574567
      peak_cam:
      - 0.04124783898132347
      - 0.04124783898132374
      swing_foot_rms_m:
      - 0.01212429723715997
      - 0.012124297238381758
      ball_distance_m:
      - null
      ball_speed_mps:
      - 1.5496294801568782
      - 1.5496294801569341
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
      - 2.7410814802415437
      - 2.7410814859548003
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_15n_20n:cp:
      status:
      - fell
      fell:
      - true
      fall_time_s:
      - 1.2510000000000001
      - 1.2510000000000001
      max_cp_error_m:
      - 0.08845558955892183
      - 0.08845561614106806
      rms_cp_error_m:
      - 0.027680680873884575
      - 0.027680684458085476
      max_com_height_error_m:
      - 0.0323384300370374
      - 0.03233846342218963
      max_torso_tilt_deg:
      - 45.20839845692732
      - 45.20843598037595
      rms_cam:
      - 0.13785141006865873
      - 0.13785142671418324
      peak_cam:
      - 0.5798099490996893
      - 0.5798101157829577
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
      - 12.86352641139148
      - 12.86356343628165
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
      - 1.453
      - 1.982
      max_cp_error_m:
      - 0.10753491990590386
      - 0.25388555504217075
      rms_cp_error_m:
      - 0.04568691574386045
      - 0.10093012613009733
      max_com_height_error_m:
      - 0.0409249752640424
      - 0.05018141357185901
      max_torso_tilt_deg:
      - 45.000787522505576
      - 45.11659535686589
      rms_cam:
      - 0.0915194096536486
      - 0.10375878327846048
      peak_cam:
      - 0.2605350414528721
      - 0.37550576678774866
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
      - 13.580691793230407
      - 13.989215329268308
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.07201634643323503
      - 0.07201634643323533
      pre_push.rms_cp_error_m:
      - 0.012181294519480846
      - 0.012181294519480912
      pre_push.max_com_height_error_m:
      - 0.0008009368938149408
      - 0.0008009368938150518
      pre_push.max_torso_tilt_deg:
      - 4.073654099312123
      - 4.073654099312123
      pre_push.rms_cam:
      - 0.02193249172186536
      - 0.02193249172186542
      pre_push.peak_cam:
      - 0.095958233975759
      - 0.09595823397576017
      pre_push.peak_speed_ratio:
      - 1.0167934092704267
      - 1.0167934092704327
      pre_push.peak_envelope_excess_nm:
      - 0.0
      - 0.0
    push_15n_20n:cp+flywheel:
      status:
      - fell
      fell:
      - true
      fall_time_s:
      - 1.593
      - 1.593
      max_cp_error_m:
      - 0.06394965195714986
      - 0.06394965195715012
      rms_cp_error_m:
      - 0.029237875106469708
      - 0.029237875106469906
      max_com_height_error_m:
      - 0.0027653868605462817
      - 0.0027653868605463927
      max_torso_tilt_deg:
      - 45.05611364321532
      - 45.05611364321647
      rms_cam:
      - 0.10094394465852748
      - 0.10094394465852992
      peak_cam:
      - 0.24638824515645677
      - 0.2463882451564654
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
      - 0.9974994296862718
      - 0.9974994296862756
      peak_envelope_excess_nm:
      - 0.0
      - 0.0
      pre_push.status:
      - ok
      pre_push.fell:
      - false
      pre_push.max_cp_error_m:
      - 0.06394965195714986
      - 0.06394965195715012
      pre_push.rms_cp_error_m:
      - 0.011457107442403061
      - 0.011457107442403133
      pre_push.max_com_height_error_m:
      - 0.0016378728819294586
      - 0.001637872881929625
      pre_push.max_torso_tilt_deg:
      - 4.73716129165248
      - 4.737161291652558
      pre_push.rms_cam:
      - 0.028485103949069772
      - 0.028485103949069904
      pre_push.peak_cam:
      - 0.16844632315809263
      - 0.16844632315809338
      pre_push.peak_speed_ratio:
      - 0.9974994296862718
      - 0.9974994296862756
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
      - 0.014757550447076473
      - 0.014757550447076762
      max_com_height_error_m:
      - 0.003346183065597308
      - 0.0033461830655979186
      max_torso_tilt_deg:
      - 10.006817564461098
      - 10.006817564461427
      rms_cam:
      - 0.02341790938839968
      - 0.023417909388400077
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
      - 1.1579513852335845
      - 1.1579513852337358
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
      - 27.376800000000003
      - 27.376800000000003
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
    rms_cp_error_m: 0.014757550447076762
    max_com_height_error_m: 0.0033461830655976965
    max_torso_tilt_deg: 10.006817564461134
    rms_cam: 0.023417909388399733
    peak_cam: 0.11111448574571119
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 1.1579513852336583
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
    status: fell
    fell: true
    fall_time_s: 1.2510000000000001
    max_cp_error_m: 0.08845561614106806
    rms_cp_error_m: 0.027680682605978352
    max_com_height_error_m: 0.032338437724829444
    max_torso_tilt_deg: 45.20840562916701
    rms_cam: 0.13785141006865873
    peak_cam: 0.5798099490996893
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 12.86355564182647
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
    fall_time_s: 1.455
    max_cp_error_m: 0.10753491990590386
    rms_cp_error_m: 0.04568691574386045
    max_com_height_error_m: 0.0409249752640424
    max_torso_tilt_deg: 45.000787522505576
    rms_cam: 0.10247805214716645
    peak_cam: 0.37550576678774866
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 13.58620706139372
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.07201634643323504
    pre_push.rms_cp_error_m: 0.012181294519480855
    pre_push.max_com_height_error_m: 0.0008009368938149408
    pre_push.max_torso_tilt_deg: 4.073654099312123
    pre_push.rms_cam: 0.02193249172186539
    pre_push.peak_cam: 0.09595823397576017
    pre_push.peak_speed_ratio: 1.0167934092704327
    pre_push.peak_envelope_excess_nm: 0.0
  kick:base:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.046563670713101524
    rms_cp_error_m: 0.02615583651384462
    max_com_height_error_m: 0.0024133814132742404
    max_torso_tilt_deg: 19.444994405248536
    rms_cam: 0.010945418894874864
    peak_cam: 0.04262258870263829
    swing_foot_rms_m: 0.01248365480719155
    ball_distance_m: null
    ball_speed_mps: 1.4992572251798721
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0798531304012331
    peak_speed_ratio: 2.5609826389391825
    peak_envelope_excess_nm: 0.0
  kick:spl_ball:
    status: ok
    fell: false
    fall_time_s: null
    max_cp_error_m: 0.046563670713101524
    rms_cp_error_m: 0.02611064362075511
    max_com_height_error_m: 0.0024133814132742404
    max_torso_tilt_deg: 18.343228336523556
    rms_cam: 0.01067179177257185
    peak_cam: 0.04124783898132354
    swing_foot_rms_m: 0.012124297237954853
    ball_distance_m: null
    ball_speed_mps: 1.5496294801569057
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0798531304012331
    peak_speed_ratio: 2.7410814821928304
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
    fall_time_s: 1.593
    max_cp_error_m: 0.06394965195715009
    rms_cp_error_m: 0.029237875106469895
    max_com_height_error_m: 0.0027653868605463927
    max_torso_tilt_deg: 45.05611364321548
    rms_cam: 0.1009439446585278
    peak_cam: 0.24638824515645677
    swing_foot_rms_m: null
    ball_distance_m: null
    ball_speed_mps: null
    ball_at_rest: null
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: null
    peak_speed_ratio: 0.9974994296862718
    peak_envelope_excess_nm: 0.0
    pre_push.status: ok
    pre_push.fell: false
    pre_push.max_cp_error_m: 0.06394965195715009
    pre_push.rms_cp_error_m: 0.011457107442403127
    pre_push.max_com_height_error_m: 0.001637872881929514
    pre_push.max_torso_tilt_deg: 4.73716129165248
    pre_push.rms_cam: 0.028485103949069814
    pre_push.peak_cam: 0.16844632315809296
    pre_push.peak_speed_ratio: 0.9974994296862718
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
    peak_envelope_excess_nm: 27.376800000000003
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
    rms_cp_error_m: 0.02571794629991802
    max_com_height_error_m: 0.0035608882594546643
    max_torso_tilt_deg: 22.2114883127952
    rms_cam: 0.013752750353594714
    peak_cam: 0.08019636110514766
    swing_foot_rms_m: 0.012702697716827973
    ball_distance_m: null
    ball_speed_mps: 1.465435763927305
    ball_at_rest: false
    orientation_rms_deg: null
    joint_tracking_rms_rad: null
    switch_torque_jump_nm: 0.0823332544808815
    peak_speed_ratio: 1.1753843194879419
    peak_envelope_excess_nm: 0.0
