rig: rigs/screwcell_rendered_truth.yaml
rig_choice: given with --rig
settings:
- rig.cameras.overhead.plugin=projective
- rig.cameras.side.plugin=projective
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111819
  wall_s: 9.961578981001367
  cpu_s: 9.819808639000001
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111829
  wall_s: 10.28722739099976
  cpu_s: 10.168774022000001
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111840
  wall_s: 10.079440891000559
  cpu_s: 9.990242657000003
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111850
  wall_s: 10.577684779000265
  cpu_s: 10.047151455999998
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111900
  wall_s: 10.66777903899856
  cpu_s: 10.421370817000003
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111911
  wall_s: 9.956711168000766
  cpu_s: 9.789473721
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
- seed: 3
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111921
  wall_s: 9.845083493000857
  cpu_s: 9.607770549000008
  ticks: 3223
  sim_time_s: 107.39999999999647
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06118933277242135
      angle_deg: 0.022316495137425625
      error_xyz_mm:
      - -0.0011327104828069423
      - 0.01098209630150393
      - 0.06018508929062705
      far_angle_deg: 2.421485316310093
      standoff_off_axis_mm: 0.2692009492312342
      standoff_height_mm: 99.98779958384543
      approach_off_axis_mm: 2.2240363816613034
      approach_last5_off_axis_mm: 0.3151148393438039
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 90
        locate: 202
        align near: 80
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051918321814903884
      angle_deg: 0.018005896491087303
      error_xyz_mm:
      - -0.016251791891477296
      - -0.013477952528724302
      - 0.047431384082962325
      far_angle_deg: 3.372344191385415
      standoff_off_axis_mm: 0.16033631495538672
      standoff_height_mm: 99.83606754545882
      approach_off_axis_mm: 8.637726905451164
      approach_last5_off_axis_mm: 1.822363250188292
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
      position_mm: 0.07539052850032704
      angle_deg: 0.01543324913406216
      error_xyz_mm:
      - -0.019173115673766006
      - 0.021289491643365466
      - 0.06973436002779465
      far_angle_deg: 5.815217277550798
      standoff_off_axis_mm: 0.11769773043804962
      standoff_height_mm: 99.85986788329834
      approach_off_axis_mm: 8.383389444894716
      approach_last5_off_axis_mm: 1.432416572947302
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
- seed: 3
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111931
  wall_s: 9.939455966003152
  cpu_s: 9.74038118499999
  ticks: 3273
  sim_time_s: 109.06666666666304
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.061187743755346795
      angle_deg: 0.04226683758569988
      error_xyz_mm:
      - -0.001132692069973018
      - 0.010981884117100549
      - 0.060183512823556384
      far_angle_deg: 2.400385316551265
      standoff_off_axis_mm: 0.23345825765210867
      standoff_height_mm: 99.98777495170552
      approach_off_axis_mm: 2.2191768380040733
      approach_last5_off_axis_mm: 0.3151075558165786
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 95
        locate: 202
        align near: 92
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05039991013181056
      angle_deg: 0.060720227097146966
      error_xyz_mm:
      - -0.015909362753973255
      - -0.013160901964823779
      - 0.04597644807430612
      far_angle_deg: 3.3549011161246027
      standoff_off_axis_mm: 0.25833588001112606
      standoff_height_mm: 99.83958203705559
      approach_off_axis_mm: 8.612527586828438
      approach_last5_off_axis_mm: 1.8115172923203255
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
      position_mm: 0.07502952461973142
      angle_deg: 0.028430357505359584
      error_xyz_mm:
      - -0.019127133647543815
      - 0.021208188897922753
      - 0.06938151804884285
      far_angle_deg: 5.771056420549975
      standoff_off_axis_mm: 0.09250247626308322
      standoff_height_mm: 99.8595193331107
      approach_off_axis_mm: 8.378269802294179
      approach_last5_off_axis_mm: 1.4311051105385337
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
- seed: 4
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111941
  wall_s: 9.35229367500142
  cpu_s: 9.195150254000012
  ticks: 3306
  sim_time_s: 110.16666666666298
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0751140525595808
      angle_deg: 0.025434337651555197
      error_xyz_mm:
      - 0.013255369430225983
      - 0.017811911614728615
      - 0.07175759108150714
      far_angle_deg: 4.237735796860142
      standoff_off_axis_mm: 0.228125195430338
      standoff_height_mm: 99.86028574473642
      approach_off_axis_mm: 3.8580171143323057
      approach_last5_off_axis_mm: 0.5500812259805495
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 231
        align near: 90
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.05101785478943565
      angle_deg: 0.018487909988548542
      error_xyz_mm:
      - -0.016095772856033363
      - -0.013306169440745919
      - 0.04654775459994909
      far_angle_deg: 3.352407923289499
      standoff_off_axis_mm: 0.18525105374714104
      standoff_height_mm: 99.82388401970077
      approach_off_axis_mm: 8.633409229305911
      approach_last5_off_axis_mm: 1.817805220993966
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
      position_mm: 0.07551357471172494
      angle_deg: 0.015307805366976008
      error_xyz_mm:
      - -0.01919310745961411
      - 0.021312503790376525
      - 0.06985486220709447
      far_angle_deg: 5.814701216224957
      standoff_off_axis_mm: 0.1151971134181959
      standoff_height_mm: 99.86218486293595
      approach_off_axis_mm: 8.382588052828124
      approach_last5_off_axis_mm: 1.4329078579547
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
- seed: 4
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-111951
  wall_s: 9.355438653001329
  cpu_s: 9.260462283999999
  ticks: 3371
  sim_time_s: 112.33333333332952
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07511144969454941
      angle_deg: 0.056933899030923815
      error_xyz_mm:
      - 0.013254926249032906
      - 0.017811417540315233
      - 0.07175507097448985
      far_angle_deg: 4.521392415653054
      standoff_off_axis_mm: 0.28590984652814694
      standoff_height_mm: 99.8602491356828
      approach_off_axis_mm: 3.849946314818988
      approach_last5_off_axis_mm: 0.550032853917183
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 140
        locate: 231
        align near: 117
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.049650132387935586
      angle_deg: 0.06359046182791282
      error_xyz_mm:
      - -0.015787091572974532
      - -0.013012008950326504
      - 0.04523926401791556
      far_angle_deg: 3.362375026459804
      standoff_off_axis_mm: 0.2806500632808588
      standoff_height_mm: 99.831786863798
      approach_off_axis_mm: 8.60577317537996
      approach_last5_off_axis_mm: 1.8076681118129407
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
      position_mm: 0.07510592048745796
      angle_deg: 0.02877807398924831
      error_xyz_mm:
      - -0.019140289111419406
      - 0.021221999159330096
      - 0.06945628392507786
      far_angle_deg: 5.771100263366031
      standoff_off_axis_mm: 0.0897173182274946
      standoff_height_mm: 99.8611694162809
      approach_off_axis_mm: 8.377644117576441
      approach_last5_off_axis_mm: 1.4314227435417575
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
- seed: 5
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112000
  wall_s: 9.607572066997818
  cpu_s: 9.458046862000003
  ticks: 3242
  sim_time_s: 108.03333333332976
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.060831861348428
      angle_deg: 0.016817578580058667
      error_xyz_mm:
      - -0.001701107875192065
      - 0.01290042025821947
      - 0.05942390717777357
      far_angle_deg: 2.940269596899724
      standoff_off_axis_mm: 0.2057234626756507
      standoff_height_mm: 99.90336653413632
      approach_off_axis_mm: 2.622652893211137
      approach_last5_off_axis_mm: 0.36924290804619664
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 224
        align near: 84
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.051152789107483415
      angle_deg: 0.01834568475709374
      error_xyz_mm:
      - -0.016102776056527546
      - -0.013338810981942117
      - 0.046683878998386774
      far_angle_deg: 3.3717977237667536
      standoff_off_axis_mm: 0.18129513347098736
      standoff_height_mm: 99.82535197616151
      approach_off_axis_mm: 8.635801190485505
      approach_last5_off_axis_mm: 1.818852736022409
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
      position_mm: 0.07549969940133171
      angle_deg: 0.015322812443663144
      error_xyz_mm:
      - -0.019190760222841163
      - 0.021309940403988037
      - 0.06984128987740235
      far_angle_deg: 5.814774846261323
      standoff_off_axis_mm: 0.11547976638084781
      standoff_height_mm: 99.8619207791671
      approach_off_axis_mm: 8.382671138326717
      approach_last5_off_axis_mm: 1.4328505972023455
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
- seed: 5
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112010
  wall_s: 9.669090470997617
  cpu_s: 9.519021429000006
  ticks: 3291
  sim_time_s: 109.666666666663
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06083027424136256
      angle_deg: 0.03008093096497933
      error_xyz_mm:
      - -0.0017010843757816474
      - 0.012900162878096921
      - 0.05942233901441796
      far_angle_deg: 2.942499690899328
      standoff_off_axis_mm: 0.18773801586797403
      standoff_height_mm: 99.90333721806672
      approach_off_axis_mm: 2.617219809550994
      approach_last5_off_axis_mm: 0.3692305161958806
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 91
        locate: 224
        align near: 93
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.049648593646873324
      angle_deg: 0.061152180317382065
      error_xyz_mm:
      - -0.015763857282763638
      - -0.013021721930343233
      - 0.045242882452932065
      far_angle_deg: 3.3547010310827563
      standoff_off_axis_mm: 0.27896213408378484
      standoff_height_mm: 99.82911865356856
      approach_off_axis_mm: 8.610061193748905
      approach_last5_off_axis_mm: 1.8079242237178845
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
      position_mm: 0.07513565700275988
      angle_deg: 0.02843573764854929
      error_xyz_mm:
      - -0.019144439936667368
      - 0.02122800242800338
      - 0.06948546096604957
      far_angle_deg: 5.770201682512098
      standoff_off_axis_mm: 0.09000012754669652
      standoff_height_mm: 99.86157421854372
      approach_off_axis_mm: 8.377529528275183
      approach_last5_off_axis_mm: 1.43153007630187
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
- seed: 6
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112020
  wall_s: 9.53166664300079
  cpu_s: 9.426507080000007
  ticks: 3265
  sim_time_s: 108.79999999999639
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09784370968668513
      angle_deg: 0.05801431048005693
      error_xyz_mm:
      - 0.023020866959313935
      - 0.018422458830599453
      - 0.09329546730859306
      far_angle_deg: 4.371789896943682
      standoff_off_axis_mm: 0.2781128767957103
      standoff_height_mm: 99.99954788285851
      approach_off_axis_mm: 4.126002935649656
      approach_last5_off_axis_mm: 0.6101321218477894
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 80
        locate: 243
        align near: 93
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.050827438048075026
      angle_deg: 0.018838119827389973
      error_xyz_mm:
      - -0.016030315304647047
      - -0.01327904258951662
      - 0.04636943473528987
      far_angle_deg: 3.3563630985785866
      standoff_off_axis_mm: 0.19305999456898015
      standoff_height_mm: 99.8189152486004
      approach_off_axis_mm: 8.637017290244048
      approach_last5_off_axis_mm: 1.8167459894570792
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
      position_mm: 0.0755582215296856
      angle_deg: 0.015261319224898713
      error_xyz_mm:
      - -0.019200248050765367
      - 0.02132087898115742
      - 0.06989860824786831
      far_angle_deg: 5.814470046537722
      standoff_off_axis_mm: 0.11430210818291751
      standoff_height_mm: 99.86301876700179
      approach_off_axis_mm: 8.38229312970286
      approach_last5_off_axis_mm: 1.433083521880994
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
- seed: 6
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112029
  wall_s: 9.970340641000803
  cpu_s: 9.825027669999997
  ticks: 3342
  sim_time_s: 111.36666666666291
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09785416354426896
      angle_deg: 0.027635697478915783
      error_xyz_mm:
      - 0.02302301460701983
      - 0.01842401292921636
      - 0.09330559398523519
      far_angle_deg: 4.29624093731549
      standoff_off_axis_mm: 0.368565831367486
      standoff_height_mm: 99.99967605080809
      approach_off_axis_mm: 4.1448687007806075
      approach_last5_off_axis_mm: 0.6102556248308612
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 88
        locate: 243
        align near: 128
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.049287517496642126
      angle_deg: 0.06088659417792645
      error_xyz_mm:
      - -0.01567517133878482
      - -0.012957140933004041
      - 0.04489611211813127
      far_angle_deg: 3.3573125561701938
      standoff_off_axis_mm: 0.29174797178188305
      standoff_height_mm: 99.8210411676505
      approach_off_axis_mm: 8.612587220438046
      approach_last5_off_axis_mm: 1.8055698595188578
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
      position_mm: 0.07520836606298867
      angle_deg: 0.028483451423524937
      error_xyz_mm:
      - -0.019156070814347004
      - 0.02124160001234543
      - 0.06955672293700843
      far_angle_deg: 5.769723449172143
      standoff_off_axis_mm: 0.08818531450414037
      standoff_height_mm: 99.86298858019872
      approach_off_axis_mm: 8.376993383826411
      approach_last5_off_axis_mm: 1.4318159475544583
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
- seed: 7
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112039
  wall_s: 9.384355221998703
  cpu_s: 9.302423558999976
  ticks: 3281
  sim_time_s: 109.33333333332969
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0763964354942431
      angle_deg: 0.021840148179445826
      error_xyz_mm:
      - 0.011463344262097053
      - 0.015568076497729066
      - 0.07390968873372117
      far_angle_deg: 3.6510789647841273
      standoff_off_axis_mm: 0.24025881792573314
      standoff_height_mm: 99.91067656048585
      approach_off_axis_mm: 3.3450147087932973
      approach_last5_off_axis_mm: 0.4751741153918381
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 131
        locate: 214
        align near: 87
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.05128310570623038
      angle_deg: 0.018290476493064978
      error_xyz_mm:
      - -0.016145103902658775
      - -0.013357640507862811
      - 0.04680668745928784
      far_angle_deg: 3.3518140192366386
      standoff_off_axis_mm: 0.17616156535970567
      standoff_height_mm: 99.82853296001578
      approach_off_axis_mm: 8.633656265973842
      approach_last5_off_axis_mm: 1.8195275954459684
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
      position_mm: 0.0754696914560167
      angle_deg: 0.0153526402004932
      error_xyz_mm:
      - -0.019185965024121288
      - 0.021304306356967118
      - 0.06981188727722554
      far_angle_deg: 5.814890036969668
      standoff_off_axis_mm: 0.11608595312812287
      standoff_height_mm: 99.86135924624999
      approach_off_axis_mm: 8.382871528713858
      approach_last5_off_axis_mm: 1.4327325602066416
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
- seed: 7
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112049
  wall_s: 9.468169356001454
  cpu_s: 9.357546081999999
  ticks: 3343
  sim_time_s: 111.39999999999624
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07639071439131191
      angle_deg: 0.06762518667440162
      error_xyz_mm:
      - 0.011462598842285843
      - 0.015567181028600885
      - 0.07390407937197097
      far_angle_deg: 3.6630318504431307
      standoff_off_axis_mm: 0.30153448092533364
      standoff_height_mm: 99.91059385834316
      approach_off_axis_mm: 3.3317988261570375
      approach_last5_off_axis_mm: 0.47511694574271407
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 214
        align near: 110
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.04986551554916519
      angle_deg: 0.06350568882124874
      error_xyz_mm:
      - -0.015828935993681625
      - -0.013053711752696984
      - 0.045449037787058444
      far_angle_deg: 3.36082069167718
      standoff_off_axis_mm: 0.2734160244307763
      standoff_height_mm: 99.83569486091399
      approach_off_axis_mm: 8.605838222278093
      approach_last5_off_axis_mm: 1.809096979263576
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
      position_mm: 0.07507098672420688
      angle_deg: 0.028726086647402865
      error_xyz_mm:
      - -0.019134578076432263
      - 0.02121551605316796
      - 0.06942206312247379
      far_angle_deg: 5.771274444024483
      standoff_off_axis_mm: 0.09067602954776517
      standoff_height_mm: 99.86047240612008
      approach_off_axis_mm: 8.377906258519552
      approach_last5_off_axis_mm: 1.431282988230861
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
- seed: 8
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112058
  wall_s: 9.127922081999714
  cpu_s: 8.99263233900001
  ticks: 3215
  sim_time_s: 107.13333333332982
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0954685209462356
      angle_deg: 0.04241021416218828
      error_xyz_mm:
      - 0.008531673017841968
      - 0.008063622464376863
      - 0.0947440079368107
      far_angle_deg: 1.8826066105346373
      standoff_off_axis_mm: 0.05160341306004533
      standoff_height_mm: 100.39485641006456
      approach_off_axis_mm: 1.648544730312948
      approach_last5_off_axis_mm: 0.2255340997488014
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 103
        locate: 184
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051218018889665276
      angle_deg: 0.018950764030464425
      error_xyz_mm:
      - -0.016114025529873288
      - -0.01334508911188692
      - 0.04674967632829663
      far_angle_deg: 3.3600455573862216
      standoff_off_axis_mm: 0.1838327465385949
      standoff_height_mm: 99.82344042623859
      approach_off_axis_mm: 8.63812580053454
      approach_last5_off_axis_mm: 1.8178340206616155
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
      position_mm: 0.07550489750551446
      angle_deg: 0.015312439792834124
      error_xyz_mm:
      - -0.01919177084414514
      - 0.021310859606003874
      - 0.06984635095720648
      far_angle_deg: 5.81463065815776
      standoff_off_axis_mm: 0.11537768958186803
      standoff_height_mm: 99.86202158966384
      approach_off_axis_mm: 8.382653281065496
      approach_last5_off_axis_mm: 1.4328744742981676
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
- seed: 8
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112108
  wall_s: 9.57811883300019
  cpu_s: 9.423197885000008
  ticks: 3368
  sim_time_s: 112.23333333332953
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09547534886374906
      angle_deg: 0.014968045795330988
      error_xyz_mm:
      - 0.008532142766739526
      - 0.008064057081853093
      - 0.09475080877672326
      far_angle_deg: 2.0288633576912027
      standoff_off_axis_mm: 0.028960157079665823
      standoff_height_mm: 100.39493873272491
      approach_off_axis_mm: 1.6576457162775922
      approach_last5_off_axis_mm: 0.22555530691688394
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 201
        locate: 184
        align near: 99
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.049900563581450424
      angle_deg: 0.06211856454981372
      error_xyz_mm:
      - -0.015810701061354848
      - -0.013066340280815325
      - 0.04549020476279253
      far_angle_deg: 3.365870506924872
      standoff_off_axis_mm: 0.28392882430533095
      standoff_height_mm: 99.82926406238585
      approach_off_axis_mm: 8.614130500605519
      approach_last5_off_axis_mm: 1.8082029535338113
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
      position_mm: 0.07514076823199475
      angle_deg: 0.03035517741453641
      error_xyz_mm:
      - -0.01914475228761603
      - 0.021227860362643014
      - 0.06949094512786758
      far_angle_deg: 5.757121913999635
      standoff_off_axis_mm: 0.08838855744092071
      standoff_height_mm: 99.86243481220441
      approach_off_axis_mm: 8.375581686962523
      approach_last5_off_axis_mm: 1.4315161331189876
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
- seed: 9
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112117
  wall_s: 10.24332041299931
  cpu_s: 9.993991317000024
  ticks: 3302
  sim_time_s: 110.03333333332965
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.10085725939686967
      angle_deg: 0.05692922876041656
      error_xyz_mm:
      - 0.02551194378031596
      - 0.008018415785201682
      - 0.09724727505638953
      far_angle_deg: 3.2585995537288346
      standoff_off_axis_mm: 0.46955310044117393
      standoff_height_mm: 100.0812969554018
      approach_off_axis_mm: 3.4279133046766717
      approach_last5_off_axis_mm: 0.5281697106412546
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 128
        locate: 235
        align near: 90
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.05114116990220648
      angle_deg: 0.01872417617799267
      error_xyz_mm:
      - -0.01607883447218228
      - -0.013343507592274761
      - 0.046678058508440756
      far_angle_deg: 3.35785214270647
      standoff_off_axis_mm: 0.18249413472463213
      standoff_height_mm: 99.82405252849603
      approach_off_axis_mm: 8.638452936065315
      approach_last5_off_axis_mm: 1.8188661727157376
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
      position_mm: 0.07550767146003409
      angle_deg: 0.015311850613774635
      error_xyz_mm:
      - -0.019192049490925456
      - 0.021311433312675376
      - 0.06984909803149719
      far_angle_deg: 5.814663558101586
      standoff_off_axis_mm: 0.11532338677000888
      standoff_height_mm: 99.86206906797806
      approach_off_axis_mm: 8.382621343975478
      approach_last5_off_axis_mm: 1.4328822347604206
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
- seed: 9
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112128
  wall_s: 9.966236729997036
  cpu_s: 9.791375403000018
  ticks: 3393
  sim_time_s: 113.06666666666281
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.10086670643768696
      angle_deg: 0.05322169120637278
      error_xyz_mm:
      - 0.025513797568919472
      - 0.008018965393219446
      - 0.09725654114362214
      far_angle_deg: 3.307862492213366
      standoff_off_axis_mm: 0.4869586001920768
      standoff_height_mm: 100.08141918484569
      approach_off_axis_mm: 3.430238493130759
      approach_last5_off_axis_mm: 0.5282056042824665
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 140
        locate: 235
        align near: 135
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 150
    screw2:
      aligned: true
      position_mm: 0.04957074649862213
      angle_deg: 0.06125615558841213
      error_xyz_mm:
      - -0.01572532610680355
      - -0.01301433402272778
      - 0.04517300230458687
      far_angle_deg: 3.358272861232338
      standoff_off_axis_mm: 0.28257179590470927
      standoff_height_mm: 99.82630860269788
      approach_off_axis_mm: 8.613130876147386
      approach_last5_off_axis_mm: 1.8075088360594096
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
      position_mm: 0.07515748003352614
      angle_deg: 0.02852462546204856
      error_xyz_mm:
      - -0.019147906119656
      - 0.021232042873897683
      - 0.06950686909668491
      far_angle_deg: 5.770234160359075
      standoff_off_axis_mm: 0.08924754854084667
      standoff_height_mm: 99.862029455356
      approach_off_axis_mm: 8.377335857452415
      approach_last5_off_axis_mm: 1.431614824629093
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112138
  wall_s: 9.57037953300096
  cpu_s: 9.399782700000003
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112147
  wall_s: 10.380302965000737
  cpu_s: 10.227253044999998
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112158
  wall_s: 10.571005270998285
  cpu_s: 10.33397321199999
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112209
  wall_s: 12.607022129999677
  cpu_s: 12.570497294000006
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112222
  wall_s: 12.28530165399934
  cpu_s: 12.032344327999994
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112234
  wall_s: 13.007635402002052
  cpu_s: 12.803715117999985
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
- seed: 3
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112247
  wall_s: 11.426691510998353
  cpu_s: 11.245006434000004
  ticks: 3195
  sim_time_s: 106.46666666666319
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.060232309864478646
      angle_deg: 0.02281631349261468
      error_xyz_mm:
      - -0.00022055579120205948
      - 0.007363652767210738
      - 0.059780089701149564
      far_angle_deg: 2.1592316151929944
      standoff_off_axis_mm: 0.2583955104408801
      standoff_height_mm: 100.0218512211047
      approach_off_axis_mm: 1.5412132797716165
      approach_last5_off_axis_mm: 0.21571773409375858
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 88
        locate: 202
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05196616017508191
      angle_deg: 0.016656925571798636
      error_xyz_mm:
      - -0.013536485085523964
      - -0.00956915428501759
      - 0.049251158982720256
      far_angle_deg: 2.7923516649856603
      standoff_off_axis_mm: 0.14847370163804777
      standoff_height_mm: 99.83479845424263
      approach_off_axis_mm: 8.060555569121489
      approach_last5_off_axis_mm: 1.711035318247677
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
      position_mm: 0.07197724333160842
      angle_deg: 0.023770295578361078
      error_xyz_mm:
      - -0.014493797351519788
      - 0.013560281067626079
      - 0.06918650282618444
      far_angle_deg: 4.931367715920518
      standoff_off_axis_mm: 0.20454282941823396
      standoff_height_mm: 99.79919986948421
      approach_off_axis_mm: 7.246420675084758
      approach_last5_off_axis_mm: 1.2195536859797944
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
- seed: 3
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112259
  wall_s: 11.952515517001302
  cpu_s: 11.562152818000015
  ticks: 3277
  sim_time_s: 109.19999999999636
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06023072592196711
      angle_deg: 0.044158353851988026
      error_xyz_mm:
      - -0.00022054889564060431
      - 0.007363510299001064
      - 0.059778511351055386
      far_angle_deg: 2.1623571202201117
      standoff_off_axis_mm: 0.22707229142955387
      standoff_height_mm: 100.02182712136863
      approach_off_axis_mm: 1.5393528457381374
      approach_last5_off_axis_mm: 0.21571682144887133
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 94
        locate: 202
        align near: 91
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05163814560072758
      angle_deg: 0.030058130388510417
      error_xyz_mm:
      - -0.01347128417296517
      - -0.009523014813133557
      - 0.04893194020966263
      far_angle_deg: 2.804564552962959
      standoff_off_axis_mm: 0.14402456822508916
      standoff_height_mm: 99.83461603607647
      approach_off_axis_mm: 8.0556105515272
      approach_last5_off_axis_mm: 1.70891168964324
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
      position_mm: 0.07543376455105111
      angle_deg: 0.032134658327897664
      error_xyz_mm:
      - -0.014959300845589496
      - 0.01405272975034677
      - 0.07258782913903872
      far_angle_deg: 4.870516894641856
      standoff_off_axis_mm: 0.09416986187482654
      standoff_height_mm: 99.8717615916416
      approach_off_axis_mm: 7.214426710737351
      approach_last5_off_axis_mm: 1.2328719387881684
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 291
        align near: 122
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 4
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112311
  wall_s: 12.305797577002522
  cpu_s: 12.058606526000005
  ticks: 3279
  sim_time_s: 109.26666666666303
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07009463446487733
      angle_deg: 0.025621611788832734
      error_xyz_mm:
      - 0.012868756766806655
      - 0.010667713249148392
      - 0.06807240831699346
      far_angle_deg: 3.8150245554514406
      standoff_off_axis_mm: 0.3127600362571109
      standoff_height_mm: 99.86048605112902
      approach_off_axis_mm: 3.0489120744531735
      approach_last5_off_axis_mm: 0.4308621644707853
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 134
        locate: 230
        align near: 88
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05208276969374993
      angle_deg: 0.01668186111366603
      error_xyz_mm:
      - -0.013568232589477702
      - -0.009582355748719351
      - 0.04936290532044296
      far_angle_deg: 2.7941729815545946
      standoff_off_axis_mm: 0.14336176960017372
      standoff_height_mm: 99.83767401614473
      approach_off_axis_mm: 8.058907586998693
      approach_last5_off_axis_mm: 1.7116482199286025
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
      position_mm: 0.07194567421796359
      angle_deg: 0.02380709998208833
      error_xyz_mm:
      - -0.014489532132984095
      - 0.01355627639448187
      - 0.0691553386772199
      far_angle_deg: 4.931446184296897
      standoff_off_axis_mm: 0.2054346946287411
      standoff_height_mm: 99.79855046223723
      approach_off_axis_mm: 7.246681098334736
      approach_last5_off_axis_mm: 1.2194348942462048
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
- seed: 4
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112323
  wall_s: 11.296706225999515
  cpu_s: 11.04556063199999
  ticks: 3387
  sim_time_s: 112.86666666666282
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07009801486237209
      angle_deg: 0.040118174437178855
      error_xyz_mm:
      - 0.012869297076235853
      - 0.0106681077940749
      - 0.06807572516325422
      far_angle_deg: 3.797709262487993
      standoff_off_axis_mm: 0.2599324575242985
      standoff_height_mm: 99.86054615509204
      approach_off_axis_mm: 3.05181514389481
      approach_last5_off_axis_mm: 0.4308992676234961
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 138
        locate: 230
        align near: 129
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05166432250898728
      angle_deg: 0.029946196944562943
      error_xyz_mm:
      - -0.013489004114376257
      - -0.00952502789127152
      - 0.04895429329472023
      far_angle_deg: 2.8026934870130726
      standoff_off_axis_mm: 0.14270174420013462
      standoff_height_mm: 99.83563551459048
      approach_off_axis_mm: 8.054129537085739
      approach_last5_off_axis_mm: 1.7089734077793313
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
      position_mm: 0.07543813354296751
      angle_deg: 0.03085247049590549
      error_xyz_mm:
      - -0.014959880234414413
      - 0.014053508626183486
      - 0.07259209923340393
      far_angle_deg: 4.870699736976216
      standoff_off_axis_mm: 0.09408041635728269
      standoff_height_mm: 99.87160267380084
      approach_off_axis_mm: 7.214991325980204
      approach_last5_off_axis_mm: 1.2328928989981711
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 291
        align near: 122
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 5
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112334
  wall_s: 9.589235969000583
  cpu_s: 9.365890886000045
  ticks: 3213
  sim_time_s: 107.06666666666315
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.059630669292306246
      angle_deg: 0.024885997671232618
      error_xyz_mm:
      - -0.00043581369345702115
      - 0.008582029475192599
      - 0.05900826685100924
      far_angle_deg: 2.620158183703989
      standoff_off_axis_mm: 0.3214284252015114
      standoff_height_mm: 99.93621048697011
      approach_off_axis_mm: 1.8372839237452225
      approach_last5_off_axis_mm: 0.250977449960542
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 82
        locate: 223
        align near: 81
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05208954615839071
      angle_deg: 0.016508743545311594
      error_xyz_mm:
      - -0.013560612091623625
      - -0.009584151971729682
      - 0.04937180014614029
      far_angle_deg: 2.790969349700924
      standoff_off_axis_mm: 0.14366331752299058
      standoff_height_mm: 99.83737118168335
      approach_off_axis_mm: 8.059938252562363
      approach_last5_off_axis_mm: 1.7117632575488082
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
      position_mm: 0.07195016187884472
      angle_deg: 0.023804880307372277
      error_xyz_mm:
      - -0.01449010046553667
      - 0.013556847453202181
      - 0.06915977638787751
      far_angle_deg: 4.931486391987237
      standoff_off_axis_mm: 0.2053035976467434
      standoff_height_mm: 99.79864258540981
      approach_off_axis_mm: 7.246639106695303
      approach_last5_off_axis_mm: 1.219450924810032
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
- seed: 5
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112344
  wall_s: 9.967351573999622
  cpu_s: 9.736471981000022
  ticks: 3294
  sim_time_s: 109.766666666663
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.059629315275192434
      angle_deg: 0.04129605732807977
      error_xyz_mm:
      - -0.00043580734416082123
      - 0.00858188422313333
      - 0.059006919724112095
      far_angle_deg: 2.7366114501848053
      standoff_off_axis_mm: 0.2916408620531961
      standoff_height_mm: 99.93618737117066
      approach_off_axis_mm: 1.8347071805943926
      approach_last5_off_axis_mm: 0.2509751388601402
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 89
        locate: 223
        align near: 92
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05175689116582453
      angle_deg: 0.029915967081851406
      error_xyz_mm:
      - -0.013496053335870783
      - -0.009537336580372369
      - 0.049047645595472034
      far_angle_deg: 2.8033665396395606
      standoff_off_axis_mm: 0.13973063711828257
      standoff_height_mm: 99.83720418788121
      approach_off_axis_mm: 8.054815475154038
      approach_last5_off_axis_mm: 1.7096059405128232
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
      position_mm: 0.0754159983777849
      angle_deg: 0.03175741630440236
      error_xyz_mm:
      - -0.014956926593981734
      - 0.014050687685944752
      - 0.07257025102431669
      far_angle_deg: 4.870788084132125
      standoff_off_axis_mm: 0.09458098976814629
      standoff_height_mm: 99.87133877905188
      approach_off_axis_mm: 7.214735142429609
      approach_last5_off_axis_mm: 1.2328095235396885
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 291
        align near: 122
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 6
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112354
  wall_s: 9.834004353997443
  cpu_s: 9.595640332000016
  ticks: 3240
  sim_time_s: 107.9666666666631
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09298390314920339
      angle_deg: 0.031075148743363357
      error_xyz_mm:
      - 0.02121222577818571
      - 0.011190828675182729
      - 0.08983770408886471
      far_angle_deg: 3.9606612839009356
      standoff_off_axis_mm: 0.34080430510440385
      standoff_height_mm: 100.02830600553094
      approach_off_axis_mm: 3.450120604170132
      approach_last5_off_axis_mm: 0.5119379133536212
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 243
        align near: 92
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051308866718841065
      angle_deg: 0.017645104598915138
      error_xyz_mm:
      - -0.013406887360702058
      - -0.009488384724356536
      - 0.04860890587733735
      far_angle_deg: 2.802825824723788
      standoff_off_axis_mm: 0.17516873437037597
      standoff_height_mm: 99.82082294642971
      approach_off_axis_mm: 8.063988279807345
      approach_last5_off_axis_mm: 1.707079605940745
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
      position_mm: 0.07212557431077932
      angle_deg: 0.02357886602983888
      error_xyz_mm:
      - -0.01451400475173159
      - 0.0135790736438679
      - 0.06933289907901496
      far_angle_deg: 4.930661768167012
      standoff_off_axis_mm: 0.20040782971251392
      standoff_height_mm: 99.80224347960728
      approach_off_axis_mm: 7.2452315798823195
      approach_last5_off_axis_mm: 1.2201152518994978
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
- seed: 6
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112404
  wall_s: 9.71314859499762
  cpu_s: 9.511983482999995
  ticks: 3387
  sim_time_s: 112.86666666666282
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09298370304834461
      angle_deg: 0.0572140646662695
      error_xyz_mm:
      - 0.021212117003528874
      - 0.011190791128811384
      - 0.08983752734087602
      far_angle_deg: 3.8699956187858073
      standoff_off_axis_mm: 0.29537487370069887
      standoff_height_mm: 100.02830868782107
      approach_off_axis_mm: 3.4392623506909157
      approach_last5_off_axis_mm: 0.5118967411388189
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 83
        locate: 243
        align near: 172
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05102524871564194
      angle_deg: 0.03073080870211395
      error_xyz_mm:
      - -0.013357111573441216
      - -0.009446919213822014
      - 0.048331348980504174
      far_angle_deg: 2.813288547254582
      standoff_off_axis_mm: 0.1674818850823654
      standoff_height_mm: 99.82171120801456
      approach_off_axis_mm: 8.058144292221867
      approach_last5_off_axis_mm: 1.705159183223392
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
      position_mm: 0.07182107307220911
      angle_deg: 0.033312784762853265
      error_xyz_mm:
      - -0.0144746410329617
      - 0.013537559631153329
      - 0.06903249802407174
      far_angle_deg: 4.86950544674809
      standoff_off_axis_mm: 0.19107435075130175
      standoff_height_mm: 99.79976486070397
      approach_off_axis_mm: 7.241373485855608
      approach_last5_off_axis_mm: 1.218960882814432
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
- seed: 7
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112414
  wall_s: 10.390321658000175
  cpu_s: 10.134998171000007
  ticks: 3255
  sim_time_s: 108.46666666666307
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0733285453879945
      angle_deg: 0.024138435534641962
      error_xyz_mm:
      - 0.011224498717410825
      - 0.009695302076522694
      - 0.07181286315770308
      far_angle_deg: 3.290694460951482
      standoff_off_axis_mm: 0.21884926114866704
      standoff_height_mm: 99.94547364158333
      approach_off_axis_mm: 2.630770608217825
      approach_last5_off_axis_mm: 0.37548330953322084
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 129
        locate: 214
        align near: 85
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.0517836703687136
      angle_deg: 0.016976635976827033
      error_xyz_mm:
      - -0.013515838507714761
      - -0.009545365670540207
      - 0.04906889667095271
      far_angle_deg: 2.796317215371569
      standoff_off_axis_mm: 0.15489276973087626
      standoff_height_mm: 99.83162248726869
      approach_off_axis_mm: 8.059770819537192
      approach_last5_off_axis_mm: 1.7098380610377544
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
      position_mm: 0.0720104869742203
      angle_deg: 0.023725458142162738
      error_xyz_mm:
      - -0.014498363090979183
      - 0.01356449353383482
      - 0.06921930523428443
      far_angle_deg: 4.9311801326986755
      standoff_off_axis_mm: 0.20361426355078918
      standoff_height_mm: 99.79988365718695
      approach_off_axis_mm: 7.246156838543434
      approach_last5_off_axis_mm: 1.2196804455079298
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
- seed: 7
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112424
  wall_s: 10.574750526000571
  cpu_s: 10.482539347999989
  ticks: 3360
  sim_time_s: 111.96666666666287
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0733301986565494
      angle_deg: 0.04007058830539028
      error_xyz_mm:
      - 0.011224748796621498
      - 0.009695488040719624
      - 0.07181448712560723
      far_angle_deg: 3.2194535045620705
      standoff_off_axis_mm: 0.20128877562945327
      standoff_height_mm: 99.94550465252627
      approach_off_axis_mm: 2.6509867179804707
      approach_last5_off_axis_mm: 0.3755424465421368
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 146
        locate: 214
        align near: 111
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.0515165359124248
      angle_deg: 0.029982472141436376
      error_xyz_mm:
      - -0.013456331128963939
      - -0.009507157885096262
      - 0.0488108038646331
      far_angle_deg: 2.808142603516278
      standoff_off_axis_mm: 0.14879589152569128
      standoff_height_mm: 99.832487480577
      approach_off_axis_mm: 8.055181557869455
      approach_last5_off_axis_mm: 1.7081087528504093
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
      position_mm: 0.0754344762144616
      angle_deg: 0.03163120760744929
      error_xyz_mm:
      - -0.014959486610791828
      - 0.014052398445556946
      - 0.07258859455878053
      far_angle_deg: 4.873723736690637
      standoff_off_axis_mm: 0.09032101083669479
      standoff_height_mm: 99.87217534431454
      approach_off_axis_mm: 7.214193838589574
      approach_last5_off_axis_mm: 1.232873864125811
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
- seed: 8
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112435
  wall_s: 9.250122797999211
  cpu_s: 9.090705349000018
  ticks: 3193
  sim_time_s: 106.39999999999652
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0899407923720894
      angle_deg: 0.02490788490078013
      error_xyz_mm:
      - 0.007673967118989822
      - 0.0052942396411879145
      - 0.08945628758112889
      far_angle_deg: 1.712462910204797
      standoff_off_axis_mm: 0.024215181078161504
      standoff_height_mm: 100.38522409254671
      approach_off_axis_mm: 1.3593281958510357
      approach_last5_off_axis_mm: 0.18620653597927345
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 104
        locate: 184
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05132612644043651
      angle_deg: 0.017572729436794634
      error_xyz_mm:
      - -0.0134285915817145
      - -0.009488805914649845
      - 0.04862105249606685
      far_angle_deg: 2.8019090012253227
      standoff_off_axis_mm: 0.17357004880317872
      standoff_height_mm: 99.82199776888872
      approach_off_axis_mm: 8.061822075891602
      approach_last5_off_axis_mm: 1.7070659710808194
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
      position_mm: 0.07211388601413012
      angle_deg: 0.0235936663974954
      error_xyz_mm:
      - -0.014512445655100237
      - 0.013577591784432741
      - 0.0693213565829609
      far_angle_deg: 4.930716593648549
      standoff_off_axis_mm: 0.2007309829812047
      standoff_height_mm: 99.80200529272783
      approach_off_axis_mm: 7.2453272680508745
      approach_last5_off_axis_mm: 1.2200717831456316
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
- seed: 8
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112444
  wall_s: 10.571127627998067
  cpu_s: 10.279977340000016
  ticks: 3424
  sim_time_s: 114.09999999999609
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.08994265186593288
      angle_deg: 0.0397458760764055
      error_xyz_mm:
      - 0.007674076834746302
      - 0.005294314242789255
      - 0.08945814331914903
      far_angle_deg: 1.564006380485505
      standoff_off_axis_mm: 0.03914438573031286
      standoff_height_mm: 100.38524963199342
      approach_off_axis_mm: 1.353047564648895
      approach_last5_off_axis_mm: 0.18619852657837077
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 184
        align near: 163
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05098388107033616
      angle_deg: 0.030573498688942866
      error_xyz_mm:
      - -0.01336673393802812
      - -0.00944017006492004
      - 0.04828633079836919
      far_angle_deg: 2.810727043589519
      standoff_off_axis_mm: 0.16863889473638888
      standoff_height_mm: 99.82155968263953
      approach_off_axis_mm: 8.056375949696776
      approach_last5_off_axis_mm: 1.7047972877985567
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
      position_mm: 0.0716972716498351
      angle_deg: 0.03764445302392761
      error_xyz_mm:
      - -0.014457857124853035
      - 0.013519760066088793
      - 0.06891070466294025
      far_angle_deg: 4.8751198245313745
      standoff_off_axis_mm: 0.17941968481202608
      standoff_height_mm: 99.7999899215579
      approach_off_axis_mm: 7.238501806433635
      approach_last5_off_axis_mm: 1.2184651242291726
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
- seed: 9
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112455
  wall_s: 10.16939352999907
  cpu_s: 9.94933475199997
  ticks: 3279
  sim_time_s: 109.26666666666303
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09051338802832704
      angle_deg: 0.04080391337666429
      error_xyz_mm:
      - 0.021399734922624702
      - 0.0051224522736248446
      - 0.08779797970518644
      far_angle_deg: 3.0369103785010756
      standoff_off_axis_mm: 0.3280057293656587
      standoff_height_mm: 100.04028281739744
      approach_off_axis_mm: 3.021777773131019
      approach_last5_off_axis_mm: 0.4641733688877409
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 127
        locate: 236
        align near: 89
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.0513847349045321
      angle_deg: 0.01761892949608704
      error_xyz_mm:
      - -0.013420532912505223
      - -0.009497852699134057
      - 0.04868337572168713
      far_angle_deg: 2.8032023339288594
      standoff_off_axis_mm: 0.17193191802891997
      standoff_height_mm: 99.82243447128688
      approach_off_axis_mm: 8.063702143711051
      approach_last5_off_axis_mm: 1.707544531076799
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
      position_mm: 0.07210731401389413
      angle_deg: 0.023600685036696573
      error_xyz_mm:
      - -0.014511533960217093
      - 0.01357676112817785
      - 0.06931487339444686
      far_angle_deg: 4.930719659434431
      standoff_off_axis_mm: 0.20091719063403274
      standoff_height_mm: 99.80186927486648
      approach_off_axis_mm: 7.245379655524119
      approach_last5_off_axis_mm: 1.2200465295567366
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
- seed: 9
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112505
  wall_s: 9.687769404001301
  cpu_s: 9.488487453000005
  ticks: 3374
  sim_time_s: 112.43333333332951
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.09051748226705249
      angle_deg: 0.030123009164083645
      error_xyz_mm:
      - 0.021400533980113323
      - 0.005122642184929305
      - 0.08780199472892036
      far_angle_deg: 3.015826601182127
      standoff_off_axis_mm: 0.3927241323354301
      standoff_height_mm: 100.0403387963573
      approach_off_axis_mm: 3.038420748439374
      approach_last5_off_axis_mm: 0.4642305079649178
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 137
        locate: 236
        align near: 108
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05134185251953585
      angle_deg: 0.03086405752422951
      error_xyz_mm:
      - -0.013403550655311847
      - -0.009488075427874776
      - 0.0486447024314387
      far_angle_deg: 2.793262999525803
      standoff_off_axis_mm: 0.15400094006944703
      standoff_height_mm: 99.82716584457083
      approach_off_axis_mm: 8.058887863774952
      approach_last5_off_axis_mm: 1.7071833478435274
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 191
        locate: 274
        align near: 92
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07557030206398803
      angle_deg: 0.03841347253200936
      error_xyz_mm:
      - -0.014977271135876435
      - 0.014070731729070474
      - 0.07272253029132969
      far_angle_deg: 4.879728899751908
      standoff_off_axis_mm: 0.10020255069251485
      standoff_height_mm: 99.87287637213099
      approach_off_axis_mm: 7.221244821256971
      approach_last5_off_axis_mm: 1.233424904926372
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 281
        locate: 291
        align near: 126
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112515
  wall_s: 9.16032505199837
  cpu_s: 8.97804604099997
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112525
  wall_s: 10.101028551998752
  cpu_s: 9.943229683000027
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112535
  wall_s: 9.171381479001866
  cpu_s: 9.011318982000034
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112544
  wall_s: 10.14889228299944
  cpu_s: 10.01949687900003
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112554
  wall_s: 10.445656750001945
  cpu_s: 10.227302410999982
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112605
  wall_s: 10.689155110001593
  cpu_s: 10.426056207999977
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
- seed: 3
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112616
  wall_s: 9.16259404199809
  cpu_s: 9.084956067999997
  ticks: 3153
  sim_time_s: 105.06666666666327
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.059719572851496185
      angle_deg: 0.019214452956476936
      error_xyz_mm:
      - 0.0009930936886348718
      - 0.0012657614928883731
      - 0.05969789773797629
      far_angle_deg: 1.726031076301736
      standoff_off_axis_mm: 0.24431465725968837
      standoff_height_mm: 100.09262088274423
      approach_off_axis_mm: 0.35465245308158344
      approach_last5_off_axis_mm: 0.04959775109276211
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 85
        locate: 202
        align near: 75
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.050657541643446824
      angle_deg: 0.01802530377834374
      error_xyz_mm:
      - -0.009056378048398983
      - -0.0015534514753383633
      - 0.049817219217011655
      far_angle_deg: 1.8452677435209184
      standoff_off_axis_mm: 0.254799919367091
      standoff_height_mm: 99.7887135173314
      approach_off_axis_mm: 7.094235567500486
      approach_last5_off_axis_mm: 1.515978212466228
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
      position_mm: 0.07459856591652107
      angle_deg: 0.03122473673101229
      error_xyz_mm:
      - -0.008701896823708921
      - -7.453485586950137e-06
      - 0.0740892905413233
      far_angle_deg: 3.525173846277162
      standoff_off_axis_mm: 0.1579735584353573
      standoff_height_mm: 99.84414489813219
      approach_off_axis_mm: 5.221048069287348
      approach_last5_off_axis_mm: 0.9014312950579109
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
- seed: 3
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112625
  wall_s: 10.196513224000228
  cpu_s: 10.150469817999976
  ticks: 3462
  sim_time_s: 115.36666666666268
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.059718687136767694
      angle_deg: 0.043237153102734
      error_xyz_mm:
      - 0.0009930894268563861
      - 0.0012657539380143135
      - 0.05969701193274091
      far_angle_deg: 1.8916175439664669
      standoff_off_axis_mm: 0.2774956014640111
      standoff_height_mm: 100.09260951469707
      approach_off_axis_mm: 0.3785910785805588
      approach_last5_off_axis_mm: 0.049625132641983545
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 183
        locate: 202
        align near: 87
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.0504743180882039
      angle_deg: 0.04955481690198592
      error_xyz_mm:
      - -0.00902356387018699
      - -0.001547040166400393
      - 0.04963707030308484
      far_angle_deg: 1.9857882659375503
      standoff_off_axis_mm: 0.1918971061116975
      standoff_height_mm: 99.79383616421734
      approach_off_axis_mm: 7.088183557282447
      approach_last5_off_axis_mm: 1.5148893297225428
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
      position_mm: 0.07397948538799319
      angle_deg: 0.05384653464902884
      error_xyz_mm:
      - -0.008646371264944719
      - -8.200457514817572e-06
      - 0.0734724741312931
      far_angle_deg: 3.6753954793092705
      standoff_off_axis_mm: 0.13543480208907013
      standoff_height_mm: 99.83945129928689
      approach_off_axis_mm: 5.213042170948678
      approach_last5_off_axis_mm: 0.8995769877158654
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 114
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 4
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112635
  wall_s: 9.905128964001051
  cpu_s: 9.806600989999993
  ticks: 3237
  sim_time_s: 107.86666666666311
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06630357898004888
      angle_deg: 0.019399393611967315
      error_xyz_mm:
      - 0.012140728252006738
      - 0.0005047935716930851
      - 0.06518061434601918
      far_angle_deg: 3.1358474373057663
      standoff_off_axis_mm: 0.1590475055058172
      standoff_height_mm: 99.92044891663025
      approach_off_axis_mm: 2.033234473492888
      approach_last5_off_axis_mm: 0.30810540863847247
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 130
        locate: 231
        align near: 85
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.050460222089120245
      angle_deg: 0.01840379539860329
      error_xyz_mm:
      - -0.009033403317175726
      - -0.0015504833964001818
      - 0.04962083875782497
      far_angle_deg: 1.8499857512903954
      standoff_off_axis_mm: 0.26680348691003686
      standoff_height_mm: 99.78392228416932
      approach_off_axis_mm: 7.094504812421269
      approach_last5_off_axis_mm: 1.5147606551581174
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
      position_mm: 0.0746405148307641
      angle_deg: 0.031148953680089155
      error_xyz_mm:
      - -0.008705955403343069
      - -7.283617527775732e-06
      - 0.07413105113018048
      far_angle_deg: 3.524894696587535
      standoff_off_axis_mm: 0.15646459626096804
      standoff_height_mm: 99.84506340332418
      approach_off_axis_mm: 5.220720848453164
      approach_last5_off_axis_mm: 0.901562565551543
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
- seed: 4
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112645
  wall_s: 10.428543948997685
  cpu_s: 10.231045950999999
  ticks: 3460
  sim_time_s: 115.29999999999602
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06630261535777952
      angle_deg: 0.04005735497069629
      error_xyz_mm:
      - 0.012140560182956506
      - 0.0005047886068894059
      - 0.0651796654654504
      far_angle_deg: 3.5230280078003973
      standoff_off_axis_mm: 0.16085387182710711
      standoff_height_mm: 99.92043409355887
      approach_off_axis_mm: 2.02455526639243
      approach_last5_off_axis_mm: 0.30807765467804193
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 149
        locate: 231
        align near: 93
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05010973720407436
      angle_deg: 0.050434981338637226
      error_xyz_mm:
      - -0.008988174761498158
      - -0.0015431562554582001
      - 0.04927288448923406
      far_angle_deg: 1.995527745079984
      standoff_off_axis_mm: 0.21198984389105188
      standoff_height_mm: 99.785778232541
      approach_off_axis_mm: 7.08750721002545
      approach_last5_off_axis_mm: 1.512596866255657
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
      position_mm: 0.07358269510501089
      angle_deg: 0.07474006106930794
      error_xyz_mm:
      - -0.008612644121285484
      - -7.791001031876021e-06
      - 0.07307691372422198
      far_angle_deg: 3.7120872739470037
      standoff_off_axis_mm: 0.09393203431736827
      standoff_height_mm: 99.84156831756366
      approach_off_axis_mm: 5.200364564684297
      approach_last5_off_axis_mm: 0.8984257340492604
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 334
        locate: 290
        align near: 112
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 5
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112656
  wall_s: 9.430554711998411
  cpu_s: 9.23229857800004
  ticks: 3170
  sim_time_s: 105.6333333333299
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05930666883557745
      angle_deg: 0.027669721455539014
      error_xyz_mm:
      - 0.0012189751024607176
      - 0.0014372935676618681
      - 0.05927671764928277
      far_angle_deg: 2.110425968614851
      standoff_off_axis_mm: 0.29360858284431424
      standoff_height_mm: 100.01536968589176
      approach_off_axis_mm: 0.4277394397617787
      approach_last5_off_axis_mm: 0.05848216633682956
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 223
        align near: 77
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05077619148351179
      angle_deg: 0.017741729987439152
      error_xyz_mm:
      - -0.009074442718770115
      - -0.0015562822606227655
      - 0.049934498059350574
      far_angle_deg: 1.8615626232624873
      standoff_off_axis_mm: 0.2474761070207657
      standoff_height_mm: 99.79172165651498
      approach_off_axis_mm: 7.093664529431563
      approach_last5_off_axis_mm: 1.5166796898239128
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 178
        locate: 273
        align near: 76
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07457273363268427
      angle_deg: 0.031273140749837926
      error_xyz_mm:
      - -0.008699394096083779
      - -7.558776324856353e-06
      - 0.07406357462799917
      far_angle_deg: 3.525359859218395
      standoff_off_axis_mm: 0.15890242107678593
      standoff_height_mm: 99.84357922950944
      approach_off_axis_mm: 5.221249059944254
      approach_last5_off_axis_mm: 0.9013503621872689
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
- seed: 5
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112705
  wall_s: 10.82620979600324
  cpu_s: 10.588679693000017
  ticks: 3460
  sim_time_s: 115.29999999999602
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05930744348277326
      angle_deg: 0.036638811395667055
      error_xyz_mm:
      - 0.0012189731008902527
      - 0.0014373085465990698
      - 0.059277492365851
      far_angle_deg: 2.188074596437896
      standoff_off_axis_mm: 0.3198255405862878
      standoff_height_mm: 100.01538572829102
      approach_off_axis_mm: 0.4215807011359484
      approach_last5_off_axis_mm: 0.058468710300646626
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 82
        locate: 223
        align near: 166
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05046496036328183
      angle_deg: 0.04919627798782129
      error_xyz_mm:
      - -0.009035372106723116
      - -0.0015500009977884588
      - 0.0496253138253806
      far_angle_deg: 1.9818588251373292
      standoff_off_axis_mm: 0.19223371377389067
      standoff_height_mm: 99.79374915615361
      approach_off_axis_mm: 7.0871813152108825
      approach_last5_off_axis_mm: 1.5147677505804773
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 253
        locate: 273
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07399600957163595
      angle_deg: 0.05247089140587202
      error_xyz_mm:
      - -0.008647726953086021
      - -8.217751577888066e-06
      - 0.073488952799309
      far_angle_deg: 3.676843050385275
      standoff_off_axis_mm: 0.13599227427767568
      standoff_height_mm: 99.83951044606886
      approach_off_axis_mm: 5.213337973834233
      approach_last5_off_axis_mm: 0.8996243525734308
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 114
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 6
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112716
  wall_s: 9.358370977002778
  cpu_s: 9.18773830300006
  ticks: 3201
  sim_time_s: 106.66666666666318
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0809835349017749
      angle_deg: 0.03103341454107053
      error_xyz_mm:
      - 0.01729867956794351
      - 0.0006165392468631126
      - 0.07911199965712967
      far_angle_deg: 3.356050855501594
      standoff_off_axis_mm: 0.3213437838510307
      standoff_height_mm: 100.0274007190049
      approach_off_axis_mm: 2.5652566116622326
      approach_last5_off_axis_mm: 0.39010991624332575
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 243
        align near: 88
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051994447921248826
      angle_deg: 0.017992914314675063
      error_xyz_mm:
      - -0.00922507898440017
      - -0.0015821506513375994
      - 0.05114506165489985
      far_angle_deg: 1.855521560429744
      standoff_off_axis_mm: 0.17330565660307354
      standoff_height_mm: 99.82172026654747
      approach_off_axis_mm: 7.095086378069049
      approach_last5_off_axis_mm: 1.523977759391523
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
      position_mm: 0.07429810230395104
      angle_deg: 0.03167899929614412
      error_xyz_mm:
      - -0.00867327050525546
      - -8.552131717465272e-06
      - 0.07379012340125257
      far_angle_deg: 3.5263855073431234
      standoff_off_axis_mm: 0.1691461367374309
      standoff_height_mm: 99.83750634202792
      approach_off_axis_mm: 5.223550272017186
      approach_last5_off_axis_mm: 0.9005012323052379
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
- seed: 6
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112726
  wall_s: 10.584771149999142
  cpu_s: 9.743529668000065
  ticks: 3495
  sim_time_s: 116.46666666666262
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.08098350432643946
      angle_deg: 0.04817673611517664
      error_xyz_mm:
      - 0.01729863560888134
      - 0.0006165383081935261
      - 0.07911197797790237
      far_angle_deg: 3.428508869996825
      standoff_off_axis_mm: 0.2915303181831405
      standoff_height_mm: 100.02740365313878
      approach_off_axis_mm: 2.5576930540378457
      approach_last5_off_axis_mm: 0.3900832632219388
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 243
        align near: 173
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05167409072969159
      angle_deg: 0.04914815117866131
      error_xyz_mm:
      - -0.009183869397020317
      - -0.0015754215481393885
      - 0.050827022759399654
      far_angle_deg: 1.9911397447542165
      standoff_off_axis_mm: 0.1233745959648398
      standoff_height_mm: 99.82355029145313
      approach_off_axis_mm: 7.088892454655418
      approach_last5_off_axis_mm: 1.5220615248504765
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
      position_mm: 0.0745294574310996
      angle_deg: 0.032661738229776596
      error_xyz_mm:
      - -0.008691765979278898
      - -9.386703517577644e-06
      - 0.07402089665104938
      far_angle_deg: 3.6784073910147237
      standoff_off_axis_mm: 0.2163217088315669
      standoff_height_mm: 99.83225172596012
      approach_off_axis_mm: 5.236692982629995
      approach_last5_off_axis_mm: 0.9011387662439386
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 118
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 7
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112736
  wall_s: 11.155024569998204
  cpu_s: 9.027560626000081
  ticks: 3213
  sim_time_s: 107.06666666666315
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07111216915871968
      angle_deg: 0.025548022735573855
      error_xyz_mm:
      - 0.010663140044925967
      - 0.0007991357523877696
      - 0.07030362315620664
      far_angle_deg: 2.700640756787113
      standoff_off_axis_mm: 0.17307709349867023
      standoff_height_mm: 100.03901479653854
      approach_off_axis_mm: 1.732013196034255
      approach_last5_off_axis_mm: 0.26551657343237567
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 126
        locate: 214
        align near: 82
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05049517730876311
      angle_deg: 0.018334213048844743
      error_xyz_mm:
      - -0.009039157612278359
      - -0.0015514822264535155
      - 0.049655306503986196
      far_angle_deg: 1.8491844504772235
      standoff_off_axis_mm: 0.26457158980231804
      standoff_height_mm: 99.78482758232018
      approach_off_axis_mm: 7.09430980498616
      approach_last5_off_axis_mm: 1.5149622780721124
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
      position_mm: 0.07463256331516868
      angle_deg: 0.031163185682749353
      error_xyz_mm:
      - -0.00870518950762289
      - -7.315031766097491e-06
      - 0.07412313491157363
      far_angle_deg: 3.5249468471796876
      standoff_off_axis_mm: 0.15675017400124203
      standoff_height_mm: 99.84488949260717
      approach_off_axis_mm: 5.220783133871537
      approach_last5_off_axis_mm: 0.901537769453745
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
- seed: 7
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112748
  wall_s: 38.73594623999816
  cpu_s: 10.88979641200001
  ticks: 3523
  sim_time_s: 117.3999999999959
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07111013216585066
      angle_deg: 0.03904220749783648
      error_xyz_mm:
      - 0.01066288166225604
      - 0.0007991205567492443
      - 0.07030160209865244
      far_angle_deg: 2.679130978642855
      standoff_off_axis_mm: 0.20105304714874972
      standoff_height_mm: 100.03898225740235
      approach_off_axis_mm: 1.726019895175405
      approach_last5_off_axis_mm: 0.2654917121027794
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 214
        align near: 89
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05017735353194433
      angle_deg: 0.049313001643850315
      error_xyz_mm:
      - -0.00899683921011274
      - -0.0015443446623848445
      - 0.04934003132610343
      far_angle_deg: 2.216930093481992
      standoff_off_axis_mm: 0.2095205552980525
      standoff_height_mm: 99.78867441745176
      approach_off_axis_mm: 7.0863778071280334
      approach_last5_off_axis_mm: 1.5130011027538295
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 180
        locate: 273
        align near: 88
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07573350814340103
      angle_deg: 0.037305729329148885
      error_xyz_mm:
      - -0.008799363319553777
      - -8.224638762044378e-06
      - 0.07522057825643458
      far_angle_deg: 3.622809516043822
      standoff_off_axis_mm: 0.2760987047774159
      standoff_height_mm: 99.83826168460999
      approach_off_axis_mm: 5.2564366862146095
      approach_last5_off_axis_mm: 0.9047189522003882
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 332
        locate: 290
        align near: 283
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 8
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112827
  wall_s: 50.16645330100073
  cpu_s: 10.525288930999977
  ticks: 3159
  sim_time_s: 105.26666666666326
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07166028736577905
      angle_deg: 0.016580701389713366
      error_xyz_mm:
      - 0.005771313257810107
      - 0.0009299711681194367
      - 0.0714214525353043
      far_angle_deg: 1.4379740036200694
      standoff_off_axis_mm: 0.015163057337345572
      standoff_height_mm: 100.22457386569263
      approach_off_axis_mm: 0.9623304592735482
      approach_last5_off_axis_mm: 0.13014826090709528
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 105
        locate: 185
        align near: 77
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051939949494126864
      angle_deg: 0.017897305149176646
      error_xyz_mm:
      - -0.009236654361302499
      - -0.0015855051693947075
      - 0.051087461700696224
      far_angle_deg: 1.8540921828818295
      standoff_off_axis_mm: 0.17488497157462976
      standoff_height_mm: 99.82118241074778
      approach_off_axis_mm: 7.093341979866576
      approach_last5_off_axis_mm: 1.5235675907916986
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
      position_mm: 0.07430364900059797
      angle_deg: 0.03167366979777569
      error_xyz_mm:
      - -0.008673774418525682
      - -8.538608419428328e-06
      - 0.07379564905353675
      far_angle_deg: 3.5263892710934
      standoff_off_axis_mm: 0.16893096059863427
      standoff_height_mm: 99.8376301370123
      approach_off_axis_mm: 5.223498410948742
      approach_last5_off_axis_mm: 0.900517830329603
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
- seed: 8
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112917
  wall_s: 34.62221429000056
  cpu_s: 10.601402108000002
  ticks: 3435
  sim_time_s: 114.46666666666273
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07165783786581086
      angle_deg: 0.03605572694300318
      error_xyz_mm:
      - 0.005771153911609872
      - 0.0009299521643697517
      - 0.07141900796779055
      far_angle_deg: 1.3895627164599966
      standoff_off_axis_mm: 0.05538363686605116
      standoff_height_mm: 100.2245387016925
      approach_off_axis_mm: 0.9583272848101413
      approach_last5_off_axis_mm: 0.13013662235264423
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 110
        locate: 185
        align near: 88
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051641696177573804
      angle_deg: 0.04963509587257845
      error_xyz_mm:
      - -0.009196714272661666
      - -0.0015785914725654493
      - 0.05079166545454683
      far_angle_deg: 2.1432967159300236
      standoff_off_axis_mm: 0.12317702180256944
      standoff_height_mm: 99.82547816086876
      approach_off_axis_mm: 7.085614870489962
      approach_last5_off_axis_mm: 1.521780885375116
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 180
        locate: 274
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07509427476376541
      angle_deg: 0.03755007222341847
      error_xyz_mm:
      - -0.008741037577919997
      - -9.463729426784084e-06
      - 0.07458380705485013
      far_angle_deg: 3.710207556952654
      standoff_off_axis_mm: 0.2659534647704657
      standoff_height_mm: 99.83099518778344
      approach_off_axis_mm: 5.25193330142221
      approach_last5_off_axis_mm: 0.9027946991400048
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 334
        locate: 290
        align near: 249
        back off: 145
        approach: 148
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 9
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-112952
  wall_s: 11.330307582000387
  cpu_s: 9.67932418700002
  ticks: 3237
  sim_time_s: 107.86666666666311
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07721438777675968
      angle_deg: 0.02607369134640584
      error_xyz_mm:
      - 0.015954039523876418
      - 0.001122145095123983
      - 0.07553986426381698
      far_angle_deg: 2.496927970564333
      standoff_off_axis_mm: 0.32703809626974156
      standoff_height_mm: 100.02549857663121
      approach_off_axis_mm: 2.453585383614081
      approach_last5_off_axis_mm: 0.3716235468993493
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 123
        locate: 236
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.051973062788787716
      angle_deg: 0.018041841580296387
      error_xyz_mm:
      - -0.009221170745490781
      - -0.0015814513100451677
      - 0.05112404793718639
      far_angle_deg: 1.8561052884536244
      standoff_off_axis_mm: 0.17450476870230533
      standoff_height_mm: 99.82117327883967
      approach_off_axis_mm: 7.095248697587806
      approach_last5_off_axis_mm: 1.5238609750087502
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
      position_mm: 0.07430266709963482
      angle_deg: 0.03167045635337831
      error_xyz_mm:
      - -0.00867370840012427
      - -8.534932817383378e-06
      - 0.07379466815335434
      far_angle_deg: 3.5263533311392083
      standoff_off_axis_mm: 0.1689772064279896
      standoff_height_mm: 99.83760715462041
      approach_off_axis_mm: 5.223512809842394
      approach_last5_off_axis_mm: 0.9005154445081154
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
- seed: 9
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113003
  wall_s: 53.86749287999919
  cpu_s: 12.724809489999984
  ticks: 3542
  sim_time_s: 118.0333333333292
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07721552597628253
      angle_deg: 0.0461594777680586
      error_xyz_mm:
      - 0.01595417448288572
      - 0.0011221568644543822
      - 0.07554099901599898
      far_angle_deg: 2.6719412032473913
      standoff_off_axis_mm: 0.2920062958577832
      standoff_height_mm: 100.02551971866191
      approach_off_axis_mm: 2.4449477453555986
      approach_last5_off_axis_mm: 0.37159669226915154
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 141
        locate: 236
        align near: 170
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05163650710551921
      angle_deg: 0.049198320880511744
      error_xyz_mm:
      - -0.009178347922329522
      - -0.0015745477737212354
      - 0.050789837514834346
      far_angle_deg: 1.9915833918694792
      standoff_off_axis_mm: 0.125256925234011
      standoff_height_mm: 99.82261190933791
      approach_off_axis_mm: 7.089068110304156
      approach_last5_off_axis_mm: 1.5218457289579932
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 255
        locate: 274
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.07365384279894985
      angle_deg: 0.053650037708122794
      error_xyz_mm:
      - -0.008615764819865035
      - -9.144752297629566e-06
      - 0.07314818570542059
      far_angle_deg: 3.6782995697008207
      standoff_off_axis_mm: 0.13849821197600748
      standoff_height_mm: 99.83367236892803
      approach_off_axis_mm: 5.213638798062832
      approach_last5_off_axis_mm: 0.8985773849487839
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 335
        locate: 290
        align near: 117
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113058
  wall_s: 36.26445379800134
  cpu_s: 10.323946331999991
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113134
  wall_s: 14.227474326999072
  cpu_s: 9.881270191999988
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113148
  wall_s: 30.47833877499943
  cpu_s: 10.428804310999908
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113220
  wall_s: 54.33316869199916
  cpu_s: 12.230803900000069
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113314
  wall_s: 15.075600429001497
  cpu_s: 10.363131119999935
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113329
  wall_s: 14.228858761001902
  cpu_s: 11.200852570999928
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
- seed: 3
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113343
  wall_s: 14.249530924000283
  cpu_s: 9.738929398999971
  ticks: 3100
  sim_time_s: 103.2999999999967
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.057087463119518365
      angle_deg: 0.019023340453567784
      error_xyz_mm:
      - 0.0020446568765919437
      - -0.007631711704064514
      - 0.05653808274203698
      far_angle_deg: 1.1172309159846963
      standoff_off_axis_mm: 0.11627239542469812
      standoff_height_mm: 100.12538367789409
      approach_off_axis_mm: 1.815695603604418
      approach_last5_off_axis_mm: 0.2556349780759986
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 80
        locate: 203
        align near: 71
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.054510292578135056
      angle_deg: 0.021324262092372342
      error_xyz_mm:
      - -0.003895379258210596
      - 0.013894735666930558
      - 0.05256552423532668
      far_angle_deg: 0.4983755680049948
      standoff_off_axis_mm: 0.32490906087430493
      standoff_height_mm: 99.79051208830576
      approach_off_axis_mm: 5.766831763379701
      approach_last5_off_axis_mm: 1.2568079148703426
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
      position_mm: 0.042390596877305724
      angle_deg: 0.04498454501924139
      error_xyz_mm:
      - -0.0006177350906000356
      - -0.015414275891949103
      - 0.03948393604618161
      far_angle_deg: 1.5916787392639626
      standoff_off_axis_mm: 0.36663643360304043
      standoff_height_mm: 99.78865303077654
      approach_off_axis_mm: 3.325521772889562
      approach_last5_off_axis_mm: 0.4854484259359113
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
- seed: 3
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113358
  wall_s: 19.477281021001545
  cpu_s: 12.296677866999971
  ticks: 3356
  sim_time_s: 111.83333333332955
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.057088890014398916
      angle_deg: 0.03987552878610126
      error_xyz_mm:
      - 0.0020446642910201263
      - -0.007631841807210549
      - 0.05653950567207744
      far_angle_deg: 1.9658678923428086
      standoff_off_axis_mm: 0.19266641370333776
      standoff_height_mm: 100.12541219115863
      approach_off_axis_mm: 1.798861443051359
      approach_last5_off_axis_mm: 0.2555976898997797
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 92
        locate: 203
        align near: 172
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05468534446701717
      angle_deg: 0.0632869644185111
      error_xyz_mm:
      - -0.003912672161732189
      - 0.013919458122927608
      - 0.05273923190183183
      far_angle_deg: 0.5632547857896794
      standoff_off_axis_mm: 0.5565466905723796
      standoff_height_mm: 99.73793626727209
      approach_off_axis_mm: 5.793433488407054
      approach_last5_off_axis_mm: 1.2581458989283607
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 186
        locate: 272
        align near: 79
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04336359043350692
      angle_deg: 0.03549238456811499
      error_xyz_mm:
      - -0.000657190804304264
      - -0.015679026804740204
      - 0.040424462816318396
      far_angle_deg: 1.4681221215148053
      standoff_off_axis_mm: 0.3917112449667401
      standoff_height_mm: 99.8088160912658
      approach_off_axis_mm: 3.337831292148808
      approach_last5_off_axis_mm: 0.48849412630637845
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
- seed: 4
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113417
  wall_s: 22.402528997001355
  cpu_s: 14.293946517999984
  ticks: 3184
  sim_time_s: 106.09999999999654
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.061992959876158805
      angle_deg: 0.015780420139268843
      error_xyz_mm:
      - 0.010168755282506936
      - -0.011779941382698667
      - 0.060007970064248184
      far_angle_deg: 2.2445165595404646
      standoff_off_axis_mm: 0.1986960164631737
      standoff_height_mm: 99.9886385347678
      approach_off_axis_mm: 3.3830368956507626
      approach_last5_off_axis_mm: 0.4643088381354152
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 233
        align near: 81
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.054455042052058075
      angle_deg: 0.02133806725563363
      error_xyz_mm:
      - -0.0038754845527364523
      - 0.013928169543227398
      - 0.052500841112767205
      far_angle_deg: 0.5006456595125117
      standoff_off_axis_mm: 0.322122099693556
      standoff_height_mm: 99.79135299444758
      approach_off_axis_mm: 5.762231997951289
      approach_last5_off_axis_mm: 1.2564287042506372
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
      position_mm: 0.042387526150634215
      angle_deg: 0.04499424573677627
      error_xyz_mm:
      - -0.0006175378819079924
      - -0.015413536660879856
      - 0.03948093093809746
      far_angle_deg: 1.591691938882185
      standoff_off_axis_mm: 0.3670434358429444
      standoff_height_mm: 99.788492061772
      approach_off_axis_mm: 3.3255406274285724
      approach_last5_off_axis_mm: 0.4854366494544392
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
- seed: 4
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113440
  wall_s: 19.3904214159993
  cpu_s: 13.30297890099996
  ticks: 3439
  sim_time_s: 114.59999999999606
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06199112538083239
      angle_deg: 0.04466868684707492
      error_xyz_mm:
      - 0.010168505494675628
      - -0.011779644445070403
      - 0.060006175504980774
      far_angle_deg: 2.4866274086479536
      standoff_off_axis_mm: 0.14884767715134703
      standoff_height_mm: 99.9886069193536
      approach_off_axis_mm: 3.374318219973223
      approach_last5_off_axis_mm: 0.46427518286836067
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 223
        locate: 233
        align near: 90
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05439279020299507
      angle_deg: 0.06297725895890559
      error_xyz_mm:
      - -0.003876375292861667
      - 0.01391152542059615
      - 0.05244062166992336
      far_angle_deg: 0.5580944199540524
      standoff_off_axis_mm: 0.5677818695096752
      standoff_height_mm: 99.73461876800067
      approach_off_axis_mm: 5.786702248280597
      approach_last5_off_axis_mm: 1.256497993107657
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 272
        align near: 79
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0433660798123229
      angle_deg: 0.03295258367542203
      error_xyz_mm:
      - -0.0006580948323744451
      - -0.015678737430725675
      - 0.04042723069984788
      far_angle_deg: 1.4405861308158883
      standoff_off_axis_mm: 0.38854086051886705
      standoff_height_mm: 99.80961878058609
      approach_off_axis_mm: 3.336617060107261
      approach_last5_off_axis_mm: 0.4885271256733743
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 269
        locate: 288
        align near: 162
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 5
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113500
  wall_s: 16.312551637998695
  cpu_s: 10.7905510679999
  ticks: 3113
  sim_time_s: 103.73333333333001
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0583571901969423
      angle_deg: 0.02553466430748923
      error_xyz_mm:
      - 0.002655532241305991
      - -0.008955709770702924
      - 0.05760473121802079
      far_angle_deg: 1.3818211250863797
      standoff_off_axis_mm: 0.14066218716597315
      standoff_height_mm: 100.09269488527988
      approach_off_axis_mm: 2.135832741531181
      approach_last5_off_axis_mm: 0.29871269921129673
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 72
        locate: 224
        align near: 72
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.053166192448987626
      angle_deg: 0.02152324077541064
      error_xyz_mm:
      - -0.003806070268410622
      - 0.01362414680372126
      - 0.051249785097162714
      far_angle_deg: 0.4947795222317614
      standoff_off_axis_mm: 0.4710367294768734
      standoff_height_mm: 99.74232964105192
      approach_off_axis_mm: 5.771678864572607
      approach_last5_off_axis_mm: 1.2506353810330042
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
      position_mm: 0.042651399188147116
      angle_deg: 0.044199025695104754
      error_xyz_mm:
      - -0.0006327826926053604
      - -0.01547770622907052
      - 0.039738923597113285
      far_angle_deg: 1.5903757814350659
      standoff_off_axis_mm: 0.3326660829587168
      standoff_height_mm: 99.80214054758058
      approach_off_axis_mm: 3.3235758734969902
      approach_last5_off_axis_mm: 0.4863730517834088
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
- seed: 5
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113516
  wall_s: 16.499024679000286
  cpu_s: 11.525662888000056
  ticks: 3280
  sim_time_s: 109.29999999999636
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05835434863699029
      angle_deg: 0.07186553786818423
      error_xyz_mm:
      - 0.002655488842606246
      - -0.00895538780648053
      - 0.05760190459602654
      far_angle_deg: 1.7485727953127266
      standoff_off_axis_mm: 0.051474271111467886
      standoff_height_mm: 100.0926526442046
      approach_off_axis_mm: 2.1565831434621074
      approach_last5_off_axis_mm: 0.2987569833263516
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 224
        align near: 88
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05585895308579923
      angle_deg: 0.06304991810472477
      error_xyz_mm:
      - -0.0039855622246705025
      - 0.014163869884001201
      - 0.053886201605827466
      far_angle_deg: 0.5776052427135097
      standoff_off_axis_mm: 0.4260740786733788
      standoff_height_mm: 99.78019555054364
      approach_off_axis_mm: 5.787964525017675
      approach_last5_off_axis_mm: 1.2632190135655
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 186
        locate: 273
        align near: 79
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04315120197122341
      angle_deg: 0.035044113045242256
      error_xyz_mm:
      - -0.0006444023658787046
      - -0.015628929514129197
      - 0.04021625963953568
      far_angle_deg: 1.4698386404039279
      standoff_off_axis_mm: 0.41862352524690577
      standoff_height_mm: 99.7979750480274
      approach_off_axis_mm: 3.339210756922134
      approach_last5_off_axis_mm: 0.48773384829929883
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
- seed: 6
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113533
  wall_s: 15.583170822999818
  cpu_s: 11.624913976999892
  ticks: 3154
  sim_time_s: 105.0999999999966
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06734579302482893
      angle_deg: 0.02451768501599741
      error_xyz_mm:
      - 0.012221325744576461
      - -0.010226017989992897
      - 0.06543335228502656
      far_angle_deg: 2.5145714462501134
      standoff_off_axis_mm: 0.3051669653184461
      standoff_height_mm: 100.01643673406087
      approach_off_axis_mm: 3.218609498332444
      approach_last5_off_axis_mm: 0.44110153198686397
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 83
        locate: 243
        align near: 83
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.054343523885995754
      angle_deg: 0.021469172776765178
      error_xyz_mm:
      - -0.0038605346068152357
      - 0.013914796673525132
      - 0.0523898205229969
      far_angle_deg: 0.5026577246338061
      standoff_off_axis_mm: 0.3347703889529629
      standoff_height_mm: 99.7869346135193
      approach_off_axis_mm: 5.762927599335598
      approach_last5_off_axis_mm: 1.2558020173084175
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
      position_mm: 0.0424107701454837
      angle_deg: 0.04492349542437756
      error_xyz_mm:
      - -0.0006188690528006191
      - -0.015419213312405589
      - 0.039503649024553056
      far_angle_deg: 1.5915713362045705
      standoff_off_axis_mm: 0.3639876905685105
      standoff_height_mm: 99.7896996631446
      approach_off_axis_mm: 3.3253654296415416
      approach_last5_off_axis_mm: 0.48551886754697016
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
- seed: 6
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113549
  wall_s: 18.332895609000843
  cpu_s: 11.92335493400003
  ticks: 3314
  sim_time_s: 110.43333333332963
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06734362186670348
      angle_deg: 0.049102534523289366
      error_xyz_mm:
      - 0.012221018696209285
      - -0.01022574361137174
      - 0.06543121789900397
      far_angle_deg: 2.5832084360035443
      standoff_off_axis_mm: 0.2914043677134418
      standoff_height_mm: 100.0164023019777
      approach_off_axis_mm: 3.204517261851075
      approach_last5_off_axis_mm: 0.4410740115950055
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 88
        locate: 243
        align near: 94
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.055936845431405556
      angle_deg: 0.06374289869000613
      error_xyz_mm:
      - -0.003972234129264507
      - 0.014220573053400187
      - 0.05395301043382261
      far_angle_deg: 0.5600367988673918
      standoff_off_axis_mm: 0.41503141709739183
      standoff_height_mm: 99.78391694146471
      approach_off_axis_mm: 5.784267582008282
      approach_last5_off_axis_mm: 1.2635984412445846
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 186
        locate: 273
        align near: 79
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04313705036235053
      angle_deg: 0.035352998900596344
      error_xyz_mm:
      - -0.0006433879927953967
      - -0.01562566502759921
      - 0.04020236010858014
      far_angle_deg: 1.467270481440835
      standoff_off_axis_mm: 0.4209235975750021
      standoff_height_mm: 99.79713665657444
      approach_off_axis_mm: 3.339446773073267
      approach_last5_off_axis_mm: 0.48767688335278836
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
- seed: 7
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113607
  wall_s: 16.25478394700258
  cpu_s: 10.630721816999994
  ticks: 3161
  sim_time_s: 105.33333333332992
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07312666187681999
      angle_deg: 0.016906807652755866
      error_xyz_mm:
      - 0.009528317369358774
      - -0.011317151591072161
      - 0.07161453710818932
      far_angle_deg: 1.8643355111321536
      standoff_off_axis_mm: 0.17093164716208506
      standoff_height_mm: 100.22267283722837
      approach_off_axis_mm: 2.825781534274578
      approach_last5_off_axis_mm: 0.34824391491275813
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 121
        locate: 215
        align near: 79
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05444702796028935
      angle_deg: 0.021587508089197117
      error_xyz_mm:
      - -0.003878916579765246
      - 0.013890334787454606
      - 0.0525022995626685
      far_angle_deg: 0.5052322602871426
      standoff_off_axis_mm: 0.33334368505000694
      standoff_height_mm: 99.78761059266475
      approach_off_axis_mm: 5.767981076948826
      approach_last5_off_axis_mm: 1.256504701860567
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
      position_mm: 0.04240592047533421
      angle_deg: 0.044936201894552365
      error_xyz_mm:
      - -0.0006186333923778875
      - -0.01541801142138155
      - 0.03949891527493321
      far_angle_deg: 1.5915909356251219
      standoff_off_axis_mm: 0.3646220279707862
      standoff_height_mm: 99.78945018623213
      approach_off_axis_mm: 3.325410689005528
      approach_last5_off_axis_mm: 0.4855035497535865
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
- seed: 7
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113623
  wall_s: 19.076838403001602
  cpu_s: 12.501587337999922
  ticks: 3350
  sim_time_s: 111.63333333332956
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.07312558820345257
      angle_deg: 0.04618591890277808
      error_xyz_mm:
      - 0.009528186800480398
      - -0.01131700771099986
      - 0.0716134808738218
      far_angle_deg: 2.3009181346563365
      standoff_off_axis_mm: 0.1198563686762261
      standoff_height_mm: 100.22266048839774
      approach_off_axis_mm: 2.8202960992074395
      approach_last5_off_axis_mm: 0.3482254169792163
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 150
        locate: 215
        align near: 90
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.05577757875988773
      angle_deg: 0.06336610482911857
      error_xyz_mm:
      - -0.003973552107936484
      - 0.014149866209969275
      - 0.05380641655231244
      far_angle_deg: 0.5705088049189274
      standoff_off_axis_mm: 0.4275752131042531
      standoff_height_mm: 99.78056352005305
      approach_off_axis_mm: 5.786735166360586
      approach_last5_off_axis_mm: 1.2628875898078975
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 79
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.04313886843430108
      angle_deg: 0.03284837305652085
      error_xyz_mm:
      - -0.0006443347210733918
      - -0.015625292864406504
      - 0.04020444036994775
      far_angle_deg: 1.4490351169015445
      standoff_off_axis_mm: 0.4178693543472665
      standoff_height_mm: 99.79790882575787
      approach_off_axis_mm: 3.338284635568108
      approach_last5_off_axis_mm: 0.4877119030898895
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 269
        locate: 288
        align near: 162
        back off: 145
        approach: 149
        turn: 96
        store: 8
        retract: 150
  screws_driven: 3
- seed: 8
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113643
  wall_s: 16.2341201119998
  cpu_s: 10.142985167999996
  ticks: 3113
  sim_time_s: 103.73333333333001
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06294706889727224
      angle_deg: 0.016678889613108296
      error_xyz_mm:
      - 0.004253706949953084
      - -0.004006067047114925
      - 0.06267528130575784
      far_angle_deg: 1.0762046635923277
      standoff_off_axis_mm: 0.01905504690303763
      standoff_height_mm: 100.20770667006951
      approach_off_axis_mm: 1.1930866393807416
      approach_last5_off_axis_mm: 0.1477507888608693
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 107
        locate: 185
        align near: 75
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.054223048597450994
      angle_deg: 0.021596215749411247
      error_xyz_mm:
      - -0.0038707479089907793
      - 0.013853185693719183
      - 0.05228045099233469
      far_angle_deg: 0.504506813622608
      standoff_off_axis_mm: 0.35568136982557413
      standoff_height_mm: 99.77998046832256
      approach_off_axis_mm: 5.767353003084168
      approach_last5_off_axis_mm: 1.2551346396366792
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
      position_mm: 0.042446624735738965
      angle_deg: 0.04481450611086861
      error_xyz_mm:
      - -0.0006209480843608617
      - -0.015427952305167025
      - 0.03953869829170742
      far_angle_deg: 1.5913894631540992
      standoff_off_axis_mm: 0.35929711382779833
      standoff_height_mm: 99.79155931048574
      approach_off_axis_mm: 3.3251004075283683
      approach_last5_off_axis_mm: 0.48564673437128836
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
- seed: 8
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113659
  wall_s: 17.864846251999552
  cpu_s: 11.999701280999943
  ticks: 3273
  sim_time_s: 109.06666666666304
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06294480041206907
      angle_deg: 0.03884959673413608
      error_xyz_mm:
      - 0.004253581296438824
      - -0.004005951801673291
      - 0.06267301887760368
      far_angle_deg: 1.0708495917020115
      standoff_off_axis_mm: 0.055135178850259835
      standoff_height_mm: 100.20767081385102
      approach_off_axis_mm: 1.1842461512929898
      approach_last5_off_axis_mm: 0.14773492130786958
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 115
        locate: 185
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.055821444356682993
      angle_deg: 0.06458487064380314
      error_xyz_mm:
      - -0.003983535368433877
      - 0.014163391215703314
      - 0.05384759461021105
      far_angle_deg: 0.5232449200027465
      standoff_off_axis_mm: 0.44495423323101835
      standoff_height_mm: 99.77374362630349
      approach_off_axis_mm: 5.790502990021534
      approach_last5_off_axis_mm: 1.262865982638931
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
      position_mm: 0.043192809004558456
      angle_deg: 0.03545065476273712
      error_xyz_mm:
      - -0.0006463264061267182
      - -0.015639220364612072
      - 0.0402568726836563
      far_angle_deg: 1.4109868916905413
      standoff_off_axis_mm: 0.4139224114942891
      standoff_height_mm: 99.7999469417714
      approach_off_axis_mm: 3.339026528587709
      approach_last5_off_axis_mm: 0.4878601841025974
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
- seed: 9
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113717
  wall_s: 14.37863613999798
  cpu_s: 10.444819007999968
  ticks: 3180
  sim_time_s: 105.96666666666322
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06248976972124033
      angle_deg: 0.023165658514391643
      error_xyz_mm:
      - 0.010100726168616347
      - -0.0032233937759968967
      - 0.06158373472959511
      far_angle_deg: 1.798961695217943
      standoff_off_axis_mm: 0.2990319840632519
      standoff_height_mm: 100.00818720585943
      approach_off_axis_mm: 2.0077313254136713
      approach_last5_off_axis_mm: 0.2882811933567009
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 236
        align near: 81
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05416570874843816
      angle_deg: 0.021556288442787324
      error_xyz_mm:
      - -0.003845157050363923
      - 0.013889185427004236
      - 0.05221330577212058
      far_angle_deg: 0.5036569336694383
      standoff_off_axis_mm: 0.3538752101658256
      standoff_height_mm: 99.78036160203689
      approach_off_axis_mm: 5.763251950678888
      approach_last5_off_axis_mm: 1.2547705045576725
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
      position_mm: 0.04244569718316428
      angle_deg: 0.044818341241544164
      error_xyz_mm:
      - -0.0006208636597193617
      - -0.015427739682309038
      - 0.039537786811806086
      far_angle_deg: 1.5913944899020818
      standoff_off_axis_mm: 0.3594208102486365
      standoff_height_mm: 99.7915094233632
      approach_off_axis_mm: 3.3251009904796205
      approach_last5_off_axis_mm: 0.4856420977488103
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
- seed: 9
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113732
  wall_s: 15.044413038998755
  cpu_s: 10.51017858399996
  ticks: 3359
  sim_time_s: 111.93333333332954
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06248736722679985
      angle_deg: 0.062072309906115265
      error_xyz_mm:
      - 0.010100444174781842
      - -0.003223291262145267
      - 0.06158134850625174
      far_angle_deg: 2.0371419219131806
      standoff_off_axis_mm: 0.3219907368850862
      standoff_height_mm: 100.00814928069406
      approach_off_axis_mm: 1.9999116706556022
      approach_last5_off_axis_mm: 0.2882729251224429
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 236
        align near: 91
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 151
    screw2:
      aligned: true
      position_mm: 0.05574410680899469
      angle_deg: 0.06358438080231432
      error_xyz_mm:
      - -0.0039553223911070745
      - 0.014189413888388458
      - 0.05376263946477167
      far_angle_deg: 0.5432624063223588
      standoff_off_axis_mm: 0.425689065310638
      standoff_height_mm: 99.78096774418475
      approach_off_axis_mm: 5.782559049434768
      approach_last5_off_axis_mm: 1.2625971507478213
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 186
        locate: 273
        align near: 79
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.043141733635145556
      angle_deg: 0.034174072899796355
      error_xyz_mm:
      - -0.0006442868880185415
      - -0.015626172359802126
      - 0.040207173648909134
      far_angle_deg: 1.6190153908853133
      standoff_off_axis_mm: 0.4178295329147889
      standoff_height_mm: 99.7979231319822
      approach_off_axis_mm: 3.3388315268671707
      approach_last5_off_axis_mm: 0.48771452870283266
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 270
        locate: 288
        align near: 164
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113747
  wall_s: 10.656285880999349
  cpu_s: 9.298861084999999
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113757
  wall_s: 11.49042250400089
  cpu_s: 11.13912537200008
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113809
  wall_s: 13.966911706000246
  cpu_s: 9.97137719500006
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113823
  wall_s: 12.838212231999933
  cpu_s: 10.15800510500003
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113836
  wall_s: 13.701136490002682
  cpu_s: 10.123350999999957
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
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113850
  wall_s: 14.717219136000494
  cpu_s: 10.140182198999923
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
- seed: 3
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113905
  wall_s: 10.061381585997879
  cpu_s: 9.05713197
  ticks: 3064
  sim_time_s: 102.09999999999677
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05938464135760403
      angle_deg: 0.01960370047814755
      error_xyz_mm:
      - 0.0025196846489734526
      - -0.02111295775647193
      - 0.05544754127294027
      far_angle_deg: 0.4767807783366692
      standoff_off_axis_mm: 0.042302268300358575
      standoff_height_mm: 100.22434271789402
      approach_off_axis_mm: 5.614434561031727
      approach_last5_off_axis_mm: 0.700939302448091
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 76
        locate: 205
        align near: 70
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08369906500314311
      angle_deg: 0.059446453259254656
      error_xyz_mm:
      - 0.0031528634526694077
      - 0.0640019646042802
      - 0.053845533345317165
      far_angle_deg: 1.8858122597304456
      standoff_off_axis_mm: 1.1823480888805353
      standoff_height_mm: 99.58787603786476
      approach_off_axis_mm: 4.846904199933691
      approach_last5_off_axis_mm: 1.1961798191717246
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
      position_mm: 0.08621749505416397
      angle_deg: 0.1332137891162971
      error_xyz_mm:
      - 0.006933971559874408
      - -0.07374514228645523
      - 0.04412516833930624
      far_angle_deg: 1.8505279384673317
      standoff_off_axis_mm: 1.426006227095754
      standoff_height_mm: 99.69249305960764
      approach_off_axis_mm: 12.596982851872255
      approach_last5_off_axis_mm: 2.209222717682581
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
- seed: 3
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113915
  wall_s: 9.376553603000502
  cpu_s: 9.008101140999997
  ticks: 3195
  sim_time_s: 106.46666666666319
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.059382548610402715
      angle_deg: 0.04475947507035906
      error_xyz_mm:
      - 0.0025196289960831564
      - -0.02111235489658725
      - 0.05544553201033864
      far_angle_deg: 0.20262256804625212
      standoff_off_axis_mm: 0.08767692429526117
      standoff_height_mm: 100.22430827437253
      approach_off_axis_mm: 5.624765411319477
      approach_last5_off_axis_mm: 0.7009500811594762
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 205
        align near: 81
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.0813734686355589
      angle_deg: 0.04026783001338848
      error_xyz_mm:
      - 0.0031296747753231102
      - 0.06247255792347772
      - 0.05204830487230794
      far_angle_deg: 1.83706020236428
      standoff_off_axis_mm: 1.111530869475905
      standoff_height_mm: 99.59402874191247
      approach_off_axis_mm: 4.830970314722606
      approach_last5_off_axis_mm: 1.1878701001598027
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 164
        locate: 271
        align near: 172
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08834516617355169
      angle_deg: 0.261449887943377
      error_xyz_mm:
      - 0.007049499880167787
      - -0.07550750283218832
      - 0.04531875940180896
      far_angle_deg: 2.5098756471614516
      standoff_off_axis_mm: 1.692311485321238
      standoff_height_mm: 99.68210469109653
      approach_off_axis_mm: 12.522626021618462
      approach_last5_off_axis_mm: 2.221126058359984
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 285
        align near: 84
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 4
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113925
  wall_s: 9.245471253001597
  cpu_s: 9.142054692999977
  ticks: 3154
  sim_time_s: 105.0999999999966
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05531411398660323
      angle_deg: 0.014084569033892701
      error_xyz_mm:
      - 0.006474998444446101
      - -0.02327363577744279
      - 0.049760059073179264
      far_angle_deg: 1.223199439306217
      standoff_off_axis_mm: 0.18746820087181862
      standoff_height_mm: 99.9934342743108
      approach_off_axis_mm: 9.813139616238393
      approach_last5_off_axis_mm: 1.2258910789269886
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 245
        align near: 76
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08372443109277708
      angle_deg: 0.05846210132528133
      error_xyz_mm:
      - 0.003148692718923485
      - 0.06397408052389153
      - 0.05391830039136636
      far_angle_deg: 1.8810645412910303
      standoff_off_axis_mm: 1.1487830791892313
      standoff_height_mm: 99.59648407672161
      approach_off_axis_mm: 4.851068679682258
      approach_last5_off_axis_mm: 1.196581815223274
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
      position_mm: 0.08620685476336981
      angle_deg: 0.13315159295127416
      error_xyz_mm:
      - 0.006937624174156554
      - -0.07374286308673561
      - 0.044107610712686096
      far_angle_deg: 1.8503739577796428
      standoff_off_axis_mm: 1.4371694934258492
      standoff_height_mm: 99.69002508642511
      approach_off_axis_mm: 12.596707846434239
      approach_last5_off_axis_mm: 2.2096007946900458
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
- seed: 4
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113934
  wall_s: 10.05481684500046
  cpu_s: 9.943124632999911
  ticks: 3204
  sim_time_s: 106.76666666666317
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.055311434568133575
      angle_deg: 0.04097149589487426
      error_xyz_mm:
      - 0.006474743347780532
      - -0.023272596489704256
      - 0.04975759987371475
      far_angle_deg: 0.822089841930461
      standoff_off_axis_mm: 0.1395526402058153
      standoff_height_mm: 99.99338232636816
      approach_off_axis_mm: 9.805093769956237
      approach_last5_off_axis_mm: 1.2258147074502819
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 129
        locate: 245
        align near: 83
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08307453733631885
      angle_deg: 0.03405723255756357
      error_xyz_mm:
      - 0.003147146060655359
      - 0.06356694907741911
      - 0.05339210812756079
      far_angle_deg: 1.8320442704647264
      standoff_off_axis_mm: 1.0131707866004387
      standoff_height_mm: 99.60108222180232
      approach_off_axis_mm: 4.881303428544694
      approach_last5_off_axis_mm: 1.196073607779473
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 271
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08795847323772178
      angle_deg: 0.24220914574966027
      error_xyz_mm:
      - 0.007038624816232186
      - -0.07518430295646539
      - 0.04510511460973987
      far_angle_deg: 2.5411038878278838
      standoff_off_axis_mm: 1.682186555360571
      standoff_height_mm: 99.6774657640661
      approach_off_axis_mm: 12.537102292210978
      approach_last5_off_axis_mm: 2.220270826594166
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
- seed: 5
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113944
  wall_s: 11.105767099001241
  cpu_s: 10.998248058000058
  ticks: 3076
  sim_time_s: 102.49999999999675
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06432639144394586
      angle_deg: 0.022745264386280727
      error_xyz_mm:
      - 0.003322417103049702
      - -0.024889186210046432
      - 0.059223091700744135
      far_angle_deg: 0.608524348890112
      standoff_off_axis_mm: 0.053397791506961764
      standoff_height_mm: 100.25669732320571
      approach_off_axis_mm: 6.457522075634675
      approach_last5_off_axis_mm: 0.8173286325022351
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 67
        locate: 226
        align near: 70
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.0837381899062325
      angle_deg: 0.05948478842533041
      error_xyz_mm:
      - 0.003148671048847973
      - 0.06401711227505302
      - 0.05388858557581244
      far_angle_deg: 1.8860126305994318
      standoff_off_axis_mm: 1.1654614111239054
      standoff_height_mm: 99.59238670498463
      approach_off_axis_mm: 4.8484582899161754
      approach_last5_off_axis_mm: 1.1962234976487889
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
      position_mm: 0.08621143991759438
      angle_deg: 0.13314641182898282
      error_xyz_mm:
      - 0.006935796108109571
      - -0.07374344487503492
      - 0.044115886514660474
      far_angle_deg: 1.850339703566521
      standoff_off_axis_mm: 1.4315945268197752
      standoff_height_mm: 99.6912425993698
      approach_off_axis_mm: 12.596872479169587
      approach_last5_off_axis_mm: 2.20941187751146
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
- seed: 5
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-113955
  wall_s: 9.853534285000933
  cpu_s: 9.790940241000044
  ticks: 3124
  sim_time_s: 104.09999999999665
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.06432400684582838
      angle_deg: 0.0378148120642966
      error_xyz_mm:
      - 0.0033223137340883113
      - -0.024888395520875406
      - 0.05922083971501024
      far_angle_deg: 0.13105546073211743
      standoff_off_axis_mm: 0.07694123881869964
      standoff_height_mm: 100.25665980771095
      approach_off_axis_mm: 6.453442754097397
      approach_last5_off_axis_mm: 0.8172854199112628
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 69
        locate: 226
        align near: 78
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.07718861300798018
      angle_deg: 0.20374001449346033
      error_xyz_mm:
      - 0.003083011737999186
      - 0.05968091908885498
      - 0.048854528074976145
      far_angle_deg: 1.8376803688871308
      standoff_off_axis_mm: 0.6951745840599921
      standoff_height_mm: 99.62269009656801
      approach_off_axis_mm: 4.87548915957234
      approach_last5_off_axis_mm: 1.175963878767189
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 271
        align near: 89
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.0881820498229621
      angle_deg: 0.2571018205752555
      error_xyz_mm:
      - 0.007094393436545943
      - -0.07545168653004453
      - 0.045086433575065143
      far_angle_deg: 2.614780358801324
      standoff_off_axis_mm: 1.847216117833187
      standoff_height_mm: 99.64862739433042
      approach_off_axis_mm: 12.516506724132263
      approach_last5_off_axis_mm: 2.225608963513873
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 214
        locate: 285
        align near: 85
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 6
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114005
  wall_s: 10.50064147699959
  cpu_s: 10.36810769300007
  ticks: 3130
  sim_time_s: 104.29999999999664
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05384396801737868
      angle_deg: 0.018599555394205863
      error_xyz_mm:
      - 0.00657162613458695
      - -0.018148385808984813
      - 0.05026552212333968
      far_angle_deg: 1.4965510302059783
      standoff_off_axis_mm: 0.1979465058015681
      standoff_height_mm: 99.98607356649441
      approach_off_axis_mm: 8.800560361357396
      approach_last5_off_axis_mm: 0.9900540409402814
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 90
        locate: 250
        align near: 77
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08364442246541531
      angle_deg: 0.05822921198731706
      error_xyz_mm:
      - 0.0031560257979208473
      - 0.06394185378994877
      - 0.05383185158101611
      far_angle_deg: 1.8797532535642432
      standoff_off_axis_mm: 1.1805306650958556
      standoff_height_mm: 99.58795177891798
      approach_off_axis_mm: 4.847998220113687
      approach_last5_off_axis_mm: 1.1964167322654362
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
      position_mm: 0.0862184667883338
      angle_deg: 0.1332926535020055
      error_xyz_mm:
      - 0.006934220473681307
      - -0.07374628251434956
      - 0.04412512228954313
      far_angle_deg: 1.8507711649088554
      standoff_off_axis_mm: 1.4266840192545285
      standoff_height_mm: 99.69237373347138
      approach_off_axis_mm: 12.596915711936402
      approach_last5_off_axis_mm: 2.2092481733855345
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
- seed: 6
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114016
  wall_s: 11.847907283001405
  cpu_s: 11.56341535599995
  ticks: 3181
  sim_time_s: 105.99999999999655
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.053842146230064496
      angle_deg: 0.04400681369211592
      error_xyz_mm:
      - 0.0065714452554175296
      - -0.018147811616856302
      - 0.05026380160148847
      far_angle_deg: 1.590570524101661
      standoff_off_axis_mm: 0.1538873942594872
      standoff_height_mm: 99.98603871487055
      approach_off_axis_mm: 8.795480559549
      approach_last5_off_axis_mm: 0.9900168484683031
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 94
        locate: 250
        align near: 86
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.07855049956582522
      angle_deg: 0.1600590513111046
      error_xyz_mm:
      - 0.0031073576664084612
      - 0.060585159356335794
      - 0.0498995368329318
      far_angle_deg: 1.8312825598225968
      standoff_off_axis_mm: 0.7875376749947052
      standoff_height_mm: 99.6115374736399
      approach_off_axis_mm: 4.877590531401178
      approach_last5_off_axis_mm: 1.1812414277065448
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 271
        align near: 89
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08803924369791412
      angle_deg: 0.24826047467303883
      error_xyz_mm:
      - 0.0070741334782269405
      - -0.07531002338345871
      - 0.04504736889559524
      far_angle_deg: 2.59818472874956
      standoff_off_axis_mm: 1.7898941053898256
      standoff_height_mm: 99.65725669789276
      approach_off_axis_mm: 12.525180045981088
      approach_last5_off_axis_mm: 2.2236435196093005
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 214
        locate: 285
        align near: 85
        back off: 146
        approach: 149
        turn: 96
        store: 8
        retract: 151
  screws_driven: 3
- seed: 7
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114028
  wall_s: 10.049193736002053
  cpu_s: 9.95573510600002
  ticks: 3125
  sim_time_s: 104.13333333332999
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0630118534841149
      angle_deg: 0.02280549118773793
      error_xyz_mm:
      - 0.005973224631816265
      - -0.022883527585491947
      - 0.05840512333901415
      far_angle_deg: 0.8204596940290987
      standoff_off_axis_mm: 0.19087327241252094
      standoff_height_mm: 100.19141124588182
      approach_off_axis_mm: 8.130379062722954
      approach_last5_off_axis_mm: 0.8900713252327401
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 114
        locate: 224
        align near: 74
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08363899445722385
      angle_deg: 0.05831327026174408
      error_xyz_mm:
      - 0.0031560318079755234
      - 0.0639437551526143
      - 0.05382115786589026
      far_angle_deg: 1.8801022752698404
      standoff_off_axis_mm: 1.1848748482559115
      standoff_height_mm: 99.5868329812049
      approach_off_axis_mm: 4.847361491261782
      approach_last5_off_axis_mm: 1.196300137891866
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
      position_mm: 0.08621987848125136
      angle_deg: 0.13330456895373685
      error_xyz_mm:
      - 0.006933757854085343
      - -0.07374662352278705
      - 0.04412738340680278
      far_angle_deg: 1.850803046100069
      standoff_off_axis_mm: 1.4252867414841397
      standoff_height_mm: 99.69268485161989
      approach_off_axis_mm: 12.596941698713273
      approach_last5_off_axis_mm: 2.209199994444625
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
- seed: 7
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114038
  wall_s: 11.171372639000765
  cpu_s: 11.074748769000053
  ticks: 3191
  sim_time_s: 106.33333333332986
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.0630101125468291
      angle_deg: 0.040102375611973586
      error_xyz_mm:
      - 0.005973089649273788
      - -0.022882956197022963
      - 0.058403482763367265
      far_angle_deg: 0.8168133028859705
      standoff_off_axis_mm: 0.1608107568260341
      standoff_height_mm: 100.191384409618
      approach_off_axis_mm: 8.124886800881294
      approach_last5_off_axis_mm: 0.8900408001700839
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 135
        locate: 224
        align near: 85
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08313474898062534
      angle_deg: 0.03187377604719643
      error_xyz_mm:
      - 0.003156313075351136
      - 0.0636305425239172
      - 0.0534095331748361
      far_angle_deg: 1.831667823528535
      standoff_off_axis_mm: 1.062208654023823
      standoff_height_mm: 99.59035634580891
      approach_off_axis_mm: 4.876487901813207
      approach_last5_off_axis_mm: 1.1962399538407222
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 271
        align near: 86
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08794957295050357
      angle_deg: 0.24090397360436305
      error_xyz_mm:
      - 0.007032011080923439
      - -0.07516752753210909
      - 0.045116748631116366
      far_angle_deg: 2.5380956093268923
      standoff_off_axis_mm: 1.661002303103359
      standoff_height_mm: 99.68145627807759
      approach_off_axis_mm: 12.538854333663012
      approach_last5_off_axis_mm: 2.219614194634309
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
- seed: 8
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114049
  wall_s: 10.401620302000083
  cpu_s: 10.27725663900003
  ticks: 3081
  sim_time_s: 102.6666666666634
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05430919670392523
      angle_deg: 0.023271931365598433
      error_xyz_mm:
      - 0.0025180105656090745
      - -0.009879602188505032
      - 0.05334362126828296
      far_angle_deg: 0.6143472577845681
      standoff_off_axis_mm: 0.03729576375832913
      standoff_height_mm: 100.18836245482078
      approach_off_axis_mm: 3.293479048197009
      approach_last5_off_axis_mm: 0.3525848079353185
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 110
        locate: 185
        align near: 72
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08453698153698622
      angle_deg: 0.05911091713262323
      error_xyz_mm:
      - 0.0031932052387446674
      - 0.06464020520635927
      - 0.054387025645532106
      far_angle_deg: 1.8844779717283646
      standoff_off_axis_mm: 1.0052264987286041
      standoff_height_mm: 99.63533832532403
      approach_off_axis_mm: 4.867584711617398
      approach_last5_off_axis_mm: 1.2022737614311165
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 272
        align near: 74
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08616155583777667
      angle_deg: 0.13257649976321806
      error_xyz_mm:
      - 0.006952695825589217
      - -0.07373230311559098
      - 0.04403431846201045
      far_angle_deg: 1.8487517322127822
      standoff_off_axis_mm: 1.4881278374767692
      standoff_height_mm: 99.67899943774299
      approach_off_axis_mm: 12.594171700545502
      approach_last5_off_axis_mm: 2.211105119726945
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
- seed: 8
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114059
  wall_s: 10.440847050998855
  cpu_s: 10.087484530999973
  ticks: 3136
  sim_time_s: 104.49999999999663
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.05430772760988069
      angle_deg: 0.03809536797745903
      error_xyz_mm:
      - 0.0025179534119388336
      - -0.009879375479627583
      - 0.053342170267967504
      far_angle_deg: 0.6388102376882767
      standoff_off_axis_mm: 0.05735678115263726
      standoff_height_mm: 100.18833638156289
      approach_off_axis_mm: 3.2888055616624996
      approach_last5_off_axis_mm: 0.35257455115214115
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 185
        align near: 83
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08140804850433944
      angle_deg: 0.10017709346886632
      error_xyz_mm:
      - 0.0031671562829842514
      - 0.0625922905925762
      - 0.0519561800052557
      far_angle_deg: 1.8360238415656047
      standoff_off_axis_mm: 0.7163134001707574
      standoff_height_mm: 99.65087494084561
      approach_off_axis_mm: 4.902211955040449
      approach_last5_off_axis_mm: 1.194024090768205
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 272
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08823797247971817
      angle_deg: 0.262073658251079
      error_xyz_mm:
      - 0.007090483098977529
      - -0.075475827698817
      - 0.04515599926845937
      far_angle_deg: 2.579039339341882
      standoff_off_axis_mm: 1.8364273404300215
      standoff_height_mm: 99.65255282698098
      approach_off_axis_mm: 12.517902517524103
      approach_last5_off_axis_mm: 2.225394205069458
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
- seed: 9
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114110
  wall_s: 10.009542965002765
  cpu_s: 9.859222074999934
  ticks: 3137
  sim_time_s: 104.53333333332996
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.04867926843250668
      angle_deg: 0.024666969454977303
      error_xyz_mm:
      - 0.004806468857736945
      - -0.006957820301522588
      - 0.04793910479864394
      far_angle_deg: 1.0246596319290842
      standoff_off_axis_mm: 0.26179214377142246
      standoff_height_mm: 99.99107949279221
      approach_off_axis_mm: 3.7147780890234836
      approach_last5_off_axis_mm: 0.3893061474240378
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 112
        locate: 236
        align near: 75
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08442981369219825
      angle_deg: 0.057318281904757996
      error_xyz_mm:
      - 0.0032003567521314835
      - 0.06454363337675062
      - 0.05433480051758721
      far_angle_deg: 1.8754540946214389
      standoff_off_axis_mm: 1.012724036553615
      standoff_height_mm: 99.63259736030436
      approach_off_axis_mm: 4.8681874447148035
      approach_last5_off_axis_mm: 1.202549178186088
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 272
        align near: 74
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08616601196355156
      angle_deg: 0.13273152396747695
      error_xyz_mm:
      - 0.006951954841156294
      - -0.07373452432809557
      - 0.044039435324478404
      far_angle_deg: 1.8492197267242
      standoff_off_axis_mm: 1.4853920478302298
      standoff_height_mm: 99.67962630212477
      approach_off_axis_mm: 12.59425237004622
      approach_last5_off_axis_mm: 2.211032226109009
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
- seed: 9
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors_norender/runs/screwdriving-20261212-114120
  wall_s: 9.702313267000136
  cpu_s: 9.573558920999858
  ticks: 3192
  sim_time_s: 106.36666666666319
  image_size:
  - 160
  - 120
  screws:
    screw1:
      aligned: true
      position_mm: 0.04867858356516003
      angle_deg: 0.04527696440926801
      error_xyz_mm:
      - 0.004806406983675515
      - -0.006957728787256201
      - 0.04793842884305377
      far_angle_deg: 1.4456124364708525
      standoff_off_axis_mm: 0.22577117226853452
      standoff_height_mm: 99.9910670718204
      approach_off_axis_mm: 3.7104985176500094
      approach_last5_off_axis_mm: 0.38929306589042617
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 236
        align near: 89
        back off: 147
        approach: 151
        turn: 96
        store: 8
        retract: 152
    screw2:
      aligned: true
      position_mm: 0.08311222465376628
      angle_deg: 0.0454670016519933
      error_xyz_mm:
      - 0.003193375866317183
      - 0.0636982264013426
      - 0.053291464521045384
      far_angle_deg: 1.8272830692821458
      standoff_off_axis_mm: 0.8425866606711303
      standoff_height_mm: 99.63890734766505
      approach_off_axis_mm: 4.899074724271522
      approach_last5_off_axis_mm: 1.1999933623506658
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 272
        align near: 87
        back off: 138
        approach: 142
        turn: 96
        store: 8
        retract: 142
    screw3:
      aligned: true
      position_mm: 0.08801145810239887
      angle_deg: 0.2473774592366615
      error_xyz_mm:
      - 0.007062495929176293
      - -0.0752617818247785
      - 0.04507551558351963
      far_angle_deg: 2.5506974451970748
      standoff_off_axis_mm: 1.757135323910592
      standoff_height_mm: 99.6637100114986
      approach_off_axis_mm: 12.53001714523049
      approach_last5_off_axis_mm: 2.2226190846763005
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
