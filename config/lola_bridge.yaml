# Defaults of node 'lola_bridge', generated from dmp_kick.nodes.lola_bridge.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
lola_bridge:
  ros__parameters:
    # LoLA's Unix socket (a NAO V6's is /tmp/robocup).
    # read-only
    lola_socket: "/tmp/robocup"
    # Wall seconds without a LoLA state after which the robot goes into the safe hold.
    # range [0.015, 10.0]
    state_timeout: 0.05
    # Wall seconds between attempts to connect to LoLA.
    # range [0.01, 60.0]
    reconnect_period: 0.5
    # Robot seconds between periodic /lola_bridge/status messages (events come at once).
    # range [0.012, 10.0]
    status_period: 0.1
    # Posture the robot moves to after connecting: the kick stance, or the measured one.
    # one of: kick_stance, measured; read-only
    initial_hold: "kick_stance"
    # Seconds of the move to the initial posture after connecting (longer if a joint would move
    #   faster than a quarter of its velocity limit).
    # range [0.0, 30.0]
    stand_time: 1.0
    # Stiffness of every joint while holding (0: limp, 1: full).
    # range [0.0, 1.0]
    hold_stiffness: 0.7
    # Stiffness of every joint while a trajectory executes.
    # range [0.0, 1.0]
    kick_stiffness: 1.0
    # Stiffness of every joint after a detected fall.
    # range [0.0, 1.0]
    fallen_stiffness: 0.1
    # Seconds a stiffness takes to change by 1 (ramps before and after a trajectory).
    # range [0.012, 5.0]
    stiffness_ramp_time: 0.2
    # Torso tilt from upright (from LoLA's Angles) beyond which the robot has fallen, rad.
    # range [0.05, 1.5]
    fall_tilt: 0.5
    # A trajectory whose header.stamp is older than this when it arrives is stale and refused, s.
    # range [0.0, 10.0]
    max_trajectory_age: 0.2
    # A trajectory may move a joint at up to this multiple of its velocity limit (the V6 datasheet
    #   no-load speed); faster trajectories are refused.
    # range [0.1, 1.0]
    velocity_limit_factor: 1.0
    # Support ankle pitch per torso pitch, rad/rad.
    # range [0.0, 10.0]
    feedback_pitch_p: 0.6
    # Support ankle pitch per torso pitch rate, rad/(rad/s).
    # range [0.0, 1.0]
    feedback_pitch_d: 0.0275
    # Support ankle roll per torso roll, rad/rad.
    # range [0.0, 10.0]
    feedback_roll_p: 0.1
    # Support ankle roll per torso roll rate, rad/(rad/s).
    # range [0.0, 1.0]
    feedback_roll_d: 0.045
    # Largest feedback correction of either ankle joint, rad (0 turns feedback off).
    # range [0.0, 0.5]
    feedback_limit: 0.15
    # Share of the support ankle's torque, from the trajectory's own ZMP, added to its targets as
    #   the servo's static error (torque / kp); 0 turns it off.
    # range [0.0, 2.0]
    feedforward_ankle_torque: 1.4
