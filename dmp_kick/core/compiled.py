"""Compiled loops: numba's ``njit`` as the core uses it.

A plan runs a few sequential loops that numpy cannot vectorise (the orientation DMP's RK4 steps,
the per-sample leg IK and centre of mass, the interior point of a support box); in Python their
per-operation overhead was most of a plan's time. ``kernel`` compiles such a loop to machine
code as written: no fast-math, so every sum and product is the IEEE operation of the Python
code in the same order, and ``math`` functions are the C library's, as in CPython; a kernel
ported from Python floats gives the same bits. Compiled code is cached on disk beside the module
(numba's cache), so a process after the first loads it instead of compiling it; a package
installed read-only caches in the user's cache directory instead.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TypeVar

from numba import njit

Function = TypeVar("Function", bound=Callable)


def kernel(function: Function) -> Function:
    """``function`` compiled by numba on its first call (nopython, cached, no fast-math)."""
    return njit(cache=True, fastmath=False, nogil=True)(function)
