task: dissector_calibration
description: >
  EXP-1: self-calibration of the mosquito-dissection robot from two uncalibrated camera views.
  Home: detect the homing cone's geometric vertex, initialise the image Jacobian, point-servo the
  closed forceps onto it, store the joints. Blade: the same for the centre of the cutting blade.
  Tray: move above the tray, 1-DoF servo down on the tip-to-shadow distance in the side view until
  tip and shadow coincide, store Z.
rig: ../rigs/dissector_rendered.yaml
params:
  speed: 4000                 # servo speed per axis, counts/s (2000 counts = 1 mm)
  tolerance_px: 0.2           # point servo tolerance per camera
  settle_ticks: 3             # frames over which the point servo's error is averaged before it counts as converged
  lost_ticks: 30              # frames a servo may coast on its last step while a feature is unseen
  tray_offset: {x: -6400, y: 5000, z: -1000}   # counts from the blade centre to ~2 mm above a free tray area
  shadow_stop_px: 8           # tip-to-shadow distance (side image px, ~0.7 mm at 320x240) where the tray
                              # servo stops short; it scales with the image: 16 at 640x480
subtrees:
  calibrate_point:
    params: {goal_detector: null, label: null}
    tree:
      sequence:
        name: calibrate ${label}
        children:
          - detect: {name: "detect ${label}", detector: "${goal_detector}", output: "{goal}", frames: 5}
          - init_jacobian: {name: "probe ${label}", tool: forceps_tip, output: "{J}", speed: "${speed}"}
          - point_servo:
              name: servo ${label}
              tool: forceps_tip
              goal: "{goal}"
              jacobian: "{J}"
              tolerance_px: "${tolerance_px}"
              settle_ticks: "${settle_ticks}"
              speed: "${speed}"
              goal_detector: "${goal_detector}"     # the goal follows a camera that is bumped
              redetect_every: 1    # one camera a tick: Table I (3 runs per speed) 12/12 this way, 11/12 at 10
                                   # (the overhead tip lost mid-approach on a path the 10-tick goal took)
              lost_ticks: "${lost_ticks}"
          - store_joints: {name: "store ${label}", label: "${label}", output: "{${label}_joints}"}
tree:
  sequence:
    name: calibration
    children:
      - subtree: {use: calibrate_point, with: {goal_detector: cone_vertex, label: home}}
      - subtree: {use: calibrate_point, with: {goal_detector: blade_centre, label: blade}}
      - sequence:
          name: calibrate tray
          children:
            - move_to: {name: "above tray", start: "{blade_joints}", offset: "${tray_offset}"}
            - shadow_servo:
                name: servo tray
                tool: forceps_tip
                shadow: tip_shadow
                camera: side
                axis: z
                speed: "${speed}"
                tolerance_px: 1.0      # where it stops short does not matter: the line fit decides
                probe_step: 1000       # ±0.5 mm: a probe well above the detectors' noise
                stop_px: "${shadow_stop_px}"   # the tip hides its shadow in the last ~0.4 mm: stop short,
                max_final_move: 2000   # then a line fitted to the descent covers the rest (≤ 1 mm)
            - store_joints: {name: "store tray", label: tray, axes: [z]}
