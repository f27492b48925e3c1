"""Projective (numpy) simulation: pinhole cameras, a Cartesian stage and a UR10 arm with ground truth."""
