"""Figures, simulation snapshots and the evaluation report (``dmp-kick eval``).

MuJoCo picks its OpenGL backend when ``mujoco`` is first imported, from ``MUJOCO_GL``. Headless
rendering needs EGL, so importing this package sets ``MUJOCO_GL=egl`` unless the variable is
already set. That only takes effect if nothing imported ``mujoco`` before (``dmp_kick.sim``
does); the ``eval`` command and the test configuration therefore set it first themselves.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
