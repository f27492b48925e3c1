rig: rigs/screwcell_rendered_truth.yaml
rig_choice: given with --rig
settings: []
angles_deg:
- 30.0
- 60.0
- 90.0
- 120.0
- 150.0
forms:
- signed
- energy
runs:
- seed: 0
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-104932
  wall_s: 79.57714809200115
  cpu_s: 48.852280861000004
  ticks: 3291
  sim_time_s: 109.666666666663
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07914639888199707
      angle_deg: 0.018141730793468397
      error_xyz_mm:
      - 0.00489065941201261
      - 0.015353480489793014
      - 0.07748873817112667
      far_angle_deg: 3.08968748686249
      standoff_off_axis_mm: 0.17351154301365554
      standoff_height_mm: 100.0185348282244
      approach_off_axis_mm: 2.7971893110001966
      approach_last5_off_axis_mm: 0.3964091799308977
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 137
        locate: 220
        align near: 83
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05139958504732811
      angle_deg: 0.01851197744069213
      error_xyz_mm:
      - -0.016151836572589673
      - -0.013379209706961603
      - 0.04692581662568074
      far_angle_deg: 3.3753879122079242
      standoff_off_axis_mm: 0.1776138409142388
      standoff_height_mm: 99.8267357431349
      approach_off_axis_mm: 8.637888435020844
      approach_last5_off_axis_mm: 1.8190204828350685
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07547681166841029
      angle_deg: 0.01534384783066544
      error_xyz_mm:
      - -0.019187141079783032
      - 0.021305630402160602
      - 0.0698188572663554
      far_angle_deg: 5.81481888242413
      standoff_off_axis_mm: 0.11594434318412515
      standoff_height_mm: 99.86149213327263
      approach_off_axis_mm: 8.382828823808559
      approach_last5_off_axis_mm: 1.4327610899646472
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 268
        locate: 291
        align near: 104
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105052
  wall_s: 101.02489124800013
  cpu_s: 50.619829587000005
  ticks: 3400
  sim_time_s: 113.29999999999613
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07914455574872017
      angle_deg: 0.040327468995779575
      error_xyz_mm:
      - 0.004890601817692186
      - 0.01535321702993997
      - 0.0774869114454475
      far_angle_deg: 3.2000972327780124
      standoff_off_axis_mm: 0.131393519968571
      standoff_height_mm: 100.01850893415073
      approach_off_axis_mm: 2.792527782487231
      approach_last5_off_axis_mm: 0.3964055824975046
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 197
        locate: 220
        align near: 99
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.049848654332658615
      angle_deg: 0.060726136165088096
      error_xyz_mm:
      - -0.015802490810756353
      - -0.01305475009672108
      - 0.04543944457038407
      far_angle_deg: 3.356780457983606
      standoff_off_axis_mm: 0.2765046361635498
      standoff_height_mm: 99.82931875669027
      approach_off_axis_mm: 8.612698751557359
      approach_last5_off_axis_mm: 1.8078513864677583
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 192
        locate: 274
        align near: 94
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07512267301717533
      angle_deg: 0.02849464251549442
      error_xyz_mm:
      - -0.01914227711483818
      - 0.021225553907598282
      - 0.06947276509121991
      far_angle_deg: 5.770440925123899
      standoff_off_axis_mm: 0.09014056348416423
      standoff_height_mm: 99.86134609370717
      approach_off_axis_mm: 8.37759250200062
      approach_last5_off_axis_mm: 1.431476609336471
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 282
        locate: 291
        align near: 113
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105233
  wall_s: 85.02297376600109
  cpu_s: 47.977714792000015
  ticks: 3228
  sim_time_s: 107.56666666666312
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09200809783451176
      angle_deg: 0.05116610900017726
      error_xyz_mm:
      - 0.009686930943416883
      - 0.009241587390391715
      - 0.09102882235055176
      far_angle_deg: 1.9983329503158866
      standoff_off_axis_mm: 0.0619850215294964
      standoff_height_mm: 100.33727932516197
      approach_off_axis_mm: 1.9323289154973768
      approach_last5_off_axis_mm: 0.2613855244302055
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 181
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05122592496766409
      angle_deg: 0.018885203613272145
      error_xyz_mm:
      - -0.016117038652623705
      - -0.013346163695786117
      - 0.04675699272267053
      far_angle_deg: 3.3590107614095666
      standoff_off_axis_mm: 0.18352866316507774
      standoff_height_mm: 99.8236427976533
      approach_off_axis_mm: 8.637959937911075
      approach_last5_off_axis_mm: 1.817881944069749
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 188
        locate: 274
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07550359074716156
      angle_deg: 0.015314284279178988
      error_xyz_mm:
      - -0.019191550838968396
      - 0.021310617629211492
      - 0.06984507261340411
      far_angle_deg: 5.814649324610993
      standoff_off_axis_mm: 0.1154035715952369
      standoff_height_mm: 99.8619969582695
      approach_off_axis_mm: 8.38266084631926
      approach_last5_off_axis_mm: 1.432869107250534
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 268
        locate: 291
        align near: 104
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105358
  wall_s: 79.32248760899893
  cpu_s: 48.533486778
  ticks: 3290
  sim_time_s: 109.63333333332967
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0920059933454857
      angle_deg: 0.05857588239584422
      error_xyz_mm:
      - 0.009686745979138323
      - 0.009241435745792614
      - 0.0910267303003991
      far_angle_deg: 1.8340199396741725
      standoff_off_axis_mm: 0.08863399864520576
      standoff_height_mm: 100.33725427182179
      approach_off_axis_mm: 1.9333389421810925
      approach_last5_off_axis_mm: 0.2613811788606525
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 123
        locate: 181
        align near: 102
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.04994955337955707
      angle_deg: 0.06317300769421715
      error_xyz_mm:
      - -0.015826188968958377
      - -0.013072949069915296
      - 0.04553666246170707
      far_angle_deg: 3.368215771812384
      standoff_off_axis_mm: 0.2829756193950839
      standoff_height_mm: 99.83110795484546
      approach_off_axis_mm: 8.612779943459012
      approach_last5_off_axis_mm: 1.8084619342726291
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 192
        locate: 274
        align near: 95
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07512063408085701
      angle_deg: 0.030510356712378017
      error_xyz_mm:
      - -0.019141739604833674
      - 0.021223894297364154
      - 0.0694712154814141
      far_angle_deg: 5.7578181297168705
      standoff_off_axis_mm: 0.08832021096420667
      standoff_height_mm: 99.8621335395092
      approach_off_axis_mm: 8.375659130845929
      approach_last5_off_axis_mm: 1.4314396940884697
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 282
        locate: 291
        align near: 112
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105517
  wall_s: 73.67040790300052
  cpu_s: 49.13260361100001
  ticks: 3316
  sim_time_s: 110.49999999999629
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0518250748141266
      angle_deg: 0.024385545482585123
      error_xyz_mm:
      - -0.005615030243006913
      - 0.013871293644186267
      - 0.04961750726806713
      far_angle_deg: 3.7123452949400084
      standoff_off_axis_mm: 0.2538730354082096
      standoff_height_mm: 99.81803593301603
      approach_off_axis_mm: 3.213221380987748
      approach_last5_off_axis_mm: 0.45908157763185986
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 257
        align near: 89
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.05104265107674099
      angle_deg: 0.01828770514806091
      error_xyz_mm:
      - -0.016079900672821168
      - -0.01331841936796252
      - 0.04657691197184732
      far_angle_deg: 3.3704520848905237
      standoff_off_axis_mm: 0.18528765448096327
      standoff_height_mm: 99.82325134553925
      approach_off_axis_mm: 8.636056123054859
      approach_last5_off_axis_mm: 1.8181759113034632
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0755209506920123
      angle_deg: 0.01530249425945455
      error_xyz_mm:
      - -0.019194171159597317
      - 0.021313923614421526
      - 0.06986211023924227
      far_angle_deg: 5.814715634754333
      standoff_off_axis_mm: 0.11504949504759504
      standoff_height_mm: 99.86231919666699
      approach_off_axis_mm: 8.382529896238802
      approach_last5_off_axis_mm: 1.4329344894408367
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 268
        locate: 291
        align near: 104
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105631
  wall_s: 78.11576147899905
  cpu_s: 52.16841660900002
  ticks: 3367
  sim_time_s: 112.1999999999962
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05182139917870759
      angle_deg: 0.06021319660540515
      error_xyz_mm:
      - -0.005614789793071395
      - 0.013870513291706743
      - 0.04961391346631672
      far_angle_deg: 3.5969555402103
      standoff_off_axis_mm: 0.33362604188513834
      standoff_height_mm: 99.81795207562172
      approach_off_axis_mm: 3.21378366960541
      approach_last5_off_axis_mm: 0.4590559576462314
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 130
        locate: 257
        align near: 97
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.04961903998285146
      angle_deg: 0.06232540609946694
      error_xyz_mm:
      - -0.015764555552323145
      - -0.01301291873639343
      - 0.04521274005208653
      far_angle_deg: 3.3583865578495273
      standoff_off_axis_mm: 0.2808645537438532
      standoff_height_mm: 99.82966660037592
      approach_off_axis_mm: 8.608537560163304
      approach_last5_off_axis_mm: 1.807666140585575
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 192
        locate: 274
        align near: 94
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07512821830803948
      angle_deg: 0.02860185526327965
      error_xyz_mm:
      - -0.019143540049071817
      - 0.021226401702243436
      - 0.0694781543458447
      far_angle_deg: 5.770607725776162
      standoff_off_axis_mm: 0.08969854964879828
      standoff_height_mm: 99.8615121851673
      approach_off_axis_mm: 8.377534347726437
      approach_last5_off_axis_mm: 1.4315054310838176
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 282
        locate: 291
        align near: 113
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105750
  wall_s: 73.02494005100016
  cpu_s: 49.656566801999986
  ticks: 3264
  sim_time_s: 108.76666666666306
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07906377893623005
      angle_deg: 0.018972988124514416
      error_xyz_mm:
      - 0.005632548130279247
      - 0.010112836111431989
      - 0.07821180273475647
      far_angle_deg: 2.8134859958460186
      standoff_off_axis_mm: 0.17499605747376992
      standoff_height_mm: 100.0943244201896
      approach_off_axis_mm: 2.059466586457216
      approach_last5_off_axis_mm: 0.29150318129158515
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 137
        locate: 219
        align near: 81
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051610772518094414
      angle_deg: 0.01701887895887468
      error_xyz_mm:
      - -0.013480924034297459
      - -0.009524359451901887
      - 0.04890013398884463
      far_angle_deg: 2.7950535172866062
      standoff_off_axis_mm: 0.16221899486047522
      standoff_height_mm: 99.8277772092913
      approach_off_axis_mm: 8.060903740514107
      approach_last5_off_axis_mm: 1.708810695805727
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 274
        align near: 83
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07205345893165187
      angle_deg: 0.023674243389609405
      error_xyz_mm:
      - -0.014504170042414444
      - 0.01356994096158104
      - 0.06926172606638659
      far_angle_deg: 4.931049714218396
      standoff_off_axis_mm: 0.20240836618169764
      standoff_height_mm: 99.80076583254406
      approach_off_axis_mm: 7.245805203009495
      approach_last5_off_axis_mm: 1.2198421066918825
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 261
        locate: 290
        align near: 97
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105903
  wall_s: 52.68443920900063
  cpu_s: 46.97039854799999
  ticks: 3351
  sim_time_s: 111.66666666666289
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07906158068039731
      angle_deg: 0.044033349409391145
      error_xyz_mm:
      - 0.005632462453490916
      - 0.01011262864332707
      - 0.07820961352874178
      far_angle_deg: 2.78855960580207
      standoff_off_axis_mm: 0.1242010431089991
      standoff_height_mm: 100.09429324888703
      approach_off_axis_mm: 2.0574009831341957
      approach_last5_off_axis_mm: 0.2915089911003759
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 147
        locate: 219
        align near: 96
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051204135284570185
      angle_deg: 0.030449782368910976
      error_xyz_mm:
      - -0.013403821937004068
      - -0.009468165738404366
      - 0.04850314283911672
      far_angle_deg: 2.8049145570930096
      standoff_off_axis_mm: 0.15968283210716724
      standoff_height_mm: 99.82590821381758
      approach_off_axis_mm: 8.056055704945237
      approach_last5_off_axis_mm: 1.7061843383497755
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 192
        locate: 274
        align near: 92
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0717646014919016
      angle_deg: 0.03331018415858931
      error_xyz_mm:
      - -0.014466904810319647
      - 0.013530206194275252
      - 0.06897680923934502
      far_angle_deg: 4.87187921132345
      standoff_off_axis_mm: 0.19100073154556965
      standoff_height_mm: 99.79885341206302
      approach_off_axis_mm: 7.241601168334376
      approach_last5_off_axis_mm: 1.2187442873548928
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 290
        align near: 122
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-105956
  wall_s: 68.68334674800099
  cpu_s: 48.20788181500001
  ticks: 3204
  sim_time_s: 106.76666666666317
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0866620909565153
      angle_deg: 0.028969745851638844
      error_xyz_mm:
      - 0.008752015968184423
      - 0.005980422444636702
      - 0.08601136420747935
      far_angle_deg: 1.812762307595772
      standoff_off_axis_mm: 0.030631495624558108
      standoff_height_mm: 100.32922864347944
      approach_off_axis_mm: 1.5894587339900372
      approach_last5_off_axis_mm: 0.21509617275231174
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 181
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05133703429321908
      angle_deg: 0.017535938965871033
      error_xyz_mm:
      - -0.013431023137854936
      - -0.009490148143349586
      - 0.04863163369362411
      far_angle_deg: 2.801388951634288
      standoff_off_axis_mm: 0.1731045260018199
      standoff_height_mm: 99.82224480969288
      approach_off_axis_mm: 8.061733242783996
      approach_last5_off_axis_mm: 1.7071353678070602
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 274
        align near: 83
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07211144817090373
      angle_deg: 0.023597161057910543
      error_xyz_mm:
      - -0.01451211025585053
      - 0.013577283259252226
      - 0.06931895117877218
      far_angle_deg: 4.9307344529386565
      standoff_off_axis_mm: 0.20079809040768531
      standoff_height_mm: 99.80195537525933
      approach_off_axis_mm: 7.245346204226789
      approach_last5_off_axis_mm: 1.220062486214968
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 261
        locate: 290
        align near: 97
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110104
  wall_s: 75.541158516
  cpu_s: 51.91116898299998
  ticks: 3374
  sim_time_s: 112.43333333332951
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0866650898150025
      angle_deg: 0.04185245173402225
      error_xyz_mm:
      - 0.008752226351134595
      - 0.0059805742078964386
      - 0.0860143537944964
      far_angle_deg: 1.7496660188531181
      standoff_off_axis_mm: 0.04704932116884823
      standoff_height_mm: 100.32927048392767
      approach_off_axis_mm: 1.585571564813269
      approach_last5_off_axis_mm: 0.21508950934483145
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 181
        align near: 172
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.0510831761178077
      angle_deg: 0.030416441626839562
      error_xyz_mm:
      - -0.013384305932049756
      - -0.009452567687517899
      - 0.04838388369191904
      far_angle_deg: 2.812382207769931
      standoff_off_axis_mm: 0.16498847002318612
      standoff_height_mm: 99.82373302587914
      approach_off_axis_mm: 8.055982250683705
      approach_last5_off_axis_mm: 1.7054101321670252
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 192
        locate: 274
        align near: 92
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07168953930714786
      angle_deg: 0.03727009327579952
      error_xyz_mm:
      - -0.014456840372758961
      - 0.01351902714971942
      - 0.06890301675132093
      far_angle_deg: 4.874829593518848
      standoff_off_axis_mm: 0.18160179200547258
      standoff_height_mm: 99.79949433516018
      approach_off_axis_mm: 7.238967194801998
      approach_last5_off_axis_mm: 1.2184393932594655
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 290
        align near: 121
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110220
  wall_s: 63.85281637799926
  cpu_s: 48.60179528699996
  ticks: 3291
  sim_time_s: 109.666666666663
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.050878500371337204
      angle_deg: 0.027093341995256738
      error_xyz_mm:
      - -0.003570581928329375
      - 0.009350676596938001
      - 0.04988424191975582
      far_angle_deg: 3.3342803866817374
      standoff_off_axis_mm: 0.24506344768686178
      standoff_height_mm: 99.83612017165558
      approach_off_axis_mm: 2.2181398548436917
      approach_last5_off_axis_mm: 0.309542490684802
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 121
        locate: 257
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05169885938761771
      angle_deg: 0.016788806824391114
      error_xyz_mm:
      - -0.013492173856207046
      - -0.009535872988131189
      - 0.048987757990836656
      far_angle_deg: 2.7918578020724993
      standoff_off_axis_mm: 0.15888381451164688
      standoff_height_mm: 99.82943653412939
      approach_off_axis_mm: 8.06108507100113
      approach_last5_off_axis_mm: 1.7094204191586493
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 274
        align near: 83
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0720366723222162
      angle_deg: 0.02369801829616949
      error_xyz_mm:
      - -0.01450185485282418
      - 0.013567815387084181
      - 0.06924516409618775
      far_angle_deg: 4.93116532771796
      standoff_off_axis_mm: 0.20287364978205524
      standoff_height_mm: 99.80042113937607
      approach_off_axis_mm: 7.245936241800851
      approach_last5_off_axis_mm: 1.2197779170877474
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 261
        locate: 290
        align near: 97
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110324
  wall_s: 46.985233815001266
  cpu_s: 46.34625499699996
  ticks: 3377
  sim_time_s: 112.53333333332951
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05087537854637212
      angle_deg: 0.057289558040665635
      error_xyz_mm:
      - -0.0035704728966265975
      - 0.009350223912974798
      - 0.049881150531120966
      far_angle_deg: 3.394316711864327
      standoff_off_axis_mm: 0.3432291763165125
      standoff_height_mm: 99.83604989363954
      approach_off_axis_mm: 2.2274525697859033
      approach_last5_off_axis_mm: 0.3095463384904313
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 135
        locate: 257
        align near: 96
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051541359707023976
      angle_deg: 0.029951672032476506
      error_xyz_mm:
      - -0.013468627175370784
      - -0.0095095088260706
      - 0.04883315558456758
      far_angle_deg: 2.809034610181676
      standoff_off_axis_mm: 0.14745786735677596
      standoff_height_mm: 99.83347743725298
      approach_off_axis_mm: 8.05407908763962
      approach_last5_off_axis_mm: 1.708242077684919
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 192
        locate: 274
        align near: 92
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0754125394418388
      angle_deg: 0.03282601721727044
      error_xyz_mm:
      - -0.014956586084508672
      - 0.014049477887546402
      - 0.07256696086271575
      far_angle_deg: 4.872540187729966
      standoff_off_axis_mm: 0.09041272517666292
      standoff_height_mm: 99.87203332971983
      approach_off_axis_mm: 7.213724612863526
      approach_last5_off_axis_mm: 1.2327898732338407
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 291
        align near: 121
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110411
  wall_s: 44.491399810000075
  cpu_s: 43.955660526999964
  ticks: 3225
  sim_time_s: 107.46666666666313
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07313239871656033
      angle_deg: 0.01683095565718198
      error_xyz_mm:
      - 0.006006209998417944
      - 0.001282328141741118
      - 0.07287406135264973
      far_angle_deg: 2.3359307763704154
      standoff_off_axis_mm: 0.07000331928471311
      standoff_height_mm: 100.11964968995855
      approach_off_axis_mm: 1.0317415396170029
      approach_last5_off_axis_mm: 0.15617628074977327
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 219
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.052061053316171724
      angle_deg: 0.01751341685718688
      error_xyz_mm:
      - -0.009254371293764052
      - -0.001588196158373023
      - 0.05120729945338809
      far_angle_deg: 1.8486139167154267
      standoff_off_axis_mm: 0.16854243766849714
      standoff_height_mm: 99.82407850711049
      approach_off_axis_mm: 7.092845119888972
      approach_last5_off_axis_mm: 1.5242693304186616
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 76
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07428021738932593
      angle_deg: 0.031722145370498236
      error_xyz_mm:
      - -0.008671504890003234
      - -8.631986986529228e-06
      - 0.07377232288492053
      far_angle_deg: 3.526593595104334
      standoff_off_axis_mm: 0.16978998359726266
      standoff_height_mm: 99.8371135484832
      approach_off_axis_mm: 5.223685850727664
      approach_last5_off_axis_mm: 0.9004443341018806
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 251
        locate: 290
        align near: 86
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110456
  wall_s: 56.86179008199906
  cpu_s: 47.247584899
  ticks: 3531
  sim_time_s: 117.66666666666255
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07313013099158136
      angle_deg: 0.04477728009981198
      error_xyz_mm:
      - 0.006006092717711908
      - 0.0012822939794574495
      - 0.07287179585588888
      far_angle_deg: 2.244892580985817
      standoff_off_axis_mm: 0.04048173918886161
      standoff_height_mm: 100.11961473125837
      approach_off_axis_mm: 1.032125731445671
      approach_last5_off_axis_mm: 0.15618900404282393
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 157
        locate: 219
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051605114095154905
      angle_deg: 0.048805939240401344
      error_xyz_mm:
      - -0.009193281266561826
      - -0.0015785134577157578
      - 0.0507550950702651
      far_angle_deg: 1.9869299410933745
      standoff_off_axis_mm: 0.1260882280695667
      standoff_height_mm: 99.8222013532255
      approach_off_axis_mm: 7.087562205327509
      approach_last5_off_axis_mm: 1.5215653994444698
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 253
        locate: 274
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0749222408865598
      angle_deg: 0.03487184644037853
      error_xyz_mm:
      - -0.00872578281450842
      - -9.455310141959217e-06
      - 0.07441238340716438
      far_angle_deg: 3.679657533974125
      standoff_off_axis_mm: 0.2476192246492151
      standoff_height_mm: 99.83206090015588
      approach_off_axis_mm: 5.246226823126203
      approach_last5_off_axis_mm: 0.9022827591511656
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 193
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110553
  wall_s: 69.68757144400115
  cpu_s: 46.276216912999985
  ticks: 3167
  sim_time_s: 105.5333333333299
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07864568324353914
      angle_deg: 0.017598048304575273
      error_xyz_mm:
      - 0.007285694201868864
      - 0.0009964511262126052
      - 0.07830114455097714
      far_angle_deg: 1.4911134906533619
      standoff_off_axis_mm: 0.013491147779456114
      standoff_height_mm: 100.31601836926959
      approach_off_axis_mm: 1.1300558731347563
      approach_last5_off_axis_mm: 0.1556871450174333
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 116
        locate: 181
        align near: 77
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05210559786904894
      angle_deg: 0.01818000851392784
      error_xyz_mm:
      - -0.009254254670054252
      - -0.0015961322081921026
      - 0.051252360548240006
      far_angle_deg: 1.8577735907775121
      standoff_off_axis_mm: 0.17368561038658212
      standoff_height_mm: 99.82149503580696
      approach_off_axis_mm: 7.097553669920461
      approach_last5_off_axis_mm: 1.5239097067397311
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 76
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07429641422405461
      angle_deg: 0.031674899835069256
      error_xyz_mm:
      - -0.008673183552105002
      - -8.53845126869146e-06
      - 0.07378843392238821
      far_angle_deg: 3.5263385162254415
      standoff_off_axis_mm: 0.16922146544099578
      standoff_height_mm: 99.8374680829983
      approach_off_axis_mm: 5.223577182817805
      approach_last5_off_axis_mm: 0.9004977485788306
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 251
        locate: 290
        align near: 86
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110703
  wall_s: 73.44998326099994
  cpu_s: 50.59123503600006
  ticks: 3383
  sim_time_s: 112.7333333333295
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07864228992061441
      angle_deg: 0.043315034552881757
      error_xyz_mm:
      - 0.007285441795033876
      - 0.0009964210845367916
      - 0.07829776016484402
      far_angle_deg: 1.4743414616728205
      standoff_off_axis_mm: 0.04478793129204043
      standoff_height_mm: 100.31597330569639
      approach_off_axis_mm: 1.1206882588490783
      approach_last5_off_axis_mm: 0.15566561984383256
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 181
        align near: 88
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05181704755217333
      angle_deg: 0.04929098914394648
      error_xyz_mm:
      - -0.009218096070753745
      - -0.0015901618966225328
      - 0.05096571893927404
      far_angle_deg: 1.994117840340192
      standoff_off_axis_mm: 0.12218509990482317
      standoff_height_mm: 99.82414420549011
      approach_off_axis_mm: 7.091154143980952
      approach_last5_off_axis_mm: 1.5221798938015396
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 254
        locate: 274
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07350112379459224
      angle_deg: 0.0619907474516594
      error_xyz_mm:
      - -0.008602380549405098
      - -9.15887250130254e-06
      - 0.07299598731482604
      far_angle_deg: 3.6785664060157637
      standoff_off_axis_mm: 0.12841908536104701
      standoff_height_mm: 99.83343575550117
      approach_off_axis_mm: 5.210291063387017
      approach_last5_off_axis_mm: 0.8981223758362996
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 111
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110816
  wall_s: 50.44268749600087
  cpu_s: 48.17366785400009
  ticks: 3251
  sim_time_s: 108.33333333332975
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.049617737033163606
      angle_deg: 0.021962924388608494
      error_xyz_mm:
      - -0.0008212935883875616
      - 0.0016506482018741053
      - 0.04958347169821309
      far_angle_deg: 2.733213188479017
      standoff_off_axis_mm: 0.24458311607052985
      standoff_height_mm: 99.86352779165054
      approach_off_axis_mm: 0.43460773851524276
      approach_last5_off_axis_mm: 0.05739172730626886
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 121
        locate: 257
        align near: 82
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05058359673134379
      angle_deg: 0.018020583679489215
      error_xyz_mm:
      - -0.009047823157288803
      - -0.00155221806536332
      - 0.04974362042987224
      far_angle_deg: 1.8443933155424839
      standoff_off_axis_mm: 0.2594563040176812
      standoff_height_mm: 99.78688406762244
      approach_off_axis_mm: 7.094334464865237
      approach_last5_off_axis_mm: 1.5155339048204384
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 273
        align near: 76
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0746152916351732
      angle_deg: 0.03119990116278607
      error_xyz_mm:
      - -0.00870349192575759
      - -7.3913457470098365e-06
      - 0.07410594388757374
      far_angle_deg: 3.5251078602716013
      standoff_off_axis_mm: 0.15736070734104884
      standoff_height_mm: 99.84451263699945
      approach_off_axis_mm: 5.220911645629665
      approach_last5_off_axis_mm: 0.9014830696600827
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 251
        locate: 290
        align near: 86
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110907
  wall_s: 50.191482426998846
  cpu_s: 49.74121220799998
  ticks: 3464
  sim_time_s: 115.43333333332934
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.04961696293552572
      angle_deg: 0.037070270205423125
      error_xyz_mm:
      - -0.0008213001885906124
      - 0.0016506360777555074
      - 0.04958269735990939
      far_angle_deg: 2.7286277456625556
      standoff_off_axis_mm: 0.29519139855746346
      standoff_height_mm: 99.8635142813284
      approach_off_axis_mm: 0.4534793912992787
      approach_last5_off_axis_mm: 0.0574154315662171
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 126
        locate: 257
        align near: 90
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05049089382815635
      angle_deg: 0.049268014755515774
      error_xyz_mm:
      - -0.009028860431840258
      - -0.0015480115686088425
      - 0.04965293243154889
      far_angle_deg: 1.9831930363406194
      standoff_off_axis_mm: 0.19122930062370688
      standoff_height_mm: 99.79402558106624
      approach_off_axis_mm: 7.088072769958478
      approach_last5_off_axis_mm: 1.514985043130369
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 254
        locate: 273
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0740730264612464
      angle_deg: 0.049397198305875675
      error_xyz_mm:
      - -0.008654394141899502
      - -8.24760994078133e-06
      - 0.07356571649309274
      far_angle_deg: 3.676837034120164
      standoff_off_axis_mm: 0.14309185242001685
      standoff_height_mm: 99.83933595328871
      approach_off_axis_mm: 5.215452778866756
      approach_last5_off_axis_mm: 0.8998495821520035
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 115
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-110957
  wall_s: 43.06063481700039
  cpu_s: 42.439980286000036
  ticks: 3175
  sim_time_s: 105.79999999999656
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07256267072256659
      angle_deg: 0.013339486254984498
      error_xyz_mm:
      - 0.006066901475037412
      - -0.010273185136682628
      - 0.07157510430332081
      far_angle_deg: 1.6813080084429999
      standoff_off_axis_mm: 0.02380069064113122
      standoff_height_mm: 100.24457113103517
      approach_off_axis_mm: 2.3428483500358888
      approach_last5_off_axis_mm: 0.2868630413181866
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 221
        align near: 75
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05435727673824473
      angle_deg: 0.021451156248118622
      error_xyz_mm:
      - -0.0038827454625334212
      - 0.013872059649123969
      - 0.05241377474636266
      far_angle_deg: 0.5012099267893594
      standoff_off_axis_mm: 0.3412628125739629
      standoff_height_mm: 99.78487486048914
      approach_off_axis_mm: 5.767153459447426
      approach_last5_off_axis_mm: 1.2559098274622447
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 167
        locate: 273
        align near: 71
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04242041290826251
      angle_deg: 0.04489405549422098
      error_xyz_mm:
      - -0.0006194420872134287
      - -0.015421557058019175
      - 0.039513077591024626
      far_angle_deg: 1.5915254537007222
      standoff_off_axis_mm: 0.3627209408793964
      standoff_height_mm: 99.79020129199115
      approach_off_axis_mm: 3.3252969224245996
      approach_last5_off_axis_mm: 0.4855538565293157
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 236
        locate: 288
        align near: 71
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111041
  wall_s: 45.816787497000405
  cpu_s: 45.42680264400008
  ticks: 3352
  sim_time_s: 111.69999999999622
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07256121665444565
      angle_deg: 0.035683237715632345
      error_xyz_mm:
      - 0.006066795308697692
      - -0.010273011561110934
      - 0.07157366408478083
      far_angle_deg: 1.9747343794407837
      standoff_off_axis_mm: 0.0664622967908675
      standoff_height_mm: 100.24455125847919
      approach_off_axis_mm: 2.33515835063356
      approach_last5_off_axis_mm: 0.2868449077391879
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 158
        locate: 221
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05596435609398081
      angle_deg: 0.06420103982899907
      error_xyz_mm:
      - -0.00399654346870193
      - 0.014183714449238494
      - 0.05398943450101257
      far_angle_deg: 0.5249125597666913
      standoff_off_axis_mm: 0.4303105064282508
      standoff_height_mm: 99.77824338615339
      approach_off_axis_mm: 5.790614582311784
      approach_last5_off_axis_mm: 1.2636562906467548
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 80
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04316602370404941
      angle_deg: 0.03508218929635112
      error_xyz_mm:
      - -0.0006447352061513811
      - -0.01563268852025601
      - 0.040230696844091085
      far_angle_deg: 1.4202420718939321
      standoff_off_axis_mm: 0.41689900798818075
      standoff_height_mm: 99.79867313331411
      approach_off_axis_mm: 3.339016557577308
      approach_last5_off_axis_mm: 0.4877630405308058
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 262
        locate: 288
        align near: 160
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111127
  wall_s: 40.88066162799987
  cpu_s: 40.492198852
  ticks: 3116
  sim_time_s: 103.83333333333
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06911271629801093
      angle_deg: 0.014671941616942191
      error_xyz_mm:
      - 0.005406322815815656
      - -0.005282799833949525
      - 0.06869811681272608
      far_angle_deg: 1.0864532513679472
      standoff_off_axis_mm: 0.016997409079622248
      standoff_height_mm: 100.29800504003666
      approach_off_axis_mm: 1.4415672981250136
      approach_last5_off_axis_mm: 0.18219711062185415
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 114
        locate: 181
        align near: 75
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.054244029895512635
      angle_deg: 0.021596948557583293
      error_xyz_mm:
      - -0.0038712206792297366
      - 0.013856563138944011
      - 0.052301281893797125
      far_angle_deg: 0.5046669148477645
      standoff_off_axis_mm: 0.35368831348523655
      standoff_height_mm: 99.78065610506155
      approach_off_axis_mm: 5.767480868902627
      approach_last5_off_axis_mm: 1.255265774886445
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 167
        locate: 273
        align near: 71
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.042442987381186834
      angle_deg: 0.044825314212102924
      error_xyz_mm:
      - -0.0006207418161920941
      - -0.015427064126548373
      - 0.039535143225648994
      far_angle_deg: 1.5914073245490246
      standoff_off_axis_mm: 0.35977123380095255
      standoff_height_mm: 99.79137117944617
      approach_off_axis_mm: 3.3251282519789713
      approach_last5_off_axis_mm: 0.48563396862368385
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 236
        locate: 288
        align near: 71
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 1
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111208
  wall_s: 44.01276883100036
  cpu_s: 42.79493482499993
  ticks: 3280
  sim_time_s: 109.29999999999636
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06910967730536888
      angle_deg: 0.042318498631364214
      error_xyz_mm:
      - 0.005406131385939261
      - -0.005282616741283164
      - 0.06869508862396856
      far_angle_deg: 1.067194072449563
      standoff_off_axis_mm: 0.03714759597991859
      standoff_height_mm: 100.29796043375933
      approach_off_axis_mm: 1.4331470013835084
      approach_last5_off_axis_mm: 0.1821776290279769
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 124
        locate: 181
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05576890371816358
      angle_deg: 0.0633455676773359
      error_xyz_mm:
      - -0.003979467279009441
      - 0.014153233256493536
      - 0.053796100699663896
      far_angle_deg: 0.5540947392079084
      standoff_off_axis_mm: 0.4437899812236174
      standoff_height_mm: 99.77377544467375
      approach_off_axis_mm: 5.789780282701398
      approach_last5_off_axis_mm: 1.2626160773529913
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 80
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04318975556124846
      angle_deg: 0.035582333777018915
      error_xyz_mm:
      - -0.0006462554154040845
      - -0.015638482887119665
      - 0.04025388418982345
      far_angle_deg: 1.4688809800006595
      standoff_off_axis_mm: 0.41443740259562234
      standoff_height_mm: 99.7997675786915
      approach_off_axis_mm: 3.3391408249807086
      approach_last5_off_axis_mm: 0.48785458530975045
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 264
        locate: 288
        align near: 160
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111252
  wall_s: 41.472139595000044
  cpu_s: 41.13205369699995
  ticks: 3196
  sim_time_s: 106.49999999999652
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.04834173021818074
      angle_deg: 0.04249539065732462
      error_xyz_mm:
      - 0.0017984725914175215
      - -0.009454946687512233
      - 0.04737396289061735
      far_angle_deg: 1.9430332629307878
      standoff_off_axis_mm: 0.346828463507743
      standoff_height_mm: 99.88262090339381
      approach_off_axis_mm: 2.489636784334881
      approach_last5_off_axis_mm: 0.3433415273126342
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 121
        locate: 256
        align near: 75
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05361605006740023
      angle_deg: 0.020868867417227502
      error_xyz_mm:
      - -0.003840645940840659
      - 0.013727838798658354
      - 0.0516863299674597
      far_angle_deg: 0.48114240929265545
      standoff_off_axis_mm: 0.407405847516034
      standoff_height_mm: 99.7627384443813
      approach_off_axis_mm: 5.764926890301292
      approach_last5_off_axis_mm: 1.253101033441452
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 167
        locate: 272
        align near: 71
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.042540750118176505
      angle_deg: 0.044538110816293386
      error_xyz_mm:
      - -0.0006262776921630575
      - -0.015450897115584894
      - 0.03963070747782638
      far_angle_deg: 1.590949956120818
      standoff_off_axis_mm: 0.34704263172380745
      standoff_height_mm: 99.79642281046841
      approach_off_axis_mm: 3.324375963191949
      approach_last5_off_axis_mm: 0.48597622014414865
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 236
        locate: 288
        align near: 71
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 2
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111333
  wall_s: 45.328061615999104
  cpu_s: 44.7178165790001
  ticks: 3449
  sim_time_s: 114.93333333332937
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.04834355027524424
      angle_deg: 0.03243371632549905
      error_xyz_mm:
      - 0.0017984638856205493
      - -0.009455199694713201
      - 0.04737576996313919
      far_angle_deg: 2.1767825529047613
      standoff_off_axis_mm: 0.4239107936381171
      standoff_height_mm: 99.8826630787949
      approach_off_axis_mm: 2.4752586718043648
      approach_last5_off_axis_mm: 0.3432978648657496
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 256
        align near: 183
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05525045382836591
      angle_deg: 0.062202673244566915
      error_xyz_mm:
      - -0.0039585680257232525
      - 0.014041523776114673
      - 0.05328956743557711
      far_angle_deg: 0.5139648575158751
      standoff_off_axis_mm: 0.48458893305747586
      standoff_height_mm: 99.75970374183004
      approach_off_axis_mm: 5.787619460013484
      approach_last5_off_axis_mm: 1.2611365781791901
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 272
        align near: 80
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04325650060577319
      angle_deg: 0.03521572842591792
      error_xyz_mm:
      - -0.0006501412501620507
      - -0.01565419142892921
      - 0.04031933099294349
      far_angle_deg: 1.4274047821794291
      standoff_off_axis_mm: 0.4054002678466453
      standoff_height_mm: 99.80329874721421
      approach_off_axis_mm: 3.338407063225727
      approach_last5_off_axis_mm: 0.4880862633679925
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 262
        locate: 288
        align near: 160
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 0
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111419
  wall_s: 39.60433994499908
  cpu_s: 39.10971718099995
  ticks: 3145
  sim_time_s: 104.79999999999661
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06216763249964416
      angle_deg: 0.013042589798802429
      error_xyz_mm:
      - 0.004342199392567636
      - -0.021511231828355903
      - 0.05816551160501149
      far_angle_deg: 0.9133324023294652
      standoff_off_axis_mm: 0.04693406159624685
      standoff_height_mm: 100.20117994612431
      approach_off_axis_mm: 6.815018508296743
      approach_last5_off_axis_mm: 0.7769258024514546
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 131
        locate: 229
        align near: 72
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08369374432246349
      angle_deg: 0.059555511340618095
      error_xyz_mm:
      - 0.0031536338709656775
      - 0.06399910505342632
      - 0.05384061649426286
      far_angle_deg: 1.8864381610657444
      standoff_off_axis_mm: 1.1858869773330167
      standoff_height_mm: 99.5869747247809
      approach_off_axis_mm: 4.846610460375353
      approach_last5_off_axis_mm: 1.1961710646469141
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 271
        align near: 74
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08621855015526926
      angle_deg: 0.13321778227156192
      error_xyz_mm:
      - 0.006933577255836099
      - -0.07374531180906985
      - 0.04412700854915386
      far_angle_deg: 1.8505366804041719
      standoff_off_axis_mm: 1.4248247626670958
      standoff_height_mm: 99.69275393220929
      approach_off_axis_mm: 12.597010710314873
      approach_last5_off_axis_mm: 2.2091817947794006
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 214
        locate: 285
        align near: 72
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 0
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111459
  wall_s: 39.203429252000205
  cpu_s: 38.84245305899981
  ticks: 3222
  sim_time_s: 107.36666666666314
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06215356325691078
      angle_deg: 0.1351790863258092
      error_xyz_mm:
      - 0.004341609167113347
      - -0.021507064698297995
      - 0.058152059494346986
      far_angle_deg: 1.5722551441245727
      standoff_off_axis_mm: 0.27602442551293827
      standoff_height_mm: 100.20097364171852
      approach_off_axis_mm: 6.87691468225408
      approach_last5_off_axis_mm: 0.7770117195311661
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 229
        align near: 93
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08328870292061576
      angle_deg: 0.043049871434036456
      error_xyz_mm:
      - 0.003193448973092927
      - 0.06384670432390038
      - 0.053389214873710955
      far_angle_deg: 1.8375672233429
      standoff_off_axis_mm: 0.8584316437797828
      standoff_height_mm: 99.63609291762155
      approach_off_axis_mm: 4.897643503483974
      approach_last5_off_axis_mm: 1.2001600201466678
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 163
        locate: 272
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0879959787649102
      angle_deg: 0.24632686865091905
      error_xyz_mm:
      - 0.007059656851993168
      - -0.07524534558653784
      - 0.04507317929200383
      far_angle_deg: 2.5489559789404694
      standoff_off_axis_mm: 1.7488412484793359
      standoff_height_mm: 99.66505728523292
      approach_off_axis_mm: 12.53112347977148
      approach_last5_off_axis_mm: 2.2223432597847417
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 285
        align near: 85
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 1
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111538
  wall_s: 37.77219182800036
  cpu_s: 37.480013594999946
  ticks: 3078
  sim_time_s: 102.56666666666341
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05314190632754404
      angle_deg: 0.016585697812813528
      error_xyz_mm:
      - 0.0029743529184997897
      - -0.011487871676678196
      - 0.051800040899422584
      far_angle_deg: 0.575679797291713
      standoff_off_axis_mm: 0.022805212225506907
      standoff_height_mm: 100.15194187328325
      approach_off_axis_mm: 3.990925904342397
      approach_last5_off_axis_mm: 0.4253531949039847
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 111
        locate: 182
        align near: 72
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08356728484494413
      angle_deg: 0.05931465029977686
      error_xyz_mm:
      - 0.003166180206108038
      - 0.06395261794605034
      - 0.05369850144189314
      far_angle_deg: 1.885016921130254
      standoff_off_axis_mm: 1.2404406390210503
      standoff_height_mm: 99.57245941077912
      approach_off_axis_mm: 4.841334833033435
      approach_last5_off_axis_mm: 1.1959277437082447
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 271
        align near: 74
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08623872099658983
      angle_deg: 0.1334500833201047
      error_xyz_mm:
      - 0.0069277328599355315
      - -0.07375135059357518
      - 0.044157239521652514
      far_angle_deg: 1.8511847567685347
      standoff_off_axis_mm: 1.4068029473176331
      standoff_height_mm: 99.69679193843027
      approach_off_axis_mm: 12.597360199735578
      approach_last5_off_axis_mm: 2.208575973885449
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 214
        locate: 285
        align near: 72
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 1
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111616
  wall_s: 39.92327923600169
  cpu_s: 39.34109510600001
  ticks: 3134
  sim_time_s: 104.43333333332997
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05313985679760411
      angle_deg: 0.04093771166571325
      error_xyz_mm:
      - 0.00297425661278794
      - -0.01148749131992588
      - 0.05179802815982271
      far_angle_deg: 0.5784890966585308
      standoff_off_axis_mm: 0.05737494673303543
      standoff_height_mm: 100.15190521368072
      approach_off_axis_mm: 3.987479696975027
      approach_last5_off_axis_mm: 0.4253369512643011
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 122
        locate: 182
        align near: 82
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08086235415389804
      angle_deg: 0.08491399247306644
      error_xyz_mm:
      - 0.0031445715512745664
      - 0.062186603052929
      - 0.05159126272739201
      far_angle_deg: 1.8363327892418486
      standoff_off_axis_mm: 0.98278162199465
      standoff_height_mm: 99.58525095709733
      approach_off_axis_mm: 4.872573750715426
      approach_last5_off_axis_mm: 1.1888492932952883
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 271
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08821641633802224
      angle_deg: 0.2583443288550228
      error_xyz_mm:
      - 0.007056208973608591
      - -0.07540656834535753
      - 0.04523489224946786
      far_angle_deg: 2.5727083167042064
      standoff_off_axis_mm: 1.7265629897956072
      standoff_height_mm: 99.67384134551847
      approach_off_axis_mm: 12.52647385243186
      approach_last5_off_axis_mm: 2.2220201046559973
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 285
        align near: 85
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 2
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111656
  wall_s: 39.400007663
  cpu_s: 39.100603715000034
  ticks: 3158
  sim_time_s: 105.23333333332992
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.057764946205106006
      angle_deg: 0.03273198548516454
      error_xyz_mm:
      - 0.003658774342397919
      - -0.028237791804841095
      - 0.05025962091357883
      far_angle_deg: 1.01500811109332
      standoff_off_axis_mm: 0.497479040738789
      standoff_height_mm: 100.06527642204804
      approach_off_axis_mm: 7.371050013265076
      approach_last5_off_axis_mm: 1.1504903760486147
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 121
        locate: 256
        align near: 69
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08323696678482959
      angle_deg: 0.060807102075061126
      error_xyz_mm:
      - 0.0030768395689619865
      - 0.06351749209295576
      - 0.05370711215497437
      far_angle_deg: 1.892452462305757
      standoff_off_axis_mm: 1.2239161265683551
      standoff_height_mm: 99.57797734333296
      approach_off_axis_mm: 4.839195096887273
      approach_last5_off_axis_mm: 1.1906668865443901
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 270
        align near: 74
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08622935687941187
      angle_deg: 0.13326570935268614
      error_xyz_mm:
      - 0.006929870499448043
      - -0.07374768264371312
      - 0.04414474133325541
      far_angle_deg: 1.8506447724133663
      standoff_off_axis_mm: 1.4134532758737184
      standoff_height_mm: 99.69526202106
      approach_off_axis_mm: 12.597287418298809
      approach_last5_off_axis_mm: 2.2087977196757844
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 214
        locate: 285
        align near: 72
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 2
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-111735
  wall_s: 41.60756278799818
  cpu_s: 41.11766957200007
  ticks: 3292
  sim_time_s: 109.69999999999634
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05774988089843197
      angle_deg: 0.14235255285778975
      error_xyz_mm:
      - 0.0036585651506584327
      - -0.028232057926715015
      - 0.05024554258881153
      far_angle_deg: 1.1836349319386092
      standoff_off_axis_mm: 0.301972823277666
      standoff_height_mm: 100.06502011454725
      approach_off_axis_mm: 7.427279283901946
      approach_last5_off_axis_mm: 1.1509669042100996
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 256
        align near: 82
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08125670551013532
      angle_deg: 0.04026801665394448
      error_xyz_mm:
      - 0.0030881419163506507
      - 0.06229222946041091
      - 0.052084486353585646
      far_angle_deg: 1.843958258959302
      standoff_off_axis_mm: 0.9142024870131823
      standoff_height_mm: 99.63863626205546
      approach_off_axis_mm: 4.850195320630797
      approach_last5_off_axis_mm: 1.1872081288590084
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 163
        locate: 271
        align near: 170
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08801112924355392
      angle_deg: 0.24545053085174884
      error_xyz_mm:
      - 0.007058341318838757
      - -0.0752738278530316
      - 0.045055405101990686
      far_angle_deg: 2.520638660144591
      standoff_off_axis_mm: 1.7393147759297067
      standoff_height_mm: 99.66658608431243
      approach_off_axis_mm: 12.52728453113195
      approach_last5_off_axis_mm: 2.221924977438086
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 285
        align near: 85
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
