rig: rigs/screwcell_rendered.yaml
rig_choice: given with --rig
settings:
- locate_tolerance_px=0.5
- tolerance_px=0.3
- tolerance_deg=0.1
- far_tolerance_deg=0.3
- standoff_point=[0]
- standoff_tolerance_px=2
- retract_tolerance_px=2
- lost_ticks=30
angles_deg:
- 90.0
forms:
- signed
runs:
- seed: 0
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: /work/main/results/exp2_image_detectors_smoke/runs/screwdriving-20261212-120405
  wall_s: 394.53515532200254
  cpu_s: 402.231694559
  ticks: 3122
  sim_time_s: 104.03333333332999
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.29221197515134434
      angle_deg: 0.33089999892348465
      error_xyz_mm:
      - -0.08822900111067611
      - -0.2517061455888978
      - -0.11936288391976291
      far_angle_deg: 2.2661614017054164
      standoff_off_axis_mm: 0.680437864153598
      standoff_height_mm: 69.77594761154828
      approach_off_axis_mm: 5.43760027507293
      approach_last5_off_axis_mm: 1.8914146426660738
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 138
        locate: 228
        align near: 77
        back off: 106
        approach: 127
        turn: 96
        store: 8
        retract: 127
    screw2:
      aligned: true
      position_mm: 0.04394073732511925
      angle_deg: 0.17053287502996095
      error_xyz_mm:
      - 0.027803106881833628
      - 0.005459006640933239
      - 0.033585337438928775
      far_angle_deg: 1.7436837288811686
      standoff_off_axis_mm: 0.7309874103012862
      standoff_height_mm: 68.66150290646976
      approach_off_axis_mm: 4.430654659675912
      approach_last5_off_axis_mm: 3.813978021636356
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 276
        align near: 73
        back off: 218
        approach: 103
        turn: 96
        store: 8
        retract: 222
    screw3:
      aligned: true
      position_mm: 0.25968605257894717
      angle_deg: 0.127322585478808
      error_xyz_mm:
      - -0.08376505428338987
      - -0.23231555885706
      - -0.08031029011196722
      far_angle_deg: 3.2453347214762838
      standoff_off_axis_mm: 0.4186836166273274
      standoff_height_mm: 68.4235245582338
      approach_off_axis_mm: 2.652406928609182
      approach_last5_off_axis_mm: 1.240398691413652
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 250
        locate: 283
        align near: 83
        back off: 100
        approach: 102
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
