"""dmp_kick: a NAO kick learned from one demonstration, kept balanced by a ZMP pelvis plan."""

__version__ = "0.1.0"
