"""A node process stops when the process that started it dies, even by SIGKILL.

``dmp-kick kick`` starts every node with ``PARENT_PID_ENV`` set to its own pid. Such a node asks
the kernel (Linux ``prctl(PR_SET_PDEATHSIG)``) for SIGTERM when its parent dies, as soon as the
:mod:`dmp_kick.nodes` package is imported, before the seconds a node's own imports take; from
:func:`dmp_kick.nodes.spin.run_node` on, SIGTERM is a clean stop (the recorder closes its bag).
A parent that died before the request was made is seen by the process having another parent.
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys

PARENT_PID_ENV = "DMP_KICK_PARENT_PID"
#: prctl(2) option: the signal the kernel sends the calling process when its parent dies.
PR_SET_PDEATHSIG = 1


def stop_with_parent() -> None:
    """If ``PARENT_PID_ENV`` names this process's parent: SIGTERM when it dies (now, if it
    already has). Nothing otherwise: a node started by hand, or by a tool that means it to
    outlive it, is left alone."""
    parent = os.environ.get(PARENT_PID_ENV, "")
    if not parent.isdigit():
        return
    prctl = getattr(ctypes.CDLL(None, use_errno=True), "prctl", None)  # Linux only
    if prctl is None or prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0) != 0:
        reason = "no prctl here" if prctl is None else os.strerror(ctypes.get_errno())
        print(
            f"prctl(PR_SET_PDEATHSIG) failed ({reason}): this node outlives its parent",
            file=sys.stderr,
        )
    if os.getppid() != int(parent):
        os.kill(os.getpid(), signal.SIGTERM)
