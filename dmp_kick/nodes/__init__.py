"""The ROS 2 nodes of dmp_kick, one module (and process) each; ``run_node`` is their ``main``.

Importing the package makes a node started by ``dmp-kick kick`` stop with its parent
(:mod:`dmp_kick.nodes.parent`); for any other process this does nothing.
"""

from dmp_kick.nodes.parent import stop_with_parent

stop_with_parent()
