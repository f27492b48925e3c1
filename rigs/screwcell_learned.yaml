rig: screwcell_learned
description: >
  Rendered (pybullet TinyRenderer, shadows) UR10 screwdriving cell (EXP-2) with learned detectors:
  the robot, cameras and detector names of rigs/screwcell_rendered.yaml, but the screwdriver's tip,
  each screw's head point and each screw's axis (shank point on the platform -> head point, angle
  atan2(dv, du) from the shank to the head) come from the keypoint CNN of uibvs_learned
  (learned/weights/screwcell_keypoints.pt, trained on domain-randomised renders of this cell at
  the rig's 640x480, so its fine stage reads full-resolution pixels); the tool's shaft direction
  stays the OpenCV `shaft_axis`. Which screw is which is given per camera as its head's
  approximate image position (fractions of the image width and height, any resolution), here for
  the scene's cameras at 90 degrees, as for the OpenCV screw detectors: the model reads head and
  shank in a window around it. At another camera_angle_deg give new `near` positions
  (uibvs study exp2 computes them for each angle). The learned screw axis joins two points
  ~16 px apart: a few tenths of a degree less accurate than `screw_axis` (see the model card
  learned/weights/screwcell_keypoints.md).
frame_rate_hz: 30
robot:
  plugin: rendered_ur10
  params: {image_size: [640, 480], camera_angle_deg: 90, noise_std: 0.0, blur_sigma: 0.0}
cameras:
  overhead: {plugin: rendered}
  side: {plugin: rendered}
detectors:
  tool_tip: {plugin: learned_keypoint, params: {weights: screwcell_keypoints, keypoint: tool_tip}}
  tool_axis: {plugin: shaft_axis}
  screw1_head:
    plugin: learned_keypoint
    params: {weights: screwcell_keypoints, keypoint: screw_head, near: {overhead: [0.50, 0.54], side: [0.32, 0.69]}}
  screw1_axis: {plugin: learned_axis, params: {weights: screwcell_keypoints, near: {overhead: [0.50, 0.54], side: [0.32, 0.69]}}}
  screw2_head:
    plugin: learned_keypoint
    params: {weights: screwcell_keypoints, keypoint: screw_head, near: {overhead: [0.52, 0.76], side: [0.63, 0.63]}}
  screw2_axis: {plugin: learned_axis, params: {weights: screwcell_keypoints, near: {overhead: [0.52, 0.76], side: [0.63, 0.63]}}}
  screw3_head:
    plugin: learned_keypoint
    params: {weights: screwcell_keypoints, keypoint: screw_head, near: {overhead: [0.32, 0.65], side: [0.55, 0.79]}}
  screw3_axis: {plugin: learned_axis, params: {weights: screwcell_keypoints, near: {overhead: [0.32, 0.65], side: [0.55, 0.79]}}}
envelope:                      # a box around the platform and its screws (see docs/safety.md)
  workspace: {x: [400, 1000], y: [-300, 300], z: [10, 500], alpha: [-45, 45], beta: [-45, 45]}
  # The tip detector misses frames while the tip is at a screw head (the retract starts there):
  # the task coasts up to 30 of them (its lost_ticks), so this cell allows 30 blind commands,
  # reaching at most 30 mm / 5 deg from where the features were last seen.
  max_blind_ticks: 30
  max_blind_distance: {x: 30, y: 30, z: 30, alpha: 5, beta: 5}
