rig: dissector_rendered_truth
description: >
  Rendered (pybullet TinyRenderer, shadows) mosquito-dissector: 3-DoF stage in encoder counts
  carrying closed micro-forceps, yellow homing cone with a rounded tip, magenta cutting blade,
  beige tray; overhead and side cameras, uncalibrated. Detectors here are the simulation's ground-truth projections (no image processing),
  to separate servo accuracy from detection accuracy. Scene geometry: sim/scenes/dissector.yaml.
frame_rate_hz: 30
robot:
  plugin: rendered_dissector
  params: {image_size: [320, 240], speed_counts_s: 4000, noise_std: 0.0, blur_sigma: 0.0}
cameras:
  overhead: {plugin: rendered}
  side: {plugin: rendered}
detectors:
  forceps_tip: {plugin: projected_point, params: {points: [tool_tip]}}
  tip_shadow: {plugin: projected_point, params: {points: [tool_shadow]}}
  cone_vertex: {plugin: projected_point, params: {points: [cone_vertex]}}
  blade_centre: {plugin: projected_point, params: {points: [blade_centre]}}
envelope:                      # the stage's travel (see docs/safety.md)
  workspace: {x: [0, 100000], y: [0, 100000], z: [0, 100000]}
