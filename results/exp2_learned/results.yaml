rig: rigs/screwcell_learned.yaml
rig_choice: given with --rig
task: tasks/screwdriving.yaml
settings: []
angles_deg:
- 60.0
- 90.0
- 120.0
forms:
- signed
runs:
- seed: 0
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_learned/runs/screwdriving-20261212-155414
  wall_s: 437.41705250299856
  cpu_s: 433.40430676899996
  ticks: 2965
  sim_time_s: 98.79999999999696
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13563909986376388
      angle_deg: 0.7132177788104129
      error_xyz_mm:
      - -0.02142701625780319
      - -0.06785634419048847
      - -0.11547452073614295
      far_angle_deg: 1.8509445682025878
      standoff_off_axis_mm: 0.6346109964525644
      standoff_height_mm: 68.20972519371401
      approach_off_axis_mm: 5.922059894223623
      approach_last5_off_axis_mm: 2.0832628031466687
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 140
        locate: 222
        align near: 77
        back off: 101
        approach: 105
        turn: 96
        store: 8
        retract: 108
    screw2:
      aligned: true
      position_mm: 0.15527265657463657
      angle_deg: 0.3367284171977966
      error_xyz_mm:
      - -0.10139404905794436
      - 0.09621437152001988
      - 0.06761389952064434
      far_angle_deg: 1.6819744553833307
      standoff_off_axis_mm: 2.1988335284102956
      standoff_height_mm: 69.182192259608
      approach_off_axis_mm: 10.566493543501373
      approach_last5_off_axis_mm: 10.196838408365881
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 171
        locate: 297
        align near: 73
        back off: 107
        approach: 111
        turn: 96
        store: 8
        retract: 113
    screw3:
      aligned: true
      position_mm: 0.2397659569751552
      angle_deg: 0.5143503166303199
      error_xyz_mm:
      - -0.14494577654386376
      - -0.05087989863722697
      - 0.18409147699166795
      far_angle_deg: 3.452775963163089
      standoff_off_axis_mm: 0.7924084019063753
      standoff_height_mm: 68.20296740572554
      approach_off_axis_mm: 11.12551059304202
      approach_last5_off_axis_mm: 1.0070961727671504
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 340
        locate: 280
        align near: 83
        back off: 102
        approach: 104
        turn: 96
        store: 8
        retract: 107
  screws_driven: 3
- seed: 1
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_learned/runs/screwdriving-20261212-160130
  wall_s: 363.5697828190023
  cpu_s: 359.73941501799993
  ticks: 2876
  sim_time_s: 95.83333333333046
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.21126857077010786
      angle_deg: 0.45434211855273415
      error_xyz_mm:
      - 0.015657264077844957
      - -0.19797793679656195
      - -0.07206938058993728
      far_angle_deg: 1.4280050018255193
      standoff_off_axis_mm: 0.3047703429415062
      standoff_height_mm: 68.80228472961556
      approach_off_axis_mm: 1.4021064351230779
      approach_last5_off_axis_mm: 0.5280711469873688
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 185
        align near: 80
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
    screw2:
      aligned: true
      position_mm: 0.4241432761766905
      angle_deg: 0.627408151333429
      error_xyz_mm:
      - 0.2861779690060757
      - 0.29801069093061017
      - 0.0958609246383233
      far_angle_deg: 1.9946607017368487
      standoff_off_axis_mm: 1.9023712266036683
      standoff_height_mm: 68.65392168894816
      approach_off_axis_mm: 24.17342353794747
      approach_last5_off_axis_mm: 11.024202821785751
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 290
        align near: 73
        back off: 100
        approach: 129
        turn: 96
        store: 8
        retract: 126
    screw3:
      aligned: true
      position_mm: 0.19620911037661176
      angle_deg: 0.42788570469812137
      error_xyz_mm:
      - -0.0851538609704221
      - -0.0691156862630038
      - 0.16269559572712922
      far_angle_deg: 3.2529643583201846
      standoff_off_axis_mm: 0.8943930473164281
      standoff_height_mm: 67.70016123088294
      approach_off_axis_mm: 22.539013798016
      approach_last5_off_axis_mm: 6.116142748098303
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 252
        locate: 288
        align near: 83
        back off: 116
        approach: 115
        turn: 96
        store: 8
        retract: 106
  screws_driven: 3
- seed: 0
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_learned/runs/screwdriving-20261212-160734
  wall_s: 413.0275532710002
  cpu_s: 409.2659626829999
  ticks: 3184
  sim_time_s: 106.09999999999654
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.2031561502381241
      angle_deg: 0.6823587758118764
      error_xyz_mm:
      - 0.07088357652185096
      - -0.005744129380744312
      - 0.1903022462734043
      far_angle_deg: 2.0553232224254994
      standoff_off_axis_mm: 0.6787001176560025
      standoff_height_mm: 68.70650427471617
      approach_off_axis_mm: 13.84050451122525
      approach_last5_off_axis_mm: 8.449836432473571
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 134
        locate: 235
        align near: 80
        back off: 102
        approach: 112
        turn: 96
        store: 8
        retract: 113
    screw2:
      aligned: true
      position_mm: 0.20984816859236002
      angle_deg: 0.18270818518103582
      error_xyz_mm:
      - 0.0526412868356374
      - 0.14899252554425857
      - -0.13808104907553087
      far_angle_deg: 2.4806241096598116
      standoff_off_axis_mm: 0.8580329859054022
      standoff_height_mm: 68.89321658705636
      approach_off_axis_mm: 13.79849285741652
      approach_last5_off_axis_mm: 10.573014910264803
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 180
        locate: 285
        align near: 80
        back off: 109
        approach: 106
        turn: 96
        store: 8
        retract: 105
    screw3:
      aligned: true
      position_mm: 0.42641536142935715
      angle_deg: 0.9179268634068326
      error_xyz_mm:
      - -0.01894909216468932
      - 0.0873959903000241
      - 0.41693276825951386
      far_angle_deg: 4.383245290444944
      standoff_off_axis_mm: 1.2426910254878774
      standoff_height_mm: 66.6374861942564
      approach_off_axis_mm: 2.044297865147972
      approach_last5_off_axis_mm: 0.3789463557595748
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 259
        locate: 312
        align near: 93
        back off: 351
        approach: 99
        turn: 96
        store: 8
        retract: 105
  screws_driven: 3
- seed: 1
  angle_deg: 60.0
  form: signed
  status: failed
  reason: 'turn screw3: tip 0.5003 mm from screw3 head (tolerance 0.5 mm)'
  run_dir: results/exp2_learned/runs/screwdriving-20261212-161427
  wall_s: 398.3574832009981
  cpu_s: 394.46813538599986
  ticks: 2996
  sim_time_s: 99.83333333333023
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.32105782048344805
      angle_deg: 0.6302806852878126
      error_xyz_mm:
      - 0.1413813554368062
      - 0.14390508145586978
      - 0.24976141407273644
      far_angle_deg: 1.1980395253956324
      standoff_off_axis_mm: 1.5908390982765381
      standoff_height_mm: 67.82650662791477
      approach_off_axis_mm: 5.0056914173929785
      approach_last5_off_axis_mm: 3.195495599713498
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 117
        locate: 183
        align near: 79
        back off: 100
        approach: 108
        turn: 96
        store: 8
        retract: 108
    screw2:
      aligned: true
      position_mm: 0.3590742302252995
      angle_deg: 0.2991347852728891
      error_xyz_mm:
      - 0.2615661351395602
      - 0.0027556266011927733
      - -0.24598753277773966
      far_angle_deg: 2.6481010040678967
      standoff_off_axis_mm: 1.4295594163485
      standoff_height_mm: 68.6752566703152
      approach_off_axis_mm: 39.48933432932568
      approach_last5_off_axis_mm: 11.432229115011621
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 181
        locate: 295
        align near: 80
        back off: 361
        approach: 214
        turn: 96
        store: 8
        retract: 109
    screw3:
      aligned: true
      position_mm: 0.4903625666807371
      angle_deg: 0.9918107500799951
      error_xyz_mm:
      - 0.020108470897184816
      - -0.031377087464058206
      - 0.4889443471216026
      far_angle_deg: 4.579877390537798
      standoff_off_axis_mm: 1.8024973835858245
      standoff_height_mm: 66.54632207792356
      approach_off_axis_mm: 4.817770061265462
      approach_last5_off_axis_mm: 2.166537541215758
      driven: false
      depth_mm: 0.01333333333333447
      ticks:
        detect: 4
        align far: 262
        locate: 280
        align near: 93
        back off: 99
        approach: 104
        turn: 3
  screws_driven: 2
- seed: 0
  angle_deg: 120.0
  form: signed
  status: failed
  reason: "turn screw1: axis 1.1\xB0 off screw1 (tolerance 1\xB0)"
  run_dir: results/exp2_learned/runs/screwdriving-20261212-162105
  wall_s: 86.62375713799702
  cpu_s: 86.55868754200014
  ticks: 647
  sim_time_s: 21.533333333333562
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.235273896021425
      angle_deg: 1.0838895710395131
      error_xyz_mm:
      - -0.2191683780653193
      - 0.08189491192082698
      - -0.024743718532135972
      far_angle_deg: 1.108678729837103
      standoff_off_axis_mm: 0.9694616373869027
      standoff_height_mm: 69.47531492559506
      approach_off_axis_mm: 5.707504581165506
      approach_last5_off_axis_mm: 1.6533769222504129
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 135
        locate: 222
        align near: 75
        back off: 104
        approach: 106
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
- seed: 1
  angle_deg: 120.0
  form: signed
  status: failed
  reason: "turn screw2: axis 1.3\xB0 off screw2 (tolerance 1\xB0)"
  run_dir: results/exp2_learned/runs/screwdriving-20261212-162232
  wall_s: 196.014640555004
  cpu_s: 195.62575600700006
  ticks: 1566
  sim_time_s: 52.166666666666266
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.26100576088213373
      angle_deg: 0.9717154341277661
      error_xyz_mm:
      - -0.24559396367578756
      - 0.085180229117924
      - -0.023493420080853866
      far_angle_deg: 0.9284559414352338
      standoff_off_axis_mm: 1.355131547941829
      standoff_height_mm: 68.88922515476577
      approach_off_axis_mm: 9.635737726049248
      approach_last5_off_axis_mm: 2.934710853152984
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 117
        locate: 188
        align near: 74
        back off: 112
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.42067074826919537
      angle_deg: 1.3267283437274715
      error_xyz_mm:
      - 0.32502791233685
      - 0.26335547734898057
      - 0.044324115350498516
      far_angle_deg: 1.3775452601149154
      standoff_off_axis_mm: 2.8004663121058195
      standoff_height_mm: 68.15090825612705
      approach_off_axis_mm: 11.214971190102492
      approach_last5_off_axis_mm: 6.966409447773775
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 167
        locate: 282
        align near: 70
        back off: 122
        approach: 105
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
- seed: 2
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_learned/runs/screwdriving-20261212-164920
  wall_s: 394.7383335859995
  cpu_s: 397.506755501
  ticks: 3123
  sim_time_s: 104.06666666666332
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.2511126214684543
      angle_deg: 0.6402420636982915
      error_xyz_mm:
      - 0.0548679438727504
      - -0.2433779235864506
      - 0.028534955873169565
      far_angle_deg: 2.2568944920380276
      standoff_off_axis_mm: 0.5033316037159326
      standoff_height_mm: 68.65337128647252
      approach_off_axis_mm: 4.085229289660756
      approach_last5_off_axis_mm: 0.99586123658061
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 123
        locate: 265
        align near: 85
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 108
    screw2:
      aligned: true
      position_mm: 0.32632291661130935
      angle_deg: 0.4387914855134194
      error_xyz_mm:
      - 0.2920455380723297
      - 0.14410172134198262
      - -0.020754361084662776
      far_angle_deg: 1.7279877767241296
      standoff_off_axis_mm: 0.8178848814122455
      standoff_height_mm: 67.83167076656432
      approach_off_axis_mm: 8.717599810505302
      approach_last5_off_axis_mm: 6.5165257853257055
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 172
        locate: 278
        align near: 73
        back off: 216
        approach: 107
        turn: 96
        store: 8
        retract: 102
    screw3:
      aligned: true
      position_mm: 0.27612401018689586
      angle_deg: 0.4602520830740428
      error_xyz_mm:
      - -0.19307116587287965
      - -0.025008759922094725
      - 0.19581255280839116
      far_angle_deg: 3.251326976670015
      standoff_off_axis_mm: 1.2745359936989598
      standoff_height_mm: 68.08413131681817
      approach_off_axis_mm: 14.325052714808283
      approach_last5_off_axis_mm: 4.215199182959996
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 339
        locate: 281
        align near: 83
        back off: 123
        approach: 125
        turn: 96
        store: 8
        retract: 112
  screws_driven: 3
- seed: 2
  angle_deg: 60.0
  form: signed
  status: failed
  reason: 'turn screw3: tip 0.8 mm from screw3 head (tolerance 0.5 mm)'
  run_dir: results/exp2_learned/runs/screwdriving-20261212-165554
  wall_s: 383.77706894199946
  cpu_s: 386.563597811
  ticks: 2997
  sim_time_s: 99.86666666666356
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.15617876443884496
      angle_deg: 0.6094039820945376
      error_xyz_mm:
      - -0.04042865190717748
      - 0.05515051497427237
      - 0.14041278882169195
      far_angle_deg: 2.951142161957541
      standoff_off_axis_mm: 2.2111739758991646
      standoff_height_mm: 69.7038647252325
      approach_off_axis_mm: 18.41687804476194
      approach_last5_off_axis_mm: 0.5367393225785569
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 261
        align near: 87
        back off: 104
        approach: 108
        turn: 96
        store: 8
        retract: 107
    screw2:
      aligned: true
      position_mm: 0.4328674557990124
      angle_deg: 0.3148000037539567
      error_xyz_mm:
      - 0.38130135285359756
      - 0.14307189498397577
      - -0.14667632892740556
      far_angle_deg: 2.824410134856654
      standoff_off_axis_mm: 1.2468698076074292
      standoff_height_mm: 68.19645176832285
      approach_off_axis_mm: 34.8455826731298
      approach_last5_off_axis_mm: 13.561366264715616
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 314
        align near: 80
        back off: 106
        approach: 325
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.7685597285649479
      angle_deg: 0.7100589971119315
      error_xyz_mm:
      - 0.06976319191710445
      - 0.008241819359191993
      - 0.7653425545721433
      far_angle_deg: 4.397741938860127
      standoff_off_axis_mm: 0.7396936506735181
      standoff_height_mm: 68.33797352791447
      approach_off_axis_mm: 11.08833814903407
      approach_last5_off_axis_mm: 3.7421070928874074
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 262
        locate: 304
        align near: 93
        back off: 114
        approach: 107
        turn: 1
  screws_driven: 2
- seed: 2
  angle_deg: 120.0
  form: signed
  status: failed
  reason: 'turn screw2: tip 0.7 mm from screw2 head (tolerance 0.5 mm)'
  run_dir: results/exp2_learned/runs/screwdriving-20261212-170218
  wall_s: 247.79662112899678
  cpu_s: 249.34205410200013
  ticks: 1863
  sim_time_s: 62.066666666665704
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.20535640737574962
      angle_deg: 0.8417738809106905
      error_xyz_mm:
      - -0.13535859356966284
      - 0.009230829438550359
      - -0.15415607994819425
      far_angle_deg: 0.9774686561343859
      standoff_off_axis_mm: 0.6065954966908366
      standoff_height_mm: 68.8473994629071
      approach_off_axis_mm: 11.711655687739409
      approach_last5_off_axis_mm: 4.30417680485389
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 123
        locate: 259
        align near: 73
        back off: 103
        approach: 107
        turn: 96
        store: 8
        retract: 113
    screw2:
      aligned: true
      position_mm: 0.6591312452982658
      angle_deg: 1.2648217843347924
      error_xyz_mm:
      - 0.0421182501200974
      - 0.5254023668497041
      - 0.3957681195397029
      far_angle_deg: 1.366823489752479
      standoff_off_axis_mm: 1.953300138595511
      standoff_height_mm: 69.52946825819484
      approach_off_axis_mm: 14.998275415817963
      approach_last5_off_axis_mm: 5.8019050600862485
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 168
        locate: 405
        align near: 70
        back off: 226
        approach: 103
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
