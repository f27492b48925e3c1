task: calibrate_points
description: >
  Calibration-style task on three goals: for each, detect the goal in both cameras, estimate the
  image Jacobian by central differences, point-servo the forceps tip onto it, store the joints.
rig: ../rigs/projective_stage.yaml
params:
  tolerance_px: 0.5        # servo tolerance per camera
  speed: 8000              # counts/s per axis (4 mm/s)
subtrees:
  calibrate_point:
    params: {goal_detector: null, label: null}
    tree:
      sequence:
        name: calibrate ${label}
        children:
          - detect: {detector: "${goal_detector}", output: "{goal}", frames: 5}
          - init_jacobian: {tool: forceps_tip, output: "{J}", speed: "${speed}"}
          - point_servo:
              tool: forceps_tip
              goal: "{goal}"
              jacobian: "{J}"
              tolerance_px: ${tolerance_px}
              speed: ${speed}
          - store_joints: {label: "${label}"}
tree:
  sequence:
    name: calibration
    children:
      - subtree: {use: calibrate_point, with: {goal_detector: cone_vertex, label: home}}
      - subtree: {use: calibrate_point, with: {goal_detector: blade_centre, label: blade}}
      - subtree: {use: calibrate_point, with: {goal_detector: tray_mark, label: tray}}
