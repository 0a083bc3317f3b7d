# Defaults of node 'planner', generated from dmp_kick.nodes.planner.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
planner:
  ros__parameters:
    # Kick primitive YAML loaded at start-up; empty: the one learned from the shipped demonstration.
    #   A primitive on /learner/primitive replaces it.
    # read-only
    primitive_file: ""
    # Pelvis method (paper section 2.2): qp, the horizon QP; paper, eq. 8-9 as printed (diverges);
    #   paper-start, paper-backward, paper-nearest, per-sample readings of eq. 8-9 that stay bounded
    #   (core/pelvis_readings.py); none, the demonstrated pelvis.
    # one of: qp, paper, paper-start, paper-backward, paper-nearest, none
    method: "qp"
    # Kicking foot; auto kicks with the foot on the ball's side.
    # one of: auto, left, right
    kick_foot: "auto"
    # The frame ball poses must be given in.
    # a frame name, not empty
    frame_id: "base_footprint"
    # Plan sample period, s, until the executing bridge announces its control period on
    #   /kick/control_period (then that period).
    # range [0.002, 0.05]
    dt: 0.01
    # DMP temporal scaling of the kick: > 1 kicks slower than demonstrated.
    # range [0.25, 4.0]
    time_scale: 1.0
    # Distance kept between the model ZMP and the sole edge, m.
    # range [0.0, 0.04]
    zmp_margin: 0.015
    # Ball x, lower bound, m, where no workspace map holds.
    # range [0.0, 0.5]
    workspace_x_min: 0.155
    # Ball x, upper bound, m, where no workspace map holds.
    # range [0.0, 0.5]
    workspace_x_max: 0.185
    # Ball y (right kick), lower bound, m, where no workspace map holds.
    # range [-0.3, 0.0]
    workspace_y_min: -0.06
    # Ball y (right kick), upper bound, m, where no workspace map holds.
    # range [-0.3, 0.0]
    workspace_y_max: -0.025
    # Height above the sole of the point of the foot's front that meets the ball, m.
    # range [0.0, 0.034]
    strike_height: 0.025
    # Rest distance of a kick asked for without a (fresh) target: straight ahead, m.
    # range [0.05, 20.0]
    default_distance: 2.0
    # Largest angle from straight ahead that a target may ask for, rad.
    # range [0.0, 1.5707963267948966]
    max_direction: 0.7853981633974483
    # Share of the requested distance a kick may fall short by when the joints cannot swing it as
    #   fast as the distance asks: it is then struck as fast as they allow; 0: such a kick is
    #   refused.
    # range [0.0, 0.49]
    joint_speed_slack: 0.05
    # A /kick/target older than this (by its stamp) is ignored: the ball is then kicked straight,
    #   default_distance far, s.
    # range [0.0, 3600.0]
    target_timeout: 2.0
    # Distance calibration YAML (dmp-kick calibrate); empty: the shipped one. One that does not hold
    #   for the primitive is reported and targets are refused.
    # read-only
    calibration_file: ""
    # Workspace map YAML (dmp-kick workspace): where a ball is kicked in which direction; empty: the
    #   shipped one. One that does not hold for the primitive and calibration is reported and the
    #   workspace_* box bounds the balls instead.
    # read-only
    workspace_file: ""
    # A ball pose older (or further in the future) than this is stale, s.
    # range [0.01, 60.0]
    max_ball_age: 1.0
    # The kick starts this long after the ball pose's stamp (the plan's header stamp), s; time to
    #   plan, solve and deliver it.
    # range [0.0, 5.0]
    start_delay: 0.5
    # After a plan, new balls are refused for the kick's duration plus this, s.
    # range [0.0, 30.0]
    busy_margin: 1.0
    # A ball that moves during a kick is re-planned to switch this long after its pose's stamp, s:
    #   time to plan, solve and deliver the new rest of the kick.
    # range [0.01, 1.0]
    replan_delay: 0.05
    # Shortest time between the re-plan's switch and the planned contact, s; a later change is
    #   refused and the running kick goes on.
    # range [0.0, 1.0]
    replan_min_lead: 0.05
    # A ball pose during a kick this close (m) to the planned ball changes nothing.
    # range [0.0, 0.1]
    replan_min_shift: 0.005
    # A ball that moved farther than this (m) during a kick is refused, not re-planned.
    # range [0.001, 0.2]
    replan_max_shift: 0.05
    # Re-solve the pelvis so the whole-body COM follows the planned COM.
    com_correction: true
