# Defaults of node 'learner', generated from dmp_kick.nodes.learner.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
learner:
  ros__parameters:
    # Demonstration bags (rosbag2 directories or bare .mcap/.db3 files) to learn from, read at
    #   start-up and on every change; a non-empty list replaces the pool of demonstrations, an empty
    #   one leaves it as it is. If any bag is bad, the whole list is refused and the previous
    #   primitive kept.
    # non-empty paths, each listed once
    bag_paths: []
    # Most demonstrations the primitive is learned from: the most recent ones, averaged.
    # range [1, 100]; read-only
    max_demonstrations: 5
    # A demonstration on the topics is complete once, after the motion started, both poses have been
    #   at rest for this long (stamp time), s.
    # range [0.1, 10.0]
    rest_duration: 0.3
    # A demonstration on the topics is also complete when no pose arrived for this long (wall time),
    #   s.
    # range [0.05, 60.0]
    idle_timeout: 1.0
    # A demonstration on the topics that has not come to rest after this long (stamp time) is
    #   refused, s.
    # range [1.0, 600.0]
    max_duration: 30.0
    # Foot and pelvis slower than this count as at rest, both when cutting the topic stream and when
    #   segmenting a demonstration, m/s.
    # range [0.0001, 1.0]; read-only
    rest_speed: 0.005
    # Gaussian basis functions per DMP dimension.
    # range [2, 500]; read-only
    n_bases: 50
    # YAML file the learned primitive is written to (replaced atomically); empty: not saved. Setting
    #   it saves the current primitive there at once.
    # empty, or a file path whose directory exists (directories are never created)
    output_file: ""
