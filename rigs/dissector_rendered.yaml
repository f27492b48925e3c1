rig: dissector_rendered
description: >
  Rendered (pybullet TinyRenderer, shadows) mosquito-dissector: 3-DoF stage in encoder counts
  carrying closed micro-forceps, yellow homing cone with a rounded tip, magenta cutting blade,
  beige tray; overhead and side cameras, uncalibrated. Detectors are OpenCV image processing on
  the rendered images. Scene geometry: sim/scenes/dissector.yaml.
frame_rate_hz: 30
robot:
  plugin: rendered_dissector
  params: {image_size: [320, 240], speed_counts_s: 4000, noise_std: 0.0, blur_sigma: 0.0}
cameras:
  overhead: {plugin: rendered}
  side: {plugin: rendered}
detectors:
  forceps_tip: {plugin: taper_tip, params: {mode: color}}
  tip_shadow: {plugin: taper_tip, params: {mode: shadow}}
  cone_vertex: {plugin: cone_vertex}
  blade_centre: {plugin: blade_centre}
envelope:                      # the stage's travel (see docs/safety.md)
  workspace: {x: [0, 100000], y: [0, 100000], z: [0, 100000]}
