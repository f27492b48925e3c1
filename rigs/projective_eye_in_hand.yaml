rig: projective_eye_in_hand
description: >
  The textbook 6-DoF eye-in-hand problem (Corke, Robotics, Vision and Control, 3rd ed., §15.2.2):
  the camera is the robot, moving in its own frame (x, y, z in m; rx, ry, rz in rad) and reporting
  only increments; four corners of a 0.5 m square, K = [[800, 0, 500], [0, 800, 500], [0, 0, 1]],
  start Trans(1, 1, -3)·Rz(0.6), goal 1 m in front of the square. 0.3 px pixel noise.
frame_rate_hz: 30
robot:
  plugin: projective_eye_in_hand
  params: {noise_px: 0.3, speed_m_s: 1.0, speed_rad_s: 1.0}
cameras:
  eye: {plugin: projective}
detectors:
  square: {plugin: projected_point, params: {points: [p1, p2, p3, p4]}}
envelope:                      # coordinates are summed increments: 0 is where the camera started
  workspace: {x: [-4, 4], y: [-4, 4], z: [-4, 4], rx: [-1.6, 1.6], ry: [-1.6, 1.6], rz: [-3.2, 3.2]}
  max_step: {x: 0.05, y: 0.05, z: 0.05, rx: 0.05, ry: 0.05, rz: 0.05}     # per frame (1.5 m/s, 1.5 rad/s)
