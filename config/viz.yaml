# Defaults of node 'viz', generated from dmp_kick.nodes.viz.PARAMETERS
# by `python -m dmp_kick.nodes.parameters`: change the specs there, not this file.
viz:
  ros__parameters:
    # Simulated seconds between two updates of the per-period markers (0.04: 25 Hz).
    # range [0.01, 1.0]; read-only
    marker_period: 0.04
