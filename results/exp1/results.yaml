- seed: 10000
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-130525
  wall_s: 99.79290122100065
  ticks: 578
  errors_mm:
    home:
    - 0.004659414008645399
    - -0.008631537792422024
    - -0.0003237090755756071
    blade:
    - 0.0004445980319651426
    - 0.013855576584541267
    - -0.005849361564774881
    tray:
    - .nan
    - .nan
    - 0.006821571892778593
  bumped: false
- seed: 10001
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-130704
  wall_s: 90.29973592600072
  ticks: 570
  errors_mm:
    home:
    - 0.005590559700569429
    - -0.007364845119518577
    - 0.009200439060303324
    blade:
    - 0.006458443059509591
    - 0.013003252619528212
    - -0.005632043849403999
    tray:
    - .nan
    - .nan
    - 0.004138613137045468
  bumped: false
- seed: 10002
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-130835
  wall_s: 115.40037875299822
  ticks: 605
  errors_mm:
    home:
    - 0.005810034664602426
    - -0.006885223175504507
    - -0.008126514918811154
    blade:
    - 0.00586641168694041
    - 0.009810512052077683
    - -0.014260059794876724
    tray:
    - .nan
    - .nan
    - 0.013652624257141725
  bumped: false
- seed: 10003
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-131030
  wall_s: 107.45948773700002
  ticks: 583
  errors_mm:
    home:
    - 0.005525450131754042
    - -0.008489473541194456
    - -0.008526777529579704
    blade:
    - 0.0004379555709019769
    - 0.01217413465975187
    - -0.0055869070142725834
    tray:
    - .nan
    - .nan
    - 0.009529983173233631
  bumped: false
- seed: 10004
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-131218
  wall_s: 84.19269248399723
  ticks: 574
  errors_mm:
    home:
    - 0.003422797073824768
    - -0.00617469586030711
    - 0.01443489471895009
    blade:
    - 0.0025275582854847015
    - 0.011276966731278662
    - -0.01115253097977984
    tray:
    - .nan
    - .nan
    - 0.007745071023280616
  bumped: false
- seed: 10005
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-131342
  wall_s: 90.58607800200116
  ticks: 579
  errors_mm:
    home:
    - 0.006441824614248617
    - -0.008274934605105954
    - -0.007146790881841298
    blade:
    - 0.004235738706964184
    - 0.01048546431325667
    - -0.00391871179451482
    tray:
    - .nan
    - .nan
    - 0.006815482971305755
  bumped: false
- seed: 10006
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-131512
  wall_s: 99.21441825999864
  ticks: 601
  errors_mm:
    home:
    - -0.003470082289921265
    - -0.009430070088696084
    - 0.004784093201495125
    blade:
    - 0.003976788167627092
    - 0.015769797672866844
    - -0.005469948055157147
    tray:
    - .nan
    - .nan
    - 0.003849906261519209
  bumped: false
- seed: 10007
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-131652
  wall_s: 106.32466289299919
  ticks: 613
  errors_mm:
    home:
    - -0.00034529562832904046
    - -0.002041359855669725
    - 0.01496627375872049
    blade:
    - 0.00726305247313212
    - 0.012805414363596355
    - -0.0028156993656957637
    tray:
    - .nan
    - .nan
    - -0.0001540551257021434
  bumped: false
- seed: 10008
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-131838
  wall_s: 99.6603524029997
  ticks: 606
  errors_mm:
    home:
    - 0.001801770336493064
    - -0.0074391966340008366
    - -0.006325799554851983
    blade:
    - 0.007775424630479392
    - 0.012429525775376532
    - -0.006423647559327946
    tray:
    - .nan
    - .nan
    - -0.013265425648583915
  bumped: false
- seed: 10009
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132018
  wall_s: 95.22519208499943
  ticks: 590
  errors_mm:
    home:
    - 0.001937131045586284
    - -0.007311300099961954
    - -0.0013729477509623394
    blade:
    - 0.002721024463633512
    - 0.010116804996170686
    - -0.012692133014996216
    tray:
    - .nan
    - .nan
    - 0.011818628135526523
  bumped: false
- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132153
  wall_s: 51.60076225500234
  ticks: 357
  errors_mm:
    home:
    - -0.0009656283279509808
    - -0.006447526774798462
    - 0.008955355331327155
    blade:
    - -0.002939579277688608
    - 0.00948687392246211
    - -0.011362154249607556
    tray:
    - .nan
    - .nan
    - 0.008280019427620572
  bumped: false
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132244
  wall_s: 52.66456282299987
  ticks: 356
  errors_mm:
    home:
    - 0.005620958644140046
    - -0.005322381284640869
    - 0.004887851689658418
    blade:
    - 0.003060685986249155
    - 0.013021216557237494
    - -0.011782871931816772
    tray:
    - .nan
    - .nan
    - -0.009834600990099716
  bumped: false
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132337
  wall_s: 50.99236404700059
  ticks: 358
  errors_mm:
    home:
    - -0.004750160190251335
    - -0.006935130317509902
    - 0.014214554572627094
    blade:
    - -0.0009879866970477452
    - 0.006221042153509188
    - -0.001311861625934398
    tray:
    - .nan
    - .nan
    - 0.018555506940836495
  bumped: false
- seed: 20003
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132428
  wall_s: 51.35080517199822
  ticks: 354
  errors_mm:
    home:
    - 0.0025610694851638982
    - -0.007020973941540433
    - -0.004413651996506815
    blade:
    - -0.0002689536124526057
    - 0.005667234463046043
    - -0.007864735077480874
    tray:
    - .nan
    - .nan
    - 0.020856264014098996
  bumped: false
- seed: 20004
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132520
  wall_s: 50.383502646000125
  ticks: 354
  errors_mm:
    home:
    - 0.009632906667648058
    - -0.007998639000292315
    - -0.000855744516611594
    blade:
    - -0.0032872028143428908
    - 0.00652262187926317
    - -0.009416398996308998
    tray:
    - .nan
    - .nan
    - 0.00612913533694882
  bumped: false
- seed: 20005
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132610
  wall_s: 34.776952216998325
  ticks: 349
  errors_mm:
    home:
    - 0.00134522426066178
    - -0.006981152439093421
    - 0.005698402092093602
    blade:
    - 0.007578970669892442
    - 0.012805211794871867
    - -0.014486546991513024
    tray:
    - .nan
    - .nan
    - 0.018062714703984965
  bumped: false
- seed: 20006
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132645
  wall_s: 24.471194990001095
  ticks: 352
  errors_mm:
    home:
    - -0.005031991008992918
    - -0.007756437521831685
    - 0.0048874726593167
    blade:
    - -0.0007057799130052445
    - 0.00670221807418784
    - -0.00880779685663947
    tray:
    - .nan
    - .nan
    - 0.0070964776922737656
  bumped: false
- seed: 20007
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132709
  wall_s: 23.29116857200279
  ticks: 350
  errors_mm:
    home:
    - 0.0009275573643826646
    - -0.00772909014619654
    - -0.0007771931488678092
    blade:
    - 0.011886441722690506
    - 0.015596527076926577
    - -0.0010821273116343945
    tray:
    - .nan
    - .nan
    - 0.007327882131459774
  bumped: false
- seed: 20008
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132732
  wall_s: 23.772584557998925
  ticks: 351
  errors_mm:
    home:
    - 0.0076285631006903715
    - -0.006841983126210835
    - 0.006734091941616498
    blade:
    - 0.003510907159838098
    - 0.008928473422092792
    - -0.01482671321790258
    tray:
    - .nan
    - .nan
    - -0.005583260101037013
  bumped: false
- seed: 20009
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132756
  wall_s: 53.35560302600061
  ticks: 421
  errors_mm:
    home:
    - 0.00552899551153314
    - -0.006114101945284347
    - 0.004911965870011045
    blade:
    - 0.008300676615006523
    - 0.007962061816342611
    - -0.03187407190101294
    tray:
    - .nan
    - .nan
    - 0.0025496479185458157
  bumped: false
- seed: 30000
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132850
  wall_s: 24.11140147900005
  ticks: 272
  errors_mm:
    home:
    - 0.0007306480698571249
    - -0.006686422168651916
    - 0.012909674536553211
    blade:
    - 0.004370248394487135
    - 0.010116614849088365
    - -0.009276884758743107
    tray:
    - .nan
    - .nan
    - 0.0019870335452942525
  bumped: false
- seed: 30001
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132914
  wall_s: 31.582661077998637
  ticks: 266
  errors_mm:
    home:
    - 0.005355857253845898
    - -0.008912870822561671
    - -0.004121370478133031
    blade:
    - 0.0038106606271176135
    - 0.010752181123003537
    - -0.01979631842141316
    tray:
    - .nan
    - .nan
    - 0.014896816909251357
  bumped: false
- seed: 30002
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-132945
  wall_s: 18.821308244001557
  ticks: 271
  errors_mm:
    home:
    - 0.008991010279172769
    - -0.009417500215098698
    - 0.0025353658873355014
    blade:
    - 0.0014607529151908238
    - 0.009136654956851998
    - -0.008763056748703093
    tray:
    - .nan
    - .nan
    - 0.019917683456529632
  bumped: false
- seed: 30003
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133004
  wall_s: 32.34478587199919
  ticks: 283
  errors_mm:
    home:
    - 0.001102773373164382
    - -0.00645393538713688
    - 0.012732358035966172
    blade:
    - 0.003520285744471039
    - 0.003863716728566942
    - -0.015400492984579614
    tray:
    - .nan
    - .nan
    - 0.024888866173296265
  bumped: false
- seed: 30004
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133037
  wall_s: 25.23740426600125
  ticks: 280
  errors_mm:
    home:
    - 0.007744136913963302
    - -0.005346335786165582
    - 0.0064143232680107755
    blade:
    - 0.004937085316571029
    - 0.011618863553132542
    - -0.010885899396107561
    tray:
    - .nan
    - .nan
    - 0.021936389289068756
  bumped: false
- seed: 30005
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133102
  wall_s: 24.961313451000024
  ticks: 279
  errors_mm:
    home:
    - 0.007536554836689902
    - -0.0055634796817939786
    - 0.0031392076600641303
    blade:
    - 0.006562178574335121
    - 0.013870854546526971
    - -0.010479266998587264
    tray:
    - .nan
    - .nan
    - -0.0031715971898083808
  bumped: false
- seed: 30006
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133127
  wall_s: 21.971006976000353
  ticks: 282
  errors_mm:
    home:
    - 0.001194909067988192
    - -0.006374632557475707
    - 0.0007704821557199466
    blade:
    - -0.0026584699274826563
    - 0.007018567973329482
    - -0.0060865299986653555
    tray:
    - .nan
    - .nan
    - 0.010485287076902751
  bumped: false
- seed: 30007
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133149
  wall_s: 25.177836874001514
  ticks: 278
  errors_mm:
    home:
    - 0.004076934947966947
    - -0.006305173369437398
    - 0.004709894429644919
    blade:
    - 0.0052060766667746065
    - 0.012453925457761215
    - -0.012515456722754607
    tray:
    - .nan
    - .nan
    - 0.013642469248919951
  bumped: false
- seed: 30008
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133214
  wall_s: 18.727461753998796
  ticks: 270
  errors_mm:
    home:
    - 0.00529586182066123
    - -0.007449749580810021
    - 0.00753770747337694
    blade:
    - -0.0005517097028932767
    - 0.012111353356500331
    - -0.004597387531113782
    tray:
    - .nan
    - .nan
    - 0.015974003741139314
  bumped: false
- seed: 30009
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133233
  wall_s: 19.988914118999674
  ticks: 283
  errors_mm:
    home:
    - 0.007381129712211987
    - -0.008216404079405038
    - 0.007172594158189895
    blade:
    - 0.0032785818806733004
    - 0.006933077429210243
    - -0.010834966784357676
    tray:
    - .nan
    - .nan
    - 0.01969550446050562
  bumped: false
- seed: 40000
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133253
  wall_s: 15.87209326700031
  ticks: 251
  errors_mm:
    home:
    - 0.002233327446509065
    - -0.008316217740994034
    - 0.010442120112671547
    blade:
    - 0.005549171197533724
    - 0.013080866672586126
    - -0.00014462799884495326
    tray:
    - .nan
    - .nan
    - -0.015617845902037516
  bumped: false
- seed: 40001
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133309
  wall_s: 17.935503613000037
  ticks: 248
  errors_mm:
    home:
    - 0.011882796764522936
    - -0.01064860279623099
    - 0.00383466799562666
    blade:
    - 0.0027363269430352374
    - 0.010089131706863555
    - -0.014626181913990876
    tray:
    - .nan
    - .nan
    - -0.012909387362036796
  bumped: false
- seed: 40002
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133327
  wall_s: 17.367512125001667
  ticks: 259
  errors_mm:
    home:
    - 0.004125035259399738
    - -0.007503224143129046
    - 0.0037731034108910537
    blade:
    - -0.001265377589275886
    - 0.010363163619138504
    - -0.008364778597104305
    tray:
    - .nan
    - .nan
    - 0.012312322844609298
  bumped: false
- seed: 40003
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133344
  wall_s: 19.13091273199825
  ticks: 260
  errors_mm:
    home:
    - 0.005171652188651933
    - -0.007935199749110325
    - -0.0017675851856110967
    blade:
    - -0.006982496218446613
    - 0.007092798264300654
    - -0.016593656692813964
    tray:
    - .nan
    - .nan
    - 0.018876720465326798
  bumped: false
- seed: 40004
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133403
  wall_s: 17.774058211998636
  ticks: 251
  errors_mm:
    home:
    - 0.003957812443979492
    - -0.0068049412890613895
    - 0.003457675693141937
    blade:
    - 0.0010005086508353997
    - 0.012769561469165637
    - -0.007652724642441171
    tray:
    - .nan
    - .nan
    - 0.014863247054905514
  bumped: false
- seed: 40005
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133421
  wall_s: 18.27384797400009
  ticks: 246
  errors_mm:
    home:
    - 0.0019275697982011478
    - -0.006120423696505895
    - -0.006171898717202567
    blade:
    - 0.006904507622111851
    - 0.013003728093954123
    - -0.004490810738901928
    tray:
    - .nan
    - .nan
    - 0.004999536068928137
  bumped: false
- seed: 40006
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133439
  wall_s: 18.55408754599921
  ticks: 262
  errors_mm:
    home:
    - -0.005937836660479661
    - -0.006342355300257623
    - 0.016895477241028856
    blade:
    - 0.003036973135174776
    - 0.007509221208027156
    - -0.01414463177223297
    tray:
    - .nan
    - .nan
    - -0.021261607397500482
  bumped: false
- seed: 40007
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133458
  wall_s: 16.461991010997735
  ticks: 255
  errors_mm:
    home:
    - 0.005223265079981502
    - -0.007829007850927156
    - 0.0005930890894196636
    blade:
    - 0.003568378735162696
    - 0.011223772441950133
    - -0.022808984141356632
    tray:
    - .nan
    - .nan
    - -0.0003610305934744247
  bumped: false
- seed: 40008
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133514
  wall_s: 17.205984404998162
  ticks: 260
  errors_mm:
    home:
    - -0.000654311905058421
    - -0.004988094357278897
    - 0.000986448466188449
    blade:
    - 0.006864697145661921
    - 0.010788520880414581
    - -0.014072806271953595
    tray:
    - .nan
    - .nan
    - 0.00801935369626517
  bumped: false
- seed: 40009
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1/runs/dissector_calibration-20261212-133531
  wall_s: 16.75706497200008
  ticks: 249
  errors_mm:
    home:
    - 0.0006764155825985654
    - -0.004885898752218054
    - 0.012491925091959274
    blade:
    - 0.0013494677384769602
    - 0.012108826079434948
    - -0.0015172212770012264
    tray:
    - .nan
    - .nan
    - 0.02066245573058404
  bumped: false
