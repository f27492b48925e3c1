rig: rigs/screwcell_learned.yaml
rig_choice: given with --rig
task: tasks/screwdriving.yaml
settings:
- rig.detectors.tool_tip.params.views=9
- rig.detectors.screw1_head.params.views=9
- rig.detectors.screw1_axis.params.views=9
- rig.detectors.screw2_head.params.views=9
- rig.detectors.screw2_axis.params.views=9
- rig.detectors.screw3_head.params.views=9
- rig.detectors.screw3_axis.params.views=9
angles_deg:
- 90.0
- 60.0
- 120.0
forms:
- signed
runs:
- seed: 0
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_learned_views9/runs/screwdriving-20261212-162433
  wall_s: 428.28234001999954
  cpu_s: 428.678941208
  ticks: 2990
  sim_time_s: 99.63333333333024
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1516889357929193
      angle_deg: 0.5694952728992175
      error_xyz_mm:
      - 0.11914080694180029
      - -0.027199662377967115
      - 0.0898620038156821
      far_angle_deg: 1.9400885266752905
      standoff_off_axis_mm: 0.2866027783799594
      standoff_height_mm: 69.2697406588411
      approach_off_axis_mm: 3.763887595328673
      approach_last5_off_axis_mm: 0.28881250379741913
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 137
        locate: 222
        align near: 76
        back off: 108
        approach: 104
        turn: 96
        store: 8
        retract: 109
    screw2:
      aligned: true
      position_mm: 0.2744781353085815
      angle_deg: 0.1488212194389594
      error_xyz_mm:
      - 0.17828435773628826
      - -0.08167851051507569
      - -0.1920457119257648
      far_angle_deg: 1.605331192680684
      standoff_off_axis_mm: 1.5017416797321856
      standoff_height_mm: 69.10905275263981
      approach_off_axis_mm: 25.30078556964426
      approach_last5_off_axis_mm: 9.95793076729737
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 172
        locate: 282
        align near: 73
        back off: 98
        approach: 230
        turn: 96
        store: 8
        retract: 107
    screw3:
      aligned: true
      position_mm: 0.11091665148642124
      angle_deg: 0.6313390748824139
      error_xyz_mm:
      - -0.08718692602121791
      - 0.021481081002207247
      - 0.06511149412283146
      far_angle_deg: 3.191610645094494
      standoff_off_axis_mm: 1.0015642213802685
      standoff_height_mm: 68.14232234976353
      approach_off_axis_mm: 5.304806666243224
      approach_last5_off_axis_mm: 3.2980531466777894
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 249
        locate: 282
        align near: 82
        back off: 123
        approach: 104
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
- seed: 0
  angle_deg: 60.0
  form: signed
  status: failed
  reason: 'turn screw1: tip 0.6 mm from screw1 head (tolerance 0.5 mm)'
  run_dir: results/exp2_learned_views9/runs/screwdriving-20261212-163141
  wall_s: 101.17583023099724
  cpu_s: 101.81914779699997
  ticks: 660
  sim_time_s: 21.966666666666917
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.5717714216223247
      angle_deg: 0.31589006483999676
      error_xyz_mm:
      - 0.38405567930578854
      - -0.2553318833109586
      - 0.337978435912504
      far_angle_deg: 3.0271254957129696
      standoff_off_axis_mm: 0.6782937020670535
      standoff_height_mm: 68.75305988954807
      approach_off_axis_mm: 4.402763480703419
      approach_last5_off_axis_mm: 2.762218761735435
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 136
        locate: 228
        align near: 80
        back off: 103
        approach: 108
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
- seed: 0
  angle_deg: 120.0
  form: signed
  status: failed
  reason: 'turn screw2: tip 0.53 mm from screw2 head (tolerance 0.5 mm)'
  run_dir: results/exp2_learned_views9/runs/screwdriving-20261212-163322
  wall_s: 261.7359458370047
  cpu_s: 263.650587602
  ticks: 1881
  sim_time_s: 62.66666666666567
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.38301427038489816
      angle_deg: 0.44204450131475237
      error_xyz_mm:
      - -0.1513599047440266
      - 0.3411303985701437
      - -0.08614036060831154
      far_angle_deg: 1.1726395778664103
      standoff_off_axis_mm: 0.25903510869231605
      standoff_height_mm: 69.17300865856205
      approach_off_axis_mm: 7.260021882035135
      approach_last5_off_axis_mm: 4.743755020142239
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 286
        locate: 233
        align near: 75
        back off: 103
        approach: 112
        turn: 96
        store: 8
        retract: 114
    screw2:
      aligned: true
      position_mm: 0.5251246782184866
      angle_deg: 0.7421378183864074
      error_xyz_mm:
      - 0.02666002367755027
      - 0.4761947478975941
      - 0.2197355976766815
      far_angle_deg: 0.8696963761562226
      standoff_off_axis_mm: 1.167042073003564
      standoff_height_mm: 68.95541927343318
      approach_off_axis_mm: 8.921060450949954
      approach_last5_off_axis_mm: 5.861979812419773
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 167
        locate: 289
        align near: 69
        back off: 220
        approach: 100
        turn: 1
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
  screws_driven: 1
