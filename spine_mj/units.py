"""Unit constants: multiply a literature value by one of these to get SI.

Everything inside spine_mj is SI (m, kg, s, N, Pa, rad). Loaders convert literature units once,
e.g. ``depth_m = row["depth_mm"] * MM``.
"""

import math

MM = 1e-3
"""One millimetre in metres."""
CM = 1e-2
"""One centimetre in metres."""
DEG = math.pi / 180.0
"""One degree in radians."""
KPA = 1e3
"""One kilopascal in pascals."""
MPA = 1e6
"""One megapascal in pascals."""
GPA = 1e9
"""One gigapascal in pascals."""
N_PER_MM = 1e3
"""One newton per millimetre in N/m."""
NMM = 1e-3
"""One newton millimetre in N m."""
G = 1e-3
"""One gram in kilograms."""
