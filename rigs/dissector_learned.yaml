rig: dissector_learned
description: >
  The rendered mosquito-dissector of rigs/dissector_rendered.yaml (same robot, cameras and detector
  names) with the forceps tip and the blade centre found by the keypoint CNN of uibvs_learned
  (learned/weights/dissector_keypoints.pt, trained on domain-randomised renders of this scene; see
  its model card). The cone vertex (Hough flank lines) and the tip's shadow stay OpenCV, as the
  model was not trained on them.
  As the tip moves, the learned tip's error along the forceps varies with a std of ~0.4-0.5 px
  (OpenCV's taper_tip: 0.16-0.26 px; python benchmarks/learned_inference.py --jitter), so a servo
  does not settle within the task's 0.2 px: this rig sets the point servo tolerance to 0.5 px
  and judges convergence on the error averaged over 10 frames instead of 3 (task_params): with 3,
  whether the servo settled or stalled depended on the last bits of the network's output, i.e. on
  the CPU's kernels.
frame_rate_hz: 30
task_params:
  tolerance_px: 0.5           # point servo tolerance per camera, matched to the learned tip's jitter
  settle_ticks: 10            # average the error over 10 frames (jitter / sqrt(10)) before converging
robot:
  plugin: rendered_dissector
  params: {image_size: [320, 240], speed_counts_s: 4000, noise_std: 0.0, blur_sigma: 0.0}
cameras:
  overhead: {plugin: rendered}
  side: {plugin: rendered}
detectors:
  forceps_tip: {plugin: learned_keypoint, params: {weights: dissector_keypoints}}
  tip_shadow: {plugin: taper_tip, params: {mode: shadow}}
  cone_vertex: {plugin: cone_vertex}
  blade_centre: {plugin: learned_keypoint, params: {weights: dissector_keypoints}}
envelope:                      # the stage's travel (see docs/safety.md)
  workspace: {x: [0, 100000], y: [0, 100000], z: [0, 100000]}
