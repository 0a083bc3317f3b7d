# Defaults of node 'sim', generated from dmp_kick.nodes.sim.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
sim:
  ros__parameters:
    # lockstep: advance one control period per command stamped with the current sim time
    #   (reproducible); realtime: advance with the wall clock, latest command wins; lola: serve the
    #   robot's LoLA socket protocol (lola_socket) in its 12 ms cycles instead of /joint_commands.
    # one of: lockstep, realtime, lola; read-only
    mode: "lockstep"
    # Seconds of simulation per command and per published state.
    # range [0.001, 0.1]; read-only
    control_period: 0.01
    # Lock-step: wall seconds without a command after which the current state and clock are
    #   published again (same stamp).
    # range [0.01, 10.0]; read-only
    republish_period: 0.1
    # Lock-step: at most this many simulated seconds per wall second (the node waits before
    #   advancing); 0: as fast as the controller answers. 1 (real time): a robot standing idle costs
    #   a fraction of a core; dmp-kick kick and bench ask for 0.
    # range [0.0, 1000.0]; read-only
    max_real_time_factor: 1.0
    # Mode lola: the Unix socket path LoLA serves (a NAO's is /tmp/robocup).
    # read-only
    lola_socket: "/tmp/robocup"
    # Mode lola: LoLA cycles run at this multiple of real time (1: the robot's); 0: unpaced, with
    #   lola_lockstep.
    # range [0.0, 100.0]; read-only
    lola_speed: 1.0
    # Mode lola: every cycle waits for the client's command (reproducible runs) instead of holding
    #   the previous one when it comes late, as the robot does.
    # read-only
    lola_lockstep: false
    # Seconds between a command's instant and the instant it takes effect (robustness tests).
    # range [0.0, 1.0]; read-only
    actuation_delay: 0.0
    # MuJoCo physics step, s.
    # range [0.0001, 0.01]; read-only
    params_timestep: 0.002
    # Servo position error at which a servo reaches its effort limit (kp = effort / this), rad.
    # range [0.005, 1.0]; read-only
    params_saturation_error: 0.04
    # Servo velocity gain over position gain (kv = kp * this), s.
    # range [0.0, 0.1]; read-only
    params_derivative_time: 0.01
    # Viscous damping of every joint, N m s/rad.
    # range [0.0, 1.0]; read-only
    params_joint_damping: 0.01
    # Dry friction of every joint, N m.
    # range [0.0, 1.0]; read-only
    params_frictionloss: 0.03
    # Sliding friction coefficient between the floor and everything on it.
    # range [0.05, 5.0]; read-only
    params_floor_friction: 1.0
    # Deceleration of a ball rolling on the floor, m/s².
    # range [0.0, 5.0]; read-only
    params_ball_rolling_deceleration: 0.3
    # Coefficient of restitution of the foot-ball impact.
    # range [0.05, 0.95]; read-only
    params_ball_restitution: 0.55
    # Duration of the foot-ball impact, s (at least five physics steps).
    # range [0.002, 0.05]; read-only
    params_ball_contact_time: 0.01
