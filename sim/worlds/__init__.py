"""Simulated worlds: a robot, named cameras, named scene points and ground truth on one clock.

`projective` (numpy: point projections, no images) with the seeded test setups; `rendered` (what
the pybullet-rendered worlds share), `dissector` and `screwcell` (rendered), `screws` (the screw
model and scene schema of the UR10 cell); `render` (the renderer) and `scene_file` (scene YAML).
"""
