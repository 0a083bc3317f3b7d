# Defaults of node 'ik', generated from dmp_kick.nodes.ik.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
ik:
  ros__parameters:
    # Check every solved sample by pinocchio forward kinematics.
    verify: true
    # Largest foot/pelvis error the pinocchio check accepts, m.
    # range [1e-09, 0.01]
    max_fk_error: 0.0001
    # Largest kicking-sole rotation error or torso tilt/yaw error the pinocchio check accepts, rad.
    # range [1e-09, 0.1]
    max_fk_rotation_error: 1.0e-06
