task: eye_in_hand
description: >
  Servo a free camera (6 DoF, eye-in-hand) until the four corners of a square image where a
  taught image had them; the image Jacobian (8 × 6) is probed, then updated online (Broyden).
rig: ../rigs/projective_eye_in_hand.yaml
tree:
  sequence:
    children:
      - image_goal:
          output: "{goal}"
          points: {eye: [[300, 300], [300, 700], [700, 700], [700, 300]]}
      - point_servo:
          tool: square
          goal: "{goal}"
          probe_step: [0.05, 0.05, 0.05, 0.02, 0.02, 0.02]
          tolerance_px: 1.0

