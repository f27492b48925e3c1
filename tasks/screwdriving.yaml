task: screwdriving
description: >
  EXP-2: drive three screws with the UR10's screwdriver, from two uncalibrated camera views and
  nothing else. Per screw: align the shaft's image angle with the screw's in both views (alpha,
  beta) while still far away (off by the perspective error, 1-6 degrees in the rendered cell);
  put the tip on the screw head (x, y, z); align again with the tip there (the tool axis passes
  through the screw axis, so equal image angles in two views mean the 3-D lines coincide); note
  where the tool's own axis is in the images and back off along it to a stand-off on the screw
  axis (where the tool_axis detection's first point was: the marker band's lower end, 70 mm up
  the shaft); approach the head along the axis; store the aligned tool coordinates; turn the
  screw home (refused unless the bit is seated: tip within 0.5 mm of the head, axis within 1
  degree); store the pose after driving; retract along the axis to the stand-off.
# Default rig: the rendered cell with image-processing detectors at 640x480 (about 7 minutes a run
# on one core, mostly rendering). rigs/screwcell_rendered_truth.yaml has the same robot, cameras
# and detector names with ground-truth detectors. Tolerances are in pixels of the rig's images:
# at 640x480 and 1100 mm, 1 px is about 0.75 mm on the tool.
rig: ../rigs/screwcell_rendered.yaml
params:
  form: signed                # orientation feature: signed (wrapped angle error) or energy (the paper's)
  far_tolerance_deg: 0.3      # first alignment, far from the screw (the second one removes its error)
  tolerance_deg: 0.1          # second alignment, tip on the head; per camera
  locate_tolerance_px: 0.5    # tip onto the head the first time
  standoff_tolerance_px: 2.0  # back off to the stand-off (the two views' detections of it may disagree by ~1.5 px)
  tolerance_px: 0.3           # final approach onto the head, per camera (about 0.2 mm)
  standoff_point: [0]         # which tool_axis point is the stand-off ([0]: the band's lower end)
  retract_tolerance_px: 2.0   # back to the stand-off after driving (no precision needed)
  turn_deg: 1100              # > 3 turns: pitch 1.5 mm, driven home after 4.5 mm
  turn_rate_deg_s: 360
  move_gain: 1.0              # servo gain of the moves along the axis (back off, retract)
  max_ticks: 1500             # budget per servo leaf
  lost_ticks: 30              # frames a servo may coast on its last step while a detector misses
subtrees:
  drive_screw:
    params: {screw: null}
    tree:
      sequence:
        name: drive ${screw}
        children:
          - detect: {name: "detect ${screw} axis", detector: "${screw}_axis", output: "{${screw}_axis}", frames: 3}
          - orientation_servo:
              name: align ${screw} far
              tool: tool_axis
              goal: "{${screw}_axis}"
              axes: [alpha, beta]
              form: "${form}"
              tolerance_deg: "${far_tolerance_deg}"
              max_ticks: "${max_ticks}"
              lost_ticks: "${lost_ticks}"
          - detect: {name: "detect ${screw} head", detector: "${screw}_head", output: "{${screw}_head}", frames: 3}
          - point_servo:
              name: locate ${screw} head
              tool: tool_tip
              goal: "{${screw}_head}"
              jacobian: "{${screw}_Jp}"
              axes: [x, y, z]
              tolerance_px: "${locate_tolerance_px}"
              max_ticks: "${max_ticks}"
              lost_ticks: "${lost_ticks}"
          # Tip on the head: the tool axis now passes through the screw axis, so equal image
          # angles in both views make the two lines coincide (alpha and beta turn the tool about
          # its tip, which stays on the head). Far away this is off by the perspective error.
          - orientation_servo:
              name: align ${screw} near
              tool: tool_axis
              goal: "{${screw}_axis}"
              axes: [alpha, beta]
              form: "${form}"
              tolerance_deg: "${tolerance_deg}"
              max_ticks: "${max_ticks}"
              lost_ticks: "${lost_ticks}"
          # Every point the tool_axis detector reports lies on the shaft, which is now the screw
          # axis: the band's lower end is a stand-off on that axis, found in the images (no camera model).
          - detect: {name: "detect ${screw} stand-off", detector: tool_axis, output: "{${screw}_standoff}", frames: 1}
          - point_servo:
              name: back off ${screw}
              gain: "${move_gain}"
              tool: tool_tip
              goal: "{${screw}_standoff}"
              goal_points: "${standoff_point}"
              jacobian: "{${screw}_Jp}"
              axes: [x, y, z]
              tolerance_px: "${standoff_tolerance_px}"
              max_ticks: "${max_ticks}"
              lost_ticks: "${lost_ticks}"
          - point_servo:
              name: approach ${screw}
              tool: tool_tip
              goal: "{${screw}_head}"
              jacobian: "{${screw}_Jp}"
              axes: [x, y, z]
              tolerance_px: "${tolerance_px}"
              max_ticks: "${max_ticks}"
              lost_ticks: "${lost_ticks}"
          - store_joints: {name: "store ${screw}", label: "${screw}"}
          - turn_screw: {name: "turn ${screw}", angle_deg: "${turn_deg}", rate_deg_s: "${turn_rate_deg_s}"}
          - store_joints: {name: "store ${screw} driven", label: "${screw}_driven"}
          - point_servo:
              name: retract ${screw}
              gain: "${move_gain}"
              tool: tool_tip
              goal: "{${screw}_standoff}"
              goal_points: "${standoff_point}"
              jacobian: "{${screw}_Jp}"
              axes: [x, y, z]
              tolerance_px: "${retract_tolerance_px}"
              max_ticks: "${max_ticks}"
              lost_ticks: "${lost_ticks}"
tree:
  sequence:
    name: screwdriving
    children:
      - subtree: {use: drive_screw, with: {screw: screw1}}
      - subtree: {use: drive_screw, with: {screw: screw2}}
      - subtree: {use: drive_screw, with: {screw: screw3}}
