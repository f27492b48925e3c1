rig: rigs/screwcell_rendered_truth.yaml
rig_choice: given with --rig
task: tasks/screwdriving.yaml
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
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-124326
  wall_s: 150.26541536600052
  cpu_s: 10.20863129
  ticks: 2886
  sim_time_s: 96.16666666666377
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.09162035125171068
      angle_deg: 0.02859263965013922
      error_xyz_mm:
      - 0.009828889290474763
      - 0.001826831000116158
      - 0.09107329129497543
      far_angle_deg: 3.0384789490057518
      standoff_off_axis_mm: 0.10572607153012524
      standoff_height_mm: 70.1419752634873
      approach_off_axis_mm: 0.7616983744145562
      approach_last5_off_axis_mm: 0.1861103692423489
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 219
        align near: 82
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12626456928827626
      angle_deg: 0.04121224461246732
      error_xyz_mm:
      - -0.0013760778523419503
      - -0.000891286665840596
      - 0.12625392459396068
      far_angle_deg: 3.125377529571755
      standoff_off_axis_mm: 0.10707055878974392
      standoff_height_mm: 69.90592220919538
      approach_off_axis_mm: 4.650455961561691
      approach_last5_off_axis_mm: 1.5303658118839718
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163801444115625
      angle_deg: 0.02871227415652461
      error_xyz_mm:
      - 0.0051223340835804265
      - 0.001042448914859051
      - 0.10150350227128513
      far_angle_deg: 5.205802935565518
      standoff_off_axis_mm: 0.11291940669978694
      standoff_height_mm: 69.85223831876908
      approach_off_axis_mm: 3.158908848141154
      approach_last5_off_axis_mm: 0.7174238557786503
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 0
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-124713
  wall_s: 619.2639380939981
  cpu_s: 11.883694051
  ticks: 2990
  sim_time_s: 99.63333333333024
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0915123720028618
      angle_deg: 0.07043005737329404
      error_xyz_mm:
      - 0.00971945201717972
      - 0.0018229733130681325
      - 0.09097649834092181
      far_angle_deg: 3.22325963607447
      standoff_off_axis_mm: 0.04874913212873655
      standoff_height_mm: 70.14225961949103
      approach_off_axis_mm: 0.7594894874630179
      approach_last5_off_axis_mm: 0.18430677091153516
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 195
        locate: 219
        align near: 94
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12461450839971802
      angle_deg: 0.06937814418310212
      error_xyz_mm:
      - -0.0013626155448491772
      - -0.0008827636622825707
      - 0.12460393136212389
      far_angle_deg: 3.113283123032871
      standoff_off_axis_mm: 0.14858139726232336
      standoff_height_mm: 69.90603147345291
      approach_off_axis_mm: 4.637235026771515
      approach_last5_off_axis_mm: 1.5253147489359653
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 91
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.1016208700481165
      angle_deg: 0.06595383250923463
      error_xyz_mm:
      - 0.005074795333030124
      - 0.0010816692918211857
      - 0.10148831298828043
      far_angle_deg: 5.159090551981727
      standoff_off_axis_mm: 0.10742072068985362
      standoff_height_mm: 69.85153015692367
      approach_off_axis_mm: 3.1602292189199375
      approach_last5_off_axis_mm: 0.7183218500288788
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 280
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 1
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-125733
  wall_s: 45.42995187300039
  cpu_s: 9.387395544
  ticks: 2827
  sim_time_s: 94.19999999999722
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.09420301616315911
      angle_deg: 0.07128537534660105
      error_xyz_mm:
      - 0.001213691608654699
      - 0.00010089220252496034
      - 0.0941951433338204
      far_angle_deg: 1.9653131764531266
      standoff_off_axis_mm: 0.07231205656110892
      standoff_height_mm: 70.23895935765208
      approach_off_axis_mm: 0.08307840830367019
      approach_last5_off_axis_mm: 0.020028202740700655
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 182
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12614606239810683
      angle_deg: 0.0425387136139592
      error_xyz_mm:
      - -0.0013726296018603534
      - -0.000890848965283908
      - 0.12613544836660395
      far_angle_deg: 3.1327565369790578
      standoff_off_axis_mm: 0.11855722280948872
      standoff_height_mm: 69.902748057783
      approach_off_axis_mm: 4.65222257302072
      approach_last5_off_axis_mm: 1.5300420121087301
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10164182639561319
      angle_deg: 0.02859042919263652
      error_xyz_mm:
      - 0.005126463802753278
      - 0.0010400878492049515
      - 0.10150713501612074
      far_angle_deg: 5.20503126846199
      standoff_off_axis_mm: 0.11139702879381776
      standoff_height_mm: 69.85249370643446
      approach_off_axis_mm: 3.158184653049696
      approach_last5_off_axis_mm: 0.7173568297517218
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 1
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-125825
  wall_s: 51.957210177999514
  cpu_s: 10.514058339999998
  ticks: 2873
  sim_time_s: 95.73333333333046
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0942260684558989
      angle_deg: 0.1432940190710574
      error_xyz_mm:
      - 0.001349776365714206
      - 0.00010542356929477137
      - 0.09421634129114409
      far_angle_deg: 1.7918071477724393
      standoff_off_axis_mm: 0.1620372676389885
      standoff_height_mm: 70.23861053306072
      approach_off_axis_mm: 0.16203740816483017
      approach_last5_off_axis_mm: 0.02210562257440403
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 121
        locate: 182
        align near: 92
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12446089632826861
      angle_deg: 0.07333463627764834
      error_xyz_mm:
      - -0.0013604042454744558
      - -0.0008804578677938935
      - 0.12445034676154165
      far_angle_deg: 3.115247344579202
      standoff_off_axis_mm: 0.12969381710009661
      standoff_height_mm: 69.90518417404425
      approach_off_axis_mm: 4.63501039376751
      approach_last5_off_axis_mm: 1.5248010647026116
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 90
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10161848025789326
      angle_deg: 0.06448957443766486
      error_xyz_mm:
      - 0.005073234323617726
      - 0.0010823685686887075
      - 0.1014859906672001
      far_angle_deg: 5.162366083791263
      standoff_off_axis_mm: 0.10584014772745537
      standoff_height_mm: 69.85172412269874
      approach_off_axis_mm: 3.160212203673899
      approach_last5_off_axis_mm: 0.7183421602520575
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 277
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 2
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-125922
  wall_s: 54.040839640998456
  cpu_s: 10.610091879999999
  ticks: 2912
  sim_time_s: 97.03333333333039
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.14592715106385423
      angle_deg: 0.03535919905155332
      error_xyz_mm:
      - 0.004505100467554257
      - 0.007855601231554488
      - 0.14564589598296607
      far_angle_deg: 3.7234380091490946
      standoff_off_axis_mm: 0.08748179021478579
      standoff_height_mm: 69.98988349633322
      approach_off_axis_mm: 0.5947464949986782
      approach_last5_off_axis_mm: 0.12713658080717138
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 258
        align near: 88
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12626499693345383
      angle_deg: 0.040898612657185494
      error_xyz_mm:
      - -0.0013756517760157294
      - -0.000891362454986222
      - 0.1262543563833347
      far_angle_deg: 3.122896993826431
      standoff_off_axis_mm: 0.10908198248704559
      standoff_height_mm: 69.90547434622702
      approach_off_axis_mm: 4.65091140166394
      approach_last5_off_axis_mm: 1.530378801345272
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163871787345341
      angle_deg: 0.028704713217554516
      error_xyz_mm:
      - 0.005123078445194551
      - 0.001042017411052143
      - 0.10150417350000396
      far_angle_deg: 5.205897303991621
      standoff_off_axis_mm: 0.11263142117985608
      standoff_height_mm: 69.85228649873909
      approach_off_axis_mm: 3.158774597949956
      approach_last5_off_axis_mm: 0.7174116896408674
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 2
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-130026
  wall_s: 62.03144987599808
  cpu_s: 11.268374472000005
  ticks: 2959
  sim_time_s: 98.59999999999697
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.145981191152245
      angle_deg: 0.06368152785670951
      error_xyz_mm:
      - 0.004563673736015517
      - 0.007931907427973783
      - 0.14569408325945687
      far_angle_deg: 3.54805273472011
      standoff_off_axis_mm: 0.11452993959709346
      standoff_height_mm: 69.98961955205522
      approach_off_axis_mm: 0.5915513805726426
      approach_last5_off_axis_mm: 0.1283543729310331
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 128
        locate: 258
        align near: 94
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12456462283370245
      angle_deg: 0.07203326778178223
      error_xyz_mm:
      - -0.0013620952490782656
      - -0.0008809862964156423
      - 0.12455405983499901
      far_angle_deg: 3.104714458448858
      standoff_off_axis_mm: 0.12282692933172881
      standoff_height_mm: 69.90721891167205
      approach_off_axis_mm: 4.634379014482111
      approach_last5_off_axis_mm: 1.5251247228261329
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 90
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163871694617888
      angle_deg: 0.06200351224617621
      error_xyz_mm:
      - 0.005046631212621833
      - 0.0010625458977173707
      - 0.10150778931729576
      far_angle_deg: 5.161437906983956
      standoff_off_axis_mm: 0.0744791757781735
      standoff_height_mm: 69.86095402580503
      approach_off_axis_mm: 3.142634656679905
      approach_last5_off_axis_mm: 0.7181952128996156
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 277
        locate: 281
        align near: 106
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 3
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-130134
  wall_s: 48.967577924999205
  cpu_s: 10.113445026999997
  ticks: 2821
  sim_time_s: 93.99999999999723
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08194253721309515
      angle_deg: 0.026722022462692258
      error_xyz_mm:
      - 0.0027794184486538143
      - 0.002282889992983428
      - 0.08186356119352922
      far_angle_deg: 2.398692078267478
      standoff_off_axis_mm: 0.1167878579682523
      standoff_height_mm: 70.06456350056686
      approach_off_axis_mm: 0.3566347937637599
      approach_last5_off_axis_mm: 0.07687764883920109
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 90
        locate: 203
        align near: 79
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.126279406194578
      angle_deg: 0.041168413931085786
      error_xyz_mm:
      - -0.001376297057845477
      - -0.0008913549290454625
      - 0.1262687598800838
      far_angle_deg: 3.1254389778154517
      standoff_off_axis_mm: 0.10492812747318778
      standoff_height_mm: 69.9064650619438
      approach_off_axis_mm: 4.650191926860139
      approach_last5_off_axis_mm: 1.5304163853806292
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163729239011791
      angle_deg: 0.028729568836521027
      error_xyz_mm:
      - 0.005121558638620627
      - 0.0010428884596294097
      - 0.1015028138780707
      far_angle_deg: 5.205860687549944
      standoff_off_axis_mm: 0.11320420131036749
      standoff_height_mm: 69.8521905165483
      approach_off_axis_mm: 3.159044188823025
      approach_last5_off_axis_mm: 0.7174363752596169
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 3
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-130224
  wall_s: 9.675710645999061
  cpu_s: 9.468227005000003
  ticks: 2863
  sim_time_s: 95.39999999999715
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0818791754939549
      angle_deg: 0.06734514361104849
      error_xyz_mm:
      - 0.0027218576190080057
      - 0.0022587034276995155
      - 0.08180274524426068
      far_angle_deg: 2.3648727305204984
      standoff_off_axis_mm: 0.07523174680928671
      standoff_height_mm: 70.06475924336445
      approach_off_axis_mm: 0.3535477147222286
      approach_last5_off_axis_mm: 0.07570262841029209
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 94
        locate: 203
        align near: 88
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12462295573989084
      angle_deg: 0.07087490215932352
      error_xyz_mm:
      - -0.001360105762614694
      - -0.0008816164776703772
      - 0.12461241495953601
      far_angle_deg: 3.0967081865319415
      standoff_off_axis_mm: 0.12187774457900603
      standoff_height_mm: 69.90692238919601
      approach_off_axis_mm: 4.635725498108212
      approach_last5_off_axis_mm: 1.525381381855639
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 90
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10161506719274237
      angle_deg: 0.06530811385174201
      error_xyz_mm:
      - 0.0050688367431348524
      - 0.0010843773836199944
      - 0.1014827714459301
      far_angle_deg: 5.160874734071533
      standoff_off_axis_mm: 0.10799338701859777
      standoff_height_mm: 69.85134744160746
      approach_off_axis_mm: 3.1610463225868415
      approach_last5_off_axis_mm: 0.7184077267950968
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 277
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 4
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-130234
  wall_s: 11.393836438001017
  cpu_s: 10.981783358000001
  ticks: 2904
  sim_time_s: 96.76666666666374
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1444448475334454
      angle_deg: 0.04629781521775806
      error_xyz_mm:
      - 0.014002264856571855
      - -0.0003679373726868107
      - 0.14376409558695968
      far_angle_deg: 4.2228436523354755
      standoff_off_axis_mm: 0.18109138639824768
      standoff_height_mm: 69.9693301092687
      approach_off_axis_mm: 0.6816817659583175
      approach_last5_off_axis_mm: 0.1759096112450656
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 231
        align near: 89
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12629920248684695
      angle_deg: 0.04139152154713599
      error_xyz_mm:
      - -0.0013796586349599238
      - -0.0008910214358905932
      - 0.12628852351526376
      far_angle_deg: 3.127643383731555
      standoff_off_axis_mm: 0.09949518619519959
      standoff_height_mm: 69.90781148758019
      approach_off_axis_mm: 4.648545832002335
      approach_last5_off_axis_mm: 1.530392576454461
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163540750398796
      angle_deg: 0.02876595535298434
      error_xyz_mm:
      - 0.005119552233054492
      - 0.0010440453724598342
      - 0.10150101582100035
      far_angle_deg: 5.205869097621352
      standoff_off_axis_mm: 0.11395982414942403
      standoff_height_mm: 69.85206382572534
      approach_off_axis_mm: 3.159400163236312
      approach_last5_off_axis_mm: 0.7174690543130633
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 4
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-130247
  wall_s: 331.3744824580026
  cpu_s: 10.913558889
  ticks: 2965
  sim_time_s: 98.79999999999696
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.14468651971865132
      angle_deg: 0.1616101100292195
      error_xyz_mm:
      - 0.01454866197911997
      - -0.0003844940018922216
      - 0.14395269218488238
      far_angle_deg: 4.423008072107581
      standoff_off_axis_mm: 0.29086303402997526
      standoff_height_mm: 69.96846337925922
      approach_off_axis_mm: 0.6777317580699724
      approach_last5_off_axis_mm: 0.18222318606140725
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 138
        locate: 231
        align near: 117
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12459923347832669
      angle_deg: 0.0724087811074838
      error_xyz_mm:
      - -0.0013682068519074164
      - -0.0008804450303756539
      - 0.12458861027375434
      far_angle_deg: 3.109335406579997
      standoff_off_axis_mm: 0.1152814790011493
      standoff_height_mm: 69.90999523758076
      approach_off_axis_mm: 4.631293600085019
      approach_last5_off_axis_mm: 1.5250785667948903
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 90
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163568219251887
      angle_deg: 0.06179171145358745
      error_xyz_mm:
      - 0.005043110730753142
      - 0.0010645042410359906
      - 0.10150490510126531
      far_angle_deg: 5.162331749920702
      standoff_off_axis_mm: 0.0743497806417041
      standoff_height_mm: 69.86085151014798
      approach_off_axis_mm: 3.1430551649118916
      approach_last5_off_axis_mm: 0.7182507362793977
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 277
        locate: 281
        align near: 106
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 5
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-130957
  wall_s: 924.6452592530004
  cpu_s: 12.870672037000006
  ticks: 2839
  sim_time_s: 94.5999999999972
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.14712858474389134
      angle_deg: 0.03489425444381018
      error_xyz_mm:
      - 0.006633194982214263
      - 0.004911261136655298
      - 0.1468969049609825
      far_angle_deg: 2.917269951282961
      standoff_off_axis_mm: 0.06199917111543943
      standoff_height_mm: 70.00688654759131
      approach_off_axis_mm: 0.51385370462019
      approach_last5_off_axis_mm: 0.11419469442148922
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 225
        align near: 82
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12623452972649554
      angle_deg: 0.04108565878521047
      error_xyz_mm:
      - -0.0013745011021910614
      - -0.0008913015923113221
      - 0.12622389957318347
      far_angle_deg: 3.1235956185311378
      standoff_off_axis_mm: 0.11307742561363524
      standoff_height_mm: 69.9044325695666
      approach_off_axis_mm: 4.651603016228831
      approach_last5_off_axis_mm: 1.5303002219511888
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10164005516612516
      angle_deg: 0.028669107034567272
      error_xyz_mm:
      - 0.0051245195260207765
      - 0.0010411899724829254
      - 0.10150544831309105
      far_angle_deg: 5.205744807266308
      standoff_off_axis_mm: 0.11208577817778388
      standoff_height_mm: 69.85237785771614
      approach_off_axis_mm: 3.1585176495203076
      approach_last5_off_axis_mm: 0.7173882277489684
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 5
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-132643
  wall_s: 296.82897365700046
  cpu_s: 10.908977137999983
  ticks: 2880
  sim_time_s: 95.96666666666378
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.14707362075721003
      angle_deg: 0.05670026585504487
      error_xyz_mm:
      - 0.006576120400495711
      - 0.004888186073003453
      - 0.14684519127308704
      far_angle_deg: 2.8593794348665487
      standoff_off_axis_mm: 0.030567944470478097
      standoff_height_mm: 70.00700161315658
      approach_off_axis_mm: 0.5121650473074626
      approach_last5_off_axis_mm: 0.11343601220328742
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 88
        locate: 225
        align near: 90
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12456286180345201
      angle_deg: 0.07142985651305425
      error_xyz_mm:
      - -0.0013590002446335347
      - -0.000881353855085365
      - 0.12455232986332732
      far_angle_deg: 3.099934752590361
      standoff_off_axis_mm: 0.1270873245444932
      standoff_height_mm: 69.90545920506807
      approach_off_axis_mm: 4.636349874137025
      approach_last5_off_axis_mm: 1.5251985475296912
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 90
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.1016171808625006
      angle_deg: 0.0651502407512297
      error_xyz_mm:
      - 0.005071215676935026
      - 0.0010831037636336305
      - 0.10148478262398442
      far_angle_deg: 5.160839785951179
      standoff_off_axis_mm: 0.107150010067154
      standoff_height_mm: 69.85150855431834
      approach_off_axis_mm: 3.1606230417900854
      approach_last5_off_axis_mm: 0.718370147434485
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 277
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 6
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133219
  wall_s: 218.24139281899988
  cpu_s: 12.396413738999996
  ticks: 2864
  sim_time_s: 95.43333333333048
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.147184688980909
      angle_deg: 0.08361390187552757
      error_xyz_mm:
      - 0.006446769365993532
      - 5.7419925852286724e-05
      - 0.14704342398795234
      far_angle_deg: 4.363872267584397
      standoff_off_axis_mm: 0.1289057022924278
      standoff_height_mm: 70.04008152064506
      approach_off_axis_mm: 0.3659519624348616
      approach_last5_off_axis_mm: 0.08246762987532139
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 80
        locate: 244
        align near: 92
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12615362847592176
      angle_deg: 0.042640028780524954
      error_xyz_mm:
      - -0.0013687877526535885
      - -0.0008913868599833563
      - 0.12614305302788154
      far_angle_deg: 3.1338762420356328
      standoff_off_axis_mm: 0.11768064388335722
      standoff_height_mm: 69.9028898707038
      approach_off_axis_mm: 4.653263884815374
      approach_last5_off_axis_mm: 1.5301959835838355
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10164156570518419
      angle_deg: 0.02859364819761746
      error_xyz_mm:
      - 0.005126177169358925
      - 0.0010402313270674313
      - 0.10150688698514898
      far_angle_deg: 5.2050010541812055
      standoff_off_axis_mm: 0.11150413005479654
      standoff_height_mm: 69.85247585872587
      approach_off_axis_mm: 3.158234790125064
      approach_last5_off_axis_mm: 0.7173612150233114
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 6
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133556
  wall_s: 10.023431076999259
  cpu_s: 9.819124643999999
  ticks: 2942
  sim_time_s: 98.03333333333033
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1470154658619603
      angle_deg: 0.11299518956472385
      error_xyz_mm:
      - 0.005590419761574594
      - 5.831577568926605e-05
      - 0.14690912500171294
      far_angle_deg: 4.229278817878221
      standoff_off_axis_mm: 0.3703901420583948
      standoff_height_mm: 70.04061525275628
      approach_off_axis_mm: 0.4216897719326612
      approach_last5_off_axis_mm: 0.07239244454480413
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 244
        align near: 133
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1247663927175828
      angle_deg: 0.06522021976371777
      error_xyz_mm:
      - -0.0013547808201792577
      - -0.000884727876098168
      - 0.12475589996979153
      far_angle_deg: 3.1112443452324636
      standoff_off_axis_mm: 0.14900532905101788
      standoff_height_mm: 69.90432502231796
      approach_off_axis_mm: 4.642188533140074
      approach_last5_off_axis_mm: 1.5260656612369172
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 91
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10162282668644142
      angle_deg: 0.0656988810910002
      error_xyz_mm:
      - 0.005076864101056344
      - 0.0010798711499049318
      - 0.10149018786533759
      far_angle_deg: 5.1561650076609045
      standoff_off_axis_mm: 0.10681502437816351
      standoff_height_mm: 69.8516526427736
      approach_off_axis_mm: 3.1598725925625097
      approach_last5_off_axis_mm: 0.7182801884761844
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 280
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 7
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133607
  wall_s: 10.286956631000066
  cpu_s: 10.01878874800002
  ticks: 2878
  sim_time_s: 95.89999999999712
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.14605622978290136
      angle_deg: 0.06493095168388997
      error_xyz_mm:
      - 0.0123714230043106
      - -0.0002130004767053606
      - 0.14553118147682653
      far_angle_deg: 3.6345583787836584
      standoff_off_axis_mm: 0.20599013874695346
      standoff_height_mm: 69.9961396712776
      approach_off_axis_mm: 0.6140876693902111
      approach_last5_off_axis_mm: 0.1577138957827468
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 131
        locate: 214
        align near: 85
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12631913702740874
      angle_deg: 0.04102133884919218
      error_xyz_mm:
      - -0.0013803988041445336
      - -0.0008910974907649916
      - 0.12630845111770128
      far_angle_deg: 3.1251638354492863
      standoff_off_axis_mm: 0.09848125390313187
      standoff_height_mm: 69.90815793354734
      approach_off_axis_mm: 4.648360359933265
      approach_last5_off_axis_mm: 1.530438972143088
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163507173850247
      angle_deg: 0.02878318769223786
      error_xyz_mm:
      - 0.005119184976138058
      - 0.0010442545433946293
      - 0.1015006959824376
      far_angle_deg: 5.206044624203519
      standoff_off_axis_mm: 0.11408336757698956
      standoff_height_mm: 69.85204292331365
      approach_off_axis_mm: 3.1594611296950807
      approach_last5_off_axis_mm: 0.7174749798766331
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 7
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133618
  wall_s: 10.76322233099927
  cpu_s: 10.52178538199999
  ticks: 2928
  sim_time_s: 97.56666666666369
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.14619757101237021
      angle_deg: 0.15164487898515158
      error_xyz_mm:
      - 0.01277131442850532
      - -0.0002239268720529708
      - 0.14563850162110725
      far_angle_deg: 3.5752033637096545
      standoff_off_axis_mm: 0.30049248495447184
      standoff_height_mm: 69.99551160961823
      approach_off_axis_mm: 0.6108542462567406
      approach_last5_off_axis_mm: 0.1624223749534542
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 134
        locate: 214
        align near: 101
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1246166062626134
      angle_deg: 0.07240659323196569
      error_xyz_mm:
      - -0.0013686191540500658
      - -0.0008805200456052376
      - 0.12460597948120977
      far_angle_deg: 3.1097954726536656
      standoff_off_axis_mm: 0.11306585625901719
      standoff_height_mm: 69.91076857993667
      approach_off_axis_mm: 4.630885697029216
      approach_last5_off_axis_mm: 1.5251336127590174
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 90
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10163478466826721
      angle_deg: 0.061770973857715364
      error_xyz_mm:
      - 0.005042047526899296
      - 0.0010650704622818807
      - 0.10150405329942203
      far_angle_deg: 5.162531356593849
      standoff_off_axis_mm: 0.07438274462787703
      standoff_height_mm: 69.86081480498687
      approach_off_axis_mm: 3.143187498263367
      approach_last5_off_axis_mm: 0.7182672176809389
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 277
        locate: 281
        align near: 106
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 8
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133631
  wall_s: 11.661004653000418
  cpu_s: 11.392820803999996
  ticks: 2813
  sim_time_s: 93.73333333333058
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.09877406588299703
      angle_deg: 0.07905184584669571
      error_xyz_mm:
      - 0.0010148989426852495
      - 0.0009803953437597102
      - 0.09876398582562729
      far_angle_deg: 1.9347466174950179
      standoff_off_axis_mm: 0.08214741884947585
      standoff_height_mm: 70.29315371376495
      approach_off_axis_mm: 0.10171115147683643
      approach_last5_off_axis_mm: 0.023363326902995942
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 102
        locate: 185
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12614545085840376
      angle_deg: 0.04257418097325572
      error_xyz_mm:
      - -0.0013727803623169166
      - -0.0008908235153626265
      - 0.1261348353144811
      far_angle_deg: 3.13299881697033
      standoff_off_axis_mm: 0.11839067574225032
      standoff_height_mm: 69.90278494905918
      approach_off_axis_mm: 4.652144707343183
      approach_last5_off_axis_mm: 1.5300349393233568
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10164176707198312
      angle_deg: 0.028590869128168817
      error_xyz_mm:
      - 0.005126401318079843
      - 0.0010401253620315742
      - 0.1015070783850689
      far_angle_deg: 5.2050195352397886
      standoff_off_axis_mm: 0.11142257939136506
      standoff_height_mm: 69.85248944705141
      approach_off_axis_mm: 3.158196366218994
      approach_last5_off_axis_mm: 0.7173578716234776
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 8
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133644
  wall_s: 11.126577327999257
  cpu_s: 10.859701561999998
  ticks: 3038
  sim_time_s: 101.23333333333015
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.09873257930767367
      angle_deg: 0.07873991321995112
      error_xyz_mm:
      - 0.000825093408820976
      - 0.000877394297333467
      - 0.09872523292887081
      far_angle_deg: 2.124059372973365
      standoff_off_axis_mm: 0.1153898076220535
      standoff_height_mm: 70.29354421245361
      approach_off_axis_mm: 0.13602009090016498
      approach_last5_off_axis_mm: 0.020235854676759268
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 199
        locate: 185
        align near: 172
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12471005343885945
      angle_deg: 0.06749044531805115
      error_xyz_mm:
      - -0.0013615703480809316
      - -0.000883519492930418
      - 0.12469949056919205
      far_angle_deg: 3.123634241305907
      standoff_off_axis_mm: 0.14456975987033147
      standoff_height_mm: 69.90658649940032
      approach_off_axis_mm: 4.638158961372726
      approach_last5_off_axis_mm: 1.5256775966428107
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 91
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.1016196298779539
      angle_deg: 0.06613932086978405
      error_xyz_mm:
      - 0.0050732492626366366
      - 0.0010822214164392108
      - 0.10148714261056568
      far_angle_deg: 5.157176343386946
      standoff_off_axis_mm: 0.1082235539067626
      standoff_height_mm: 69.85138848608821
      approach_off_axis_mm: 3.1605431600204086
      approach_last5_off_axis_mm: 0.7183429894930682
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 280
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 9
  angle_deg: 30.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133656
  wall_s: 8.965594879999117
  cpu_s: 8.844437204999991
  ticks: 2900
  sim_time_s: 96.63333333333041
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08933506562580243
      angle_deg: 0.09504314126963095
      error_xyz_mm:
      - 0.012526796840006682
      - 0.0039960690245663955
      - 0.08836212278825428
      far_angle_deg: 3.192645464969119
      standoff_off_axis_mm: 0.28447572087915024
      standoff_height_mm: 70.11813774508784
      approach_off_axis_mm: 0.9842005951737789
      approach_last5_off_axis_mm: 0.23385128160710844
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 127
        locate: 236
        align near: 88
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.126159578916349
      angle_deg: 0.04278504634750053
      error_xyz_mm:
      - -0.0013664452477542
      - -0.000891698934871954
      - 0.12614902715734644
      far_angle_deg: 3.1352518186468865
      standoff_off_axis_mm: 0.11637407684150945
      standoff_height_mm: 69.9031453860201
      approach_off_axis_mm: 4.653778595718085
      approach_last5_off_axis_mm: 1.5302971033481898
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 274
        align near: 84
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10164114757147792
      angle_deg: 0.028599369361166756
      error_xyz_mm:
      - 0.005125725054199393
      - 0.0010404773766907738
      - 0.10150648860611966
      far_angle_deg: 5.2049613177226925
      standoff_off_axis_mm: 0.11167816550490442
      standoff_height_mm: 69.85244682738336
      approach_off_axis_mm: 3.1583158294712734
      approach_last5_off_axis_mm: 0.7173684010779195
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 263
        locate: 280
        align near: 99
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 9
  angle_deg: 30.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-133706
  wall_s: 207.50091012700068
  cpu_s: 11.437361435000014
  ticks: 3019
  sim_time_s: 100.59999999999685
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08933345972471575
      angle_deg: 0.08904626007253531
      error_xyz_mm:
      - 0.01251628182251352
      - 0.003948547204785768
      - 0.08836412558667917
      far_angle_deg: 3.284324974452208
      standoff_off_axis_mm: 0.2977304855993218
      standoff_height_mm: 70.11820602751294
      approach_off_axis_mm: 0.9868719655343786
      approach_last5_off_axis_mm: 0.23341057829362524
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 138
        locate: 236
        align near: 163
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12475197828775571
      angle_deg: 0.06618378109014735
      error_xyz_mm:
      - -0.001357653754439525
      - -0.0008842640969319859
      - 0.12474145638078227
      far_angle_deg: 3.1184643542612975
      standoff_off_axis_mm: 0.1455035599140706
      standoff_height_mm: 69.90570489961375
      approach_off_axis_mm: 4.640264263390734
      approach_last5_off_axis_mm: 1.5259382964534678
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 274
        align near: 91
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.10162072760083231
      angle_deg: 0.06600230985491716
      error_xyz_mm:
      - 0.005074448294749345
      - 0.0010813442953576669
      - 0.10148819117090113
      far_angle_deg: 5.156477978559487
      standoff_off_axis_mm: 0.10778984274256954
      standoff_height_mm: 69.85147190543094
      approach_off_axis_mm: 3.160322832330359
      approach_last5_off_axis_mm: 0.7183209105615145
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 280
        locate: 280
        align near: 105
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 0
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134118
  wall_s: 207.1892816799991
  cpu_s: 11.041279707000001
  ticks: 2868
  sim_time_s: 95.5666666666638
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0745589725300951
      angle_deg: 0.029479498940026088
      error_xyz_mm:
      - 1.770365656739159e-06
      - 9.63991681146581e-06
      - 0.07455897188589233
      far_angle_deg: 2.7878570172846575
      standoff_off_axis_mm: 0.03479972501104881
      standoff_height_mm: 70.009468465379
      approach_off_axis_mm: 0.03479976794686487
      approach_last5_off_axis_mm: 0.0005276065825082863
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 136
        locate: 220
        align near: 80
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12536850268048966
      angle_deg: 0.03966522443602541
      error_xyz_mm:
      - -0.0015479152898478787
      - -0.0006063371219369174
      - 0.12535747994395052
      far_angle_deg: 2.5734586045598373
      standoff_off_axis_mm: 0.11658757475767124
      standoff_height_mm: 69.9031921653489
      approach_off_axis_mm: 4.5594984877935545
      approach_last5_off_axis_mm: 1.5133456704977422
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 183
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09402580747146726
      angle_deg: 0.03407856880592625
      error_xyz_mm:
      - 0.00012250919473899557
      - -3.899373262328254e-05
      - 0.09402571957527073
      far_angle_deg: 4.453681553724052
      standoff_off_axis_mm: 0.11465665627136509
      standoff_height_mm: 69.8389391826082
      approach_off_axis_mm: 3.15839965185151
      approach_last5_off_axis_mm: 0.7393129337345988
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134444
  wall_s: 98.3108934869997
  cpu_s: 13.396086064000002
  ticks: 3003
  sim_time_s: 100.06666666666355
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0745524575986757
      angle_deg: 0.08204184131075248
      error_xyz_mm:
      - 1.555963422106288e-06
      - 9.658826527925157e-06
      - 0.07455245695675217
      far_angle_deg: 2.8027337458150527
      standoff_off_axis_mm: 0.04114323319278572
      standoff_height_mm: 70.0093966543709
      approach_off_axis_mm: 0.041143179876241706
      approach_last5_off_axis_mm: 0.0004406097079279282
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 146
        locate: 220
        align near: 89
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12492671129258497
      angle_deg: 0.07488218078206461
      error_xyz_mm:
      - -0.0015358164210965697
      - -0.0006026450939771166
      - 0.12491581677750929
      far_angle_deg: 2.5298229676047397
      standoff_off_axis_mm: 0.07727088648593038
      standoff_height_mm: 69.9013397571135
      approach_off_axis_mm: 4.555339933710587
      approach_last5_off_axis_mm: 1.512123511947186
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09497208088334516
      angle_deg: 0.07884110581744587
      error_xyz_mm:
      - 0.00012154329920122109
      - -3.860771679597974e-05
      - 0.09497199526167321
      far_angle_deg: 4.498113717586758
      standoff_off_axis_mm: 0.16241594708627696
      standoff_height_mm: 69.83530648357534
      approach_off_axis_mm: 3.1781413955042703
      approach_last5_off_axis_mm: 0.7412649116307585
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134624
  wall_s: 11.636855364999064
  cpu_s: 11.375885138000001
  ticks: 2808
  sim_time_s: 93.56666666666392
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08455262433699204
      angle_deg: 0.04250144477090172
      error_xyz_mm:
      - 1.421236333953857e-06
      - 1.026948351068313e-05
      - 0.08455262370139849
      far_angle_deg: 1.7808488515047485
      standoff_off_axis_mm: 0.04040278268704683
      standoff_height_mm: 70.13744601242055
      approach_off_axis_mm: 0.04040284049556963
      approach_last5_off_axis_mm: 0.0004740282948199649
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 182
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1255026751555976
      angle_deg: 0.03479555534415962
      error_xyz_mm:
      - -0.0015498950346000129
      - -0.0006076043466478609
      - 0.12549163363966187
      far_angle_deg: 2.533503344434021
      standoff_off_axis_mm: 0.1260594468921893
      standoff_height_mm: 69.90187754632414
      approach_off_axis_mm: 4.562004038015005
      approach_last5_off_axis_mm: 1.5137464716697862
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0940260574959861
      angle_deg: 0.034182475355975364
      error_xyz_mm:
      - 0.0001226142122732199
      - -3.903137838534576e-05
      - 0.09402596944751451
      far_angle_deg: 4.455106130477876
      standoff_off_axis_mm: 0.11306117050101924
      standoff_height_mm: 69.83919478051995
      approach_off_axis_mm: 3.157902282605968
      approach_last5_off_axis_mm: 0.7393051567808574
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134636
  wall_s: 11.552921351001714
  cpu_s: 11.296034899999995
  ticks: 2947
  sim_time_s: 98.19999999999699
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08455060812788692
      angle_deg: 0.06501544161346716
      error_xyz_mm:
      - 1.5848119119254989e-06
      - 1.0180362039591273e-05
      - 0.08455060750014809
      far_angle_deg: 1.7009933883035224
      standoff_off_axis_mm: 0.08141344029704335
      standoff_height_mm: 70.13741509976336
      approach_off_axis_mm: 0.08141346834462848
      approach_last5_off_axis_mm: 0.0005744847237455625
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 132
        locate: 182
        align near: 86
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12503423696700658
      angle_deg: 0.07381051264024863
      error_xyz_mm:
      - -0.0015396155292819458
      - -0.000602406250742149
      - 0.1250233062458861
      far_angle_deg: 2.528207572677236
      standoff_off_axis_mm: 0.06314710420025135
      standoff_height_mm: 69.90524175973741
      approach_off_axis_mm: 4.552800700196343
      approach_last5_off_axis_mm: 1.5124021177269227
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 188
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09504728013960251
      angle_deg: 0.07482556549640458
      error_xyz_mm:
      - 0.00012162859161435335
      - -3.864817660570452e-05
      - 0.09504719446012189
      far_angle_deg: 4.494464751547608
      standoff_off_axis_mm: 0.16935095019820226
      standoff_height_mm: 69.83471546204991
      approach_off_axis_mm: 3.1803951638728583
      approach_last5_off_axis_mm: 0.7414212356936384
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134649
  wall_s: 9.344864541999414
  cpu_s: 9.16726827499997
  ticks: 2893
  sim_time_s: 96.39999999999709
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13019065389557452
      angle_deg: 0.04079148349847082
      error_xyz_mm:
      - 1.2257066828169627e-07
      - 1.4246654586713703e-05
      - 0.13019065311601707
      far_angle_deg: 3.3390765461323175
      standoff_off_axis_mm: 0.09740008279582281
      standoff_height_mm: 69.92202220073293
      approach_off_axis_mm: 0.09740011061584575
      approach_last5_off_axis_mm: 0.0006009610122944234
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 258
        align near: 85
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12544830564363119
      angle_deg: 0.03875187376086647
      error_xyz_mm:
      - -0.0015512725403823424
      - -0.0006062112616405102
      - 0.1254372490541371
      far_angle_deg: 2.5678130993354586
      standoff_off_axis_mm: 0.10895099762607341
      standoff_height_mm: 69.90534381560252
      approach_off_axis_mm: 4.558077078051765
      approach_last5_off_axis_mm: 1.5135388628233835
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 183
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09402294158330811
      angle_deg: 0.034167522180288186
      error_xyz_mm:
      - 0.00012242239824900025
      - -3.896494514066262e-05
      - 0.09402285380942033
      far_angle_deg: 4.454135920342981
      standoff_off_axis_mm: 0.1156703294434921
      standoff_height_mm: 69.8387522642548
      approach_off_axis_mm: 3.158723241371931
      approach_last5_off_axis_mm: 0.7393136024763085
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134659
  wall_s: 9.928606008998031
  cpu_s: 9.704227902000014
  ticks: 3030
  sim_time_s: 100.9666666666635
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13018616365157903
      angle_deg: 0.06751637609974619
      error_xyz_mm:
      - 2.884256673496566e-07
      - 1.4512039086866935e-05
      - 0.13018616284242057
      far_angle_deg: 3.4344038152558523
      standoff_off_axis_mm: 0.09536903585818172
      standoff_height_mm: 69.92198703640815
      approach_off_axis_mm: 0.09536908720483549
      approach_last5_off_axis_mm: 0.0006070322878527398
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 258
        align near: 92
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1250165094962237
      angle_deg: 0.07428712145541189
      error_xyz_mm:
      - -0.0015421421290966464
      - -0.0006021418091179953
      - 0.1250055473549665
      far_angle_deg: 2.533645556248028
      standoff_off_axis_mm: 0.06300350232494598
      standoff_height_mm: 69.90515733025069
      approach_off_axis_mm: 4.552001306884101
      approach_last5_off_axis_mm: 1.5122607039798863
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0950136262052703
      angle_deg: 0.07608358571056091
      error_xyz_mm:
      - 0.00012153421585026081
      - -3.8611789797471374e-05
      - 0.09501354063100109
      far_angle_deg: 4.498053677553031
      standoff_off_axis_mm: 0.16711934208464255
      standoff_height_mm: 69.83481401807042
      approach_off_axis_mm: 3.1797079745176267
      approach_last5_off_axis_mm: 0.7413560275814872
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134710
  wall_s: 8.7792878140026
  cpu_s: 8.569461889999957
  ticks: 2800
  sim_time_s: 93.29999999999727
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07366836514164064
      angle_deg: 0.028488071282400558
      error_xyz_mm:
      - 1.0943811048491625e-06
      - 9.738882823739914e-06
      - 0.07366836448977665
      far_angle_deg: 2.1365703470250472
      standoff_off_axis_mm: 0.12061890970766224
      standoff_height_mm: 69.99737244917435
      approach_off_axis_mm: 0.12061893747307925
      approach_last5_off_axis_mm: 0.0006484488203374178
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 88
        locate: 203
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12545140676240682
      angle_deg: 0.039232060722277584
      error_xyz_mm:
      - -0.001550688957308921
      - -0.000606093945478392
      - 0.12544035822873667
      far_angle_deg: 2.5718372771530107
      standoff_off_axis_mm: 0.1055289917956233
      standoff_height_mm: 69.90611957064154
      approach_off_axis_mm: 4.55763653756565
      approach_last5_off_axis_mm: 1.5135711766064046
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 183
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09402212754550442
      angle_deg: 0.03417611000429465
      error_xyz_mm:
      - 0.00012238344879733631
      - -3.8951594078184826e-05
      - 0.09402203982709523
      far_angle_deg: 4.454044860066086
      standoff_off_axis_mm: 0.1161743731412219
      standoff_height_mm: 69.83866481162676
      approach_off_axis_mm: 3.158882710902946
      approach_last5_off_axis_mm: 0.7393149172717782
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134721
  wall_s: 11.041999295997812
  cpu_s: 10.753201966000006
  ticks: 2929
  sim_time_s: 97.59999999999702
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07366338383362031
      angle_deg: 0.06945427066571461
      error_xyz_mm:
      - 7.52059690967144e-07
      - 9.610234315005073e-06
      - 0.07366338320289856
      far_angle_deg: 2.10306100830899
      standoff_off_axis_mm: 0.09466720889367686
      standoff_height_mm: 69.99731607687676
      approach_off_axis_mm: 0.09466720367514259
      approach_last5_off_axis_mm: 0.000585911216048531
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 92
        locate: 203
        align near: 86
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12502870418462927
      angle_deg: 0.07430038356177109
      error_xyz_mm:
      - -0.0015389636009786045
      - -0.0006022944750299075
      - 0.1250177815452176
      far_angle_deg: 2.5325314906919663
      standoff_off_axis_mm: 0.0619404969113252
      standoff_height_mm: 69.90539662924003
      approach_off_axis_mm: 4.552727490526802
      approach_last5_off_axis_mm: 1.5124077761519847
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09502656976716935
      angle_deg: 0.07513916480585484
      error_xyz_mm:
      - 0.00012157237631527096
      - -3.862750156002903e-05
      - 0.09502648414935777
      far_angle_deg: 4.498276431240257
      standoff_off_axis_mm: 0.16812373766335548
      standoff_height_mm: 69.83475012805124
      approach_off_axis_mm: 3.180022518661651
      approach_last5_off_axis_mm: 0.7413813702887034
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134733
  wall_s: 9.57268115899933
  cpu_s: 9.383978855999999
  ticks: 2881
  sim_time_s: 95.99999999999712
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1281375276744861
      angle_deg: 0.042818360004081096
      error_xyz_mm:
      - 3.276651113992557e-06
      - 1.3504515024465036e-05
      - 0.12813752692096614
      far_angle_deg: 3.7840350644062006
      standoff_off_axis_mm: 0.16177185495407628
      standoff_height_mm: 69.90461995444394
      approach_off_axis_mm: 0.16177189334030856
      approach_last5_off_axis_mm: 0.000670783371324023
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 231
        align near: 87
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1256593294551229
      angle_deg: 0.03363248060902891
      error_xyz_mm:
      - -0.0015568986307243904
      - -0.000607117818667291
      - 0.1256482174713156
      far_angle_deg: 2.526977926920259
      standoff_off_axis_mm: 0.10675782117671515
      standoff_height_mm: 69.90704214007661
      approach_off_axis_mm: 4.5583524913225535
      approach_last5_off_axis_mm: 1.5141168616669112
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0940194603684854
      angle_deg: 0.034366781087074465
      error_xyz_mm:
      - 0.00012239619195497653
      - -3.895846258927804e-05
      - 0.09401937262815352
      far_angle_deg: 4.455871194970634
      standoff_off_axis_mm: 0.11567166993428023
      standoff_height_mm: 69.83872049790456
      approach_off_axis_mm: 3.1587337944748195
      approach_last5_off_axis_mm: 0.7393081378305553
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134743
  wall_s: 9.828341176998947
  cpu_s: 9.67474017500001
  ticks: 3036
  sim_time_s: 101.16666666666349
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.12814048678415932
      angle_deg: 0.06567720293967494
      error_xyz_mm:
      - 3.0877662311468157e-06
      - 1.3386537133897036e-05
      - 0.12814048604772665
      far_angle_deg: 3.7455266477833358
      standoff_off_axis_mm: 0.09551761960718189
      standoff_height_mm: 69.90465192177223
      approach_off_axis_mm: 0.09551762804859779
      approach_last5_off_axis_mm: 0.0005861613619983916
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 137
        locate: 231
        align near: 121
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12503685720714003
      angle_deg: 0.074217418459632
      error_xyz_mm:
      - -0.001540943213058199
      - -0.0006021699873528519
      - 0.12502591149661413
      far_angle_deg: 2.530767127637227
      standoff_off_axis_mm: 0.06102595877407841
      standoff_height_mm: 69.9056455528143
      approach_off_axis_mm: 4.552161575205826
      approach_last5_off_axis_mm: 1.5123775862482167
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09501315552408034
      angle_deg: 0.07609819161280033
      error_xyz_mm:
      - 0.00012151231135248963
      - -3.860470398819871e-05
      - 0.0950130699802827
      far_angle_deg: 4.497832543441002
      standoff_off_axis_mm: 0.167354927935553
      standoff_height_mm: 69.83476745882187
      approach_off_axis_mm: 3.179791506092832
      approach_last5_off_axis_mm: 0.741356640155485
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134755
  wall_s: 8.642443271997763
  cpu_s: 8.549223283999993
  ticks: 2816
  sim_time_s: 93.83333333333057
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13496053363253263
      angle_deg: 0.029841095929476837
      error_xyz_mm:
      - 2.323512603652489e-06
      - 1.470447898554994e-05
      - 0.13496053281147624
      far_angle_deg: 2.573472740744542
      standoff_off_axis_mm: 0.157940296948109
      standoff_height_mm: 69.96093214631213
      approach_off_axis_mm: 0.15794032577320188
      approach_last5_off_axis_mm: 0.0006936842102030933
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 81
        locate: 224
        align near: 80
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1254863956709146
      angle_deg: 0.03899063370444337
      error_xyz_mm:
      - -0.0015524376548228247
      - -0.0006059544872911715
      - 0.12547532926820537
      far_angle_deg: 2.570688140620417
      standoff_off_axis_mm: 0.10104639304252776
      standoff_height_mm: 69.9073292676453
      approach_off_axis_mm: 4.556738706787293
      approach_last5_off_axis_mm: 1.5136489840425764
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 183
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.094020591595364
      angle_deg: 0.034217705788633215
      error_xyz_mm:
      - 0.00012233203381128988
      - -3.893434035973087e-05
      - 0.09402050394957939
      far_angle_deg: 4.454214708943765
      standoff_off_axis_mm: 0.11677426103147331
      standoff_height_mm: 69.83855550841304
      approach_off_axis_mm: 3.159074815529626
      approach_last5_off_axis_mm: 0.7393156337603866
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134805
  wall_s: 10.047021598998981
  cpu_s: 9.827716886000019
  ticks: 2945
  sim_time_s: 98.13333333333033
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1349537572983791
      angle_deg: 0.06158322320310017
      error_xyz_mm:
      - 1.902220560623391e-06
      - 1.4538521654117176e-05
      - 0.13495375650185792
      far_angle_deg: 2.5454295181016513
      standoff_off_axis_mm: 0.1349622863543146
      standoff_height_mm: 69.9608854053007
      approach_off_axis_mm: 0.13496229599950196
      approach_last5_off_axis_mm: 0.0006455559848493021
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 85
        locate: 224
        align near: 89
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1250672983972458
      angle_deg: 0.07404655409267447
      error_xyz_mm:
      - -0.0015410626276661787
      - -0.0006020905971197976
      - 0.12505635426189343
      far_angle_deg: 2.5330999517102857
      standoff_off_axis_mm: 0.056246166182211114
      standoff_height_mm: 69.90693006239037
      approach_off_axis_mm: 4.551545888269406
      approach_last5_off_axis_mm: 1.5124888290972687
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09503900459825985
      angle_deg: 0.0741756508494158
      error_xyz_mm:
      - 0.00012155925548995583
      - -3.862565493761849e-05
      - 0.09503891900918404
      far_angle_deg: 4.498096284778207
      standoff_off_axis_mm: 0.1698026447960993
      standoff_height_mm: 69.83456448723148
      approach_off_axis_mm: 3.180582026929331
      approach_last5_off_axis_mm: 0.7414096012076713
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134816
  wall_s: 8.881845322001027
  cpu_s: 8.68188391000001
  ticks: 2842
  sim_time_s: 94.69999999999719
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13373415155338833
      angle_deg: 0.07197655340242086
      error_xyz_mm:
      - 4.987843112758128e-06
      - 1.3129384640819808e-05
      - 0.1337341508158829
      far_angle_deg: 3.9630255799471628
      standoff_off_axis_mm: 0.1284222684460169
      standoff_height_mm: 69.9510117407365
      approach_off_axis_mm: 0.12842221017856062
      approach_last5_off_axis_mm: 0.000479855329147208
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 244
        align near: 90
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12550646882718355
      angle_deg: 0.034774823264934335
      error_xyz_mm:
      - -0.0015468966134903894
      - -0.0006076535503680702
      - 0.1254954644020998
      far_angle_deg: 2.533500635724824
      standoff_off_axis_mm: 0.12612373672611557
      standoff_height_mm: 69.90182449267066
      approach_off_axis_mm: 4.56279718732559
      approach_last5_off_axis_mm: 1.5138654552557214
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09402609327161573
      angle_deg: 0.0341821934428783
      error_xyz_mm:
      - 0.0001226156089160213
      - -3.9032142645112344e-05
      - 0.0940260052210391
      far_angle_deg: 4.455109643756177
      standoff_off_axis_mm: 0.11303800477546919
      standoff_height_mm: 69.83919879096648
      approach_off_axis_mm: 3.157894787316696
      approach_last5_off_axis_mm: 0.7393050891549101
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134826
  wall_s: 9.375764660999266
  cpu_s: 9.185635898999976
  ticks: 3043
  sim_time_s: 101.39999999999681
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1337389572266576
      angle_deg: 0.07735343074298469
      error_xyz_mm:
      - 4.99032694278867e-06
      - 1.3130865752941645e-05
      - 0.13373895648894063
      far_angle_deg: 3.859174113573697
      standoff_off_axis_mm: 0.12228785903285817
      standoff_height_mm: 69.95105244357208
      approach_off_axis_mm: 0.12228780007127572
      approach_last5_off_axis_mm: 0.00047289500323926067
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 81
        locate: 244
        align near: 171
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12491930459601003
      angle_deg: 0.07484504564890529
      error_xyz_mm:
      - -0.001534437180794157
      - -0.0006023950602696004
      - 0.12490842759189746
      far_angle_deg: 2.547918356726578
      standoff_off_axis_mm: 0.07376706602869758
      standoff_height_mm: 69.90230977020498
      approach_off_axis_mm: 4.554827008453059
      approach_last5_off_axis_mm: 1.5121523192428328
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0950513626808835
      angle_deg: 0.07335222481830925
      error_xyz_mm:
      - 0.00012179306997950334
      - -3.8705785947001914e-05
      - 0.09505127677103076
      far_angle_deg: 4.499894725294236
      standoff_off_axis_mm: 0.16816248903421094
      standoff_height_mm: 69.8349701804472
      approach_off_axis_mm: 3.1799602178374915
      approach_last5_off_axis_mm: 0.7414189216015592
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134836
  wall_s: 8.54416221900101
  cpu_s: 8.341795289000004
  ticks: 2856
  sim_time_s: 95.16666666666383
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13192200229844508
      angle_deg: 0.04221875536550633
      error_xyz_mm:
      - 4.055883664477733e-06
      - 1.4016697932106581e-05
      - 0.1319220014914606
      far_angle_deg: 3.2365566717410927
      standoff_off_axis_mm: 0.18356236780033064
      standoff_height_mm: 69.93623601786513
      approach_off_axis_mm: 0.18356240763290324
      approach_last5_off_axis_mm: 0.0007091856063613088
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 128
        locate: 214
        align near: 84
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.1256762610205936
      angle_deg: 0.03355821449645421
      error_xyz_mm:
      - -0.001557318536697494
      - -0.0006070836417677583
      - 0.12566514549605046
      far_angle_deg: 2.5267425676864934
      standoff_off_axis_mm: 0.10440621340402216
      standoff_height_mm: 69.9076640043677
      approach_off_axis_mm: 4.55799639626673
      approach_last5_off_axis_mm: 1.5141665752180886
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09401868605312369
      angle_deg: 0.03438675848359033
      error_xyz_mm:
      - 0.00012236938823662058
      - -3.8949432308754695e-05
      - 0.0940185983507007
      far_angle_deg: 4.455942732538059
      standoff_off_axis_mm: 0.11598886837164157
      standoff_height_mm: 69.83866305477095
      approach_off_axis_mm: 3.1588352075770456
      approach_last5_off_axis_mm: 0.7393085721996856
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134846
  wall_s: 9.62527228700128
  cpu_s: 9.446860383
  ticks: 3004
  sim_time_s: 100.09999999999688
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13191294549545962
      angle_deg: 0.1029320945252674
      error_xyz_mm:
      - 4.2615794200173696e-06
      - 1.4026513866838286e-05
      - 0.13191294468089154
      far_angle_deg: 3.213078946578911
      standoff_off_axis_mm: 0.22824378131347853
      standoff_height_mm: 69.93617378413757
      approach_off_axis_mm: 0.22824383372940807
      approach_last5_off_axis_mm: 0.0007181064751503596
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 144
        locate: 214
        align near: 99
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12508277767269102
      angle_deg: 0.07364399302314717
      error_xyz_mm:
      - -0.001546690072018464
      - -0.0006016363697156635
      - 0.1250717676129014
      far_angle_deg: 2.544777465623151
      standoff_off_axis_mm: 0.05070153275492171
      standoff_height_mm: 69.90861195037144
      approach_off_axis_mm: 4.549166476969339
      approach_last5_off_axis_mm: 1.5123725427532975
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0950555607355861
      angle_deg: 0.07288468097199251
      error_xyz_mm:
      - 0.00012156069635693711
      - -3.862836265966507e-05
      - 0.09505547515847468
      far_angle_deg: 4.498107977566928
      standoff_off_axis_mm: 0.17186039274061007
      standoff_height_mm: 69.83435516748054
      approach_off_axis_mm: 3.181256903128506
      approach_last5_off_axis_mm: 0.7414459381010303
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134856
  wall_s: 8.396755981000751
  cpu_s: 8.24735950500002
  ticks: 2796
  sim_time_s: 93.16666666666394
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08815471832104353
      angle_deg: 0.05086504632181453
      error_xyz_mm:
      - 9.473110367252957e-07
      - 1.0491204960771938e-05
      - 0.08815471769167971
      far_angle_deg: 1.7640218411918915
      standoff_off_axis_mm: 0.057608623928777185
      standoff_height_mm: 70.18074806753822
      approach_off_axis_mm: 0.05760867964834785
      approach_last5_off_axis_mm: 0.0003558244293415745
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 103
        locate: 185
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12549688217481283
      angle_deg: 0.03483398784065034
      error_xyz_mm:
      - -0.0015501128036703449
      - -0.000607601377502931
      - 0.12548583747364006
      far_angle_deg: 2.533704766478813
      standoff_off_axis_mm: 0.12672347031682551
      standoff_height_mm: 69.90170477025286
      approach_off_axis_mm: 4.562016463463587
      approach_last5_off_axis_mm: 1.51371750180262
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09402627905683111
      angle_deg: 0.03417627941715429
      error_xyz_mm:
      - 0.00012262161601483967
      - -3.903382966541358e-05
      - 0.09402619099789433
      far_angle_deg: 4.455080551037472
      standoff_off_axis_mm: 0.11297341276644475
      standoff_height_mm: 69.83921072250436
      approach_off_axis_mm: 3.1578743143682106
      approach_last5_off_axis_mm: 0.7393050545348532
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134906
  wall_s: 10.180514437997772
  cpu_s: 10.030681324
  ticks: 3080
  sim_time_s: 102.63333333333007
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08814971570297943
      angle_deg: 0.10067921147279506
      error_xyz_mm:
      - 1.229353415510559e-06
      - 1.0497373551743294e-05
      - 0.08814971506936331
      far_angle_deg: 1.5623105538679962
      standoff_off_axis_mm: 0.11835405712741073
      standoff_height_mm: 70.18069883687377
      approach_off_axis_mm: 0.1183541148361433
      approach_last5_off_axis_mm: 0.00036203354764471326
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 187
        locate: 185
        align near: 160
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12491439676016358
      angle_deg: 0.07459406767339515
      error_xyz_mm:
      - -0.001539264073016966
      - -0.0006022850700162508
      - 0.12490346046752876
      far_angle_deg: 2.5494885023913123
      standoff_off_axis_mm: 0.07372725140879766
      standoff_height_mm: 69.90247382522966
      approach_off_axis_mm: 4.553515122518452
      approach_last5_off_axis_mm: 1.511968449147541
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09500643099736089
      angle_deg: 0.07670296483371111
      error_xyz_mm:
      - 0.00012161725112491695
      - -3.86366117623993e-05
      - 0.09500634530026275
      far_angle_deg: 4.498924782698836
      standoff_off_axis_mm: 0.16519763521596353
      standoff_height_mm: 69.8350971181521
      approach_off_axis_mm: 3.179051684420064
      approach_last5_off_axis_mm: 0.7413341194244664
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134917
  wall_s: 9.519133584002702
  cpu_s: 9.35238313100001
  ticks: 2879
  sim_time_s: 95.93333333333045
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.13609783082119503
      angle_deg: 0.06692527902040248
      error_xyz_mm:
      - -6.16572606304544e-08
      - 1.1814413440447424e-05
      - 0.13609783030838685
      far_angle_deg: 2.932569062889966
      standoff_off_axis_mm: 0.16839459286014957
      standoff_height_mm: 69.97009240182155
      approach_off_axis_mm: 0.168394535414825
      approach_last5_off_axis_mm: 0.0004013933493232864
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 237
        align near: 87
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12550722209621237
      angle_deg: 0.034941718192858184
      error_xyz_mm:
      - -0.0015456928559842709
      - -0.0006076530367025157
      - 0.12549623257169884
      far_angle_deg: 2.5351594988839876
      standoff_off_axis_mm: 0.12513692598531023
      standoff_height_mm: 69.90202885685208
      approach_off_axis_mm: 4.562920020306293
      approach_last5_off_axis_mm: 1.5139081507935384
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 274
        align near: 80
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0940258886647697
      angle_deg: 0.03418337027604255
      error_xyz_mm:
      - 0.00012260474568392965
      - -3.9028463625356835e-05
      - 0.09402580062969434
      far_angle_deg: 4.455073717670804
      standoff_off_axis_mm: 0.11318049489168462
      standoff_height_mm: 69.8391743129335
      approach_off_axis_mm: 3.157939727278512
      approach_last5_off_axis_mm: 0.739305498010081
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 258
        locate: 280
        align near: 93
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 60.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134928
  wall_s: 9.672376812999573
  cpu_s: 9.51418897000002
  ticks: 3096
  sim_time_s: 103.16666666666337
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1360985242423329
      angle_deg: 0.09527964214390063
      error_xyz_mm:
      - 3.3817400435509626e-08
      - 1.1828733519791967e-05
      - 0.13609852372829323
      far_angle_deg: 2.9870723181777192
      standoff_off_axis_mm: 0.13383258181152716
      standoff_height_mm: 69.97010459579008
      approach_off_axis_mm: 0.13383252379400903
      approach_last5_off_axis_mm: 0.0003999865362948376
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 135
        locate: 237
        align near: 177
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.12492234529701035
      angle_deg: 0.07487630447692091
      error_xyz_mm:
      - -0.0015340042020852707
      - -0.0006023948511781896
      - 0.12491147387672896
      far_angle_deg: 2.549139135632043
      standoff_off_axis_mm: 0.07297046193278714
      standoff_height_mm: 69.9025053789641
      approach_off_axis_mm: 4.554812630842789
      approach_last5_off_axis_mm: 1.5121774938608938
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 274
        align near: 87
        back off: 98
        approach: 100
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09506937903108179
      angle_deg: 0.07197721729079627
      error_xyz_mm:
      - 0.00012185674029296933
      - -3.873106373930568e-05
      - 0.09506929304562561
      far_angle_deg: 4.500216343588794
      standoff_off_axis_mm: 0.1695375715426062
      standoff_height_mm: 69.83489568763746
      approach_off_axis_mm: 3.1803818160637674
      approach_last5_off_axis_mm: 0.7414535620172577
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 273
        locate: 280
        align near: 181
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134939
  wall_s: 9.438213864999852
  cpu_s: 9.29817543300004
  ticks: 2829
  sim_time_s: 94.26666666666388
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07940373525570801
      angle_deg: 0.03135686365379661
      error_xyz_mm:
      - 1.6989296227620798e-06
      - 1.6656477882293075e-05
      - 0.07940373349052265
      far_angle_deg: 2.3164161686513403
      standoff_off_axis_mm: 0.07551355422730573
      standoff_height_mm: 70.07756980182376
      approach_off_axis_mm: 0.07551358859686635
      approach_last5_off_axis_mm: 0.001099257112136884
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 135
        locate: 219
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06513090471867616
      angle_deg: 0.034689955654830885
      error_xyz_mm:
      - -0.00047142885205175844
      - 1.4682884376782113e-05
      - 0.06512919689911456
      far_angle_deg: 1.5755299509678373
      standoff_off_axis_mm: 0.11884121084830063
      standoff_height_mm: 69.9044727764534
      approach_off_axis_mm: 4.528497227294927
      approach_last5_off_axis_mm: 1.5048669090547409
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09382313369979639
      angle_deg: 0.047802237450966865
      error_xyz_mm:
      - 3.293624774869386e-05
      - -3.310561055513972e-06
      - 0.09382312786031832
      far_angle_deg: 3.171251357346001
      standoff_off_axis_mm: 0.0959480598385319
      standoff_height_mm: 69.83508929915574
      approach_off_axis_mm: 3.3096946963230316
      approach_last5_off_axis_mm: 0.7445265515549115
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-134949
  wall_s: 9.852940060998662
  cpu_s: 9.695346841000003
  ticks: 2910
  sim_time_s: 96.96666666666373
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07939956767993825
      angle_deg: 0.06607137091628613
      error_xyz_mm:
      - 1.6458138816233259e-06
      - 1.660743009779253e-05
      - 0.07939956592605313
      far_angle_deg: 2.1756893115879627
      standoff_off_axis_mm: 0.03643583375386377
      standoff_height_mm: 70.07752362013352
      approach_off_axis_mm: 0.037957299472874725
      approach_last5_off_axis_mm: 0.0010408887171749538
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 219
        align near: 83
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06443461400486296
      angle_deg: 0.09752128523627464
      error_xyz_mm:
      - -0.000464902091039221
      - 1.4940425877796315e-05
      - 0.0644329350936701
      far_angle_deg: 1.7423620769761172
      standoff_off_axis_mm: 0.042655976707048425
      standoff_height_mm: 69.90426238230411
      approach_off_axis_mm: 4.515656758937735
      approach_last5_off_axis_mm: 1.5013738144037487
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 81
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.095777912287503
      angle_deg: 0.07950200955339096
      error_xyz_mm:
      - 3.4928246122944984e-05
      - -2.9217518147106603e-06
      - 0.09577790587412949
      far_angle_deg: 3.5330389901999877
      standoff_off_axis_mm: 0.26023160273628965
      standoff_height_mm: 69.82630915621235
      approach_off_axis_mm: 3.3546453324984116
      approach_last5_off_axis_mm: 0.7484374910406573
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 270
        locate: 280
        align near: 106
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135000
  wall_s: 9.107605064000381
  cpu_s: 8.985499914999991
  ticks: 2772
  sim_time_s: 92.36666666666399
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0831179386399449
      angle_deg: 0.04674147346052875
      error_xyz_mm:
      - 1.4427074574996368e-06
      - 1.6966503224580265e-05
      - 0.08311793689577485
      far_angle_deg: 1.4595849058174977
      standoff_off_axis_mm: 0.04729809736599972
      standoff_height_mm: 70.12438315310479
      approach_off_axis_mm: 0.04729815662490752
      approach_last5_off_axis_mm: 0.0009939818796885136
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 116
        locate: 182
        align near: 75
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 111
    screw2:
      aligned: true
      position_mm: 0.06507287159924355
      angle_deg: 0.036067350891246755
      error_xyz_mm:
      - -0.0004711464297315615
      - 1.460712838508016e-05
      - 0.06507116431911442
      far_angle_deg: 1.5865978143255566
      standoff_off_axis_mm: 0.12672586766099114
      standoff_height_mm: 69.90214878588597
      approach_off_axis_mm: 4.529596923060572
      approach_last5_off_axis_mm: 1.5045807827755024
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09383301665325895
      angle_deg: 0.04767172890845665
      error_xyz_mm:
      - 3.296169711575203e-05
      - -3.3131223275972843e-06
      - 0.0938330108053691
      far_angle_deg: 3.170493137561948
      standoff_off_axis_mm: 0.09497017775061943
      standoff_height_mm: 69.83535154465241
      approach_off_axis_mm: 3.3094218170001115
      approach_last5_off_axis_mm: 0.7445422541734349
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135010
  wall_s: 10.592867884999578
  cpu_s: 10.39013326099996
  ticks: 2858
  sim_time_s: 95.23333333333049
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08311478019943255
      angle_deg: 0.07150727389203936
      error_xyz_mm:
      - 1.6074103541541263e-06
      - 1.708321323690143e-05
      - 0.08311477842826775
      far_angle_deg: 1.4045431161098378
      standoff_off_axis_mm: 0.09515644575054232
      standoff_height_mm: 70.12434093576871
      approach_off_axis_mm: 0.09515646590798088
      approach_last5_off_axis_mm: 0.0011222028719488444
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 182
        align near: 86
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 111
    screw2:
      aligned: true
      position_mm: 0.06447190642467893
      angle_deg: 0.09509277703194997
      error_xyz_mm:
      - -0.00046476228772007744
      - 1.5008799259419447e-05
      - 0.06447022947674697
      far_angle_deg: 1.8852133951483048
      standoff_off_axis_mm: 0.0387934400565022
      standoff_height_mm: 69.90644884021533
      approach_off_axis_mm: 4.5146408854708975
      approach_last5_off_axis_mm: 1.5015747565448576
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 179
        locate: 274
        align near: 82
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09394742344492232
      angle_deg: 0.058629062902773366
      error_xyz_mm:
      - 3.458838932601793e-05
      - -3.23539303792586e-06
      - 0.09394741702205067
      far_angle_deg: 3.3524803140246924
      standoff_off_axis_mm: 0.1758703965152463
      standoff_height_mm: 69.83200695438494
      approach_off_axis_mm: 3.317649525701806
      approach_last5_off_axis_mm: 0.7447697302184082
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 282
        locate: 280
        align near: 107
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135022
  wall_s: 8.635357052000472
  cpu_s: 8.435428613999989
  ticks: 2856
  sim_time_s: 95.16666666666383
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06723912816040299
      angle_deg: 0.05799026194287318
      error_xyz_mm:
      - 5.372520490709576e-07
      - 1.7831425765280073e-05
      - 0.06723912579386138
      far_angle_deg: 2.7355877920737823
      standoff_off_axis_mm: 0.18498267033122118
      standoff_height_mm: 69.90978860755715
      approach_off_axis_mm: 0.1849826985119728
      approach_last5_off_axis_mm: 0.001140803387273685
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 257
        align near: 80
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06507148146774362
      angle_deg: 0.039264748976501264
      error_xyz_mm:
      - -0.00047163220210677537
      - 1.4807311949027735e-05
      - 0.06506977058678132
      far_angle_deg: 1.6165456002618759
      standoff_off_axis_mm: 0.1016814371907465
      standoff_height_mm: 69.90827094677091
      approach_off_axis_mm: 4.523748983922927
      approach_last5_off_axis_mm: 1.504484151208921
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 176
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09380692011352053
      angle_deg: 0.04763368476525809
      error_xyz_mm:
      - 3.288401387635531e-05
      - -3.303161079770689e-06
      - 0.09380691429161914
      far_angle_deg: 3.1691956717458267
      standoff_off_axis_mm: 0.09891568146314353
      standoff_height_mm: 69.8344275541455
      approach_off_axis_mm: 3.3105185550512064
      approach_last5_off_axis_mm: 0.7445036785137821
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135032
  wall_s: 10.86376799899881
  cpu_s: 10.635812155999986
  ticks: 2923
  sim_time_s: 97.39999999999704
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06723761111607991
      angle_deg: 0.062134577387280863
      error_xyz_mm:
      - 4.485027602640912e-07
      - 1.7822214488205645e-05
      - 0.06723760875257767
      far_angle_deg: 2.6740238518561332
      standoff_off_axis_mm: 0.20138203320128442
      standoff_height_mm: 69.90976953565917
      approach_off_axis_mm: 0.20138204558104505
      approach_last5_off_axis_mm: 0.0011572645758009112
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 124
        locate: 257
        align near: 87
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06454565742571007
      angle_deg: 0.09584040552655616
      error_xyz_mm:
      - -0.0004657894153297093
      - 1.51172286422252e-05
      - 0.06454397496441544
      far_angle_deg: 1.7316168200644197
      standoff_off_axis_mm: 0.026443768103917315
      standoff_height_mm: 69.90972459602865
      approach_off_axis_mm: 4.512483206356712
      approach_last5_off_axis_mm: 1.5018943130707127
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 178
        locate: 274
        align near: 81
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09567777095501295
      angle_deg: 0.07431702572958458
      error_xyz_mm:
      - 3.478090593489469e-05
      - -2.9296833901071295e-06
      - 0.09567776458835908
      far_angle_deg: 3.5345964354146764
      standoff_off_axis_mm: 0.2568555247991362
      standoff_height_mm: 69.82593805941524
      approach_off_axis_mm: 3.353725832125202
      approach_last5_off_axis_mm: 0.7482460776249905
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 270
        locate: 280
        align near: 107
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135044
  wall_s: 9.41325564500221
  cpu_s: 9.245936609000069
  ticks: 2759
  sim_time_s: 91.93333333333068
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0742304411719916
      angle_deg: 0.04233763484335235
      error_xyz_mm:
      - 6.359231292663026e-07
      - 1.532517056546112e-05
      - 0.07423043958729636
      far_angle_deg: 1.664766744980659
      standoff_off_axis_mm: 0.10645280950474754
      standoff_height_mm: 70.00952851058085
      approach_off_axis_mm: 0.10645284199412997
      approach_last5_off_axis_mm: 0.001091295289355761
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 203
        align near: 73
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06501849159042948
      angle_deg: 0.04036277800137842
      error_xyz_mm:
      - -0.00047091451085634617
      - 1.4727209965315069e-05
      - 0.06501678453543747
      far_angle_deg: 1.623754824042995
      standoff_off_axis_mm: 0.11032102255067014
      standoff_height_mm: 69.90573364043667
      approach_off_axis_mm: 4.525356017916303
      approach_last5_off_axis_mm: 1.5042577550002385
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 176
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09381775065929267
      angle_deg: 0.047513353685684934
      error_xyz_mm:
      - 3.29124931113256e-05
      - -3.3061050714877638e-06
      - 0.09381774482797312
      far_angle_deg: 3.1685531803421014
      standoff_off_axis_mm: 0.09778344369084374
      standoff_height_mm: 69.83472559495047
      approach_off_axis_mm: 3.3102026322669587
      approach_last5_off_axis_mm: 0.7445207567971937
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135054
  wall_s: 9.76678561099834
  cpu_s: 9.752235793000068
  ticks: 2924
  sim_time_s: 97.43333333333037
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07422003227873163
      angle_deg: 0.13103068896356837
      error_xyz_mm:
      - 8.413802561335615e-07
      - 1.5500594656714384e-05
      - 0.07422003065534
      far_angle_deg: 2.1521797684215658
      standoff_off_axis_mm: 0.3008782321373589
      standoff_height_mm: 70.00940184399246
      approach_off_axis_mm: 0.30087823821230614
      approach_last5_off_axis_mm: 0.001332416198551078
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 100
        locate: 203
        align near: 86
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06431679722728488
      angle_deg: 0.09285948107422601
      error_xyz_mm:
      - -0.000463348238213257
      - 1.4680729911731305e-05
      - 0.0643151265136126
      far_angle_deg: 1.8461532023599747
      standoff_off_axis_mm: 0.11094307659439731
      standoff_height_mm: 69.88888907211253
      approach_off_axis_mm: 4.530885259928721
      approach_last5_off_axis_mm: 1.5012133663546903
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 178
        locate: 273
        align near: 82
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0950006375506808
      angle_deg: 0.05819157368589245
      error_xyz_mm:
      - 3.2585194503553794e-05
      - -3.122143894529472e-06
      - 0.09500063191102015
      far_angle_deg: 3.576892647959547
      standoff_off_axis_mm: 0.1622526387886553
      standoff_height_mm: 69.83156813446466
      approach_off_axis_mm: 3.3329533943217267
      approach_last5_off_axis_mm: 0.7468756899011821
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 282
        locate: 280
        align near: 175
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135105
  wall_s: 10.180722027998854
  cpu_s: 10.156291683000063
  ticks: 2842
  sim_time_s: 94.69999999999719
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06705812343664373
      angle_deg: 0.033862841023302816
      error_xyz_mm:
      - 3.6791790307688643e-06
      - 1.736741198499203e-05
      - 0.06705812108671694
      far_angle_deg: 3.095342060031378
      standoff_off_axis_mm: 0.15806427982322654
      standoff_height_mm: 69.90717558026941
      approach_off_axis_mm: 0.15806430742851246
      approach_last5_off_axis_mm: 0.0011291803287291685
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 129
        locate: 231
        align near: 84
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06515069032518973
      angle_deg: 0.03518895292999744
      error_xyz_mm:
      - -0.0004722449374412463
      - 1.4765027934515729e-05
      - 0.06514897709528356
      far_angle_deg: 1.5820361477043328
      standoff_off_axis_mm: 0.10811207056392141
      standoff_height_mm: 69.90723834934849
      approach_off_axis_mm: 4.525950115815245
      approach_last5_off_axis_mm: 1.504897783089892
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09381133142824134
      angle_deg: 0.047839506981936675
      error_xyz_mm:
      - 3.2902742987062084e-05
      - -3.3064795061932273e-06
      - 0.09381132559992977
      far_angle_deg: 3.171133162169837
      standoff_off_axis_mm: 0.09754891490079937
      standoff_height_mm: 69.83470275573579
      approach_off_axis_mm: 3.3101399146308124
      approach_last5_off_axis_mm: 0.7445087089939281
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135117
  wall_s: 10.796135276999848
  cpu_s: 10.786201706999918
  ticks: 2933
  sim_time_s: 97.73333333333035
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06705584050022219
      angle_deg: 0.07538343148456933
      error_xyz_mm:
      - 3.7373056329670362e-06
      - 1.735012818926407e-05
      - 0.0670558381514752
      far_angle_deg: 3.462690485730951
      standoff_off_axis_mm: 0.15206240293767984
      standoff_height_mm: 69.90715008565175
      approach_off_axis_mm: 0.15206244688626494
      approach_last5_off_axis_mm: 0.001101945694079839
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 147
        locate: 231
        align near: 91
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06460017814317136
      angle_deg: 0.08835026923518845
      error_xyz_mm:
      - -0.0004673026106729594
      - 1.5012153284033047e-05
      - 0.0645984861977027
      far_angle_deg: 1.8175773748277015
      standoff_off_axis_mm: 0.04004606609420176
      standoff_height_mm: 69.90765118357686
      approach_off_axis_mm: 4.514922956623354
      approach_last5_off_axis_mm: 1.5021137202223334
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 82
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09543913648832851
      angle_deg: 0.053733985089783894
      error_xyz_mm:
      - 3.341750607432914e-05
      - -2.9938508845361866e-06
      - 0.09543913059088993
      far_angle_deg: 3.541225710685035
      standoff_off_axis_mm: 0.21373864562556805
      standoff_height_mm: 69.8273663036476
      approach_off_axis_mm: 3.347003511089978
      approach_last5_off_axis_mm: 0.7477830160436936
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 282
        locate: 280
        align near: 104
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135129
  wall_s: 9.944649819997721
  cpu_s: 9.909790251999993
  ticks: 2776
  sim_time_s: 92.49999999999731
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07175289855590208
      angle_deg: 0.035698557236714494
      error_xyz_mm:
      - 8.880398354449426e-07
      - 1.4868061597894666e-05
      - 0.07175289700998633
      far_angle_deg: 2.053785184283033
      standoff_off_axis_mm: 0.15136000859701185
      standoff_height_mm: 69.97540827095557
      approach_off_axis_mm: 0.15136003768473627
      approach_last5_off_axis_mm: 0.0011371188104708147
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 77
        locate: 224
        align near: 76
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06503419402093957
      angle_deg: 0.04042636833006221
      error_xyz_mm:
      - -0.00047110887987855676
      - 1.4777556707201711e-05
      - 0.06503248595894462
      far_angle_deg: 1.6249425186463446
      standoff_off_axis_mm: 0.10473299267070783
      standoff_height_mm: 69.90723583282197
      approach_off_axis_mm: 4.524209814095792
      approach_last5_off_axis_mm: 1.5043189761099123
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 176
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09381133498810662
      angle_deg: 0.04754430650047609
      error_xyz_mm:
      - 3.2894532637328666e-05
      - -3.3040095246406054e-06
      - 0.09381132916276158
      far_angle_deg: 3.168584003738809
      standoff_off_axis_mm: 0.09860335923000121
      standoff_height_mm: 69.83452380416975
      approach_off_axis_mm: 3.3104308904854385
      approach_last5_off_axis_mm: 0.7445109548542396
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135141
  wall_s: 11.362434664999455
  cpu_s: 11.335544524000056
  ticks: 2842
  sim_time_s: 94.69999999999719
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07174850665969089
      angle_deg: 0.07663882934352152
      error_xyz_mm:
      - 7.549152769570355e-07
      - 1.4831235148449196e-05
      - 0.0717485051228266
      far_angle_deg: 2.101990830149325
      standoff_off_axis_mm: 0.13767377490616414
      standoff_height_mm: 69.9753547179183
      approach_off_axis_mm: 0.1376737726779541
      approach_last5_off_axis_mm: 0.0011100890817796441
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 80
        locate: 224
        align near: 84
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06454650731128037
      angle_deg: 0.09453143889238083
      error_xyz_mm:
      - -0.0004654453956618454
      - 1.5036193474315951e-05
      - 0.064544827372778
      far_angle_deg: 1.7179577188834687
      standoff_off_axis_mm: 0.033733602629519
      standoff_height_mm: 69.907350625712
      approach_off_axis_mm: 4.514836305176573
      approach_last5_off_axis_mm: 1.5019459935012203
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 178
        locate: 274
        align near: 81
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09607465810678549
      angle_deg: 0.09698935913600683
      error_xyz_mm:
      - 3.512110208703234e-05
      - -2.861027937228755e-06
      - 0.0960746516447415
      far_angle_deg: 3.538368268961286
      standoff_off_axis_mm: 0.28271434691084135
      standoff_height_mm: 69.82477979139182
      approach_off_axis_mm: 3.3616919653855097
      approach_last5_off_axis_mm: 0.7490387705551894
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 270
        locate: 280
        align near: 106
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135154
  wall_s: 10.731476942997688
  cpu_s: 10.709346413000048
  ticks: 2807
  sim_time_s: 93.53333333333059
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06979344901056277
      angle_deg: 0.05097674443456357
      error_xyz_mm:
      - 5.449649847832916e-06
      - 1.8309545154693296e-05
      - 0.06979344639614737
      far_angle_deg: 3.3606386128512478
      standoff_off_axis_mm: 0.12747607996052793
      standoff_height_mm: 69.94563178596593
      approach_off_axis_mm: 0.12747602277304748
      approach_last5_off_axis_mm: 0.0009975734868001738
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 78
        locate: 244
        align near: 87
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.0650727688333707
      angle_deg: 0.03615190414218465
      error_xyz_mm:
      - -0.00047038456204973045
      - 1.4593182278588301e-05
      - 0.06507106706551014
      far_angle_deg: 1.5873455923245807
      standoff_off_axis_mm: 0.12648101279723548
      standoff_height_mm: 69.9021710182848
      approach_off_axis_mm: 4.5299449951872965
      approach_last5_off_axis_mm: 1.5046447204518623
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09383287858147421
      angle_deg: 0.04766851420289475
      error_xyz_mm:
      - 3.2961190413516306e-05
      - -3.3130506409406735e-06
      - 0.09383287273375629
      far_angle_deg: 3.170458785420235
      standoff_off_axis_mm: 0.09500192291005573
      standoff_height_mm: 69.83534481738697
      approach_off_axis_mm: 3.309430602222086
      approach_last5_off_axis_mm: 0.7445420724266872
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135206
  wall_s: 12.607887860998744
  cpu_s: 12.523237518999963
  ticks: 3016
  sim_time_s: 100.49999999999686
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06979172314548387
      angle_deg: 0.08530752889346126
      error_xyz_mm:
      - 5.585882604464132e-06
      - 1.831449081635128e-05
      - 0.06979172051893556
      far_angle_deg: 3.4424262825113647
      standoff_off_axis_mm: 0.08555139850384433
      standoff_height_mm: 69.9456146750911
      approach_off_axis_mm: 0.08555134195596041
      approach_last5_off_axis_mm: 0.0009919224660494815
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 83
        locate: 244
        align near: 169
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06451697375176592
      angle_deg: 0.0900321059977516
      error_xyz_mm:
      - -0.0004653403763086317
      - 1.486704463360411e-05
      - 0.06451529384100496
      far_angle_deg: 1.8326261467266753
      standoff_off_axis_mm: 0.05395219479814463
      standoff_height_mm: 69.90325535999818
      approach_off_axis_mm: 4.518229723252614
      approach_last5_off_axis_mm: 1.5018300910975744
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 82
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09574970274239386
      angle_deg: 0.08954133043578708
      error_xyz_mm:
      - 3.545526828929724e-05
      - -2.9279723321451456e-06
      - 0.09574969613323958
      far_angle_deg: 3.4612855687246196
      standoff_off_axis_mm: 0.2692227485270453
      standoff_height_mm: 69.82683759702078
      approach_off_axis_mm: 3.3537020456699813
      approach_last5_off_axis_mm: 0.7483643993477489
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 332
        locate: 280
        align near: 110
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135221
  wall_s: 10.347975634002069
  cpu_s: 10.327541014000076
  ticks: 2818
  sim_time_s: 93.89999999999723
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07069489665687893
      angle_deg: 0.04342736747964489
      error_xyz_mm:
      - 3.850705411423405e-06
      - 1.8682918465628973e-05
      - 0.07069489408328877
      far_angle_deg: 2.625991721529288
      standoff_off_axis_mm: 0.17860111543893856
      standoff_height_mm: 69.95818852213827
      approach_off_axis_mm: 0.1786011504608633
      approach_last5_off_axis_mm: 0.001183162319582636
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 214
        align near: 81
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06515923365698928
      angle_deg: 0.03506495428044137
      error_xyz_mm:
      - -0.00047231952919446485
      - 1.4787540763450124e-05
      - 0.06515752010594866
      far_angle_deg: 1.581218866747544
      standoff_off_axis_mm: 0.10628520711631585
      standoff_height_mm: 69.90775699237977
      approach_off_axis_mm: 4.52562354616465
      approach_last5_off_axis_mm: 1.5049338844727713
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09380912362911688
      angle_deg: 0.04785861344547721
      error_xyz_mm:
      - 3.2896835477913555e-05
      - -3.305815631904352e-06
      - 0.09380911780276335
      far_angle_deg: 3.1712159362900167
      standoff_off_axis_mm: 0.09780515030558819
      standoff_height_mm: 69.83463778445835
      approach_off_axis_mm: 3.3102112627264613
      approach_last5_off_axis_mm: 0.7445052786588737
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135233
  wall_s: 9.021070555001643
  cpu_s: 9.012939911999979
  ticks: 2959
  sim_time_s: 98.59999999999697
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07069124531167954
      angle_deg: 0.07217789504448872
      error_xyz_mm:
      - 3.961430479648698e-06
      - 1.869172817237086e-05
      - 0.07069124272950944
      far_angle_deg: 2.582340434805172
      standoff_off_axis_mm: 0.19509425247608905
      standoff_height_mm: 69.95814110278002
      approach_off_axis_mm: 0.19509429591381428
      approach_last5_off_axis_mm: 0.001188416026779059
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 134
        locate: 214
        align near: 86
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.0646123190957259
      angle_deg: 0.08872386938707612
      error_xyz_mm:
      - -0.0004672660566029663
      - 1.5064436922784807e-05
      - 0.06461062772039128
      far_angle_deg: 1.8229148351533506
      standoff_off_axis_mm: 0.03547190496705565
      standoff_height_mm: 69.9089539244123
      approach_off_axis_mm: 4.514008842977131
      approach_last5_off_axis_mm: 1.5021712716965585
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 82
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09179104194501639
      angle_deg: 0.15564377733888193
      error_xyz_mm:
      - 3.387727520021144e-05
      - -3.5864699228227437e-06
      - 0.09179103562341595
      far_angle_deg: 3.4639161938894123
      standoff_off_axis_mm: 0.14388638541836996
      standoff_height_mm: 69.83826171547229
      approach_off_axis_mm: 3.2745504558818928
      approach_last5_off_axis_mm: 0.8537482242953388
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 332
        locate: 280
        align near: 115
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135243
  wall_s: 8.928165078999882
  cpu_s: 8.90577208600007
  ticks: 2765
  sim_time_s: 92.13333333333067
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07804090613665259
      angle_deg: 0.03587050580574629
      error_xyz_mm:
      - 7.494758165194071e-07
      - 1.5648710245841357e-05
      - 0.07804090456411927
      far_angle_deg: 1.4667798498003666
      standoff_off_axis_mm: 0.04307749023430016
      standoff_height_mm: 70.06000533041356
      approach_off_axis_mm: 0.04307754772585006
      approach_last5_off_axis_mm: 0.0009532489168334063
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 105
        locate: 186
        align near: 76
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.0650693879608275
      angle_deg: 0.03614813915810401
      error_xyz_mm:
      - -0.00047135089550920384
      - 1.4596945568712272e-05
      - 0.06506767911074718
      far_angle_deg: 1.5872988034173279
      standoff_off_axis_mm: 0.12716983608488155
      standoff_height_mm: 69.90201304536876
      approach_off_axis_mm: 4.529535617293427
      approach_last5_off_axis_mm: 1.50454938247693
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09383359111501327
      angle_deg: 0.04766383522226176
      error_xyz_mm:
      - 3.296316901924001e-05
      - -3.313269083093928e-06
      - 0.09383358526663699
      far_angle_deg: 3.1704461690431742
      standoff_off_axis_mm: 0.09491451928471202
      standoff_height_mm: 69.83536658930112
      approach_off_axis_mm: 3.3094062771117536
      approach_last5_off_axis_mm: 0.7445431691477105
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135253
  wall_s: 9.476310035999632
  cpu_s: 9.467670763000001
  ticks: 2979
  sim_time_s: 99.2666666666636
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07803629447789123
      angle_deg: 0.07535131597084399
      error_xyz_mm:
      - 8.776233926255372e-07
      - 1.5685930051745345e-05
      - 0.07803629289645642
      far_angle_deg: 1.5141905356979077
      standoff_off_axis_mm: 0.09183970791695689
      standoff_height_mm: 70.05995032506175
      approach_off_axis_mm: 0.09183976973551539
      approach_last5_off_axis_mm: 0.0009905015307414364
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 107
        locate: 186
        align near: 83
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06457246942670682
      angle_deg: 0.08822101444586546
      error_xyz_mm:
      - -0.0004667338758963524
      - 1.4898865785539783e-05
      - 0.06457078089488988
      far_angle_deg: 1.8178254701644863
      standoff_off_axis_mm: 0.05250842969490276
      standoff_height_mm: 69.90396392474082
      approach_off_axis_mm: 4.5179841420633995
      approach_last5_off_axis_mm: 1.5020292365676424
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 82
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0955128652607062
      angle_deg: 0.06450696204513387
      error_xyz_mm:
      - 3.303878099814028e-05
      - -2.99375267331925e-06
      - 0.09551285949957844
      far_angle_deg: 3.4664652843745785
      standoff_off_axis_mm: 0.21076022595847793
      standoff_height_mm: 69.82772442166191
      approach_off_axis_mm: 3.347345318853208
      approach_last5_off_axis_mm: 0.7479337945561423
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 332
        locate: 280
        align near: 193
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135304
  wall_s: 10.27974144199834
  cpu_s: 10.26988867
  ticks: 2841
  sim_time_s: 94.66666666666386
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06842481733794444
      angle_deg: 0.05145455645931529
      error_xyz_mm:
      - 1.3979570212541148e-06
      - 1.805512100361284e-05
      - 0.06842481494157937
      far_angle_deg: 2.450759881423832
      standoff_off_axis_mm: 0.11357406213045186
      standoff_height_mm: 69.92656631590793
      approach_off_axis_mm: 0.11357400418777727
      approach_last5_off_axis_mm: 0.0009502852715644685
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 122
        locate: 237
        align near: 84
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06506840881476592
      angle_deg: 0.03626345905614074
      error_xyz_mm:
      - -0.00047055945742613403
      - 1.4586559842655333e-05
      - 0.06506670566975714
      far_angle_deg: 1.5882901161590617
      standoff_off_axis_mm: 0.12694098672669193
      standoff_height_mm: 69.90203050799067
      approach_off_axis_mm: 4.529892138636753
      approach_last5_off_axis_mm: 1.5046089611924423
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 175
        locate: 274
        align near: 73
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0938334793845625
      angle_deg: 0.04765883636033325
      error_xyz_mm:
      - 3.296269153452158e-05
      - -3.3131912644535078e-06
      - 0.09383347353634974
      far_angle_deg: 3.1703976088000148
      standoff_off_axis_mm: 0.09494884774846898
      standoff_height_mm: 69.83535968019521
      approach_off_axis_mm: 3.3094157697604536
      approach_last5_off_axis_mm: 0.7445430404061473
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 248
        locate: 280
        align near: 83
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 90.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135316
  wall_s: 9.787983431000612
  cpu_s: 9.778929841000036
  ticks: 2930
  sim_time_s: 97.63333333333036
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06842294832271842
      angle_deg: 0.08863584595450238
      error_xyz_mm:
      - 1.859446683738497e-06
      - 1.819065326458258e-05
      - 0.068422945879405
      far_angle_deg: 2.719911041547959
      standoff_off_axis_mm: 0.19308642316519276
      standoff_height_mm: 69.92653245463805
      approach_off_axis_mm: 0.1930863872140494
      approach_last5_off_axis_mm: 0.0011028571644935252
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 140
        locate: 237
        align near: 98
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06442917976731449
      angle_deg: 0.10008251807863983
      error_xyz_mm:
      - -0.0004637846768673626
      - 1.5029665583199403e-05
      - 0.06442750874720815
      far_angle_deg: 1.7699589175857846
      standoff_off_axis_mm: 0.031982438671210686
      standoff_height_mm: 69.90691751536139
      approach_off_axis_mm: 4.513645485192332
      approach_last5_off_axis_mm: 1.5014059496234935
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 178
        locate: 274
        align near: 81
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0956591006436259
      angle_deg: 0.07253085631570112
      error_xyz_mm:
      - 3.476614745068218e-05
      - -2.9372687890827365e-06
      - 0.09565909428086172
      far_angle_deg: 3.5196840846683997
      standoff_off_axis_mm: 0.2537071428834052
      standoff_height_mm: 69.82627611747921
      approach_off_axis_mm: 3.352899392663468
      approach_last5_off_axis_mm: 0.7482054839637199
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 270
        locate: 280
        align near: 107
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135327
  wall_s: 8.589725364003243
  cpu_s: 8.580890796999938
  ticks: 2781
  sim_time_s: 92.66666666666397
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0791508123431
      angle_deg: 0.043523557101417774
      error_xyz_mm:
      - 1.7923805444297614e-06
      - 2.568707124339653e-05
      - 0.07915080815465103
      far_angle_deg: 1.6725299646636635
      standoff_off_axis_mm: 0.05740446734373808
      standoff_height_mm: 70.07658631568165
      approach_off_axis_mm: 0.05842218596734773
      approach_last5_off_axis_mm: 0.0015633090557887407
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 220
        align near: 73
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06417366074721428
      angle_deg: 0.03815369193695064
      error_xyz_mm:
      - -0.0003469012825689788
      - 0.00043095720933195025
      - 0.06417127604374429
      far_angle_deg: 0.20385955574255907
      standoff_off_axis_mm: 0.27897181861510717
      standoff_height_mm: 69.86642741956683
      approach_off_axis_mm: 4.479735341690627
      approach_last5_off_axis_mm: 1.481645268328511
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09013737979240866
      angle_deg: 0.10618329186558342
      error_xyz_mm:
      - 9.713182862469694e-07
      - 2.4457672054722934e-05
      - 0.09013737646903053
      far_angle_deg: 1.395733619507652
      standoff_off_axis_mm: 0.11708438092313046
      standoff_height_mm: 69.79492403490326
      approach_off_axis_mm: 3.6284484768372116
      approach_last5_off_axis_mm: 0.8617840813606881
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135337
  wall_s: 11.00676738400216
  cpu_s: 10.998983847999966
  ticks: 2866
  sim_time_s: 95.49999999999714
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07915024295338538
      angle_deg: 0.05826167589361729
      error_xyz_mm:
      - 1.7791048776416574e-06
      - 2.5638060094479442e-05
      - 0.0791502387810965
      far_angle_deg: 2.186220338740369
      standoff_off_axis_mm: 0.05461856262453789
      standoff_height_mm: 70.07658184028011
      approach_off_axis_mm: 0.054618622957867034
      approach_last5_off_axis_mm: 0.0015409895443476522
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 155
        locate: 220
        align near: 84
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06432699248690521
      angle_deg: 0.061836259640245674
      error_xyz_mm:
      - -0.00034829450919460214
      - 0.00043233738527703736
      - 0.06432459667755808
      far_angle_deg: 0.3172088549885236
      standoff_off_axis_mm: 0.32149990147757157
      standoff_height_mm: 69.86524369984744
      approach_off_axis_mm: 4.483689840257223
      approach_last5_off_axis_mm: 1.4823750660913877
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08878303547991674
      angle_deg: 0.18725220585240313
      error_xyz_mm:
      - 4.374343234303524e-07
      - 2.325765423449866e-05
      - 0.08878303243254493
      far_angle_deg: 1.1280607101767053
      standoff_off_axis_mm: 0.010012354236148059
      standoff_height_mm: 69.80105380606449
      approach_off_axis_mm: 3.595224215958358
      approach_last5_off_axis_mm: 0.8588752361229148
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 75
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135350
  wall_s: 9.157326344000467
  cpu_s: 9.148371494000003
  ticks: 2725
  sim_time_s: 90.79999999999741
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0824019361636407
      angle_deg: 0.041555772078488436
      error_xyz_mm:
      - 1.651750835662824e-06
      - 2.7555184118455145e-05
      - 0.08240193153986297
      far_angle_deg: 1.056850382464501
      standoff_off_axis_mm: 0.04199260145333728
      standoff_height_mm: 70.11777852172372
      approach_off_axis_mm: 0.04199266236307668
      approach_last5_off_axis_mm: 0.0015834179325610455
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 114
        locate: 182
        align near: 73
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 111
    screw2:
      aligned: true
      position_mm: 0.06413200437487121
      angle_deg: 0.03889753528736863
      error_xyz_mm:
      - -0.0003466554173883196
      - 0.00043072118501186196
      - 0.06412962103755859
      far_angle_deg: 0.21505609269137352
      standoff_off_axis_mm: 0.2861499080777059
      standoff_height_mm: 69.86453510641645
      approach_off_axis_mm: 4.48082801919217
      approach_last5_off_axis_mm: 1.4814623589178417
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09015321110672253
      angle_deg: 0.10613065985915353
      error_xyz_mm:
      - 9.662894626671914e-07
      - 2.4455881543872238e-05
      - 0.09015320778446778
      far_angle_deg: 1.3956385351938072
      standoff_off_axis_mm: 0.11580079060379185
      standoff_height_mm: 69.79531531946806
      approach_off_axis_mm: 3.6280858725003857
      approach_last5_off_axis_mm: 0.861811164369003
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135400
  wall_s: 8.83302078700217
  cpu_s: 8.825947244000076
  ticks: 2862
  sim_time_s: 95.36666666666382
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.08239696156695518
      angle_deg: 0.07575037722051019
      error_xyz_mm:
      - 1.6931584241319797e-06
      - 2.754097313584225e-05
      - 0.08239695694680904
      far_angle_deg: 1.0163975817687285
      standoff_off_axis_mm: 0.08299119490652956
      standoff_height_mm: 70.1177227203076
      approach_off_axis_mm: 0.08299125391309492
      approach_last5_off_axis_mm: 0.001577948078192937
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 182
        align near: 80
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 111
    screw2:
      aligned: true
      position_mm: 0.06351681951057218
      angle_deg: 0.08100383638181848
      error_xyz_mm:
      - -0.0003442254778747156
      - 0.0004274406575177636
      - 0.06351444846681176
      far_angle_deg: 0.32477482200901214
      standoff_off_axis_mm: 0.3188060688317918
      standoff_height_mm: 69.86557931407604
      approach_off_axis_mm: 4.470442332084229
      approach_last5_off_axis_mm: 1.4781706499508658
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 255
        locate: 273
        align near: 76
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08919200400750757
      angle_deg: 0.16329706445851333
      error_xyz_mm:
      - 5.613768507828354e-07
      - 2.3581686157569948e-05
      - 0.08919200088833179
      far_angle_deg: 1.2195838683350528
      standoff_off_axis_mm: 0.043691237546027904
      standoff_height_mm: 69.79875701903518
      approach_off_axis_mm: 3.605864324611284
      approach_last5_off_axis_mm: 0.8597587042202185
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135411
  wall_s: 9.288768331000028
  cpu_s: 9.235488453000016
  ticks: 2807
  sim_time_s: 93.53333333333059
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06658261857573802
      angle_deg: 0.06570879702184236
      error_xyz_mm:
      - 9.143218449025881e-07
      - 2.0280967774510827e-05
      - 0.06658261548068367
      far_angle_deg: 1.9471619687402135
      standoff_off_axis_mm: 0.18203357709305415
      standoff_height_mm: 69.90477636382235
      approach_off_axis_mm: 0.18203360802008423
      approach_last5_off_axis_mm: 0.0014865622681823568
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 257
        align near: 74
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06422871735487694
      angle_deg: 0.04088711662746439
      error_xyz_mm:
      - -0.00034747925428746385
      - 0.00043127035566215
      - 0.06422632946931373
      far_angle_deg: 0.24316701774532914
      standoff_off_axis_mm: 0.2563197192327272
      standoff_height_mm: 69.87338569367003
      approach_off_axis_mm: 4.474166215335775
      approach_last5_off_axis_mm: 1.481796867758571
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 166
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09008195866278446
      angle_deg: 0.10632844167339618
      error_xyz_mm:
      - 9.896945130094537e-07
      - 2.4463401913976668e-05
      - 0.09008195533560581
      far_angle_deg: 1.3959416889175191
      standoff_off_axis_mm: 0.12164162331044533
      standoff_height_mm: 69.7935422144703
      approach_off_axis_mm: 3.6297284535392054
      approach_last5_off_axis_mm: 0.861689093744254
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135421
  wall_s: 9.475409323000349
  cpu_s: 9.463750489999939
  ticks: 2945
  sim_time_s: 98.13333333333033
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06658354254885211
      angle_deg: 0.06806329012753401
      error_xyz_mm:
      - 9.539987786411075e-07
      - 2.0135890281380853e-05
      - 0.06658353949731577
      far_angle_deg: 2.088845769256491
      standoff_off_axis_mm: 0.27903125592693123
      standoff_height_mm: 69.90479088194641
      approach_off_axis_mm: 0.2790312985373986
      approach_last5_off_axis_mm: 0.0014927695203643678
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 123
        locate: 257
        align near: 157
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06378932738467831
      angle_deg: 0.07460288189303589
      error_xyz_mm:
      - -0.00034603611561578873
      - 0.0004289650961268876
      - 0.06378694644002536
      far_angle_deg: 0.30944914946547875
      standoff_off_axis_mm: 0.270103797920027
      standoff_height_mm: 69.87814125676958
      approach_off_axis_mm: 4.463031012044371
      approach_last5_off_axis_mm: 1.4793648419814887
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08892055689055077
      angle_deg: 0.17334659538774055
      error_xyz_mm:
      - 5.274069962979411e-07
      - 2.344947881738335e-05
      - 0.08892055379702413
      far_angle_deg: 1.232423495523575
      standoff_off_axis_mm: 0.040646242094163794
      standoff_height_mm: 69.7965428830473
      approach_off_axis_mm: 3.6047316257950732
      approach_last5_off_axis_mm: 0.8592233556456524
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135432
  wall_s: 8.594456399001501
  cpu_s: 8.586096247
  ticks: 2708
  sim_time_s: 90.23333333333078
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07559032059857158
      angle_deg: 0.0339719886415664
      error_xyz_mm:
      - 6.52943867862632e-07
      - 2.3237942386344912e-05
      - 0.07559031702385255
      far_angle_deg: 1.0712640170397307
      standoff_off_axis_mm: 0.13217756261337793
      standoff_height_mm: 70.03000218388047
      approach_off_axis_mm: 0.13217759914907545
      approach_last5_off_axis_mm: 0.001533492292854189
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 80
        locate: 203
        align near: 70
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06423562079760853
      angle_deg: 0.03818984539373861
      error_xyz_mm:
      - -0.0003472756567362012
      - 0.00043131835564480525
      - 0.06423323394745495
      far_angle_deg: 0.20598309985175817
      standoff_off_axis_mm: 0.2641408517663314
      standoff_height_mm: 69.87062739771156
      approach_off_axis_mm: 4.47686138208715
      approach_last5_off_axis_mm: 1.4818924729014173
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09010301815680044
      angle_deg: 0.10628531920503141
      error_xyz_mm:
      - 9.825600955082336e-07
      - 2.446147246359942e-05
      - 0.09010301483100136
      far_angle_deg: 1.3959001763714438
      standoff_off_axis_mm: 0.11990288797263324
      standoff_height_mm: 69.79406903508104
      approach_off_axis_mm: 3.629242199406346
      approach_last5_off_axis_mm: 0.8617252642585013
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135442
  wall_s: 9.475331649002328
  cpu_s: 9.466996010000003
  ticks: 2773
  sim_time_s: 92.39999999999732
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07558211148010217
      angle_deg: 0.09777117608685024
      error_xyz_mm:
      - 5.314828968039365e-07
      - 2.327803477442103e-05
      - 0.07558210789360942
      far_angle_deg: 1.40217346087607
      standoff_off_axis_mm: 0.05990563209725841
      standoff_height_mm: 70.02990559033489
      approach_off_axis_mm: 0.05990560771816681
      approach_last5_off_axis_mm: 0.00148352028135741
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 87
        locate: 203
        align near: 79
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06369467720424854
      angle_deg: 0.06750418631176339
      error_xyz_mm:
      - -0.00034437300394074555
      - 0.00042830033143559376
      - 0.06369230620894228
      far_angle_deg: 0.14774545787820434
      standoff_off_axis_mm: 0.29829225759930034
      standoff_height_mm: 69.8672735023632
      approach_off_axis_mm: 4.471756813277915
      approach_last5_off_axis_mm: 1.479130530267137
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 273
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08880662689007521
      angle_deg: 0.1817161929347334
      error_xyz_mm:
      - 5.08230641571572e-07
      - 2.3352240681617786e-05
      - 0.08880662381831428
      far_angle_deg: 1.1045827381206155
      standoff_off_axis_mm: 0.02277805986214823
      standoff_height_mm: 69.79903910045462
      approach_off_axis_mm: 3.598903922114794
      approach_last5_off_axis_mm: 0.8589534768288691
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 255
        locate: 279
        align near: 75
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135453
  wall_s: 8.312078495000605
  cpu_s: 8.302317377000008
  ticks: 2790
  sim_time_s: 92.96666666666395
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06802783966740732
      angle_deg: 0.045615218637024134
      error_xyz_mm:
      - 2.5426393222005572e-06
      - 2.0631974138041187e-05
      - 0.06802783649118282
      far_angle_deg: 2.2182170100506036
      standoff_off_axis_mm: 0.15715818838296858
      standoff_height_mm: 69.92540959544158
      approach_off_axis_mm: 0.15715820153417676
      approach_last5_off_axis_mm: 0.0015523182784123726
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 125
        locate: 231
        align near: 79
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06425156904200585
      angle_deg: 0.038582948923458746
      error_xyz_mm:
      - -0.00034722112604868016
      - 0.0004313801359145941
      - 0.06424918266427682
      far_angle_deg: 0.21161982175411664
      standoff_off_axis_mm: 0.2592688558526305
      standoff_height_mm: 69.87208883946829
      approach_off_axis_mm: 4.475824506667273
      approach_last5_off_axis_mm: 1.4819599599338642
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09009133754707856
      angle_deg: 0.1063171987084912
      error_xyz_mm:
      - 9.862883416644763e-07
      - 2.446259410504581e-05
      - 0.09009133422050297
      far_angle_deg: 1.3959485396664757
      standoff_off_axis_mm: 0.12084509141303165
      standoff_height_mm: 69.79378072352297
      approach_off_axis_mm: 3.6295072078095507
      approach_last5_off_axis_mm: 0.861705213668512
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135503
  wall_s: 9.384398030997545
  cpu_s: 9.37546246699992
  ticks: 2940
  sim_time_s: 97.96666666666367
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06802455098014804
      angle_deg: 0.07646808389138836
      error_xyz_mm:
      - 2.56088389960496e-06
      - 2.0620191961029377e-05
      - 0.06802454780665812
      far_angle_deg: 2.2927982934062356
      standoff_off_axis_mm: 0.13753762498843913
      standoff_height_mm: 69.92536864003125
      approach_off_axis_mm: 0.1375376514304901
      approach_last5_off_axis_mm: 0.0015314259659758487
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 144
        locate: 231
        align near: 85
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.0636436264813885
      angle_deg: 0.07910321005560807
      error_xyz_mm:
      - -0.00034477392762255477
      - 0.0004281243943324853
      - 0.06364125259722897
      far_angle_deg: 0.31472047138205045
      standoff_off_axis_mm: 0.294060552899119
      standoff_height_mm: 69.87232690660677
      approach_off_axis_mm: 4.46628157318272
      approach_last5_off_axis_mm: 1.4787299661385138
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 255
        locate: 273
        align near: 76
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.089072046496903
      angle_deg: 0.16714968896541485
      error_xyz_mm:
      - 5.5595819503651e-07
      - 2.3534772637390233e-05
      - 0.08907204338596841
      far_angle_deg: 1.2222809666060759
      standoff_off_axis_mm: 0.04378051561587936
      standoff_height_mm: 69.79752881954376
      approach_off_axis_mm: 3.6057773910639948
      approach_last5_off_axis_mm: 0.8595260561547191
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135514
  wall_s: 7.854086445000576
  cpu_s: 7.845740843000044
  ticks: 2722
  sim_time_s: 90.69999999999742
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07331293187605828
      angle_deg: 0.03812835057133668
      error_xyz_mm:
      - 9.143373063125182e-07
      - 2.2607350715020402e-05
      - 0.07331292838466652
      far_angle_deg: 1.3353478700107293
      standoff_off_axis_mm: 0.1580110114036663
      standoff_height_mm: 69.9992074417876
      approach_off_axis_mm: 0.1580110451544515
      approach_last5_off_axis_mm: 0.0015452213444952132
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 72
        locate: 224
        align near: 71
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06426167660734401
      angle_deg: 0.03787218427011751
      error_xyz_mm:
      - -0.00034745104176181485
      - 0.00043146499902491087
      - 0.06425928879247778
      far_angle_deg: 0.2014038883506197
      standoff_off_axis_mm: 0.25915242587245746
      standoff_height_mm: 69.87198674400169
      approach_off_axis_mm: 4.476012121234994
      approach_last5_off_axis_mm: 1.4820025173434044
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0900917517495321
      angle_deg: 0.10632077440679547
      error_xyz_mm:
      - 9.860286809271201e-07
      - 2.4462581968975883e-05
      - 0.09009174842297796
      far_angle_deg: 1.3959624538547124
      standoff_off_axis_mm: 0.12079904808243616
      standoff_height_mm: 69.7937931742907
      approach_off_axis_mm: 3.6294951013224654
      approach_last5_off_axis_mm: 0.8617059295509584
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135523
  wall_s: 8.227370478998637
  cpu_s: 8.219613966999987
  ticks: 2787
  sim_time_s: 92.86666666666396
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07331066368544793
      angle_deg: 0.05902216402566034
      error_xyz_mm:
      - 9.797491884455667e-07
      - 2.2571660622361378e-05
      - 0.07331066020410049
      far_angle_deg: 1.1517256649189862
      standoff_off_axis_mm: 0.21417862236590757
      standoff_height_mm: 69.99917843410253
      approach_off_axis_mm: 0.2141786641661569
      approach_last5_off_axis_mm: 0.001565161791475385
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 72
        locate: 224
        align near: 84
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06444765924053555
      angle_deg: 0.07577402142541306
      error_xyz_mm:
      - -0.0003494325774227036
      - 0.00043324337546124525
      - 0.06444525567204806
      far_angle_deg: 0.3315177442651852
      standoff_off_axis_mm: 0.308167467360441
      standoff_height_mm: 69.87380514610226
      approach_off_axis_mm: 4.477873547817421
      approach_last5_off_axis_mm: 1.4828056244477656
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 74
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08901988124210893
      angle_deg: 0.17365302534462074
      error_xyz_mm:
      - 4.791677383764181e-07
      - 2.3426241966717498e-05
      - 0.0890198781584246
      far_angle_deg: 1.241379745634247
      standoff_off_axis_mm: 0.03164758061978188
      standoff_height_mm: 69.79918367006199
      approach_off_axis_mm: 3.602177598073155
      approach_last5_off_axis_mm: 0.8593932982976132
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135532
  wall_s: 8.318615206000686
  cpu_s: 8.30395188700004
  ticks: 2764
  sim_time_s: 92.09999999999734
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06927578330760584
      angle_deg: 0.04365290319392808
      error_xyz_mm:
      - 4.290519996175135e-06
      - 2.3966542997300166e-05
      - 0.06927577902902726
      far_angle_deg: 2.528252197620576
      standoff_off_axis_mm: 0.12198611144905185
      standoff_height_mm: 69.94291515870893
      approach_off_axis_mm: 0.12198605518981681
      approach_last5_off_axis_mm: 0.0015979551568212709
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 83
        locate: 244
        align near: 82
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06413405137852449
      angle_deg: 0.03896966387793555
      error_xyz_mm:
      - -0.0003460630158542699
      - 0.0004306552700938937
      - 0.06413167175936252
      far_angle_deg: 0.21605238552365835
      standoff_off_axis_mm: 0.28618113664890843
      standoff_height_mm: 69.86453149577748
      approach_off_axis_mm: 4.481067510699672
      approach_last5_off_axis_mm: 1.481511764152323
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09015338561109694
      angle_deg: 0.10612948857896846
      error_xyz_mm:
      - 9.662310276326025e-07
      - 2.4455890780927803e-05
      - 0.09015338228884673
      far_angle_deg: 1.395633370005511
      standoff_off_axis_mm: 0.11578817108156002
      standoff_height_mm: 69.79531935246064
      approach_off_axis_mm: 3.628082475850584
      approach_last5_off_axis_mm: 0.8618114732800924
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135542
  wall_s: 9.128515034000884
  cpu_s: 9.115559103999999
  ticks: 2828
  sim_time_s: 94.23333333333055
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06927182230566395
      angle_deg: 0.08122169552892727
      error_xyz_mm:
      - 4.774964850184915e-06
      - 2.434140616003333e-05
      - 0.0692718178644327
      far_angle_deg: 2.647544992508825
      standoff_off_axis_mm: 0.11843619220523557
      standoff_height_mm: 69.94286064720134
      approach_off_axis_mm: 0.11843615872927026
      approach_last5_off_axis_mm: 0.0017249813557482687
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 85
        locate: 244
        align near: 90
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06404872031454865
      angle_deg: 0.06845787747398771
      error_xyz_mm:
      - -0.000346264828749554
      - 0.0004305873220715739
      - 0.06404633689101757
      far_angle_deg: 0.36872903849638317
      standoff_off_axis_mm: 0.3109593800060992
      standoff_height_mm: 69.8680108972668
      approach_off_axis_mm: 4.476948631663759
      approach_last5_off_axis_mm: 1.4809314765229944
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 76
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08933095876125745
      angle_deg: 0.15410973039394424
      error_xyz_mm:
      - 6.491840167655027e-07
      - 2.3736991280998154e-05
      - 0.08933095560520599
      far_angle_deg: 1.1778155842962499
      standoff_off_axis_mm: 0.05397850016370323
      standoff_height_mm: 69.7984469731983
      approach_off_axis_mm: 3.6088987644063977
      approach_last5_off_axis_mm: 0.8600566510319887
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135552
  wall_s: 8.370369736996508
  cpu_s: 8.35304771799997
  ticks: 2767
  sim_time_s: 92.19999999999733
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0706962834090064
      angle_deg: 0.04693922944286528
      error_xyz_mm:
      - 2.625118895593914e-06
      - 2.2313390758199603e-05
      - 0.07069627983895543
      far_angle_deg: 1.81093679093077
      standoff_off_axis_mm: 0.09956376675499855
      standoff_height_mm: 69.96275635243074
      approach_off_axis_mm: 0.09956380911562444
      approach_last5_off_axis_mm: 0.0015514556209766735
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 215
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06420126799567577
      angle_deg: 0.03869410892325805
      error_xyz_mm:
      - -0.00034729188223536767
      - 0.00043110578458538384
      - 0.06419888120834827
      far_angle_deg: 0.21254226723516853
      standoff_off_axis_mm: 0.27073214026393616
      standoff_height_mm: 69.86887845295915
      approach_off_axis_mm: 4.477838701004231
      approach_last5_off_axis_mm: 1.4817337965276438
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09011777926969601
      angle_deg: 0.106238089955499
      error_xyz_mm:
      - 9.778649427971686e-07
      - 2.4459852220104494e-05
      - 0.09011777594493253
      far_angle_deg: 1.3958175289550019
      standoff_off_axis_mm: 0.11870686849120292
      standoff_height_mm: 69.79443383923352
      approach_off_axis_mm: 3.6289047167007484
      approach_last5_off_axis_mm: 0.8617505408727457
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135602
  wall_s: 9.058140098000877
  cpu_s: 9.044833133999987
  ticks: 2856
  sim_time_s: 95.16666666666383
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07069580194510951
      angle_deg: 0.0699795218389015
      error_xyz_mm:
      - 2.457281539136602e-06
      - 2.217894949296806e-05
      - 0.07069579842337248
      far_angle_deg: 2.3988626418352115
      standoff_off_axis_mm: 0.028465773367353633
      standoff_height_mm: 69.96275578434003
      approach_off_axis_mm: 0.04185661148022354
      approach_last5_off_axis_mm: 0.0014627439433849488
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 148
        locate: 215
        align near: 85
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06331796748444075
      angle_deg: 0.0679070623467195
      error_xyz_mm:
      - -0.00034258472032888676
      - 0.0004257219675807278
      - 0.06331560947251802
      far_angle_deg: 0.2513346834062779
      standoff_off_axis_mm: 0.27333387971771567
      standoff_height_mm: 69.86695300570321
      approach_off_axis_mm: 4.465450704375755
      approach_last5_off_axis_mm: 1.477197723470887
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 183
        locate: 273
        align near: 77
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08867977609667727
      angle_deg: 0.18623270189255295
      error_xyz_mm:
      - 4.942787654726999e-07
      - 2.329220777141927e-05
      - 0.08867977303638952
      far_angle_deg: 1.1239912843273931
      standoff_off_axis_mm: 0.022152356657346464
      standoff_height_mm: 69.79783947335218
      approach_off_axis_mm: 3.598619699703463
      approach_last5_off_axis_mm: 0.8587043900725463
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 75
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-135612
  wall_s: 284.3124087549986
  cpu_s: 12.379633055
  ticks: 2722
  sim_time_s: 90.69999999999742
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07757669531799095
      angle_deg: 0.03638811862253742
      error_xyz_mm:
      - 8.798857606961974e-07
      - 2.559755245101769e-05
      - 0.07757669108985965
      far_angle_deg: 1.105441268168801
      standoff_off_axis_mm: 0.04346698057048562
      standoff_height_mm: 70.0561984919718
      approach_off_axis_mm: 0.04346703914003568
      approach_last5_off_axis_mm: 0.0015268176762852834
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 107
        locate: 186
        align near: 74
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06412800345638718
      angle_deg: 0.03888784125141484
      error_xyz_mm:
      - -0.0003467891425543712
      - 0.00043068633640785947
      - 0.06412561948139484
      far_angle_deg: 0.21518163150177816
      standoff_off_axis_mm: 0.2873651104845959
      standoff_height_mm: 69.86421001091328
      approach_off_axis_mm: 4.480997412910187
      approach_last5_off_axis_mm: 1.481439097965676
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0901560140407026
      angle_deg: 0.1061222439442144
      error_xyz_mm:
      - 9.653726920078043e-07
      - 2.4455575079684877e-05
      - 0.0901560107186441
      far_angle_deg: 1.3956245447606488
      standoff_off_axis_mm: 0.11557141014117954
      standoff_height_mm: 69.79538497671096
      approach_off_axis_mm: 3.628021265664152
      approach_last5_off_axis_mm: 0.8618159620608445
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140142
  wall_s: 331.33023325100294
  cpu_s: 13.191971656999954
  ticks: 2787
  sim_time_s: 92.86666666666396
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07757336290623489
      angle_deg: 0.06466025371248962
      error_xyz_mm:
      - 9.643970315664774e-07
      - 2.5695390888813563e-05
      - 0.07757335864457104
      far_angle_deg: 1.1482882483755397
      standoff_off_axis_mm: 0.07904527606522695
      standoff_height_mm: 70.05615821432954
      approach_off_axis_mm: 0.07904533766052754
      approach_last5_off_axis_mm: 0.0015603833073142886
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 111
        locate: 186
        align near: 83
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06432778483707614
      angle_deg: 0.07655327737532074
      error_xyz_mm:
      - -0.00034878015605954715
      - 0.00043256224562071566
      - 0.06432538491413453
      far_angle_deg: 0.3378041315655648
      standoff_off_axis_mm: 0.3407341012777987
      standoff_height_mm: 69.86490014885182
      approach_off_axis_mm: 4.484163650750734
      approach_last5_off_axis_mm: 1.4823353391195488
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 184
        locate: 273
        align near: 74
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08909508499318917
      angle_deg: 0.1733366033954848
      error_xyz_mm:
      - 4.5670446979784174e-07
      - 2.341945437223103e-05
      - 0.08909508191401017
      far_angle_deg: 1.2393859942925785
      standoff_off_axis_mm: 0.02584084838824288
      standoff_height_mm: 69.80104376479332
      approach_off_axis_mm: 3.6004709944472895
      approach_last5_off_axis_mm: 0.8595234996591737
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140821
  wall_s: 37.74209247699764
  cpu_s: 10.999569930000007
  ticks: 2788
  sim_time_s: 92.89999999999729
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06862755512526687
      angle_deg: 0.05021669907157885
      error_xyz_mm:
      - 1.2573319736475241e-06
      - 2.7043670215221027e-05
      - 0.06862754978527619
      far_angle_deg: 1.7547549206123336
      standoff_off_axis_mm: 0.10388727146088918
      standoff_height_mm: 69.93387082290124
      approach_off_axis_mm: 0.10388721369362465
      approach_last5_off_axis_mm: 0.0017504424987559895
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 117
        locate: 237
        align near: 79
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06412660458836299
      angle_deg: 0.03905401532673615
      error_xyz_mm:
      - -0.0003461589092239592
      - 0.0004306145273886841
      - 0.06412422444888222
      far_angle_deg: 0.21688190043768807
      standoff_off_axis_mm: 0.28769869949427956
      standoff_height_mm: 69.8641296580017
      approach_off_axis_mm: 4.481266914710682
      approach_last5_off_axis_mm: 1.4814721677164995
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 165
        locate: 273
        align near: 69
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09015677790550068
      angle_deg: 0.10611890512766108
      error_xyz_mm:
      - 9.651397476773127e-07
      - 2.4455507912080066e-05
      - 0.09015677458349103
      far_angle_deg: 1.3956155810390092
      standoff_off_axis_mm: 0.11551173265539108
      standoff_height_mm: 69.79540345293003
      approach_off_axis_mm: 3.628004450980167
      approach_last5_off_axis_mm: 0.8618172757395333
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 235
        locate: 279
        align near: 69
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 120.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140859
  wall_s: 8.726685039000586
  cpu_s: 8.633772485999998
  ticks: 2860
  sim_time_s: 95.29999999999715
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06862594131016754
      angle_deg: 0.07441099522986902
      error_xyz_mm:
      - 1.5729091273897211e-06
      - 2.7797288495889916e-05
      - 0.06862593566242481
      far_angle_deg: 2.102974651022616
      standoff_off_axis_mm: 0.11223131352806623
      standoff_height_mm: 69.93384828208409
      approach_off_axis_mm: 0.1122312758742374
      approach_last5_off_axis_mm: 0.0019014727384290948
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 130
        locate: 237
        align near: 87
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06367748546572216
      angle_deg: 0.07014525955750055
      error_xyz_mm:
      - -0.00034419811811403633
      - 0.00042819384846382036
      - 0.06367511549201055
      far_angle_deg: 0.13884532487572468
      standoff_off_axis_mm: 0.29797021075270547
      standoff_height_mm: 69.86817485824066
      approach_off_axis_mm: 4.470726259250768
      approach_last5_off_axis_mm: 1.4790301062582505
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 182
        locate: 273
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.08925453209005002
      angle_deg: 0.15662777983234916
      error_xyz_mm:
      - 6.436538342313725e-07
      - 2.3702773908951258e-05
      - 0.08925452894042962
      far_angle_deg: 1.1845427398182817
      standoff_off_axis_mm: 0.05419444594076699
      standoff_height_mm: 69.79761927342692
      approach_off_axis_mm: 3.6088928312315427
      approach_last5_off_axis_mm: 0.8599083891598344
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 256
        locate: 279
        align near: 76
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140909
  wall_s: 7.8998684430007415
  cpu_s: 7.798486561000004
  ticks: 2752
  sim_time_s: 91.69999999999736
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07983935722845394
      angle_deg: 0.03870769705744655
      error_xyz_mm:
      - 7.899794809418381e-07
      - 2.4877080704754917e-05
      - 0.07983935334883085
      far_angle_deg: 0.8997469463378254
      standoff_off_axis_mm: 0.058179930685023515
      standoff_height_mm: 70.08891342068387
      approach_off_axis_mm: 0.061279189841422055
      approach_last5_off_axis_mm: 0.0018397393372009158
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 130
        locate: 223
        align near: 70
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06660628526022078
      angle_deg: 0.14379851936730345
      error_xyz_mm:
      - -0.00026180043528256647
      - 0.0010020776247401386
      - 0.06659823223728978
      far_angle_deg: 2.1869391575470365
      standoff_off_axis_mm: 0.5967655166470495
      standoff_height_mm: 69.81436549367842
      approach_off_axis_mm: 4.493544649426051
      approach_last5_off_axis_mm: 1.461855345148046
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09347626429475947
      angle_deg: 0.18778778678951363
      error_xyz_mm:
      - 2.2661417460767552e-05
      - 5.834937297777287e-05
      - 0.09347624333655347
      far_angle_deg: 1.6892656460536672
      standoff_off_axis_mm: 0.7043941739010222
      standoff_height_mm: 69.72829231902062
      approach_off_axis_mm: 4.940026388816991
      approach_last5_off_axis_mm: 0.7637645641754183
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 0
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140918
  wall_s: 8.8823434549995
  cpu_s: 8.710569699000075
  ticks: 2806
  sim_time_s: 93.49999999999726
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07978581631512274
      angle_deg: 0.26733048290522204
      error_xyz_mm:
      - 5.443383770398214e-07
      - 2.403912093029703e-05
      - 0.07978581269182428
      far_angle_deg: 1.9512655951321656
      standoff_off_axis_mm: 0.27218474033891804
      standoff_height_mm: 70.08832592405577
      approach_off_axis_mm: 0.2721847177579504
      approach_last5_off_axis_mm: 0.001526717879190204
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 144
        locate: 223
        align near: 83
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.061555828136856554
      angle_deg: 0.19961139020511953
      error_xyz_mm:
      - -0.00023914015685022605
      - 0.000919645336495023
      - 0.061548493418236205
      far_angle_deg: 2.126092897322719
      standoff_off_axis_mm: 0.2631322100086505
      standoff_height_mm: 69.8024445172942
      approach_off_axis_mm: 4.424902348569902
      approach_last5_off_axis_mm: 1.4377615211703243
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 159
        locate: 273
        align near: 85
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.0955313392680274
      angle_deg: 0.25928954714699226
      error_xyz_mm:
      - 2.3024934307613876e-05
      - 5.934133199758662e-05
      - 0.09553131806272575
      far_angle_deg: 2.6951196747218606
      standoff_off_axis_mm: 0.6936597653090847
      standoff_height_mm: 69.74702532658517
      approach_off_axis_mm: 4.944819375550841
      approach_last5_off_axis_mm: 0.7678254380117016
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 278
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140928
  wall_s: 8.564624468999682
  cpu_s: 8.402217938000035
  ticks: 2693
  sim_time_s: 89.7333333333308
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07548024777345516
      angle_deg: 0.0461576012283958
      error_xyz_mm:
      - 6.848576958873309e-07
      - 2.6651171651792538e-05
      - 0.07548024306524326
      far_angle_deg: 0.5459762891252911
      standoff_off_axis_mm: 0.0522333979654675
      standoff_height_mm: 70.03194582440574
      approach_off_axis_mm: 0.05223345810511801
      approach_last5_off_axis_mm: 0.001983154389048982
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 111
        locate: 183
        align near: 70
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06656842194523613
      angle_deg: 0.14339999022373806
      error_xyz_mm:
      - -0.00026172836771820585
      - 0.001001184925556231
      - 0.06656037805846182
      far_angle_deg: 2.1858074822656497
      standoff_off_axis_mm: 0.6047989973282467
      standoff_height_mm: 69.81210460155062
      approach_off_axis_mm: 4.495037805685874
      approach_last5_off_axis_mm: 1.4617246415231941
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09349613430714329
      angle_deg: 0.18788245584385965
      error_xyz_mm:
      - 2.266648073145916e-05
      - 5.836766196409826e-05
      - 0.09349611334074837
      far_angle_deg: 1.6894771436092813
      standoff_off_axis_mm: 0.7023338505784001
      standoff_height_mm: 69.7288378472608
      approach_off_axis_mm: 4.939365061701854
      approach_last5_off_axis_mm: 0.7638033054533094
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 1
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140938
  wall_s: 9.23439652199886
  cpu_s: 9.133810424999979
  ticks: 2737
  sim_time_s: 91.19999999999739
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07547548308697963
      angle_deg: 0.08124740883013305
      error_xyz_mm:
      - 6.526192919409368e-07
      - 2.652674614012085e-05
      - 0.0754754784225895
      far_angle_deg: 0.5552076454378557
      standoff_off_axis_mm: 0.09373951223115887
      standoff_height_mm: 70.03188922199936
      approach_off_axis_mm: 0.09373956905526769
      approach_last5_off_axis_mm: 0.0019584736833945854
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 116
        locate: 183
        align near: 76
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.05596091661959738
      angle_deg: 0.4787951358142891
      error_xyz_mm:
      - -0.00021659467677181965
      - 0.0008365329885364758
      - 0.05595424459512088
      far_angle_deg: 2.115868980955972
      standoff_off_axis_mm: 0.1819457368281027
      standoff_height_mm: 69.82917136615804
      approach_off_axis_mm: 4.305134751263859
      approach_last5_off_axis_mm: 1.4072260477962386
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 273
        align near: 87
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09442247432730674
      angle_deg: 0.246364212312211
      error_xyz_mm:
      - 2.2734205458618817e-05
      - 5.824976980051133e-05
      - 0.09442245362312462
      far_angle_deg: 2.80655981263104
      standoff_off_axis_mm: 0.7813632892722828
      standoff_height_mm: 69.72111699416277
      approach_off_axis_mm: 4.972876325272548
      approach_last5_off_axis_mm: 0.7656129045664293
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 279
        align near: 85
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-140948
  wall_s: 10.777230281997618
  cpu_s: 10.631537757000046
  ticks: 2773
  sim_time_s: 92.39999999999732
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06772971912686107
      angle_deg: 0.054513780755536055
      error_xyz_mm:
      - 9.094061397263431e-07
      - 2.3457839247953416e-05
      - 0.06772971505850478
      far_angle_deg: 1.023479228334307
      standoff_off_axis_mm: 0.3512730602635164
      standoff_height_mm: 69.92377690833789
      approach_off_axis_mm: 0.35127309130085443
      approach_last5_off_axis_mm: 0.001548862501988418
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 256
        align near: 68
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06634000847831266
      angle_deg: 0.14585504519664527
      error_xyz_mm:
      - -0.00025982092984122573
      - 0.0009963100281424886
      - 0.06633201779167308
      far_angle_deg: 2.1931576261012964
      standoff_off_axis_mm: 0.7026931906763999
      standoff_height_mm: 69.78726162878186
      approach_off_axis_mm: 4.51512103841441
      approach_last5_off_axis_mm: 1.4612569190829585
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09373683553358776
      angle_deg: 0.18801199033366903
      error_xyz_mm:
      - 2.275121903494437e-05
      - 5.858136313463547e-05
      - 0.09373681446719218
      far_angle_deg: 1.689699288588766
      standoff_off_axis_mm: 0.676552740092838
      standoff_height_mm: 69.73567358859196
      approach_off_axis_mm: 4.932157872188667
      approach_last5_off_axis_mm: 0.764268374375862
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 2
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141001
  wall_s: 10.109633698000835
  cpu_s: 9.964612188999922
  ticks: 2813
  sim_time_s: 93.73333333333058
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06768762437856017
      angle_deg: 0.2434647419901795
      error_xyz_mm:
      - 8.11890004115412e-07
      - 2.3311683506221925e-05
      - 0.06768762035940767
      far_angle_deg: 1.1499885980868054
      standoff_off_axis_mm: 0.11130501072664915
      standoff_height_mm: 69.9232550036746
      approach_off_axis_mm: 0.1113050462561091
      approach_last5_off_axis_mm: 0.0014707346812239174
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 124
        locate: 256
        align near: 78
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.0617279804199126
      angle_deg: 0.20322977437016052
      error_xyz_mm:
      - -0.00023954272876380855
      - 0.0009212439496835145
      - 0.06172064075807526
      far_angle_deg: 2.1289137591459255
      standoff_off_axis_mm: 0.15945922186252295
      standoff_height_mm: 69.82925505488127
      approach_off_axis_mm: 4.407453123352709
      approach_last5_off_axis_mm: 1.4384904524752908
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 159
        locate: 272
        align near: 85
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09531910015428234
      angle_deg: 0.26028843059370677
      error_xyz_mm:
      - 2.2972241481511446e-05
      - 5.9125650025748655e-05
      - 0.09531907904850812
      far_angle_deg: 2.696026548653441
      standoff_off_axis_mm: 0.7211412487480097
      standoff_height_mm: 69.740192793304
      approach_off_axis_mm: 4.953746283311089
      approach_last5_off_axis_mm: 0.7674040040580906
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 278
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141013
  wall_s: 8.728261360000033
  cpu_s: 8.59861002499997
  ticks: 2677
  sim_time_s: 89.1999999999975
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.0737137450219434
      angle_deg: 0.038701811203946106
      error_xyz_mm:
      - 2.20666038330819e-07
      - 2.5846010970553834e-05
      - 0.07371374049046153
      far_angle_deg: 0.4091227556686212
      standoff_off_axis_mm: 0.09130859292966861
      standoff_height_mm: 70.00741127921646
      approach_off_axis_mm: 0.09130864148172588
      approach_last5_off_axis_mm: 0.0015549160387615607
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 75
        locate: 204
        align near: 69
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.0666417882996042
      angle_deg: 0.14397085920806876
      error_xyz_mm:
      - -0.00026200459467418113
      - 0.0010023948857025289
      - 0.06663373399303651
      far_angle_deg: 2.187429540746956
      standoff_off_axis_mm: 0.5876127723165808
      standoff_height_mm: 69.81689663472059
      approach_off_axis_mm: 4.49225169974704
      approach_last5_off_axis_mm: 1.4620173350467
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09345438854292751
      angle_deg: 0.18772678073566884
      error_xyz_mm:
      - 2.2655826342088403e-05
      - 5.8328835066845386e-05
      - 0.09345436759399206
      far_angle_deg: 1.6891330771859108
      standoff_off_axis_mm: 0.7067551069775906
      standoff_height_mm: 69.72767335491606
      approach_off_axis_mm: 4.940787571757894
      approach_last5_off_axis_mm: 0.7637219022526502
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 3
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141022
  wall_s: 9.370967121998547
  cpu_s: 9.167032995
  ticks: 2718
  sim_time_s: 90.56666666666409
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07371033663127291
      angle_deg: 0.07168856013170069
      error_xyz_mm:
      - 2.0135485101491213e-07
      - 2.5630312421753843e-05
      - 0.07371033217495437
      far_angle_deg: 0.24480387271710485
      standoff_off_axis_mm: 0.1408290766963133
      standoff_height_mm: 70.00737008136528
      approach_off_axis_mm: 0.1408291275141036
      approach_last5_off_axis_mm: 0.0015312575190869644
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 74
        locate: 204
        align near: 77
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.05514994076652768
      angle_deg: 0.5256453106471108
      error_xyz_mm:
      - -0.0002131273630538999
      - 0.0008243054728040988
      - 0.05514336826642108
      far_angle_deg: 2.1134654614407697
      standoff_off_axis_mm: 0.26185683969338647
      standoff_height_mm: 69.83788759181857
      approach_off_axis_mm: 4.283691572499475
      approach_last5_off_axis_mm: 1.5881559834352856
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 161
        locate: 272
        align near: 88
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09440354097563101
      angle_deg: 0.2584888256915855
      error_xyz_mm:
      - 2.274825158110616e-05
      - 5.81725462183158e-05
      - 0.09440352031153054
      far_angle_deg: 2.827149771167939
      standoff_off_axis_mm: 0.8201235078479389
      standoff_height_mm: 69.71424407137006
      approach_off_axis_mm: 4.986014626920916
      approach_last5_off_axis_mm: 0.7655788941583094
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 279
        align near: 85
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141033
  wall_s: 9.598369564999302
  cpu_s: 9.443688209000015
  ticks: 2755
  sim_time_s: 91.79999999999735
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06897653223137629
      angle_deg: 0.04856732554642143
      error_xyz_mm:
      - 1.7375908782923943e-06
      - 2.4995473708600002e-05
      - 0.06897652768060425
      far_angle_deg: 1.192522476137647
      standoff_off_axis_mm: 0.0740093675366625
      standoff_height_mm: 69.94136480317826
      approach_off_axis_mm: 0.0740093536788272
      approach_last5_off_axis_mm: 0.001650203342713102
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 119
        locate: 233
        align near: 74
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06660292447930347
      angle_deg: 0.14266241483184577
      error_xyz_mm:
      - -0.0002616016741967542
      - 0.0010016436725095446
      - 0.06659487835947431
      far_angle_deg: 2.183595136948226
      standoff_off_axis_mm: 0.590043495104214
      standoff_height_mm: 69.81586204146603
      approach_off_axis_mm: 4.492689356066108
      approach_last5_off_axis_mm: 1.4618705595399857
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09346315457593031
      angle_deg: 0.18790286832345793
      error_xyz_mm:
      - 2.2657999807051965e-05
      - 5.833587110259941e-05
      - 0.09346313362404146
      far_angle_deg: 1.6895419420495679
      standoff_off_axis_mm: 0.7062985576151196
      standoff_height_mm: 69.72783198295863
      approach_off_axis_mm: 4.940647234931886
      approach_last5_off_axis_mm: 0.7637390288200331
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 4
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141044
  wall_s: 9.484498633999465
  cpu_s: 9.347332521999988
  ticks: 2787
  sim_time_s: 92.86666666666396
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06897313323954486
      angle_deg: 0.065250628958849
      error_xyz_mm:
      - 1.7605671018827707e-06
      - 2.5023870733775766e-05
      - 0.06897312867766914
      far_angle_deg: 0.813437792736126
      standoff_off_axis_mm: 0.06243807612830574
      standoff_height_mm: 69.94131979428022
      approach_off_axis_mm: 0.06499820474834302
      approach_last5_off_axis_mm: 0.0016524063190729982
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 116
        locate: 233
        align near: 80
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.059795223527578004
      angle_deg: 0.30493799235560476
      error_xyz_mm:
      - -0.0002314628879958036
      - 0.0008923390845652079
      - 0.05978811681766416
      far_angle_deg: 2.113194170286338
      standoff_off_axis_mm: 0.050602924226659345
      standoff_height_mm: 69.82898640963647
      approach_off_axis_mm: 4.374734229716246
      approach_last5_off_axis_mm: 1.428385949506729
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 272
        align near: 86
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09524101756297698
      angle_deg: 0.2794458237952082
      error_xyz_mm:
      - 2.3078853701008484e-05
      - 5.9038974377756404e-05
      - 0.09524099646789352
      far_angle_deg: 2.7475603275407274
      standoff_off_axis_mm: 0.77391124217419
      standoff_height_mm: 69.732219989058
      approach_off_axis_mm: 4.969999679379385
      approach_last5_off_axis_mm: 0.7672513699330222
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 279
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141055
  wall_s: 8.413472770000226
  cpu_s: 8.297130005999975
  ticks: 2687
  sim_time_s: 89.53333333333082
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07677024927023515
      angle_deg: 0.04780680651473667
      error_xyz_mm:
      - 3.165918087688624e-07
      - 2.0968243163110856e-05
      - 0.07677024640605623
      far_angle_deg: 0.4394560590620378
      standoff_off_axis_mm: 0.19664054912100112
      standoff_height_mm: 70.04906754813555
      approach_off_axis_mm: 0.19664058766521464
      approach_last5_off_axis_mm: 0.0016226004114514867
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 65
        locate: 224
        align near: 69
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06672728388730087
      angle_deg: 0.14366446094053395
      error_xyz_mm:
      - -0.00026228842955333675
      - 0.0010039728552939664
      - 0.06671921506029577
      far_angle_deg: 2.1864759288527527
      standoff_off_axis_mm: 0.5600845123078211
      standoff_height_mm: 69.82425754591573
      approach_off_axis_mm: 4.4873493738968255
      approach_last5_off_axis_mm: 1.462326064982712
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09339002884899686
      angle_deg: 0.18764611779360885
      error_xyz_mm:
      - 2.26393960929272e-05
      - 5.8267846043236204e-05
      - 0.09339000792768104
      far_angle_deg: 1.6889762405046924
      standoff_off_axis_mm: 0.7140696701870651
      standoff_height_mm: 69.7257862390453
      approach_off_axis_mm: 4.943146425403376
      approach_last5_off_axis_mm: 0.7635963680059288
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 5
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141105
  wall_s: 9.784037343000819
  cpu_s: 9.612668299999996
  ticks: 2724
  sim_time_s: 90.76666666666408
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07676755154858288
      angle_deg: 0.06121098338560949
      error_xyz_mm:
      - 2.947764414784615e-07
      - 2.0869376626819758e-05
      - 0.07676754871133085
      far_angle_deg: 0.11474900041291249
      standoff_off_axis_mm: 0.20505868970482727
      standoff_height_mm: 70.04903443585383
      approach_off_axis_mm: 0.2050587316094327
      approach_last5_off_axis_mm: 0.0015961855393031436
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 67
        locate: 224
        align near: 75
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.059935788645065984
      angle_deg: 0.30218343123697045
      error_xyz_mm:
      - -0.00023206287687571603
      - 0.0008944385158855539
      - 0.05992866498653626
      far_angle_deg: 2.1158878630236737
      standoff_off_axis_mm: 0.02542324544591764
      standoff_height_mm: 69.83772774260261
      approach_off_axis_mm: 4.37015825304374
      approach_last5_off_axis_mm: 1.4290393826673793
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 272
        align near: 86
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09514859336285063
      angle_deg: 0.2788578723657623
      error_xyz_mm:
      - 2.3032070885165012e-05
      - 5.8970576382932904e-05
      - 0.09514857230102791
      far_angle_deg: 2.746009875208946
      standoff_off_axis_mm: 0.7809845830176891
      standoff_height_mm: 69.73005508367989
      approach_off_axis_mm: 4.97123004190276
      approach_last5_off_axis_mm: 0.7670713121721724
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 279
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141116
  wall_s: 8.300584602999152
  cpu_s: 8.195981863000043
  ticks: 2741
  sim_time_s: 91.33333333333071
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06875932378355877
      angle_deg: 0.03814187325848898
      error_xyz_mm:
      - 2.706440454858239e-06
      - 3.5595771663565756e-05
      - 0.06875931451656925
      far_angle_deg: 1.5289502960177555
      standoff_off_axis_mm: 0.06134539458751539
      standoff_height_mm: 69.93830217098196
      approach_off_axis_mm: 0.0613453388912883
      approach_last5_off_axis_mm: 0.00221963331236673
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 89
        locate: 246
        align near: 76
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06656167080029628
      angle_deg: 0.14296466970869107
      error_xyz_mm:
      - -0.00026141685168568074
      - 0.0010009812346041258
      - 0.06655363038576212
      far_angle_deg: 2.1845020899682623
      standoff_off_axis_mm: 0.6049877099979618
      standoff_height_mm: 69.81190722181933
      approach_off_axis_mm: 4.495325797514355
      approach_last5_off_axis_mm: 1.4617184698411216
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 273
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09349742914840335
      angle_deg: 0.18792417892854782
      error_xyz_mm:
      - 2.266672674977599e-05
      - 5.836860928098986e-05
      - 0.09349740818164776
      far_angle_deg: 1.6895747114777828
      standoff_off_axis_mm: 0.7023155819141172
      standoff_height_mm: 69.72885224795263
      approach_off_axis_mm: 4.939360510141008
      approach_last5_off_axis_mm: 0.7638058423299362
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 6
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141125
  wall_s: 8.911930083999323
  cpu_s: 8.794038652999916
  ticks: 2779
  sim_time_s: 92.59999999999731
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06875610765894624
      angle_deg: 0.06982557825444283
      error_xyz_mm:
      - 2.7668254460877506e-06
      - 3.588093409234716e-05
      - 0.06875609824089679
      far_angle_deg: 1.6647836509922875
      standoff_off_axis_mm: 0.0245897216906226
      standoff_height_mm: 69.93826159202484
      approach_off_axis_mm: 0.039598881203878326
      approach_last5_off_axis_mm: 0.0022493716011610628
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 92
        locate: 246
        align near: 83
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.05976972717126585
      angle_deg: 0.3043844008804076
      error_xyz_mm:
      - -0.00023142375471252308
      - 0.0008920076274847588
      - 0.05976262252918474
      far_angle_deg: 2.1127961540916336
      standoff_off_axis_mm: 0.06296797467532639
      standoff_height_mm: 69.82561177063255
      approach_off_axis_mm: 4.376908455367552
      approach_last5_off_axis_mm: 1.4282769272884188
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 272
        align near: 86
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09526828154894455
      angle_deg: 0.2793263859237318
      error_xyz_mm:
      - 2.3085961970537028e-05
      - 5.906647275821797e-05
      - 0.09526826044113079
      far_angle_deg: 2.7473248071873635
      standoff_off_axis_mm: 0.770352757764128
      standoff_height_mm: 69.73310487337352
      approach_off_axis_mm: 4.968797720326052
      approach_last5_off_axis_mm: 0.7673055889183573
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 279
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141136
  wall_s: 9.151289361001545
  cpu_s: 9.007416800999863
  ticks: 2728
  sim_time_s: 90.8999999999974
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07566249629214378
      angle_deg: 0.044305705826635726
      error_xyz_mm:
      - 1.4739351854586857e-06
      - 2.2915082482199978e-05
      - 0.0756624928077656
      far_angle_deg: 0.705607159283669
      standoff_off_axis_mm: 0.10206698768318573
      standoff_height_mm: 70.03437268875919
      approach_off_axis_mm: 0.10206699396507801
      approach_last5_off_axis_mm: 0.001862182997190625
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 111
        locate: 215
        align near: 73
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06663797367615591
      angle_deg: 0.14282501946804702
      error_xyz_mm:
      - -0.00026170343903686444
      - 0.0010025471598069657
      - 0.06662991780098793
      far_angle_deg: 2.184039530631024
      standoff_off_axis_mm: 0.580994062317925
      standoff_height_mm: 69.81834128473376
      approach_off_axis_mm: 4.490884154427631
      approach_last5_off_axis_mm: 1.4619785925269873
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09344134155924223
      angle_deg: 0.187837176645976
      error_xyz_mm:
      - 2.265241789700667e-05
      - 5.8315471996195356e-05
      - 0.09344132061654875
      far_angle_deg: 1.6893989120180917
      standoff_off_axis_mm: 0.7086432927309915
      standoff_height_mm: 69.72721669321614
      approach_off_axis_mm: 4.941402195070594
      approach_last5_off_axis_mm: 0.763696484749426
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 7
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141147
  wall_s: 9.01623265300077
  cpu_s: 8.885634161000098
  ticks: 2782
  sim_time_s: 92.6999999999973
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07565972210899662
      angle_deg: 0.06259756706032868
      error_xyz_mm:
      - 1.4958867495806771e-06
      - 2.2962166227102898e-05
      - 0.07565971860978493
      far_angle_deg: 0.5646685975038273
      standoff_off_axis_mm: 0.10829375106424215
      standoff_height_mm: 70.03433838799984
      approach_off_axis_mm: 0.1082937705249023
      approach_last5_off_axis_mm: 0.001876512864228108
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 130
        locate: 215
        align near: 79
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06026572803632168
      angle_deg: 0.27916605028315616
      error_xyz_mm:
      - -0.00023336159301834414
      - 0.0008997294460897365
      - 0.06025855959976667
      far_angle_deg: 2.1128537280955864
      standoff_off_axis_mm: 0.06745668712468864
      standoff_height_mm: 69.83166079897363
      approach_off_axis_mm: 4.380438394228567
      approach_last5_off_axis_mm: 1.4308079596587595
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 272
        align near: 86
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09518988502940653
      angle_deg: 0.2739634954306865
      error_xyz_mm:
      - 2.3066005383043375e-05
      - 5.902627455611764e-05
      - 0.09518986393398166
      far_angle_deg: 2.73398623140869
      standoff_off_axis_mm: 0.7626991427338431
      standoff_height_mm: 69.73379469598478
      approach_off_axis_mm: 4.9660305286693305
      approach_last5_off_axis_mm: 0.7671483270753182
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 279
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141157
  wall_s: 8.849483964000683
  cpu_s: 8.701512442999956
  ticks: 2696
  sim_time_s: 89.8333333333308
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07715224181962335
      angle_deg: 0.04709300124106469
      error_xyz_mm:
      - 3.9389658468280686e-07
      - 2.7617072078101046e-05
      - 0.07715223687577577
      far_angle_deg: 0.6410078705412282
      standoff_off_axis_mm: 0.05654891743088335
      standoff_height_mm: 70.05408739569003
      approach_off_axis_mm: 0.056548976780756946
      approach_last5_off_axis_mm: 0.001993971580244403
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 110
        locate: 186
        align near: 71
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06656440554162384
      angle_deg: 0.1433228433929321
      error_xyz_mm:
      - -0.0002617097691199888
      - 0.0010011793008075642
      - 0.06655636132718001
      far_angle_deg: 2.1855827854025405
      standoff_off_axis_mm: 0.6053508613392226
      standoff_height_mm: 69.81193322299865
      approach_off_axis_mm: 4.495053170257954
      approach_last5_off_axis_mm: 1.4617020091074096
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 272
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09349761203490337
      angle_deg: 0.1878952772112994
      error_xyz_mm:
      - 2.266685646645783e-05
      - 5.83689736330939e-05
      - 0.09349759106792987
      far_angle_deg: 1.6895064650920655
      standoff_off_axis_mm: 0.7021992396964888
      standoff_height_mm: 69.72887501730251
      approach_off_axis_mm: 4.939322157285243
      approach_last5_off_axis_mm: 0.7638061871625804
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 8
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141207
  wall_s: 7.826757838000049
  cpu_s: 7.718051330000208
  ticks: 2739
  sim_time_s: 91.26666666666405
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.07714911891302013
      angle_deg: 0.0714654411413049
      error_xyz_mm:
      - 4.0549969071435044e-07
      - 2.774357263035654e-05
      - 0.07714911392352519
      far_angle_deg: 0.713873214343187
      standoff_off_axis_mm: 0.08747031386581748
      standoff_height_mm: 70.05405039843549
      approach_off_axis_mm: 0.08747037486406144
      approach_last5_off_axis_mm: 0.0020223541625783966
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 115
        locate: 186
        align near: 80
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.05977842038913803
      angle_deg: 0.30435073588623934
      error_xyz_mm:
      - -0.00023166190385381924
      - 0.0008922511369036101
      - 0.059771312223269035
      far_angle_deg: 2.1150245888837857
      standoff_off_axis_mm: 0.06057005094313228
      standoff_height_mm: 69.82630102014842
      approach_off_axis_mm: 4.376256178340079
      approach_last5_off_axis_mm: 1.4282930212065723
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 272
        align near: 86
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09526258463091045
      angle_deg: 0.2793062501710906
      error_xyz_mm:
      - 2.3084317490429385e-05
      - 5.9060868103699704e-05
      - 0.09526256352570783
      far_angle_deg: 2.7473322220690117
      standoff_off_axis_mm: 0.7709762865026307
      standoff_height_mm: 69.73293877455775
      approach_off_axis_mm: 4.969009523639614
      approach_last5_off_axis_mm: 0.7672942521515941
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 212
        locate: 279
        align near: 84
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 150.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141216
  wall_s: 9.008252029998403
  cpu_s: 8.85168218800004
  ticks: 2752
  sim_time_s: 91.69999999999736
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06878548771056368
      angle_deg: 0.03005466336284012
      error_xyz_mm:
      - 7.851072041376028e-07
      - 4.684965024637222e-05
      - 0.06878547175148242
      far_angle_deg: 0.9671436930523863
      standoff_off_axis_mm: 0.1248570501601244
      standoff_height_mm: 69.93868811229123
      approach_off_axis_mm: 0.12485699286078263
      approach_last5_off_axis_mm: 0.002859940335335491
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 111
        locate: 237
        align near: 74
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.06655698614116713
      angle_deg: 0.1427296203983886
      error_xyz_mm:
      - -0.0002612002807609315
      - 0.0010010375120046433
      - 0.06654894516450582
      far_angle_deg: 2.183786629207691
      standoff_off_axis_mm: 0.6055439842357969
      standoff_height_mm: 69.81166770776493
      approach_off_axis_mm: 4.4954110347781775
      approach_last5_off_axis_mm: 1.4616960439472337
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 154
        locate: 273
        align near: 75
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09349913626943475
      angle_deg: 0.18794449041609249
      error_xyz_mm:
      - 2.26671035079562e-05
      - 5.8370103701577136e-05
      - 0.0934991153020377
      far_angle_deg: 1.689621872305328
      standoff_off_axis_mm: 0.702177846904294
      standoff_height_mm: 69.72889194792985
      approach_off_axis_mm: 4.939316605715672
      approach_last5_off_axis_mm: 0.763809176207078
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 215
        locate: 278
        align near: 70
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
- seed: 9
  angle_deg: 150.0
  form: energy
  status: succeeded
  reason: ''
  run_dir: results/exp2_truth_detectors/runs/screwdriving-20261212-141227
  wall_s: 8.574925797001924
  cpu_s: 8.474173705000112
  ticks: 2795
  sim_time_s: 93.13333333333061
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.06878256384371281
      angle_deg: 0.07426683747142226
      error_xyz_mm:
      - 6.202906206453918e-07
      - 4.5304460456918605e-05
      - 0.0687825489207512
      far_angle_deg: 1.4390751110943802
      standoff_off_axis_mm: 0.07797010372223599
      standoff_height_mm: 69.9386558830067
      approach_off_axis_mm: 0.07797004238254994
      approach_last5_off_axis_mm: 0.0027077718541992516
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 115
        locate: 237
        align near: 81
        back off: 104
        approach: 107
        turn: 96
        store: 8
        retract: 110
    screw2:
      aligned: true
      position_mm: 0.057160619925528615
      angle_deg: 0.4145835161171177
      error_xyz_mm:
      - -0.00022115006117928715
      - 0.0008545934431793967
      - 0.05715380331148623
      far_angle_deg: 2.111483505271782
      standoff_off_axis_mm: 0.11002982645785324
      standoff_height_mm: 69.82668728245066
      approach_off_axis_mm: 4.328706570608325
      approach_last5_off_axis_mm: 1.413931603744808
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 160
        locate: 273
        align near: 87
        back off: 98
        approach: 101
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.09437267134438712
      angle_deg: 0.23151735474193338
      error_xyz_mm:
      - 2.270107404456212e-05
      - 5.8284939385089274e-05
      - 0.09437265061554001
      far_angle_deg: 2.777522482518748
      standoff_off_axis_mm: 0.742045958921887
      standoff_height_mm: 69.72747015360294
      approach_off_axis_mm: 4.959382136846105
      approach_last5_off_axis_mm: 0.765513311322849
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 213
        locate: 279
        align near: 85
        back off: 102
        approach: 105
        turn: 96
        store: 8
        retract: 110
  screws_driven: 3
