"""Models of the simulated hardware: pinhole cameras, the Cartesian micro stage, the UR10 arm and its URDF."""
