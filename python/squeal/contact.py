"""Wheel/rail contact: rigid contact geometry and contact mechanics.

Frames and signs: x forward, y lateral positive to the left, z normal into the wheel;
forces on the wheel; creepages of the wheel relative to the rail (Kalker's convention).
"""

from squeal._geometry import *  # noqa: F401,F403
from squeal._mechanics import *  # noqa: F401,F403
from squeal._transfer import *  # noqa: F401,F403
