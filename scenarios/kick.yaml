# Paper Sec. VI-B / Fig. 5: the dynamic kick in simulation. The NAO starts in double
# support, moves its CP target onto the left foot, switches to single support, winds up and
# swings the right foot forward into a 70 g ball (the paper's simulated ball), then
# recovers and holds. Variant spl_ball: the real 45 g SPL ball.
# Run it:  naowbc run scenarios/kick.yaml      then: rerun results/kick/<run>/recording.rrd
#
# Motors: each joint inside its V5 DC motor's torque-speed envelope, with gearbox friction
# (backend.actuators: motor). The paper's swing, 27 cm in 0.1 s, needs the hip pitch at
# ~16 rad/s, 2.4x its no-load speed; this swing is timed for the motors: 20 cm in 0.18 s
# after a 5 cm wind-up (the swing hip passes its no-load speed, up to 1.46x: README,
# issue 10). Variant ideal: the paper's Sec. VI robot (stall torque only, no
# speed limit, no friction) with the paper's 27 cm in 0.1 s after a 10 cm wind-up.
#
# Priorities (paper Sec. VII-D, with the CAM task of the complete balance controller of
# Sec. VI-B): CoM height > CP > swing-foot pose > CAM > posture. Balance gains as in the
# push scenarios; the swing foot is critically damped at 20 rad/s (kp 400, kd 40) and
# follows the trajectory's own velocity and acceleration. On motors the CAM damping is
# 5 (20 on ideal actuators): at 20 its arm swings against the kick drive the arm joints to
# their speed limits, where the controller holds and releases them tick by tick.
name: kick
description: "Fig. 5: dynamic kick of a 70 g ball, CP + CAM balance on the left foot, V5 motors"
duration: 20.0            # s: the ball rolls to rest (< 2 cm/s) well before the end
backend: {type: dart, physics_dt: 0.001, ground_friction: 0.7, actuators: motor}
controller:
  dt: 0.001
  tasks:
    - {type: com_height, kp: 100.0, kd: 20.0}
    - {type: capture_point, k: 0.5}
    - {type: foot_pose, foot: right, kp: 400.0, kd: 40.0}
    - {type: cam, kd: 5.0}
    - {type: posture, kp: 50.0, kd: 10.0}
initial:
  support: double
ball:
  mass: 0.07          # kg, the paper's simulated ball
  radius: 0.05        # m, the SPL ball (B-Human and Webots models, docs/nao-hardware.md §9)
  position: [0.17, -0.056]   # 1 cm ahead of the right toe, on the right sole's centre line
  linear_damping: 0.17       # Webots SPLBall rolling resistance (fraction lost per second)
  angular_damping: 0.7
kick:
  stance: left
  shift_start: 0.5      # s
  shift_duration: 1.0   # s, CP target: support centre -> left-sole centre (sinusoid)
  settle_duration: 0.5  # s, CP target held on the left sole, still in double support
  switch_duration: 0.05 # s, torque blend double -> single support
  lift_duration: 0.4    # s
  lift_height: 0.04     # m, sole height during wind-up and swing (ball centre at 5 cm)
  windup_duration: 0.4  # s
  windup_back: 0.05     # m
  swing_distance: 0.20  # m (paper: 27 cm, variant ideal)
  swing_duration: 0.18  # s (paper: 0.1 s, variant ideal)
  recover_duration: 0.6 # s
variants:
  spl_ball:
    ball: {mass: 0.045}   # the real 2016 SPL ball (B-Human: 45 g; Webots: 44 g)
  rotors:  # the arm and head motors' rotor inertia, t_m = 8 ms assumed (README, issue 10)
    backend: {rotor_time_constant_s: 0.008}
  end_stops:  # joint limits left to DART's end stops, as before the controller held them
    controller: {hold_joint_limits: false}
  ideal:  # the paper's Sec. VI robot and kick: stall torque only, 27 cm in 0.1 s
    backend: {actuators: ideal}
    controller: &ideal_controller
      tasks:
        - {type: com_height, kp: 100.0, kd: 20.0}
        - {type: capture_point, k: 0.5}
        - {type: foot_pose, foot: right, kp: 400.0, kd: 40.0}
        - {type: cam, kd: 20.0}
        - {type: posture, kp: 50.0, kd: 10.0}
    kick: {windup_back: 0.10, swing_distance: 0.27, swing_duration: 0.1}
  ideal_spl_ball:
    backend: {actuators: ideal}
    controller: *ideal_controller
    kick: {windup_back: 0.10, swing_distance: 0.27, swing_duration: 0.1}
    ball: {mass: 0.045}
