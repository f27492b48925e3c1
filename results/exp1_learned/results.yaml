- seed: 10000
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153246
  wall_s: 54.949165271998936
  ticks: 600
  errors_mm:
    home:
    - 0.019255663298030412
    - 0.007056606580455991
    - -0.02291060917152936
    blade:
    - 0.0328197657747005
    - 0.0049991765653285255
    - -0.0027050622823844607
    tray:
    - .nan
    - .nan
    - 0.03241593486930651
  bumped: false
- seed: 10001
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153340
  wall_s: 52.02233508399877
  ticks: 594
  errors_mm:
    home:
    - 0.01086639418181221
    - -0.02749870709753668
    - -0.009890088001691765
    blade:
    - 0.025903049575936164
    - 0.011852589339370752
    - 0.021334999041569973
    tray:
    - .nan
    - .nan
    - -0.06652206761506387
  bumped: false
- seed: 10002
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153432
  wall_s: 51.988279014
  ticks: 765
  errors_mm:
    home:
    - 0.010759307407392043
    - -0.011142119293810537
    - -0.01695367497688494
    blade:
    - 0.029878039376566447
    - -0.008257985722066223
    - -0.006251331841260253
    tray:
    - .nan
    - .nan
    - -0.0015042819724985748
  bumped: false
- seed: 10003
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153524
  wall_s: 48.68568245000279
  ticks: 724
  errors_mm:
    home:
    - -0.00454827732891863
    - -0.015847431878861243
    - -0.012443192187449314
    blade:
    - 0.03225275860535476
    - -0.005308481740426941
    - -0.009491879178625822
    tray:
    - .nan
    - .nan
    - 0.008718808166420785
  bumped: false
- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153613
  wall_s: 44.88644213600128
  ticks: 604
  errors_mm:
    home:
    - 0.02318488480880842
    - 0.005044086353675084
    - -0.018557330464260304
    blade:
    - 0.035320501231301024
    - -0.0075758973863594295
    - -0.00918046946366303
    tray:
    - .nan
    - .nan
    - 0.017726771220332012
  bumped: false
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153658
  wall_s: 28.451363559997844
  ticks: 431
  errors_mm:
    home:
    - 0.018926788160664728
    - 0.020879981388330634
    - -0.0421736075213048
    blade:
    - 0.027697898822152636
    - -0.009033926108910236
    - 0.02822393572318106
    tray:
    - .nan
    - .nan
    - -0.032444953780519425
  bumped: false
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153726
  wall_s: 27.328618333998747
  ticks: 443
  errors_mm:
    home:
    - 0.026232689299871707
    - 0.007799081131255662
    - -0.015851227085877325
    blade:
    - 0.03929945611406947
    - -0.010843744408455678
    - -0.011698248890468676
    tray:
    - .nan
    - .nan
    - -0.0338467572276204
  bumped: false
- seed: 20003
  speed_mm_s: 2.0
  status: failed
  reason: 'servo home: stalled'
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153754
  wall_s: 29.10594401599883
  ticks: 262
  errors_mm: {}
  bumped: false
- seed: 30000
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153823
  wall_s: 42.80881090500043
  ticks: 534
  errors_mm:
    home:
    - 0.012347790049941977
    - -0.007925967918174138
    - 0.005109016998714651
    blade:
    - 0.03902473266044763
    - -0.005776666516478145
    - -0.015401487843861104
    tray:
    - .nan
    - .nan
    - -0.010338646187916311
  bumped: false
- seed: 30001
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153905
  wall_s: 31.32023284599927
  ticks: 486
  errors_mm:
    home:
    - 0.025799705042252753
    - -0.008431960440397233
    - -0.017743356880528152
    blade:
    - 0.017236254411458502
    - 0.005289447255952837
    - 0.020168221832678683
    tray:
    - .nan
    - .nan
    - -0.10101344681267801
  bumped: false
- seed: 30002
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-153937
  wall_s: 25.843401872996765
  ticks: 427
  errors_mm:
    home:
    - 0.014240696224911517
    - -0.012792404007617733
    - -0.03504929358811569
    blade:
    - 0.04006021236088418
    - -0.0031314092059255925
    - -0.01587891666487485
    tray:
    - .nan
    - .nan
    - -0.000630674103693309
  bumped: false
- seed: 30003
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-154003
  wall_s: 28.25669048599957
  ticks: 448
  errors_mm:
    home:
    - 0.023143379866480244
    - -0.004769882410157152
    - -0.027439376528524007
    blade:
    - 0.01847895171903292
    - 0.0016019378702985705
    - 0.021968582494540898
    tray:
    - .nan
    - .nan
    - -0.08123402585084114
  bumped: false
- seed: 40000
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-154031
  wall_s: 18.518695165999816
  ticks: 336
  errors_mm:
    home:
    - 0.028558862351004792
    - -0.018366831592862582
    - -0.030663576228762396
    blade:
    - 0.03899195444770157
    - -0.00200021045919857
    - -0.016530600553145633
    tray:
    - .nan
    - .nan
    - -0.025826437225867267
  bumped: false
- seed: 40001
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-154049
  wall_s: 23.751712822002446
  ticks: 410
  errors_mm:
    home:
    - 0.018644783673942584
    - -0.013788008767573046
    - -0.03028946375432861
    blade:
    - 0.03166867328778608
    - -0.0017287304452402168
    - -0.002175884812972072
    tray:
    - .nan
    - .nan
    - -0.034842634305154205
  bumped: false
- seed: 40002
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-154113
  wall_s: 27.15876666799886
  ticks: 433
  errors_mm:
    home:
    - 0.0294544734855117
    - -0.008326845312483783
    - -0.023414096015683755
    blade:
    - 0.03552644770175903
    - 0.0024345015376093216
    - -0.017705468748827117
    tray:
    - .nan
    - .nan
    - 0.005674609900514042
  bumped: false
- seed: 40003
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_learned/runs/dissector_calibration-20261212-154140
  wall_s: 20.132921598000394
  ticks: 336
  errors_mm:
    home:
    - 0.013970395062431635
    - -0.01250203857491215
    - -0.01224857362129842
    blade:
    - 0.018034619329788257
    - -0.00374998604916982
    - 0.041369582324703516
    tray:
    - .nan
    - .nan
    - -0.09739097672871139
  bumped: false
