- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-104148
  wall_s: 116.26139748199967
  ticks: 350
  errors_mm:
    home:
    - -0.0009656283279509808
    - -0.006447526774798462
    - 0.008955355331327155
    blade:
    - -0.01157726684755835
    - 0.01394217033806126
    - -0.006887823879762436
    tray:
    - .nan
    - .nan
    - 0.021932648948619318
  bumped: true
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-104344
  wall_s: 77.26518050599952
  ticks: 358
  errors_mm:
    home:
    - 0.005620958644140046
    - -0.005322381284640869
    - 0.004887851689658418
    blade:
    - -0.009407344104216463
    - 0.015170209672211058
    - -0.008179531183523069
    tray:
    - .nan
    - .nan
    - 0.006479822778073867
  bumped: true
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-104501
  wall_s: 50.05749748800008
  ticks: 352
  errors_mm:
    home:
    - -0.004750160190251335
    - -0.006935130317509902
    - 0.014214554572627094
    blade:
    - -0.011666679424706672
    - 0.01679649567353772
    - -0.005572240076246089
    tray:
    - .nan
    - .nan
    - 0.009200575359707728
  bumped: true
- seed: 20003
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-104552
  wall_s: 54.42241768900021
  ticks: 346
  errors_mm:
    home:
    - 0.0025610694851638982
    - -0.007020973941540433
    - -0.004413651996506815
    blade:
    - -0.011169967708352487
    - 0.014619904575596592
    - -0.007530152688257658
    tray:
    - .nan
    - .nan
    - 0.02684279899786998
  bumped: true
- seed: 20004
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-104646
  wall_s: 43.02428741900076
  ticks: 348
  errors_mm:
    home:
    - 0.009632906667648058
    - -0.007998639000292315
    - -0.000855744516611594
    blade:
    - -0.005035591520503658
    - 0.013541847729364235
    - -0.0120499328059268
    tray:
    - .nan
    - .nan
    - 0.0006436833634870709
  bumped: true
