- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-133721
  wall_s: 35.52253391299746
  ticks: 351
  errors_mm:
    home:
    - -0.0009656283279509808
    - -0.006447526774798462
    - 0.008955355331327155
    blade:
    - -0.013817082921981636
    - 0.014058847020420217
    - 0.008522338309419866
    tray:
    - .nan
    - .nan
    - 0.01646132230245712
  bumped: true
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-133756
  wall_s: 44.123086657000385
  ticks: 358
  errors_mm:
    home:
    - 0.005620958644140046
    - -0.005322381284640869
    - 0.004887851689658418
    blade:
    - -0.011949141725945083
    - 0.01299938957370614
    - -0.0047964033765674685
    tray:
    - .nan
    - .nan
    - 0.022443063211838307
  bumped: true
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-133841
  wall_s: 48.359405723000236
  ticks: 355
  errors_mm:
    home:
    - -0.004750160190251335
    - -0.006935130317509902
    - 0.014214554572627094
    blade:
    - -0.011738167063977017
    - 0.008222120371508936
    - -0.00632288005416558
    tray:
    - .nan
    - .nan
    - 0.013113728610340332
  bumped: true
- seed: 20003
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-133929
  wall_s: 39.32402096199803
  ticks: 350
  errors_mm:
    home:
    - 0.0025610694851638982
    - -0.007020973941540433
    - -0.004413651996506815
    blade:
    - -0.011561636099315365
    - 0.0086591476439462
    - -0.004965444610810664
    tray:
    - .nan
    - .nan
    - 0.01743171811141292
  bumped: true
- seed: 20004
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_bump/runs/dissector_calibration-20261212-134008
  wall_s: 35.4917099000013
  ticks: 350
  errors_mm:
    home:
    - 0.009632906667648058
    - -0.007998639000292315
    - -0.000855744516611594
    blade:
    - -0.014232726655514852
    - 0.009374596686531731
    - 5.984100863861386e-05
    tray:
    - .nan
    - .nan
    - -0.0037870620904177487
  bumped: true
