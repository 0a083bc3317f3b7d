# Defaults of node 'player', generated from dmp_kick.nodes.player.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
player:
  ros__parameters:
    # Bag to play: a rosbag2 directory or a bare .mcap/.db3 file; empty: idle until set. Setting it
    #   starts a new playback.
    bag_path: ""
    # Topics to play; empty plays every topic of the bag. A listed topic missing from the bag is an
    #   error.
    # absolute topic names, each listed once
    topics: []
    # Playback speed factor (2.0 plays twice as fast); a change applies at once.
    # range [0.01, 100.0]
    rate: 1.0
    # Seconds after the bag's first message at which playback starts.
    # range [0.0, 1000000.0]
    start_offset: 0.0
    # Start over from start_offset after the last message, until stopped.
    loop: false
    # Hold playback (its clock stops) while true. Starting paused and unpausing once the subscribers
    #   are matched loses no message to discovery.
    paused: false
    # Playback starts once every replayed publisher has at least this many matched subscriptions
    #   (like `ros2 topic pub --wait-matching-subscriptions`), so that no reader still in discovery
    #   misses the first messages; 0 starts at once.
    # range [0, 1000]
    wait_for_subscribers: 0
    # History depth (KEEP_LAST) of the replay publishers; deep enough that a reader which stalls for
    #   a moment (a loaded machine) catches up instead of losing poses.
    # range [1, 100000]; read-only
    queue_depth: 1000
