rig: screwcell_rendered_truth
description: >
  Rendered (pybullet TinyRenderer, shadows) UR10 screwdriving cell (EXP-2): the UR10 (URDF from its
  DH table) holding a screwdriver with a blue marker band, 5-DoF tool coordinates [x, y, z (mm),
  alpha, beta (deg)] and screwdriver spin; three screws on a platform (one tilted 20 degrees); two
  uncalibrated cameras 90 degrees apart. Detectors here are the simulation's ground-truth
  projections of the points rigs/screwcell_rendered.yaml measures in the images (tool_axis: the
  marker band's ends), so the two rigs differ only in the detectors. They never look at the images:
  `--set rig.cameras.overhead.plugin=projective` (and side) skips rendering. Scene geometry and the
  screw model: sim/scenes/screwcell.yaml.
frame_rate_hz: 30
robot:
  plugin: rendered_ur10
  params: {image_size: [640, 480], camera_angle_deg: 90, noise_std: 0.0, blur_sigma: 0.0}
cameras:
  overhead: {plugin: rendered}
  side: {plugin: rendered}
detectors:
  tool_tip: {plugin: projected_point, params: {points: [tool_tip]}}
  tool_axis: {plugin: projected_axis, params: {from_point: tool_band_lower, to_point: tool_band_upper}}
  screw1_head: {plugin: projected_point, params: {points: [screw1_head]}}
  screw1_axis: {plugin: projected_axis, params: {from_point: screw1_shank, to_point: screw1_head}}
  screw2_head: {plugin: projected_point, params: {points: [screw2_head]}}
  screw2_axis: {plugin: projected_axis, params: {from_point: screw2_shank, to_point: screw2_head}}
  screw3_head: {plugin: projected_point, params: {points: [screw3_head]}}
  screw3_axis: {plugin: projected_axis, params: {from_point: screw3_shank, to_point: screw3_head}}
envelope:                      # a box around the platform and its screws (see docs/safety.md)
  workspace: {x: [400, 1000], y: [-300, 300], z: [10, 500], alpha: [-45, 45], beta: [-45, 45]}
  # The tip detector misses frames while the tip is at a screw head (the retract starts there):
  # the task coasts up to 30 of them (its lost_ticks), so this cell allows 30 blind commands,
  # reaching at most 30 mm / 5 deg from where the features were last seen.
  max_blind_ticks: 30
  max_blind_distance: {x: 30, y: 30, z: 30, alpha: 5, beta: 5}
