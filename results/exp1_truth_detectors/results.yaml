- seed: 10000
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-083912
  wall_s: 17.85535148999952
  ticks: 840
  errors_mm:
    home:
    - 0.0022721241100734915
    - -0.002781184237006528
    - 0.0024655338923512318
    blade:
    - -0.00480286016372338
    - -0.0011715492173498205
    - -6.145163643304841e-05
    tray:
    - .nan
    - .nan
    - 0.004687712291583011
  bumped: false
- seed: 10001
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-083930
  wall_s: 16.142357661999995
  ticks: 826
  errors_mm:
    home:
    - 0.0027815479564415
    - -0.0018326535521227924
    - 0.0037299091724744358
    blade:
    - -0.004753877791536069
    - -0.0011614568217300984
    - -6.068198927096091e-05
    tray:
    - .nan
    - .nan
    - 0.004687808532966301
  bumped: false
- seed: 10002
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-083946
  wall_s: 16.728218420000303
  ticks: 859
  errors_mm:
    home:
    - 0.005614141565096361
    - -0.0023941064753744286
    - 0.0020563896062776622
    blade:
    - -0.00449704810242838
    - -0.0011087407877239457
    - -5.975655253132572e-05
    tray:
    - .nan
    - .nan
    - 0.0046879242559698464
  bumped: false
- seed: 10003
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084003
  wall_s: 15.719247533999805
  ticks: 837
  errors_mm:
    home:
    - 0.0028726765278624953
    - -0.0015477486972704354
    - 0.0026327692501399726
    blade:
    - -0.004745136040412035
    - -0.0011594945366596222
    - -6.111714106373256e-05
    tray:
    - .nan
    - .nan
    - 0.004687754119058809
  bumped: false
- seed: 10004
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084019
  wall_s: 16.251390928000546
  ticks: 836
  errors_mm:
    home:
    - 0.0036297010064699864
    - -0.001511532288932358
    - 0.0016412520289231906
    blade:
    - -0.004674187830267329
    - -0.0011452228756897967
    - -6.10293024146813e-05
    tray:
    - .nan
    - .nan
    - 0.004687765103190031
  bumped: false
- seed: 10005
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084035
  wall_s: 16.40955089199997
  ticks: 834
  errors_mm:
    home:
    - 0.004614057632999902
    - -0.002889353054917592
    - 0.0027279781357647153
    blade:
    - -0.004584944364458352
    - -0.001127742623713857
    - -5.9840529542270815e-05
    tray:
    - .nan
    - .nan
    - 0.004687913754671172
  bumped: false
- seed: 10006
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084051
  wall_s: 17.29763172099956
  ticks: 862
  errors_mm:
    home:
    - 0.005445146523608856
    - -0.0017538857717627253
    - 0.0027338937268687005
    blade:
    - -0.004511587943226914
    - -0.001111541594404116
    - -5.964125015816535e-05
    tray:
    - .nan
    - .nan
    - 0.0046879386740001795
  bumped: false
- seed: 10007
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084109
  wall_s: 16.86094110399972
  ticks: 838
  errors_mm:
    home:
    - 0.004143502502502088
    - -0.0018339124689773598
    - 0.0030381776520371205
    blade:
    - -0.004627192949541495
    - -0.0011359022155884304
    - -6.0110337177320615e-05
    tray:
    - .nan
    - .nan
    - 0.004687880016183044
  bumped: false
- seed: 10008
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084125
  wall_s: 16.346515174999695
  ticks: 861
  errors_mm:
    home:
    - 0.0038531630329962352
    - -0.0017065460466874356
    - 0.0017125151642285346
    blade:
    - -0.004653635769427638
    - -0.0011411680164274004
    - -6.083596041571582e-05
    tray:
    - .nan
    - .nan
    - 0.004687789279887511
  bumped: false
- seed: 10009
  speed_mm_s: 1.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084142
  wall_s: 16.813453407000452
  ticks: 876
  errors_mm:
    home:
    - 0.004111627450885862
    - -0.001186796660262189
    - 0.0012246846503730922
    blade:
    - -0.00462992476925865
    - -0.0011359793483861722
    - -6.0962297771766314e-05
    tray:
    - .nan
    - .nan
    - 0.0046877734820081965
  bumped: false
- seed: 20000
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084159
  wall_s: 9.515870350999649
  ticks: 493
  errors_mm:
    home:
    - 0.003142570056348632
    - -0.002678933663646603
    - 0.001856360166471859
    blade:
    - -0.004429365176281863
    - -0.0008953021907436777
    - -0.0001895899613336951
    tray:
    - .nan
    - .nan
    - 0.004844540236681496
  bumped: false
- seed: 20001
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084208
  wall_s: 9.940610826000011
  ticks: 502
  errors_mm:
    home:
    - 0.005338003924651275
    - -0.001348750153203582
    - 0.0014876516173462733
    blade:
    - -0.00833904964584508
    - -0.0016358334042561183
    - -0.00027217183954417125
    tray:
    - .nan
    - .nan
    - 0.004839374649603997
  bumped: false
- seed: 20002
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084218
  wall_s: 9.515403450999656
  ticks: 493
  errors_mm:
    home:
    - 0.003545531832627603
    - -0.0031241418092758976
    - 0.0013248453504966164
    blade:
    - -0.008503120478311758
    - -0.001665978988567076
    - -0.0002752096786389302
    tray:
    - .nan
    - .nan
    - 0.0048391846293125125
  bumped: false
- seed: 20003
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084228
  wall_s: 9.536710953999318
  ticks: 483
  errors_mm:
    home:
    - 0.0032065309782010444
    - -0.001978507354255271
    - 0.002828248139067
    blade:
    - -0.0044262230291496965
    - -0.0008944449436203286
    - -0.0001892900181883306
    tray:
    - .nan
    - .nan
    - 0.004844558998356661
  bumped: false
- seed: 20004
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084237
  wall_s: 10.629345942000327
  ticks: 495
  errors_mm:
    home:
    - 0.004799215237966564
    - -0.0021990998331420995
    - 0.001685962897765421
    blade:
    - -0.008388191664293117
    - -0.0016451991079484288
    - -0.00027286233585255103
    tray:
    - .nan
    - .nan
    - 0.0048393314581735465
  bumped: false
- seed: 20005
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084248
  wall_s: 9.427544339000633
  ticks: 495
  errors_mm:
    home:
    - 0.0063526025505452706
    - -0.0017164061187868356
    - 0.0014229230034070498
    blade:
    - -0.008247648858745378
    - -0.0016200640645365639
    - -0.0002702709449004033
    tray:
    - .nan
    - .nan
    - 0.004839493552644854
  bumped: false
- seed: 20006
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084257
  wall_s: 9.348728086999472
  ticks: 486
  errors_mm:
    home:
    - 0.0046486026234306334
    - -0.004176040080696112
    - 0.002604268207887799
    blade:
    - -0.00840245900494483
    - -0.0016495157191748148
    - -0.00027216398806922373
    tray:
    - .nan
    - .nan
    - 0.00483937514019999
  bumped: false
- seed: 20007
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084307
  wall_s: 9.494117402000484
  ticks: 484
  errors_mm:
    home:
    - 0.002821534725244419
    - -0.004066829270155722
    - 0.001898069390306773
    blade:
    - -0.004444988905142964
    - -0.0008987727451458341
    - -0.0001898854554456193
    tray:
    - .nan
    - .nan
    - 0.004844521753188019
  bumped: false
- seed: 20008
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084316
  wall_s: 9.092491689999406
  ticks: 490
  errors_mm:
    home:
    - 0.002019620985418442
    - -0.003167406169402966
    - 0.0009834803518970147
    blade:
    - -0.004483415127720946
    - -0.000905133459076751
    - -0.00019152332615703926
    tray:
    - .nan
    - .nan
    - 0.004844419302862661
  bumped: false
- seed: 20009
  speed_mm_s: 2.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084325
  wall_s: 8.813345959999424
  ticks: 480
  errors_mm:
    home:
    - 0.0055693822172906944
    - -0.005437259387861559
    - 0.0016558663287542003
    blade:
    - -0.0083191506923431
    - -0.0016359479853599623
    - -0.00027073292685599883
    tray:
    - .nan
    - .nan
    - 0.004839464654796757
  bumped: false
- seed: 30000
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084334
  wall_s: 6.990483778000453
  ticks: 373
  errors_mm:
    home:
    - 0.006141393685687944
    - -0.004315871084734681
    - 0.0010325254779490933
    blade:
    - -0.005215634105265053
    - -0.0004986612256070658
    - 0.00011389047050761291
    tray:
    - .nan
    - .nan
    - 0.007638407098736934
  bumped: false
- seed: 30001
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084341
  wall_s: 6.985412085999997
  ticks: 369
  errors_mm:
    home:
    - 0.006379539852267044
    - -0.00330170932805413
    - 0.0014996628144508578
    blade:
    - -0.005205670558854763
    - -0.000497465181604639
    - 0.00011381928547416464
    tray:
    - .nan
    - .nan
    - 0.007638401981050265
  bumped: false
- seed: 30002
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084348
  wall_s: 6.64382184599981
  ticks: 368
  errors_mm:
    home:
    - 0.005280764544506383
    - -0.002518078153665556
    - 0.0025483629597110847
    blade:
    - -0.005251761550163792
    - -0.0005015320015736507
    - 0.00011502977924101287
    tray:
    - .nan
    - .nan
    - 0.007638489009728801
  bumped: false
- seed: 30003
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084355
  wall_s: 7.489336168999216
  ticks: 381
  errors_mm:
    home:
    - 0.00689305175262416
    - -0.002303874439359788
    - 0.0015913866827104357
    blade:
    - -0.005184211148058239
    - -0.000495205446070031
    - 0.00011341787718629348
    tray:
    - .nan
    - .nan
    - 0.007638373121975747
  bumped: false
- seed: 30004
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084402
  wall_s: 7.763088078999317
  ticks: 385
  errors_mm:
    home:
    - 0.007000187006327906
    - -0.0020319072799429706
    - 0.0012131757794159057
    blade:
    - -0.005179741151983762
    - -0.0004947221539005113
    - 0.00011323483107844367
    tray:
    - .nan
    - .nan
    - 0.007638359961856622
  bumped: false
- seed: 30005
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084410
  wall_s: 7.464746061999904
  ticks: 382
  errors_mm:
    home:
    - 0.004506772924389225
    - -0.001478453661329695
    - 0.0007829619125150202
    blade:
    - -0.005284362790818705
    - -0.0005042937824982801
    - 0.00011524707997159567
    tray:
    - .nan
    - .nan
    - 0.007638504632079275
  bumped: false
- seed: 30006
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084418
  wall_s: 7.337298516999908
  ticks: 380
  errors_mm:
    home:
    - 0.004248794466544496
    - -0.001516164507575013
    - 0.0006297241020874935
    blade:
    - -0.005295247517213284
    - -0.0005053096123701834
    - 0.000115424825809896
    tray:
    - .nan
    - .nan
    - 0.00763851741112012
  bumped: false
- seed: 30007
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084425
  wall_s: 7.476531126999362
  ticks: 377
  errors_mm:
    home:
    - 0.005059659073780495
    - -0.004068336813339556
    - 0.0009000225487070566
    blade:
    - -0.005261050868855819
    - -0.0005028163517308712
    - 0.00011477645631021005
    tray:
    - .nan
    - .nan
    - 0.007638470796555339
  bumped: false
- seed: 30008
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084432
  wall_s: 7.858327083999939
  ticks: 364
  errors_mm:
    home:
    - 0.0034645798510464375
    - -0.0017841913499505608
    - 0.0030673882401606534
    blade:
    - -0.005328397141354799
    - -0.0005084054369981459
    - 0.00011671190135166399
    tray:
    - .nan
    - .nan
    - 0.007638609946861834
  bumped: false
- seed: 30009
  speed_mm_s: 3.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084440
  wall_s: 7.638434785000754
  ticks: 376
  errors_mm:
    home:
    - 0.0026656824726160266
    - -0.0044822339966631266
    - 0.0013357901226117973
    blade:
    - -0.005362266367646953
    - -0.0005122516138253559
    - 0.00011690020546666347
    tray:
    - .nan
    - .nan
    - 0.007638623484588607
  bumped: false
- seed: 40000
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084448
  wall_s: 5.95970316399962
  ticks: 324
  errors_mm:
    home:
    - 0.003973935437577893
    - -0.004608161610467505
    - 0.0038339440500712954
    blade:
    - -0.007314614627106494
    - -0.0005061791793923476
    - 8.11371348281682e-05
    tray:
    - .nan
    - .nan
    - 0.005411127695890173
  bumped: false
- seed: 40001
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084454
  wall_s: 6.244983814999614
  ticks: 329
  errors_mm:
    home:
    - 0.0036478202687030715
    - -0.0022159640617574043
    - 0.0006086761671176646
    blade:
    - -0.007330405345928739
    - -0.0005065303570809192
    - 8.043264978550724e-05
    tray:
    - .nan
    - .nan
    - 0.0054110988954926146
  bumped: false
- seed: 40002
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084500
  wall_s: 6.49311982800009
  ticks: 335
  errors_mm:
    home:
    - 0.0056845844884774125
    - -0.002166570759851311
    - 0.0007590193673931936
    blade:
    - -0.007232256171399058
    - -0.000500531594720087
    - 7.988079728238517e-05
    tray:
    - .nan
    - .nan
    - 0.005411076337633858
  bumped: false
- seed: 40003
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084507
  wall_s: 6.28997521600013
  ticks: 335
  errors_mm:
    home:
    - 0.003575053574226331
    - -0.0027956133624029464
    - 0.00031627915176431995
    blade:
    - -0.007333921823199489
    - -0.0005069036488930578
    - 8.03704382997239e-05
    tray:
    - .nan
    - .nan
    - 0.0054110963521525265
  bumped: false
- seed: 40004
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084513
  wall_s: 6.120594678000089
  ticks: 328
  errors_mm:
    home:
    - 0.00426407510649733
    - -0.004281060337987583
    - 0.0009382616936636623
    blade:
    - -0.007300614743118786
    - -0.0005052727806760231
    - 8.031380216198159e-05
    tray:
    - .nan
    - .nan
    - 0.005411094037630392
  bumped: false
- seed: 40005
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084519
  wall_s: 6.012733514000502
  ticks: 325
  errors_mm:
    home:
    - 0.005317320362308238
    - -0.0026861257177224615
    - 0.0013477654647431336
    blade:
    - -0.0072498944698672855
    - -0.0005017437447640986
    - 8.013234685859061e-05
    tray:
    - .nan
    - .nan
    - 0.005411086620766582
  bumped: false
- seed: 40006
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084525
  wall_s: 6.405660818999422
  ticks: 339
  errors_mm:
    home:
    - 0.005220064405137236
    - -0.001264233596939448
    - 0.0006472010773177317
    blade:
    - -0.007254582953231875
    - -0.0005016581491909164
    - 8.000049925249187e-05
    tray:
    - .nan
    - .nan
    - 0.0054110812306062146
  bumped: false
- seed: 40007
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084532
  wall_s: 6.375758463000238
  ticks: 335
  errors_mm:
    home:
    - 0.003281018990182929
    - -0.00553783083676899
    - 0.0011671560121758375
    blade:
    - -0.007348132440998597
    - -0.0005084972488220955
    - 8.063726331602084e-05
    tray:
    - .nan
    - .nan
    - 0.00541110725989347
  bumped: false
- seed: 40008
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084538
  wall_s: 6.768775192999783
  ticks: 340
  errors_mm:
    home:
    - 0.005828967869962071
    - -0.0012220245194257586
    - 0.0007413305878944811
    blade:
    - -0.007225333439779206
    - -0.0004998555492456944
    - 7.98456484626513e-05
    tray:
    - .nan
    - .nan
    - 0.005411074900872336
  bumped: false
- seed: 40009
  speed_mm_s: 4.0
  status: succeeded
  reason: ''
  run_dir: results/exp1_truth_detectors/runs/dissector_calibration-20261212-084545
  wall_s: 5.80761100699965
  ticks: 324
  errors_mm:
    home:
    - 0.004502564200785855
    - -0.001857519309323834
    - 0.00100153915269766
    blade:
    - -0.0072891283352582836
    - -0.0005039206205838127
    - 8.029254391658469e-05
    tray:
    - .nan
    - .nan
    - 0.005411093168811931
  bumped: false
