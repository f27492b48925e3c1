# Rendered UR10 screwdriving cell (EXP-2): geometry, appearance and the screw model as data.
# Units: millimetres, world = UR10 base frame (z up), angles in degrees; colours RGB 0..255.
# Loaded by uibvs_sim.worlds.screws.load_scene; another layout is another file (or a dict).
units: mm
description: >
  UR10 holding a screwdriver (grey shaft, blue marker band, pointed tip) over a plywood platform
  with three brass-headed screws at different places and tilts (one 20 deg off vertical); two
  cameras in front of the robot whose optical axes are `cameras.angle_deg` apart; one light.

platform:                   # flat box; its top surface is the plane z = top_z_mm
  centre_xy_mm: [705.0, 0.0]
  size_mm: [420.0, 320.0]
  thickness_mm: 25.0
  top_z_mm: 40.0
  rgb: [214, 190, 150]

screw_shape:                # every screw: a round head on a shank
  head_radius_mm: 7.0
  head_height_mm: 4.5       # the head point (`screwN_head`) is the centre of the head's top
  shank_radius_mm: 3.0
  head_rgb: [210, 165, 50]
  shank_rgb: [105, 105, 100]

screws:                     # shank enters the platform at position_xy_mm; axis leans tilt_deg
  screw1:                   # towards compass direction tilt_azimuth_deg (from +x towards +y)
    position_xy_mm: [650.0, -70.0]
    tilt_deg: 0.0
    tilt_azimuth_deg: 0.0
    exposed_mm: 16.0        # platform surface -> head point, along the axis, before driving
  screw2:
    position_xy_mm: [745.0, 55.0]
    tilt_deg: 20.0
    tilt_azimuth_deg: 135.0
    exposed_mm: 16.0
  screw3:
    position_xy_mm: [775.0, -55.0]
    tilt_deg: 10.0
    tilt_azimuth_deg: 300.0
    exposed_mm: 16.0

screw_model:                # a screw turns only while the bit is seated in its head
  engage_position_tolerance_mm: 0.5   # tool tip within this distance of the head point
  engage_angle_tolerance_deg: 1.0     # tool axis within this angle of the screw axis
  pitch_mm: 1.5                       # head moves this far into the platform per turn
  drive_depth_mm: 4.5                 # ... until driven home after this depth (3 turns)

screwdriver:                # on the UR10 flange, along the flange z axis
  length_mm: 250.0          # flange face -> tip: the arm's tool length
  holder_radius_mm: 22.0
  holder_length_mm: 60.0
  shaft_radius_mm: 3.5
  tip_length_mm: 8.0        # conical tip; the tool point `tool_tip` is its point
  band_from_tip_mm: [70.0, 120.0]   # blue marker band, distances up the shaft from the tip
  band_radius_mm: 3.9
  holder_rgb: [35, 35, 38]
  shaft_rgb: [165, 165, 170]
  band_rgb: [25, 70, 225]
  tip_rgb: [120, 120, 125]
  spin_drive: bit           # bit: a motorised bit turns the screwdriver (continuous joint);
                            # wrist: wrist 3 turns it (within its +-360 deg joint limit)
  bit_speed_limit_deg_s: 720.0
  bit_accel_deg_s2: 1440.0

arm:
  joint_limits_deg: [[-360, 360], [-360, 360], [-360, 360], [-360, 360], [-360, 360], [-360, 360]]
  home_joints_deg: [180.0, -90.0, 90.0, -90.0, -90.0, 0.0]   # elbow up, tool down: IK starts here
  tube_rgb: [196, 198, 202]
  joint_rgb: [90, 94, 100]

start_region:               # seeded random tool start: tip in this box, axis within max_tilt_deg
  centre_mm: [705.0, 0.0, 140.0]   # of straight down, tip min_clearance_mm above every screw head
  half_size_mm: [60.0, 50.0, 15.0]
  max_tilt_deg: 12.0
  min_clearance_mm: 60.0

cameras:                    # two cameras at distance_mm from target_mm; their directions are the
  names: [overhead, side]   # bisector (compass azimuth, elevation above horizontal, pointing from
  target_mm: [705.0, 0.0, 120.0]   # the target to the cameras) turned by -+angle_deg/2 about the
  distance_mm: 1100.0       # bisector's vertical plane normal, so the optical axes are angle_deg apart
  bisector_azimuth_deg: 0.0
  bisector_elevation_deg: 40.0
  angle_deg: 90.0           # 30..150; the robot plugin's camera_angle_deg overrides it
  field_of_view_mm: 360.0   # across the image's short side, at the target
  roll_deg: [0.0, 0.0]

light:                      # directional; stands at compass azimuth_deg, tilt_deg from the vertical
  tilt_deg: 35.0
  azimuth_deg: 200.0
  ambient: 0.45
  diffuse: 0.65
  specular: 0.0

render:
  background_rgb: [200, 205, 212]
  shadows: true
  shadow_bias_texels: 1.0
  supersample: 1
