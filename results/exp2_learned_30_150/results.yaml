rig: rigs/screwcell_learned.yaml
rig_choice: given with --rig
task: tasks/screwdriving.yaml
settings: []
angles_deg:
- 30.0
- 150.0
forms:
- signed
runs:
- seed: 0
  angle_deg: 30.0
  form: signed
  status: failed
  reason: 'turn screw3: tip 0.52 mm from screw3 head (tolerance 0.5 mm)'
  run_dir: results/exp2_learned_30_150/runs/screwdriving-20261212-160420
  wall_s: 391.58187224399444
  cpu_s: 385.107231282
  ticks: 2885
  sim_time_s: 96.13333333333044
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.10862660738576913
      angle_deg: 0.9103914330386129
      error_xyz_mm:
      - -0.014798103908219673
      - 0.10356922549911474
      - -0.02922621224820432
      far_angle_deg: 2.072459014716053
      standoff_off_axis_mm: 2.216645241363673
      standoff_height_mm: 66.27501581052832
      approach_off_axis_mm: 13.622090214333689
      approach_last5_off_axis_mm: 5.387916969419873
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 251
        align near: 82
        back off: 102
        approach: 107
        turn: 96
        store: 8
        retract: 106
    screw2:
      aligned: true
      position_mm: 0.288714234371894
      angle_deg: 0.6493256456696066
      error_xyz_mm:
      - -0.12966342777940554
      - 0.10649836052107986
      - -0.23494979002281724
      far_angle_deg: 3.4684096384550167
      standoff_off_axis_mm: 0.6563504910791159
      standoff_height_mm: 68.4834496356219
      approach_off_axis_mm: 15.237561164305523
      approach_last5_off_axis_mm: 6.268652936112844
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 285
        align near: 191
        back off: 105
        approach: 113
        turn: 96
        store: 8
        retract: 115
    screw3:
      aligned: true
      position_mm: 0.5234740147945156
      angle_deg: 0.7083121375921138
      error_xyz_mm:
      - -0.23620820118424035
      - 0.2224493432394823
      - 0.4107882904255149
      far_angle_deg: 4.5755984110900565
      standoff_off_axis_mm: 0.9690800735106405
      standoff_height_mm: 67.5634513235229
      approach_off_axis_mm: 5.825201906073145
      approach_last5_off_axis_mm: 4.092823736436422
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 263
        locate: 293
        align near: 98
        back off: 100
        approach: 130
        turn: 1
  screws_driven: 2
- seed: 0
  angle_deg: 150.0
  form: signed
  status: failed
  reason: "turn screw1: axis 1.9\xB0 off screw1 (tolerance 1\xB0)"
  run_dir: results/exp2_learned_30_150/runs/screwdriving-20261212-161050
  wall_s: 78.35482758299622
  cpu_s: 77.52483421400001
  ticks: 656
  sim_time_s: 21.833333333333577
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.17887886579998966
      angle_deg: 1.9218438162805056
      error_xyz_mm:
      - -0.027217166171453755
      - 0.15824838225215387
      - 0.07883098382021103
      far_angle_deg: 1.279599108669739
      standoff_off_axis_mm: 1.4076083145234117
      standoff_height_mm: 70.42861465129658
      approach_off_axis_mm: 12.699889108647184
      approach_last5_off_axis_mm: 6.982964144298806
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 130
        locate: 231
        align near: 71
        back off: 106
        approach: 113
        turn: 1
    screw2:
      aligned: false
      position_mm: .nan
      angle_deg: .nan
      error_xyz_mm:
      - .nan
      - .nan
      - .nan
      far_angle_deg: .nan
      standoff_off_axis_mm: .nan
      standoff_height_mm: .nan
      approach_off_axis_mm: .nan
      approach_last5_off_axis_mm: .nan
      driven: false
      depth_mm: 0.0
      ticks: {}
    screw3:
      aligned: false
      position_mm: .nan
      angle_deg: .nan
      error_xyz_mm:
      - .nan
      - .nan
      - .nan
      far_angle_deg: .nan
      standoff_off_axis_mm: .nan
      standoff_height_mm: .nan
      approach_off_axis_mm: .nan
      approach_last5_off_axis_mm: .nan
      driven: false
      depth_mm: 0.0
      ticks: {}
  screws_driven: 0
