rig: screwcell_rendered
description: >
  Rendered (pybullet TinyRenderer, shadows) UR10 screwdriving cell (EXP-2) with image-processing
  detectors: the same robot, cameras and detector names as rigs/screwcell_rendered_truth.yaml, but
  every feature is measured on the rendered images (plugins/detectors/) — the screwdriver's tip
  (taper on the shaft axis), its shaft direction (the marker band's ends, angle from the tip side up
  the tool) and each screw's head point and axis (head-and-shank silhouette model, angle from the
  shank to the head). Which screw is which is given per camera as its head's approximate image
  position (fractions of the image width and height, any resolution), here for the scene's cameras
  at 90 degrees: at another camera_angle_deg give new `near` positions (uibvs study exp2
  computes them for each angle). 640x480: the screw axes are limited by the pixel grid (a 4 px wide
  shank at 320x240, about 1 degree).
frame_rate_hz: 30
robot:
  plugin: rendered_ur10
  params: {image_size: [640, 480], camera_angle_deg: 90, noise_std: 0.0, blur_sigma: 0.0}
cameras:
  overhead: {plugin: rendered}
  side: {plugin: rendered}
detectors:
  tool_tip: {plugin: screwdriver_tip}
  tool_axis: {plugin: shaft_axis}
  screw1_head: {plugin: screw_head, params: {near: {overhead: [0.50, 0.54], side: [0.32, 0.69]}}}
  screw1_axis: {plugin: screw_axis, params: {near: {overhead: [0.50, 0.54], side: [0.32, 0.69]}}}
  screw2_head: {plugin: screw_head, params: {near: {overhead: [0.52, 0.76], side: [0.63, 0.63]}}}
  screw2_axis: {plugin: screw_axis, params: {near: {overhead: [0.52, 0.76], side: [0.63, 0.63]}}}
  screw3_head: {plugin: screw_head, params: {near: {overhead: [0.32, 0.65], side: [0.55, 0.79]}}}
  screw3_axis: {plugin: screw_axis, params: {near: {overhead: [0.32, 0.65], side: [0.55, 0.79]}}}
envelope:                      # a box around the platform and its screws (see docs/safety.md)
  workspace: {x: [400, 1000], y: [-300, 300], z: [10, 500], alpha: [-45, 45], beta: [-45, 45]}
  # The tip detector misses frames while the tip is at a screw head (the retract starts there):
  # the task coasts up to 30 of them (its lost_ticks), so this cell allows 30 blind commands,
  # reaching at most 30 mm / 5 deg from where the features were last seen.
  max_blind_ticks: 30
  max_blind_distance: {x: 30, y: 30, z: 30, alpha: 5, beta: 5}
