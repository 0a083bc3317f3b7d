# Defaults of node 'recorder', generated from dmp_kick.nodes.recorder.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
recorder:
  ros__parameters:
    # Bag to create, a new directory; empty: rosbag2_<date>-<time> in the working directory. An
    #   existing path is never overwritten: the node refuses to start.
    # read-only
    bag_path: ""
    # Storage format of the bag.
    # one of: mcap, sqlite3; read-only
    storage: "mcap"
    # Topics to record; empty records every topic except exclude_topics.
    # absolute topic names, each listed once; read-only
    topics: []
    # Topics left out when recording every topic (the node's own ~/status always is).
    # absolute topic names, each listed once; read-only
    exclude_topics: ["/rosout", "/parameter_events"]
    # History depth (KEEP_LAST) of each subscription: how many messages may wait for the writer
    #   before the oldest is dropped (30 s at 1 kHz).
    # range [1, 1000000]; read-only
    queue_depth: 30000
    # Seconds between looks at the graph for new topics.
    # range [0.05, 60.0]; read-only
    discovery_period: 0.5
    # Seconds between ~/status messages.
    # range [0.1, 60.0]; read-only
    status_period: 1.0
    # Write /tf and /tf_static into the bag, derived from the URDF on /robot_description (when
    #   recorded), the joint_states_topic and the pose_frames topics.
    # read-only
    derive_transforms: true
    # The sensor_msgs/JointState topic whose positions move the URDF's joints.
    # an absolute topic name; read-only
    joint_states_topic: "/joint_states"
    # TOPIC=FRAME: each geometry_msgs/PoseStamped on TOPIC places FRAME in the pose's header frame
    #   (the URDF's root link among them, for a robot that is not fixed).
    # TOPIC=FRAME pairs, absolute topic names, each topic listed once; read-only
    pose_frames: ["/sim/torso_pose=torso", "/sim/ball_pose=ball"]
