- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors_bump/runs/dissector_calibration-20261212-084553
  wall_s: 10.172345599999971
  ticks: 493
  errors_mm:
    home:
    - 0.003142570056348632
    - -0.002678933663646603
    - 0.001856360166471859
    blade:
    - -0.004415996636773343
    - -0.0008967081432965643
    - -0.00021189799746935023
    tray:
    - .nan
    - .nan
    - 0.0048431527567991
  bumped: true
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors_bump/runs/dissector_calibration-20261212-084603
  wall_s: 10.702577541999744
  ticks: 502
  errors_mm:
    home:
    - 0.005338003924651275
    - -0.001348750153203582
    - 0.0014876516173462733
    blade:
    - -0.008319041100126923
    - -0.0016390581146806652
    - -0.0003105534877940954
    tray:
    - .nan
    - .nan
    - 0.00483698174026722
  bumped: true
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors_bump/runs/dissector_calibration-20261212-084614
  wall_s: 10.132363448999968
  ticks: 493
  errors_mm:
    home:
    - 0.003545531832627603
    - -0.0031241418092758976
    - 0.0013248453504966164
    blade:
    - -0.008482842090525083
    - -0.0016692552196436736
    - -0.00031421277352637844
    tray:
    - .nan
    - .nan
    - 0.0048367528475901055
  bumped: true
- seed: 20003
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors_bump/runs/dissector_calibration-20261212-084624
  wall_s: 9.43869685699974
  ticks: 483
  errors_mm:
    home:
    - 0.0032065309782010444
    - -0.001978507354255271
    - 0.002828248139067
    blade:
    - -0.004412861535576667
    - -0.0008958494558719395
    - -0.00021158494538030937
    tray:
    - .nan
    - .nan
    - 0.004843172338503792
  bumped: true
- seed: 20004
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors_bump/runs/dissector_calibration-20261212-084633
  wall_s: 10.120764025000426
  ticks: 495
  errors_mm:
    home:
    - 0.004799215237966564
    - -0.0021990998331420995
    - 0.001685962897765421
    blade:
    - -0.008368102185588214
    - -0.001648440374789061
    - -0.00031143019589580947
    tray:
    - .nan
    - .nan
    - 0.004836926901058178
  bumped: true
