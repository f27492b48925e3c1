rig: rigs/screwcell_rendered.yaml
rig_choice: the task's rig
task: tasks/screwdriving.yaml
settings: []
angles_deg:
- 30.0
- 60.0
- 90.0
- 120.0
- 150.0
forms:
- signed
runs:
- seed: 0
  angle_deg: 30.0
  form: signed
  status: failed
  reason: "turn screw1: axis 1.6\xB0 off screw1 (tolerance 1\xB0)"
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-124259
  wall_s: 141.7910475179997
  cpu_s: 101.34074984600001
  ticks: 726
  sim_time_s: 24.166666666667027
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.1727085629564155
      angle_deg: 1.5954077046045332
      error_xyz_mm:
      - 0.13843053070070255
      - 0.05049422785313595
      - 0.09008645204417576
      far_angle_deg: 3.085099929550088
      standoff_off_axis_mm: 0.6988984709852393
      standoff_height_mm: 66.41034413593471
      approach_off_axis_mm: 23.25723320296746
      approach_last5_off_axis_mm: 23.125568192994834
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 180
        locate: 225
        align near: 83
        back off: 101
        approach: 132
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
  angle_deg: 30.0
  form: signed
  status: failed
  reason: "turn screw1: axis 1.6\xB0 off screw1 (tolerance 1\xB0)"
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-124521
  wall_s: 166.85684118800054
  cpu_s: 82.51707238700001
  ticks: 586
  sim_time_s: 19.500000000000128
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.2928037323104697
      angle_deg: 1.589811260747212
      error_xyz_mm:
      - 0.24497198465496695
      - 0.01589580111186706
      - 0.1595934707190736
      far_angle_deg: 1.5219158808652242
      standoff_off_axis_mm: 1.7421700478379367
      standoff_height_mm: 66.86573605128385
      approach_off_axis_mm: 5.476177311095456
      approach_last5_off_axis_mm: 1.5424198223191157
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 119
        locate: 184
        align near: 78
        back off: 99
        approach: 101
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
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-124809
  wall_s: 867.5664768749994
  cpu_s: 381.501874748
  ticks: 2886
  sim_time_s: 96.16666666666377
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.34149621690848664
      angle_deg: 0.5823960091923874
      error_xyz_mm:
      - 0.15992672530308027
      - -0.0908574845789758
      - -0.2877290847179381
      far_angle_deg: 3.0208018269758448
      standoff_off_axis_mm: 0.8683718763198692
      standoff_height_mm: 68.18042509108989
      approach_off_axis_mm: 1.3365725817548306
      approach_last5_off_axis_mm: 0.5746014016464932
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 133
        locate: 225
        align near: 80
        back off: 105
        approach: 102
        turn: 96
        store: 8
        retract: 108
    screw2:
      aligned: true
      position_mm: 0.4841459365901011
      angle_deg: 0.5270254372409366
      error_xyz_mm:
      - 0.12497032250109896
      - -0.2252885700523919
      - -0.40990824170102513
      far_angle_deg: 2.978283501283034
      standoff_off_axis_mm: 0.48683415813304726
      standoff_height_mm: 68.31781548804194
      approach_off_axis_mm: 11.495030036903307
      approach_last5_off_axis_mm: 7.710781246439349
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 190
        locate: 282
        align near: 81
        back off: 96
        approach: 103
        turn: 96
        store: 8
        retract: 105
    screw3:
      aligned: true
      position_mm: 0.1478362633457174
      angle_deg: 0.42795079417071247
      error_xyz_mm:
      - 0.1411711608125188
      - -0.03962613221290212
      - -0.018868856900084552
      far_angle_deg: 4.6801707663931635
      standoff_off_axis_mm: 0.7891827445733531
      standoff_height_mm: 66.60789334561822
      approach_off_axis_mm: 15.722208786299538
      approach_last5_off_axis_mm: 3.438636096882188
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 264
        locate: 286
        align near: 93
        back off: 98
        approach: 105
        turn: 96
        store: 8
        retract: 106
  screws_driven: 3
- seed: 1
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-130237
  wall_s: 704.7840348979989
  cpu_s: 381.37309707200006
  ticks: 2819
  sim_time_s: 93.93333333333057
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.15228425641984855
      angle_deg: 0.5409001500145698
      error_xyz_mm:
      - 0.11699457156510107
      - -0.07866481806507863
      - 0.05757266171050901
      far_angle_deg: 1.8007139377790686
      standoff_off_axis_mm: 0.6477164322590574
      standoff_height_mm: 67.69807760660655
      approach_off_axis_mm: 1.8807886321375347
      approach_last5_off_axis_mm: 0.5413795213626578
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 184
        align near: 77
        back off: 101
        approach: 103
        turn: 96
        store: 8
        retract: 107
    screw2:
      aligned: true
      position_mm: 0.31297950935708924
      angle_deg: 0.5292792261450279
      error_xyz_mm:
      - 0.28929280016677694
      - 0.05501450485124337
      - 0.10601534466784557
      far_angle_deg: 2.915215742565722
      standoff_off_axis_mm: 1.3008079035034288
      standoff_height_mm: 68.26321629318262
      approach_off_axis_mm: 9.087576621585347
      approach_last5_off_axis_mm: 3.632494435013072
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 189
        locate: 283
        align near: 80
        back off: 96
        approach: 108
        turn: 96
        store: 8
        retract: 102
    screw3:
      aligned: true
      position_mm: 0.05650185720123346
      angle_deg: 0.42540388912125143
      error_xyz_mm:
      - 0.024757334094033467
      - 0.0010923453585505172
      - -0.05077736757023388
      far_angle_deg: 4.729674465735409
      standoff_off_axis_mm: 0.9188890242721306
      standoff_height_mm: 66.75430573275938
      approach_off_axis_mm: 11.790068103455818
      approach_last5_off_axis_mm: 7.509851122740746
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 264
        locate: 284
        align near: 93
        back off: 98
        approach: 102
        turn: 96
        store: 8
        retract: 106
  screws_driven: 3
- seed: 2
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-135615
  wall_s: 423.1264434959994
  cpu_s: 399.434817467
  ticks: 2913
  sim_time_s: 97.06666666666372
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.3293408736178253
      angle_deg: 0.6178496498367938
      error_xyz_mm:
      - -0.07441768070020771
      - -0.048140906940162154
      - -0.31719059398653826
      far_angle_deg: 3.8260861462755784
      standoff_off_axis_mm: 1.9046622592726004
      standoff_height_mm: 67.70361604595749
      approach_off_axis_mm: 19.13923214821861
      approach_last5_off_axis_mm: 7.355041851906194
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 118
        locate: 261
        align near: 86
        back off: 101
        approach: 111
        turn: 96
        store: 8
        retract: 107
    screw2:
      aligned: true
      position_mm: 0.34308550206571004
      angle_deg: 0.5277424264342826
      error_xyz_mm:
      - 0.3154451366719968
      - -0.013204906809313854
      - 0.13426711404444092
      far_angle_deg: 2.991160314034663
      standoff_off_axis_mm: 0.6849412790401903
      standoff_height_mm: 68.42082367084821
      approach_off_axis_mm: 10.219467254694946
      approach_last5_off_axis_mm: 5.331474945225685
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 191
        locate: 283
        align near: 81
        back off: 96
        approach: 101
        turn: 96
        store: 8
        retract: 107
    screw3:
      aligned: true
      position_mm: 0.17957522094927514
      angle_deg: 0.4312433023898461
      error_xyz_mm:
      - -0.10374692119467
      - 0.058435011479105015
      - -0.13442167144863504
      far_angle_deg: 4.718475223382312
      standoff_off_axis_mm: 0.8152771874431315
      standoff_height_mm: 67.71832570837093
      approach_off_axis_mm: 2.2007190223646425
      approach_last5_off_axis_mm: 1.3070159996608408
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 264
        locate: 281
        align near: 93
        back off: 99
        approach: 102
        turn: 96
        store: 8
        retract: 107
  screws_driven: 3
- seed: 3
  angle_deg: 60.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-140319
  wall_s: 388.5201354810015
  cpu_s: 378.63202056299997
  ticks: 2831
  sim_time_s: 94.33333333333054
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.20542897411451327
      angle_deg: 0.6006343055616588
      error_xyz_mm:
      - 0.1669553514987001
      - -0.10655299221151893
      - -0.05452920192391275
      far_angle_deg: 2.576166262985417
      standoff_off_axis_mm: 0.7249140667960604
      standoff_height_mm: 67.90962881007141
      approach_off_axis_mm: 1.035792021182958
      approach_last5_off_axis_mm: 0.403520514330752
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 92
        locate: 207
        align near: 77
        back off: 101
        approach: 104
        turn: 96
        store: 8
        retract: 107
    screw2:
      aligned: true
      position_mm: 0.3337729285403296
      angle_deg: 0.5225140471299144
      error_xyz_mm:
      - 0.30503097990663264
      - 0.04058704088263454
      - 0.12927939215504836
      far_angle_deg: 2.9829920358631976
      standoff_off_axis_mm: 1.1449164014481696
      standoff_height_mm: 68.8909568935763
      approach_off_axis_mm: 10.541163731692299
      approach_last5_off_axis_mm: 1.3464620042263535
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 191
        locate: 284
        align near: 81
        back off: 96
        approach: 114
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.1421057638182437
      angle_deg: 0.42524313813470327
      error_xyz_mm:
      - 0.13442179630965256
      - -0.04551299231263073
      - 0.0073072784265519886
      far_angle_deg: 4.70673284773334
      standoff_off_axis_mm: 0.8191924412159117
      standoff_height_mm: 66.88231083903912
      approach_off_axis_mm: 19.230405117371088
      approach_last5_off_axis_mm: 4.1616211516018184
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 264
        locate: 281
        align near: 93
        back off: 98
        approach: 107
        turn: 96
        store: 8
        retract: 107
  screws_driven: 3
- seed: 0
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-131424
  wall_s: 764.7109052720007
  cpu_s: 395.7294367249999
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
- seed: 1
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-132710
  wall_s: 440.0047305070002
  cpu_s: 358.4448717770001
  ticks: 2901
  sim_time_s: 96.66666666666374
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.11647510618802592
      angle_deg: 0.3789486419959927
      error_xyz_mm:
      - 0.08359748723580651
      - -0.07095100260811193
      - 0.039292056681659915
      far_angle_deg: 1.7525827512687355
      standoff_off_axis_mm: 0.7370513165947365
      standoff_height_mm: 68.74439720636755
      approach_off_axis_mm: 10.987826520045566
      approach_last5_off_axis_mm: 2.0887383414652394
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 120
        locate: 185
        align near: 75
        back off: 102
        approach: 107
        turn: 96
        store: 8
        retract: 120
    screw2:
      aligned: true
      position_mm: 0.1836652493311268
      angle_deg: 0.17810800011480174
      error_xyz_mm:
      - 0.11503843182174478
      - -0.009933847939059604
      - -0.14282997472863457
      far_angle_deg: 1.7562494245799052
      standoff_off_axis_mm: 0.5887103386655214
      standoff_height_mm: 68.97778655392706
      approach_off_axis_mm: 7.041556058263313
      approach_last5_off_axis_mm: 5.335120535268625
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 276
        align near: 73
        back off: 214
        approach: 101
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.13475548461198544
      angle_deg: 0.12407126969044036
      error_xyz_mm:
      - 0.001043589497044195
      - 0.029277862518057418
      - -0.13153234704948602
      far_angle_deg: 3.2534419995357466
      standoff_off_axis_mm: 0.49703600575036805
      standoff_height_mm: 67.95061441829007
      approach_off_axis_mm: 7.691216463301342
      approach_last5_off_axis_mm: 3.0345179928590644
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 250
        locate: 283
        align near: 83
        back off: 99
        approach: 101
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
- seed: 2
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-140949
  wall_s: 345.29239610100194
  cpu_s: 350.4140858919999
  ticks: 2874
  sim_time_s: 95.7666666666638
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.2436431833287546
      angle_deg: 0.4028692638741994
      error_xyz_mm:
      - 0.014477093692789822
      - -0.1724716640021171
      - 0.17148160151199932
      far_angle_deg: 2.5295214975334477
      standoff_off_axis_mm: 1.1524194038857576
      standoff_height_mm: 68.52581352279896
      approach_off_axis_mm: 16.875580712544206
      approach_last5_off_axis_mm: 3.699736485426235
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 123
        locate: 269
        align near: 81
        back off: 103
        approach: 110
        turn: 96
        store: 8
        retract: 112
    screw2:
      aligned: true
      position_mm: 0.08881090042928826
      angle_deg: 0.17687685807384002
      error_xyz_mm:
      - 0.015808694952397673
      - -0.05331745203774574
      - -0.06924384815393836
      far_angle_deg: 1.7005992334798505
      standoff_off_axis_mm: 0.7726261198759892
      standoff_height_mm: 69.32138888665128
      approach_off_axis_mm: 5.241733896948096
      approach_last5_off_axis_mm: 2.695283966919109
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
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.13923130318096302
      angle_deg: 0.13053971063852526
      error_xyz_mm:
      - 0.034721417352784556
      - -0.011423345763681425
      - -0.13434763166519303
      far_angle_deg: 3.258395919211345
      standoff_off_axis_mm: 1.0437837192680748
      standoff_height_mm: 68.29172484365183
      approach_off_axis_mm: 11.454103198188127
      approach_last5_off_axis_mm: 6.820182762413168
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 250
        locate: 282
        align near: 83
        back off: 100
        approach: 105
        turn: 96
        store: 8
        retract: 107
  screws_driven: 3
- seed: 3
  angle_deg: 90.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-141535
  wall_s: 353.4532527500014
  cpu_s: 362.554273855
  ticks: 2910
  sim_time_s: 96.96666666666373
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.09417196907585598
      angle_deg: 0.30359913984369163
      error_xyz_mm:
      - -0.011561593128590175
      - -0.06788965374218492
      - -0.06423148946365131
      far_angle_deg: 1.7328622231086412
      standoff_off_axis_mm: 0.9995128379318982
      standoff_height_mm: 67.88527208557431
      approach_off_axis_mm: 10.428468901200924
      approach_last5_off_axis_mm: 7.4939956413671975
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 215
        align near: 73
        back off: 118
        approach: 109
        turn: 96
        store: 8
        retract: 109
    screw2:
      aligned: true
      position_mm: 0.10348610041029985
      angle_deg: 0.1689558584985766
      error_xyz_mm:
      - 0.03359925912923245
      - -0.05085235523879561
      - -0.08363313177661524
      far_angle_deg: 1.7090715936682257
      standoff_off_axis_mm: 0.87277703701626
      standoff_height_mm: 68.84318309433446
      approach_off_axis_mm: 6.066887534354656
      approach_last5_off_axis_mm: 4.671256566284715
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 177
        locate: 274
        align near: 73
        back off: 219
        approach: 102
        turn: 96
        store: 8
        retract: 104
    screw3:
      aligned: true
      position_mm: 0.3205974553554242
      angle_deg: 0.1297871248382102
      error_xyz_mm:
      - -0.07307755707927299
      - -0.10085632095733388
      - -0.2954156420277201
      far_angle_deg: 3.2620471863030116
      standoff_off_axis_mm: 0.24318641423745516
      standoff_height_mm: 68.49618690098806
      approach_off_axis_mm: 2.3327500962752374
      approach_last5_off_axis_mm: 1.319253874474416
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 250
        locate: 284
        align near: 83
        back off: 100
        approach: 104
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
- seed: 0
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-133431
  wall_s: 451.55272631499975
  cpu_s: 351.28713248500003
  ticks: 2862
  sim_time_s: 95.36666666666382
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.3240161959967802
      angle_deg: 0.5095605842537242
      error_xyz_mm:
      - -0.1316156352083908
      - 0.2849682269938114
      - -0.08035502125517269
      far_angle_deg: 2.0935098562343537
      standoff_off_axis_mm: 1.0027064629974016
      standoff_height_mm: 68.72042883034803
      approach_off_axis_mm: 12.015729703521668
      approach_last5_off_axis_mm: 11.95210202798965
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 131
        locate: 234
        align near: 79
        back off: 103
        approach: 135
        turn: 96
        store: 8
        retract: 111
    screw2:
      aligned: true
      position_mm: 0.035840681236888314
      angle_deg: 0.16407890731325017
      error_xyz_mm:
      - 0.03549309161678593
      - -0.0049172189011699174
      - -0.0007847530086948495
      far_angle_deg: 0.3354920222674182
      standoff_off_axis_mm: 1.268162615277871
      standoff_height_mm: 69.8608071404116
      approach_off_axis_mm: 9.597153726212083
      approach_last5_off_axis_mm: 2.321160977860169
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 169
        locate: 274
        align near: 69
        back off: 101
        approach: 102
        turn: 96
        store: 8
        retract: 106
    screw3:
      aligned: true
      position_mm: 0.1916861894655325
      angle_deg: 0.6320797240563522
      error_xyz_mm:
      - -0.015688749617424946
      - -0.10270302248204644
      - -0.16108863256080497
      far_angle_deg: 1.8294763489462844
      standoff_off_axis_mm: 2.676670737573523
      standoff_height_mm: 68.17543592646784
      approach_off_axis_mm: 9.734340021473104
      approach_last5_off_axis_mm: 6.736939268316416
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 241
        locate: 296
        align near: 69
        back off: 104
        approach: 106
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
- seed: 1
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-134204
  wall_s: 371.3211924719981
  cpu_s: 361.6082337779999
  ticks: 2897
  sim_time_s: 96.53333333333042
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.18249624572706338
      angle_deg: 0.5263697776427173
      error_xyz_mm:
      - 0.06538753970301059
      - -0.16567389311073555
      - 0.03976820963524119
      far_angle_deg: 1.3870174764130379
      standoff_off_axis_mm: 1.372159858766076
      standoff_height_mm: 69.57118404932797
      approach_off_axis_mm: 33.41814024661783
      approach_last5_off_axis_mm: 24.04187955775793
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 116
        locate: 189
        align near: 75
        back off: 105
        approach: 140
        turn: 96
        store: 8
        retract: 111
    screw2:
      aligned: true
      position_mm: 0.0560835567776083
      angle_deg: 0.158452584774788
      error_xyz_mm:
      - 0.05496426380204866
      - -0.0004753059600943743
      - -0.011138632311478602
      far_angle_deg: 0.3441737253127375
      standoff_off_axis_mm: 1.318146945999071
      standoff_height_mm: 69.30471980717772
      approach_off_axis_mm: 4.601214932947289
      approach_last5_off_axis_mm: 2.1457477821846855
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 169
        locate: 277
        align near: 69
        back off: 97
        approach: 99
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.266998075813757
      angle_deg: 0.6933993243239668
      error_xyz_mm:
      - -0.027426648843857038
      - -0.08738929147736485
      - -0.25079645762356506
      far_angle_deg: 1.845846073724754
      standoff_off_axis_mm: 1.2154689721206262
      standoff_height_mm: 69.1506858093335
      approach_off_axis_mm: 2.8778120657074733
      approach_last5_off_axis_mm: 1.0067638354184039
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 241
        locate: 283
        align near: 68
        back off: 219
        approach: 103
        turn: 96
        store: 8
        retract: 109
  screws_driven: 3
- seed: 2
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: /tmp/img120b/runs/screwdriving-20261212-135615
  wall_s: 394.37870753699826
  cpu_s: 371.77661011600003
  ticks: 2917
  sim_time_s: 97.19999999999705
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.2453340851753745
      angle_deg: 0.5596324628898016
      error_xyz_mm:
      - 0.06483156658043754
      - -0.17115631157486177
      - -0.16337441149596543
      far_angle_deg: 2.5318667716368717
      standoff_off_axis_mm: 0.9911151567499652
      standoff_height_mm: 68.47359368267831
      approach_off_axis_mm: 9.732841187479357
      approach_last5_off_axis_mm: 4.789713038341053
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 117
        locate: 266
        align near: 148
        back off: 102
        approach: 129
        turn: 96
        store: 8
        retract: 115
    screw2:
      aligned: true
      position_mm: 0.13565712664066762
      angle_deg: 0.16792074002573673
      error_xyz_mm:
      - 0.09368961340624082
      - -0.09806854204566662
      - -0.002770091916993067
      far_angle_deg: 0.31978944684503186
      standoff_off_axis_mm: 1.135537830346613
      standoff_height_mm: 69.31749468915837
      approach_off_axis_mm: 3.867968577185296
      approach_last5_off_axis_mm: 1.6342326341415998
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 169
        locate: 276
        align near: 69
        back off: 97
        approach: 99
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.08895280823315434
      angle_deg: 0.7086727691534643
      error_xyz_mm:
      - -0.02613405074566799
      - -0.036545664167569214
      - -0.07677257267239668
      far_angle_deg: 1.8304309222980848
      standoff_off_axis_mm: 1.5700549202447316
      standoff_height_mm: 69.2175489509712
      approach_off_axis_mm: 1.9941509651159939
      approach_last5_off_axis_mm: 0.6103087471146058
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 241
        locate: 282
        align near: 68
        back off: 101
        approach: 103
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
- seed: 3
  angle_deg: 120.0
  form: signed
  status: succeeded
  reason: ''
  run_dir: /tmp/img120b/runs/screwdriving-20261212-140251
  wall_s: 355.1918178399974
  cpu_s: 345.764593977
  ticks: 2776
  sim_time_s: 92.49999999999731
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.3121142610087224
      angle_deg: 0.2837047594018496
      error_xyz_mm:
      - -0.10891742206410981
      - 0.2808105155386045
      - -0.08183985251008608
      far_angle_deg: 1.6069285087573153
      standoff_off_axis_mm: 0.6529283393108636
      standoff_height_mm: 69.32576902942895
      approach_off_axis_mm: 4.311458988516458
      approach_last5_off_axis_mm: 3.6273027475812745
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 84
        locate: 220
        align near: 77
        back off: 104
        approach: 109
        turn: 96
        store: 8
        retract: 126
    screw2:
      aligned: true
      position_mm: 0.10623884342112587
      angle_deg: 0.1651856580648463
      error_xyz_mm:
      - 0.05941207564399065
      - 0.029763500684993005
      - -0.08289168321433493
      far_angle_deg: 0.3634917061726686
      standoff_off_axis_mm: 1.4473955074097429
      standoff_height_mm: 69.23958620180451
      approach_off_axis_mm: 4.106229534505899
      approach_last5_off_axis_mm: 1.9035246102503804
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 168
        locate: 282
        align near: 69
        back off: 97
        approach: 102
        turn: 96
        store: 8
        retract: 103
    screw3:
      aligned: true
      position_mm: 0.19422338935830652
      angle_deg: 0.6813175504402178
      error_xyz_mm:
      - -0.017683349547610305
      - -0.02288864042883887
      - -0.19205763265729558
      far_angle_deg: 1.8515843511758154
      standoff_off_axis_mm: 1.208606377717176
      standoff_height_mm: 68.54339164335288
      approach_off_axis_mm: 8.876340998549864
      approach_last5_off_axis_mm: 7.923330771788766
      driven: true
      depth_mm: 4.5
      ticks:
        detect: 4
        align far: 241
        locate: 281
        align near: 68
        back off: 103
        approach: 110
        turn: 96
        store: 8
        retract: 108
  screws_driven: 3
- seed: 0
  angle_deg: 150.0
  form: signed
  status: failed
  reason: 'turn screw1: tip 0.7 mm from screw1 head (tolerance 0.5 mm)'
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-134816
  wall_s: 78.86859230199843
  cpu_s: 78.89438905399993
  ticks: 663
  sim_time_s: 22.066666666666922
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.6656676745968747
      angle_deg: 1.2388769676310372
      error_xyz_mm:
      - -0.17353783426506197
      - 0.6347259175161497
      - -0.1006035919591568
      far_angle_deg: 0.5770009352354524
      standoff_off_axis_mm: 0.49192943539318845
      standoff_height_mm: 70.46282164396027
      approach_off_axis_mm: 27.093949892393244
      approach_last5_off_axis_mm: 2.4049857066287768
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 139
        locate: 229
        align near: 73
        back off: 104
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
- seed: 1
  angle_deg: 150.0
  form: signed
  status: failed
  reason: "turn screw1: axis 1.02\xB0 off screw1 (tolerance 1\xB0)"
  run_dir: results/exp2_image_detectors/runs/screwdriving-20261212-134936
  wall_s: 77.22147302300073
  cpu_s: 76.96563736799999
  ticks: 603
  sim_time_s: 20.066666666666823
  image_size:
  - 640
  - 480
  screws:
    screw1:
      aligned: true
      position_mm: 0.2742897925195758
      angle_deg: 1.0235409874821866
      error_xyz_mm:
      - 0.001938301795348707
      - 0.2637411451913607
      - -0.07531096599919351
      far_angle_deg: 0.742639612841885
      standoff_off_axis_mm: 3.8605935044003568
      standoff_height_mm: 69.50286781945752
      approach_off_axis_mm: 9.922029745386256
      approach_last5_off_axis_mm: 3.482007765782547
      driven: false
      depth_mm: 0.0
      ticks:
        detect: 4
        align far: 114
        locate: 187
        align near: 71
        back off: 112
        approach: 114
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
