rig: projective_ur10
description: >
  Projective (numpy, no images) simulation of the UR10 screwdriving cell: 5-DoF tool coordinates
  [x, y, z (mm), alpha, beta (deg)], three screws, two uncalibrated cameras 90 degrees apart. tool_axis reports the marker band's
  ends, as the rendered cell's detectors do.
frame_rate_hz: 30
robot:
  plugin: projective_ur10
  params: {noise_px: 0.0, camera_angle_deg: 90}
cameras:
  overhead: {plugin: projective}
  side: {plugin: projective}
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
