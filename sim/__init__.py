"""Simulation: models of the hardware (`models`: pinhole cameras, the Cartesian stage, the UR10 arm
and its URDF), the worlds they make up (`worlds`: projective, and rendered with pybullet), and the
rig plugins that put the worlds behind the rig interfaces (`plugins`)."""
