"""Everything that touches MuJoCo's passive-force pipeline: the single mjcb_passive dispatcher,
gathering site kinematics, scattering wrenches, and (later) gluing FE discs into the run.
"""
