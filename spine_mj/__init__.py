"""spine_mj: cervical and lumbar spine multibody models in MuJoCo with FE intervertebral discs."""
