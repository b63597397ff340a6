"""Everything that touches MuJoCo's passive-force pipeline.

The single mjcb_passive dispatcher, site kinematics, wrench scattering, and (later) the gluing of
FE discs into the run.
"""
