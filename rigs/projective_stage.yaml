rig: projective_stage
description: >
  Projective (numpy, no images) simulation of the mosquito-dissector micro stage: 3-DoF stage in
  encoder counts, homing cone, blade, tray, two uncalibrated cameras. Detectors project the
  simulation's ground-truth points (with the cameras' pixel noise).
frame_rate_hz: 30
robot:
  plugin: projective_stage
  params: {noise_px: 0.0, speed_counts_s: 8000}
cameras:
  overhead: {plugin: projective}
  side: {plugin: projective}
detectors:
  forceps_tip: {plugin: projected_point, params: {points: [tool_tip]}}
  tip_shadow: {plugin: projected_point, params: {points: [tool_shadow]}}
  cone_vertex: {plugin: projected_point, params: {points: [cone_vertex]}}
  blade_centre: {plugin: projected_point, params: {points: [blade_centre]}}
  tray_mark: {plugin: projected_point, params: {points: [tray_point]}}
envelope:                      # the stage's travel (see docs/safety.md)
  workspace: {x: [0, 100000], y: [0, 100000], z: [0, 100000]}
