task: align_screwdriver
description: >
  Orientation-then-position servo of the UR10's screwdriver onto screw 1: align the shaft's image
  angle with the screw axis in both views (alpha, beta), servo the tip onto the screw head
  (x, y, z), then align once more with the tip on the axis (removes the perspective error of the
  first pass), and store the tool coordinates.
rig: ../rigs/projective_ur10.yaml
params:
  screw: screw1
tree:
  sequence:
    name: align with ${screw}
    children:
      - detect: {detector: "${screw}_axis", output: "{axis}", frames: 3}
      - orientation_servo: {tool: tool_axis, goal: "{axis}", axes: [alpha, beta], tolerance_deg: 0.05}
      - detect: {detector: "${screw}_head", output: "{head}", frames: 3}
      - point_servo: {tool: tool_tip, goal: "{head}", axes: [x, y, z], tolerance_px: 0.2}
      - orientation_servo: {tool: tool_axis, goal: "{axis}", axes: [alpha, beta], tolerance_deg: 0.05}
      - store_joints: {label: "${screw}"}
