# Rendered mosquito-dissector scene (EXP-1): geometry and appearance as data.
# Units: millimetres, world z up, angles in degrees; colours RGB 0..255.
# Loaded by uibvs_sim.worlds.dissector.load_scene; another layout is another file (or a dict).
units: mm
description: >
  Micro-forceps on a 3-DoF Cartesian stage over a beige tray, with a yellow homing cone (rounded
  tip) and a magenta cutting blade; an overhead and a side camera about 150 mm away; one light
  tilted 30 deg so the forceps tip casts a shadow the side camera sees apart from the tip.

tray:                       # flat box, top surface is the plane z = top_z_mm
  centre_xy_mm: [0.0, 0.0]
  size_mm: [40.0, 40.0]
  thickness_mm: 2.0
  top_z_mm: -5.0
  rgb: [215, 205, 185]

cone:                       # homing marker standing on the tray, pointing up
  base_centre_xy_mm: [-3.5, 2.5]
  base_radius_mm: 2.0
  height_mm: 4.0            # geometric vertex = goal `cone_vertex`, at top_z + height
  tip_rounding_mm: 0.5      # rounded apex lies this far below the geometric vertex
  rgb: [230, 200, 30]

blade:                      # thin vertical plate standing on the tray; goal = its centre
  centre_xy_mm: [3.0, -3.5]
  width_mm: 5.0
  height_mm: 2.5
  thickness_mm: 0.2
  yaw_deg: -45.0            # plate plane turned from the x-z plane about z: both cameras see its lit face
  goal: top_edge            # `blade_centre` = middle of the plate's top (cutting) edge, where the
                            # forceps tip stays visible; `centre` = plate centre (tip hidden there)
  rgb: [190, 50, 170]

forceps:                    # closed micro-forceps pointing straight down; tool point = its tip
  shaft_radius_mm: 0.3
  shaft_length_mm: 20.0
  taper_length_mm: 2.5
  rgb: [60, 70, 95]

stage:                      # tip = origin + R @ (counts - tip_at_origin_counts) / counts_per_mm
  counts_per_mm: 2000.0
  limits_counts: [[0, 100000], [0, 100000], [0, 100000]]
  tip_at_origin_counts: [50000, 50000, 50000]
  rotation_deg: [0.0, 0.0, 0.0]       # small stage misalignment, applied as Rz @ Ry @ Rx
  accel_counts_s2: 200000.0          # 100 mm/s²: the stage keeps up with per-frame servo targets

start_region:               # seeded random tip start: a box, kept at this distance from the cone vertex
  centre_mm: [-1.5, 0.5, 1.0]
  half_size_mm: [1.0, 1.0, 0.5]
  cone_distance_mm: [2.5, 4.5]

# Blade goal -> a point 2 mm above a free area of the tray (world (-0.2, -1, -3), between cone and
# blade in both views, its shadow clear of both); the task moves there (blade goal + offset)
# before the 1-DoF shadow servo down to the tray. The offset is from the blade goal point, so
# it changes with blade.goal (centre is 1.25 mm lower than top_edge: add 2500 to z).
tray_approach_offset_counts: [-6400, 5000, -1000]

cameras:
  overhead:
    target_mm: [-0.75, 0.0, -4.0]
    distance_mm: 150.0
    azimuth_deg: 0.0            # compass direction the camera looks towards (from +x towards +y)
    below_horizontal_deg: 45.0  # steep enough to look down on the tray, shallow enough that the
                                # cone's flanks (half angle 26.6 deg) form straight image edges
    roll_deg: 0.0
    field_of_view_mm: 14.0      # across the image's short side, at the target: high magnification,
                                # ~17 px/mm at 240 px (the layout above is compact for this)
  side:
    target_mm: [-0.75, 0.0, -3.0]
    distance_mm: 150.0
    azimuth_deg: 90.0
    below_horizontal_deg: 25.0  # sees the tray steeply enough that the tip's shadow is a clear patch
    roll_deg: 0.0
    field_of_view_mm: 14.0

light:                      # directional; stands at compass azimuth_deg, tilt_deg from the vertical
  tilt_deg: 30.0
  azimuth_deg: 255.0       # from behind-left of the side camera: shadows fall away from it
  ambient: 0.35             # TinyRenderer: a shadow removes 20 % of the direct light only
  diffuse: 0.75
  specular: 0.0

render:
  background_rgb: [225, 228, 232]
  shadow_bias_texels: 1.0   # shadow test margin in shadow-map texels (against shadow acne)
  supersample: 1            # render at N x resolution and box-filter down (anti-aliasing)
