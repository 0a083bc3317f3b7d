# Defaults of node 'sim_bridge', generated from dmp_kick.nodes.sim_bridge.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
sim_bridge:
  ros__parameters:
    # The simulator's control period, s: the feedback's rate, and the time over which a trajectory's
    #   first point at 0 s is reached.
    # range [0.001, 0.1]; read-only
    control_period: 0.01
    # Wall seconds without /joint_states after which an executing trajectory is aborted.
    # range [0.01, 10.0]
    state_timeout: 0.2
    # Sim seconds between periodic /sim_bridge/status messages (events come at once).
    # range [0.01, 10.0]
    status_period: 0.1
    # Posture held before the first trajectory: the kick stance, or the positions of the first
    #   /joint_states.
    # one of: kick_stance, measured; read-only
    initial_hold: "kick_stance"
    # A trajectory may move a joint at up to this multiple of its velocity limit (the V6 datasheet
    #   no-load speed); faster trajectories are refused. Applies from the next trajectory on.
    # range [0.1, 10.0]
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
