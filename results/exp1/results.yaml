- seed: 10000
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-100712
  wall_s: 72.7011164279993
  ticks: 576
  errors_mm:
    home:
    - 0.004659414008645399
    - -0.008631537792422024
    - -0.0003237090755756071
    blade:
    - 0.005699901791511365
    - 0.011542584846989485
    - -0.011932927305479098
    tray:
    - .nan
    - .nan
    - 0.01852670104617937
  bumped: false
- seed: 10001
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-100825
  wall_s: 96.37331788399933
  ticks: 613
  errors_mm:
    home:
    - 0.005590559700569429
    - -0.007364845119518577
    - 0.009200439060303324
    blade:
    - 0.006145879870444333
    - 0.009856010302311915
    - -0.007393294141525984
    tray:
    - .nan
    - .nan
    - 0.02592099744904044
  bumped: false
- seed: 10002
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101001
  wall_s: 85.488474107
  ticks: 606
  errors_mm:
    home:
    - 0.005810034664602426
    - -0.006885223175504507
    - -0.008126514918811154
    blade:
    - 0.003661800628204219
    - 0.0114008715053169
    - -0.010960729513881233
    tray:
    - .nan
    - .nan
    - -0.0037364735773953725
  bumped: false
- seed: 10003
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101127
  wall_s: 67.00090525199994
  ticks: 581
  errors_mm:
    home:
    - 0.005525450131754042
    - -0.008489473541194456
    - -0.008526777529579704
    blade:
    - -0.001820384504400863
    - 0.013092126762316183
    - -0.013718623199947615
    tray:
    - .nan
    - .nan
    - 0.010941097846094636
  bumped: false
- seed: 10004
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101234
  wall_s: 75.9568124080015
  ticks: 576
  errors_mm:
    home:
    - 0.003422797073824768
    - -0.00617469586030711
    - 0.01443489471895009
    blade:
    - 0.005184524211101234
    - 0.009644289064697659
    - -0.01712345742318939
    tray:
    - .nan
    - .nan
    - -0.016198945935055234
  bumped: false
- seed: 10005
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101350
  wall_s: 81.51863237200087
  ticks: 573
  errors_mm:
    home:
    - 0.006441824614248617
    - -0.008274934605105954
    - -0.007146790881841298
    blade:
    - 0.0062890370740788055
    - 0.010778404840428265
    - -0.010308050643565367
    tray:
    - .nan
    - .nan
    - 0.023752359648213314
  bumped: false
- seed: 10006
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101511
  wall_s: 94.52459345399984
  ticks: 594
  errors_mm:
    home:
    - -0.003470082289921265
    - -0.009430070088696084
    - 0.004784093201495125
    blade:
    - 0.00605702962552823
    - 0.013680228032852028
    - 0.0048562421856331636
    tray:
    - .nan
    - .nan
    - -0.006798646137536707
  bumped: false
- seed: 10007
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101646
  wall_s: 71.07252552099999
  ticks: 613
  errors_mm:
    home:
    - -0.00034529562832904046
    - -0.002041359855669725
    - 0.01496627375872049
    blade:
    - 0.0063061051475961
    - 0.00918423178897865
    - -0.014392798455141019
    tray:
    - .nan
    - .nan
    - 0.025978129723393067
  bumped: false
- seed: 10008
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101757
  wall_s: 79.75254024399874
  ticks: 603
  errors_mm:
    home:
    - 0.001801770336493064
    - -0.0074391966340008366
    - -0.006325799554851983
    blade:
    - -0.0023177388830190465
    - 0.014200349879152781
    - -0.007750646407286695
    tray:
    - .nan
    - .nan
    - 0.017906544743840642
  bumped: false
- seed: 10009
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-101917
  wall_s: 88.30337708500156
  ticks: 590
  errors_mm:
    home:
    - 0.001937131045586284
    - -0.007311300099961954
    - -0.0013729477509623394
    blade:
    - 0.0035080847147219174
    - 0.012060702580598446
    - -0.00977156039757756
    tray:
    - .nan
    - .nan
    - -0.010432866497536452
  bumped: false
- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102045
  wall_s: 48.39264739600003
  ticks: 353
  errors_mm:
    home:
    - -0.0009656283279509808
    - -0.006447526774798462
    - 0.008955355331327155
    blade:
    - 0.001542609033651388
    - 0.01110932507513644
    - -0.014292105621898372
    tray:
    - .nan
    - .nan
    - -0.002312448407541524
  bumped: false
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102133
  wall_s: 49.913168830998984
  ticks: 358
  errors_mm:
    home:
    - 0.005620958644140046
    - -0.005322381284640869
    - 0.004887851689658418
    blade:
    - -0.001370280037233897
    - 0.007958636112027307
    - -0.003778762891441147
    tray:
    - .nan
    - .nan
    - 0.009026600586039421
  bumped: false
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102223
  wall_s: 48.88462044900007
  ticks: 353
  errors_mm:
    home:
    - -0.004750160190251335
    - -0.006935130317509902
    - 0.014214554572627094
    blade:
    - 0.0040511807588591185
    - 0.011298462680751981
    - -0.019785840723237923
    tray:
    - .nan
    - .nan
    - 0.001657058730324934
  bumped: false
- seed: 20003
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102312
  wall_s: 48.29316952900081
  ticks: 352
  errors_mm:
    home:
    - 0.0025610694851638982
    - -0.007020973941540433
    - -0.004413651996506815
    blade:
    - 0.004318620140824351
    - 0.008586765359945275
    - -0.007979986567454035
    tray:
    - .nan
    - .nan
    - -0.0076414656772321905
  bumped: false
- seed: 20004
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102401
  wall_s: 48.37284066099892
  ticks: 350
  errors_mm:
    home:
    - 0.009632906667648058
    - -0.007998639000292315
    - -0.000855744516611594
    blade:
    - -0.0007886071441207604
    - 0.009860310963551456
    - -0.011157797627078253
    tray:
    - .nan
    - .nan
    - 0.0018270997304061893
  bumped: false
- seed: 20005
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102449
  wall_s: 44.33634552500007
  ticks: 348
  errors_mm:
    home:
    - 0.00134522426066178
    - -0.006981152439093421
    - 0.005698402092093602
    blade:
    - 0.002573178415259463
    - 0.012909120997333958
    - -0.01000083749514306
    tray:
    - .nan
    - .nan
    - -0.00901798208132459
  bumped: false
- seed: 20006
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102534
  wall_s: 47.345530909000445
  ticks: 351
  errors_mm:
    home:
    - -0.005031991008992918
    - -0.007756437521831685
    - 0.0048874726593167
    blade:
    - -0.0014797766308693098
    - 0.01277177351024875
    - -0.008402049164862547
    tray:
    - .nan
    - .nan
    - 0.007132064674882713
  bumped: false
- seed: 20007
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102621
  wall_s: 49.6872261239987
  ticks: 350
  errors_mm:
    home:
    - 0.0009275573643826646
    - -0.00772909014619654
    - -0.0007771931488678092
    blade:
    - 0.0022879592406934534
    - 0.007857460076083954
    - -0.000730974827769387
    tray:
    - .nan
    - .nan
    - 0.009887051502093527
  bumped: false
- seed: 20008
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102710
  wall_s: 48.788107024000055
  ticks: 353
  errors_mm:
    home:
    - 0.0076285631006903715
    - -0.006841983126210835
    - 0.006734091941616498
    blade:
    - 0.009527529067487195
    - 0.015031475855419557
    - -0.020077427193682523
    tray:
    - .nan
    - .nan
    - -0.005436007707241515
  bumped: false
- seed: 20009
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102759
  wall_s: 59.26939708300051
  ticks: 392
  errors_mm:
    home:
    - 0.00552899551153314
    - -0.006114101945284347
    - 0.004911965870011045
    blade:
    - -0.0034547423903786693
    - 0.004272262108279392
    - -0.008567344810286159
    tray:
    - .nan
    - .nan
    - 0.0015631022477537045
  bumped: false
- seed: 30000
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102858
  wall_s: 39.06876126199859
  ticks: 277
  errors_mm:
    home:
    - 0.0007306480698571249
    - -0.006686422168651916
    - 0.012909674536553211
    blade:
    - 0.001372919423843996
    - 0.005814038458862342
    - -0.005871390307391266
    tray:
    - .nan
    - .nan
    - 0.0015571047344019463
  bumped: false
- seed: 30001
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-102938
  wall_s: 34.784545935001006
  ticks: 270
  errors_mm:
    home:
    - 0.005355857253845898
    - -0.008912870822561671
    - -0.004121370478133031
    blade:
    - 0.0017319475526892348
    - 0.014364740587287088
    - -0.008877569305604993
    tray:
    - .nan
    - .nan
    - 0.017038212338145967
  bumped: false
- seed: 30002
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103012
  wall_s: 35.236710090001
  ticks: 271
  errors_mm:
    home:
    - 0.008991010279172769
    - -0.009417500215098698
    - 0.0025353658873355014
    blade:
    - 0.005916170315187628
    - 0.016879330661202403
    - -0.0035913555191909837
    tray:
    - .nan
    - .nan
    - -0.0004401695664819272
  bumped: false
- seed: 30003
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103048
  wall_s: 36.62085307599955
  ticks: 279
  errors_mm:
    home:
    - 0.001102773373164382
    - -0.00645393538713688
    - 0.012732358035966172
    blade:
    - 0.0022016394614038292
    - 0.010379606919908838
    - -0.006260806074387801
    tray:
    - .nan
    - .nan
    - 0.02173840418414329
  bumped: false
- seed: 30004
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103124
  wall_s: 39.02908223900158
  ticks: 282
  errors_mm:
    home:
    - 0.007744136913963302
    - -0.005346335786165582
    - 0.0064143232680107755
    blade:
    - -0.00030381053909877664
    - 0.009553388877437102
    - -0.007758007903354155
    tray:
    - .nan
    - .nan
    - 0.0012698163920467779
  bumped: false
- seed: 30005
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103203
  wall_s: 38.64897904400095
  ticks: 279
  errors_mm:
    home:
    - 0.007536554836689902
    - -0.0055634796817939786
    - 0.0031392076600641303
    blade:
    - 0.005484655343982013
    - 0.014682230454916862
    - -0.012475047789652308
    tray:
    - .nan
    - .nan
    - 0.01850849270933395
  bumped: false
- seed: 30006
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103242
  wall_s: 33.85953146000065
  ticks: 276
  errors_mm:
    home:
    - 0.001194909067988192
    - -0.006374632557475707
    - 0.0007704821557199466
    blade:
    - -0.0021403932708817593
    - 0.011269037927224418
    - -0.007047317745142209
    tray:
    - .nan
    - .nan
    - 0.015773550269084807
  bumped: false
- seed: 30007
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103316
  wall_s: 30.902053445999627
  ticks: 281
  errors_mm:
    home:
    - 0.004076934947966947
    - -0.006305173369437398
    - 0.004709894429644919
    blade:
    - 0.005480990492334968
    - 0.01139835331334325
    - -0.013522278991713392
    tray:
    - .nan
    - .nan
    - -0.010888011255246965
  bumped: false
- seed: 30008
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103347
  wall_s: 29.208278207001058
  ticks: 270
  errors_mm:
    home:
    - 0.00529586182066123
    - -0.007449749580810021
    - 0.00753770747337694
    blade:
    - 0.003734137139723316
    - 0.012767307566413364
    - -0.006304108121570607
    tray:
    - .nan
    - .nan
    - -0.001978955364993453
  bumped: false
- seed: 30009
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103416
  wall_s: 33.9073189239989
  ticks: 283
  errors_mm:
    home:
    - 0.007381129712211987
    - -0.008216404079405038
    - 0.007172594158189895
    blade:
    - 0.002545236799407576
    - 0.0033861955692627817
    - -0.01085098275549899
    tray:
    - .nan
    - .nan
    - 0.009553938187193125
  bumped: false
- seed: 40000
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103450
  wall_s: 22.720376674000363
  ticks: 249
  errors_mm:
    home:
    - 0.002233327446509065
    - -0.008316217740994034
    - 0.010442120112671547
    blade:
    - 0.00033816539413965074
    - 0.01178676813517086
    - -0.021422495527363937
    tray:
    - .nan
    - .nan
    - 0.02598297826528142
  bumped: false
- seed: 40001
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103513
  wall_s: 25.03241860900016
  ticks: 248
  errors_mm:
    home:
    - 0.011882796764522936
    - -0.01064860279623099
    - 0.00383466799562666
    blade:
    - 0.002288030039424484
    - 0.010740330375221674
    - -0.008282362181776989
    tray:
    - .nan
    - .nan
    - -0.0013685180333559402
  bumped: false
- seed: 40002
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103538
  wall_s: 25.809972875000312
  ticks: 261
  errors_mm:
    home:
    - 0.004125035259399738
    - -0.007503224143129046
    - 0.0037731034108910537
    blade:
    - 0.00011435540081947693
    - 0.009756652580246737
    - -0.0113461809319233
    tray:
    - .nan
    - .nan
    - 0.010369101749882247
  bumped: false
- seed: 40003
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103604
  wall_s: 23.355473786999937
  ticks: 259
  errors_mm:
    home:
    - 0.005171652188651933
    - -0.007935199749110325
    - -0.0017675851856110967
    blade:
    - 0.0011891923466864683
    - 0.008559307274816092
    - -0.015149383085255977
    tray:
    - .nan
    - .nan
    - 0.01357898146656953
  bumped: false
- seed: 40004
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103627
  wall_s: 22.345302913001433
  ticks: 253
  errors_mm:
    home:
    - 0.003957812443979492
    - -0.0068049412890613895
    - 0.003457675693141937
    blade:
    - 0.004836523253448831
    - 0.012964488879850251
    - 0.0033079480490487184
    tray:
    - .nan
    - .nan
    - -0.014003184491015418
  bumped: false
- seed: 40005
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103649
  wall_s: 27.497200698999222
  ticks: 246
  errors_mm:
    home:
    - 0.0019275697982011478
    - -0.006120423696505895
    - -0.006171898717202567
    blade:
    - 0.0007002100039790093
    - 0.010727769513017847
    - -0.010923347492313041
    tray:
    - .nan
    - .nan
    - 0.014752393019542068
  bumped: false
- seed: 40006
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103717
  wall_s: 23.703791206999085
  ticks: 259
  errors_mm:
    home:
    - -0.005937836660479661
    - -0.006342355300257623
    - 0.016895477241028856
    blade:
    - 0.005328031389126409
    - 0.012399295050003275
    - -0.017711540019219683
    tray:
    - .nan
    - .nan
    - -0.018968749291489076
  bumped: false
- seed: 40007
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103740
  wall_s: 14.242944180999984
  ticks: 256
  errors_mm:
    home:
    - 0.005223265079981502
    - -0.007829007850927156
    - 0.0005930890894196636
    blade:
    - 0.0009262601988120878
    - 0.010650027668249094
    - -0.016541298368323624
    tray:
    - .nan
    - .nan
    - 0.002849465135772334
  bumped: false
- seed: 40008
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103755
  wall_s: 24.29253609599982
  ticks: 257
  errors_mm:
    home:
    - -0.000654311905058421
    - -0.004988094357278897
    - 0.000986448466188449
    blade:
    - 0.0038314447796183233
    - 0.011409711121999863
    - -0.012929729586416215
    tray:
    - .nan
    - .nan
    - 0.003556127204614313
  bumped: false
- seed: 40009
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-103819
  wall_s: 31.444311466000727
  ticks: 249
  errors_mm:
    home:
    - 0.0006764155825985654
    - -0.004885898752218054
    - 0.012491925091959274
    blade:
    - 0.0009897646706594969
    - 0.013805356568427669
    - -0.008066280359278607
    tray:
    - .nan
    - .nan
    - 0.015515053183946293
  bumped: false
