format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- 0.07001700412673383
- 0.9690534266869807
- 0.14232549865994637
- -0.7717969242934423
- -1.2062961975107886
- -0.07152465871914208
- -0.3013162310235825
- -0.03210905371789629
- -0.13968123054275627
- -7.564038691133831
- 6.832948917011052
- 4.745707509528648
- -3.3180790783258667
direction_coefficients:
- 0.036984470523232546
- 0.8715342079389423
- -0.009379564106297025
- -0.05321031264443454
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 2.9958576680709177
min_speed: 0.3
max_speed: 1.4
reference_ball:
- 0.17
- -0.045
min_distance: 0.23255645011617787
max_distance: 4.848735280219993
floor:
  rolling_deceleration: 0.3
  floor_friction: 1.0
  ball_restitution: 0.55
  ball_contact_time: 0.01
strike:
- 0.0
- -0.1
- 0.0
- 1.0
- 0.0
- -0.0
- 0.0
- -3.794e-06
- -0.1
- -7.05e-07
- 1.0
- -3.0e-09
- 1.481e-06
- -2.78e-07
- -7.445e-06
- -0.1
- -1.286e-06
- 1.0
- -1.0e-08
- 2.988e-06
- -5.85e-07
- 2.2115e-05
- -0.1
- 3.768e-06
- 1.0
- 1.0e-08
- -8.885e-06
- 1.758e-06
- -8.2615e-05
- -0.1
- -1.4428e-05
- 0.999999999
- -4.1e-08
- 3.2347e-05
- -6.39e-06
- 0.000919363
- -0.1
- 0.00029217
- 0.999999999
- 1.36e-07
- -3.4009e-05
- 6.725e-06
- -0.019593231
- -0.1
- 0.013005443
- 0.998951458
- 0.00031241
- 0.044911823
- -0.008877752
- -0.052421257
- -0.1
- 0.053139958
- 0.989839901
- 0.003600679
- 0.139465865
- -0.027445924
- -0.059401989
- -0.1
- 0.08629336
- 0.978964371
- 0.007956692
- 0.200108218
- -0.03901478
- -0.060759013
- -0.1
- 0.087424688
- 0.978515117
- 0.008173374
- 0.202223701
- -0.039331108
- 0.022701113
- -0.1
- 0.02440207
- 0.99987523
- -0.00123512
- 0.013621051
- -0.007903503
residual_rms: 0.147060291058761
residual_max: 0.6784575793624343
relative_residual_max: 0.38355695984221716
kicks:
- contact_speed: 0.5
  distance: 0.3249486614609326
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8405304128241554
- contact_speed: 0.7
  distance: 0.6716575801450269
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8405448730824386
- contact_speed: 0.9
  distance: 1.0626391971922926
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8354613570390462
- contact_speed: 1.1
  distance: 1.666011941437803
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8438487350966035
- contact_speed: 0.5
  distance: 0.3554725249401269
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7541445254397696
- contact_speed: 0.7
  distance: 0.6737683063551497
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7452928904616519
- contact_speed: 0.9
  distance: 1.1114000974206464
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7268190528401453
- contact_speed: 1.1
  distance: 1.8301109646273879
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7440308975593911
- contact_speed: 0.5
  distance: 0.3753961556491863
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5993095437470931
- contact_speed: 0.7
  distance: 0.7454868783275155
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6016065772460225
- contact_speed: 0.9
  distance: 1.273265261502417
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6096892512584713
- contact_speed: 0.5
  distance: 0.4181266101063543
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.464447947734726
- contact_speed: 0.7
  distance: 0.8137544854041204
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.46413403044745616
- contact_speed: 0.9
  distance: 1.4711218346088908
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.48310669839313897
- contact_speed: 1.1
  distance: 2.3785482162133817
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4870930710577316
- contact_speed: 0.5
  distance: 0.4792676094758119
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.29881423371982735
- contact_speed: 0.7
  distance: 1.0092618327298142
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31307017343902815
- contact_speed: 0.9
  distance: 1.596946706938652
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3166582278259346
- contact_speed: 1.1
  distance: 2.463313951583132
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3248158377439434
- contact_speed: 1.3
  distance: 3.82746166541234
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3338800816642008
- contact_speed: 0.5
  distance: 0.35292563226857526
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.2707695309888091
- contact_speed: 0.7
  distance: 0.7835964503725048
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.2826245557497798
- contact_speed: 0.9
  distance: 1.372444215289936
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.28605701924214283
- contact_speed: 1.1
  distance: 2.0321805698142112
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.292157659909501
- contact_speed: 1.3
  distance: 3.329290662809807
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3045916385894899
- contact_speed: 0.5
  distance: 0.4870396414967168
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6172477976363757
- contact_speed: 0.7
  distance: 0.9722716656518093
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6008477034455204
- contact_speed: 0.9
  distance: 1.5053843740422366
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5938174729795138
- contact_speed: 1.1
  distance: 2.1259039503969066
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5774776043463336
- contact_speed: 1.3
  distance: 3.1574311715118966
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5823489375728105
- contact_speed: 0.5
  distance: 0.27560699127644134
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8286832314955326
- contact_speed: 0.7
  distance: 0.6178086915114204
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.839085477784468
- contact_speed: 0.9
  distance: 1.036988120220962
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8277601828159964
- contact_speed: 1.1
  distance: 1.5252849150293013
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.815598052577895
- contact_speed: 1.3
  distance: 1.9751178965055547
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8012220005350833
- contact_speed: 0.5
  distance: 0.3749311595097737
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6010131406564985
- contact_speed: 0.7
  distance: 0.7351027168960923
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6022633544044655
- contact_speed: 0.9
  distance: 1.2912025181522924
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6119914820614738
- contact_speed: 0.5
  distance: 0.4698887058350505
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.29950191562768486
- contact_speed: 0.7
  distance: 0.9749201882887739
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3135821962514695
- contact_speed: 0.9
  distance: 1.606991185300652
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31761521064598225
- contact_speed: 1.1
  distance: 2.510268052354186
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32572960771574655
- contact_speed: 1.3
  distance: 3.718893441374348
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3343409893343106
- contact_speed: 0.5
  distance: 0.4747020907476274
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6158168438265408
- contact_speed: 0.7
  distance: 0.9390320264948205
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5980918013541372
- contact_speed: 0.9
  distance: 1.4643161494488555
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5905843293385188
- contact_speed: 1.1
  distance: 2.1432314473995624
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5771297637311606
- contact_speed: 1.3
  distance: 3.0884157187494545
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5784849544582816
- contact_speed: 0.3
  distance: 0.33307565436101805
  ball:
  - 0.15
  - -0.03
  aim: -0.024601746363709695
  direction: -0.004254982758939732
- contact_speed: 0.4
  distance: 0.5610790610937725
  ball:
  - 0.15
  - -0.03
  aim: -0.01854654296562614
  direction: -0.009688617877373433
- contact_speed: 0.6
  distance: 0.9969471774767468
  ball:
  - 0.15
  - -0.03
  aim: -0.006436284596859995
  direction: -0.01013451265754434
- contact_speed: 0.8
  distance: 1.8639567389302825
  ball:
  - 0.15
  - -0.03
  aim: 0.005673896707609633
  direction: -0.007622229246924004
- contact_speed: 1.0
  distance: 2.7786656532612803
  ball:
  - 0.15
  - -0.03
  aim: 0.017784145947913565
  direction: -0.004635624440763463
- contact_speed: 1.2
  distance: 4.400987220235985
  ball:
  - 0.15
  - -0.03
  aim: 0.0298946081323172
  direction: -0.0004924277474085184
- contact_speed: 1.3
  distance: 4.526432610412613
  ball:
  - 0.15
  - -0.03
  aim: 0.035949964400136904
  direction: 0.0030259658613322788
- contact_speed: 1.33
  distance: 4.541382728891605
  ball:
  - 0.15
  - -0.03
  aim: 0.037766591442552074
  direction: 0.0045562204902968835
- contact_speed: 0.3
  distance: 0.19113306464038235
  ball:
  - 0.19
  - -0.03
  aim: -0.024601746363709695
  direction: -0.005087035890235074
- contact_speed: 0.4
  distance: 0.3210366732281415
  ball:
  - 0.19
  - -0.03
  aim: -0.01854654296562614
  direction: -0.009108999929264044
- contact_speed: 0.6
  distance: 0.759926146463129
  ball:
  - 0.19
  - -0.03
  aim: -0.006436284596859995
  direction: -0.011238025494483864
- contact_speed: 0.8
  distance: 1.2766879328863705
  ball:
  - 0.19
  - -0.03
  aim: 0.005673896707609633
  direction: -0.005578996585669285
- contact_speed: 1.0
  distance: 2.292994770701911
  ball:
  - 0.19
  - -0.03
  aim: 0.017784145947913565
  direction: -0.0013523745009506943
- contact_speed: 1.2
  distance: 3.172500384281429
  ball:
  - 0.19
  - -0.03
  aim: 0.0298946081323172
  direction: 0.004673748591332258
- contact_speed: 0.3
  distance: 0.3131169253867359
  ball:
  - 0.15
  - -0.07
  aim: -0.024601746363709695
  direction: 0.019930326137539593
- contact_speed: 0.4
  distance: 0.4731999063321331
  ball:
  - 0.15
  - -0.07
  aim: -0.01854654296562614
  direction: 0.00957925940160904
- contact_speed: 0.6
  distance: 0.8829799600573852
  ball:
  - 0.15
  - -0.07
  aim: -0.006436284596859995
  direction: 0.0010936159462860172
- contact_speed: 0.3
  distance: 0.1572367158294791
  ball:
  - 0.19
  - -0.07
  aim: -0.024601746363709695
  direction: 0.0502579730982379
- contact_speed: 0.4
  distance: 0.2705594403421752
  ball:
  - 0.19
  - -0.07
  aim: -0.01854654296562614
  direction: 0.016024002359484844
- contact_speed: 0.6
  distance: 0.588950298945638
  ball:
  - 0.19
  - -0.07
  aim: -0.006436284596859995
  direction: 0.003080255752716295
- contact_speed: 0.61
  distance: 0.6071009754307721
  ball:
  - 0.19
  - -0.07
  aim: -0.0058307749066816034
  direction: 0.0024439743620330544
- contact_speed: 0.3
  distance: 0.3314294201153411
  ball:
  - 0.155
  - -0.03
  aim: -0.024601746363709695
  direction: -0.007210078435523979
- contact_speed: 0.4
  distance: 0.5092366906058696
  ball:
  - 0.155
  - -0.03
  aim: -0.01854654296562614
  direction: -0.009923986334200035
- contact_speed: 0.6
  distance: 0.9148834723819079
  ball:
  - 0.155
  - -0.03
  aim: -0.006436284596859995
  direction: -0.01019260756695065
- contact_speed: 0.8
  distance: 1.7539748822921652
  ball:
  - 0.155
  - -0.03
  aim: 0.005673896707609633
  direction: -0.008733283875429538
- contact_speed: 1.0
  distance: 2.9190668207612345
  ball:
  - 0.155
  - -0.03
  aim: 0.017784145947913565
  direction: -0.00707517727535191
- contact_speed: 1.2
  distance: 3.7619610866524327
  ball:
  - 0.155
  - -0.03
  aim: 0.0298946081323172
  direction: -0.0009112936661025782
- contact_speed: 1.3
  distance: 4.615589450633559
  ball:
  - 0.155
  - -0.03
  aim: 0.035949964400136904
  direction: 0.0011052933769765457
- contact_speed: 1.4
  distance: 4.448835845249532
  ball:
  - 0.155
  - -0.03
  aim: 0.04200542829458539
  direction: 0.005213520969417646
- contact_speed: 0.3
  distance: 0.1549073797052021
  ball:
  - 0.19
  - -0.07
  aim: -0.024601746363709695
  direction: 0.051867833090559076
- contact_speed: 0.4
  distance: 0.26356863382847034
  ball:
  - 0.19
  - -0.07
  aim: -0.01854654296562614
  direction: 0.01735096692407252
- contact_speed: 0.6
  distance: 0.6438311861999071
  ball:
  - 0.19
  - -0.07
  aim: -0.006436284596859995
  direction: -0.005557856674027392
- contact_speed: 0.61
  distance: 0.6697336702920432
  ball:
  - 0.19
  - -0.07
  aim: -0.0058307749066816034
  direction: -0.006196221794282972
- contact_speed: 0.3
  distance: 0.24772972823985562
  ball:
  - 0.17
  - -0.03
  aim: -0.024601746363709695
  direction: -0.0038284665728525007
- contact_speed: 0.4
  distance: 0.3915709712721853
  ball:
  - 0.17
  - -0.03
  aim: -0.01854654296562614
  direction: -0.007346675741780435
- contact_speed: 0.6
  distance: 0.8629447032011728
  ball:
  - 0.17
  - -0.03
  aim: -0.006436284596859995
  direction: -0.01058467705886655
- contact_speed: 0.8
  distance: 1.463634180444832
  ball:
  - 0.17
  - -0.03
  aim: 0.005673896707609633
  direction: -0.006173944014045382
- contact_speed: 1.0
  distance: 2.4132018671801236
  ball:
  - 0.17
  - -0.03
  aim: 0.017784145947913565
  direction: -0.0023794789300790866
- contact_speed: 1.2
  distance: 3.911081265803437
  ball:
  - 0.17
  - -0.03
  aim: 0.0298946081323172
  direction: 0.0023118986358816977
- contact_speed: 1.3
  distance: 4.624303684519271
  ball:
  - 0.17
  - -0.03
  aim: 0.035949964400136904
  direction: 0.005078933327699688
- contact_speed: 1.4
  distance: 5.069164857338879
  ball:
  - 0.17
  - -0.03
  aim: 0.04200542829458539
  direction: 0.007499186434272637
- contact_speed: 0.3
  distance: 0.2606514493083051
  ball:
  - 0.165
  - -0.03
  aim: -0.024601746363709695
  direction: -0.0035137532361445294
- contact_speed: 0.4
  distance: 0.41002231008342366
  ball:
  - 0.165
  - -0.03
  aim: -0.01854654296562614
  direction: -0.007491306123900566
- contact_speed: 0.6
  distance: 0.8627256034109216
  ball:
  - 0.165
  - -0.03
  aim: -0.006436284596859995
  direction: -0.01069111429452578
- contact_speed: 0.8
  distance: 1.7095782667046686
  ball:
  - 0.165
  - -0.03
  aim: 0.005673896707609633
  direction: -0.008532322692729036
- contact_speed: 1.0
  distance: 2.3928871638404217
  ball:
  - 0.165
  - -0.03
  aim: 0.017784145947913565
  direction: -0.005307885609309432
- contact_speed: 1.2
  distance: 3.5880235519502888
  ball:
  - 0.165
  - -0.03
  aim: 0.0298946081323172
  direction: -0.00036541067579435677
- contact_speed: 1.3
  distance: 4.088006003315184
  ball:
  - 0.165
  - -0.03
  aim: 0.035949964400136904
  direction: 0.0016694021717395065
- contact_speed: 1.4
  distance: 4.477947344760861
  ball:
  - 0.165
  - -0.03
  aim: 0.04200542829458539
  direction: 0.004809115790100932
- contact_speed: 0.3
  distance: 0.23143771440535302
  ball:
  - 0.17
  - -0.05
  aim: -0.024601746363709695
  direction: 0.0171461086501342
- contact_speed: 0.4
  distance: 0.36351548264176325
  ball:
  - 0.17
  - -0.05
  aim: -0.01854654296562614
  direction: 0.005403501590624635
- contact_speed: 0.6
  distance: 0.7775300498715269
  ball:
  - 0.17
  - -0.05
  aim: -0.006436284596859995
  direction: -0.0058080679222373656
- contact_speed: 0.8
  distance: 1.5506172017772806
  ball:
  - 0.17
  - -0.05
  aim: 0.005673896707609633
  direction: -0.007813878794827905
- contact_speed: 1.0
  distance: 2.2431852219186688
  ball:
  - 0.17
  - -0.05
  aim: 0.017784145947913565
  direction: -0.0030487885648927747
- contact_speed: 1.2
  distance: 3.163223285423787
  ball:
  - 0.17
  - -0.05
  aim: 0.0298946081323172
  direction: -0.002451192217968486
- contact_speed: 1.3
  distance: 3.9716518737465245
  ball:
  - 0.17
  - -0.05
  aim: 0.035949964400136904
  direction: 0.0010115738163524411
- contact_speed: 1.4
  distance: 4.596903924653248
  ball:
  - 0.17
  - -0.05
  aim: 0.04200542829458539
  direction: 0.002583456817618808
- contact_speed: 0.3
  distance: 0.2604967767245783
  ball:
  - 0.165
  - -0.035
  aim: -0.024601746363709695
  direction: 0.0001809211581265182
- contact_speed: 0.4
  distance: 0.4042101892433941
  ball:
  - 0.165
  - -0.035
  aim: -0.01854654296562614
  direction: -0.004146059102168054
- contact_speed: 0.6
  distance: 0.8673439932875733
  ball:
  - 0.165
  - -0.035
  aim: -0.006436284596859995
  direction: -0.009065044979897909
- contact_speed: 0.8
  distance: 1.716259839320737
  ball:
  - 0.165
  - -0.035
  aim: 0.005673896707609633
  direction: -0.007770474082408313
- contact_speed: 1.0
  distance: 2.3695059439142665
  ball:
  - 0.165
  - -0.035
  aim: 0.017784145947913565
  direction: -0.004404273633443559
- contact_speed: 1.2
  distance: 3.58088155796317
  ball:
  - 0.165
  - -0.035
  aim: 0.0298946081323172
  direction: -0.0002661459656360235
- contact_speed: 1.3
  distance: 4.3600114375849275
  ball:
  - 0.165
  - -0.035
  aim: 0.035949964400136904
  direction: 0.0032112218626528482
- contact_speed: 1.4
  distance: 4.710881210011346
  ball:
  - 0.165
  - -0.035
  aim: 0.04200542829458539
  direction: 0.006042651609805365
- contact_speed: 0.3
  distance: 0.1943345959162617
  ball:
  - 0.18
  - -0.06
  aim: -0.024601746363709695
  direction: 0.031615808066096845
- contact_speed: 0.4
  distance: 0.3052372880137343
  ball:
  - 0.18
  - -0.06
  aim: -0.01854654296562614
  direction: 0.012485037130588957
- contact_speed: 0.6
  distance: 0.7081983324417405
  ball:
  - 0.18
  - -0.06
  aim: -0.006436284596859995
  direction: -0.0051706581050740465
- contact_speed: 0.8
  distance: 1.2331290721705366
  ball:
  - 0.18
  - -0.06
  aim: 0.005673896707609633
  direction: -0.0027967042885554557
- contact_speed: 1.0
  distance: 1.988836137308618
  ball:
  - 0.18
  - -0.06
  aim: 0.017784145947913565
  direction: -0.002701605504322429
- contact_speed: 1.2
  distance: 2.9797016489859103
  ball:
  - 0.18
  - -0.06
  aim: 0.0298946081323172
  direction: -0.002293998615798339
- contact_speed: 1.3
  distance: 3.72924435504429
  ball:
  - 0.18
  - -0.06
  aim: 0.035949964400136904
  direction: 0.0005954115342024956
- contact_speed: 0.3
  distance: 0.2879349162341165
  ball:
  - 0.155
  - -0.06
  aim: -0.024601746363709695
  direction: 0.019537767338417833
- contact_speed: 0.4
  distance: 0.4340211759924985
  ball:
  - 0.155
  - -0.06
  aim: -0.01854654296562614
  direction: 0.009273015834973702
- contact_speed: 0.6
  distance: 0.8735837323690335
  ball:
  - 0.155
  - -0.06
  aim: -0.006436284596859995
  direction: -0.004875575666158959
- contact_speed: 0.8
  distance: 1.4637190230665533
  ball:
  - 0.155
  - -0.06
  aim: 0.005673896707609633
  direction: -0.006433491821086154
- contact_speed: 1.0
  distance: 2.345048321701193
  ball:
  - 0.155
  - -0.06
  aim: 0.017784145947913565
  direction: -0.0069577457822343645
- contact_speed: 1.2
  distance: 3.691673640302696
  ball:
  - 0.155
  - -0.06
  aim: 0.0298946081323172
  direction: -0.005410499627957095
- contact_speed: 1.3
  distance: 4.288592870749095
  ball:
  - 0.155
  - -0.06
  aim: 0.035949964400136904
  direction: -0.0045810627047621075
- contact_speed: 1.4
  distance: 4.612357662028637
  ball:
  - 0.155
  - -0.06
  aim: 0.04200542829458539
  direction: -0.0016102966323896485
- contact_speed: 0.3
  distance: 0.3172508743244679
  ball:
  - 0.155
  - -0.045
  aim: -0.024601746363709695
  direction: 0.004026464848735298
- contact_speed: 0.4
  distance: 0.47965039941773696
  ball:
  - 0.155
  - -0.045
  aim: -0.01854654296562614
  direction: -0.0020059669124377335
- contact_speed: 0.6
  distance: 0.9648001165068586
  ball:
  - 0.155
  - -0.045
  aim: -0.006436284596859995
  direction: -0.008914866573767558
- contact_speed: 0.8
  distance: 1.6214234787442376
  ball:
  - 0.155
  - -0.045
  aim: 0.005673896707609633
  direction: -0.007989365751484734
- contact_speed: 1.0
  distance: 2.6902608622293185
  ball:
  - 0.155
  - -0.045
  aim: 0.017784145947913565
  direction: -0.0075792651265749285
- contact_speed: 1.2
  distance: 4.226443122377772
  ball:
  - 0.155
  - -0.045
  aim: 0.0298946081323172
  direction: -0.0037979108116964803
- contact_speed: 1.3
  distance: 4.693580300109332
  ball:
  - 0.155
  - -0.045
  aim: 0.035949964400136904
  direction: -0.0015737603680353804
- contact_speed: 1.4
  distance: 4.85582341924555
  ball:
  - 0.155
  - -0.045
  aim: 0.04200542829458539
  direction: 0.0025141419276694817
- contact_speed: 0.3
  distance: 0.17150353056013604
  ball:
  - 0.19
  - -0.05
  aim: -0.024601746363709695
  direction: 0.02033894273240751
- contact_speed: 0.4
  distance: 0.3022945609820766
  ball:
  - 0.19
  - -0.05
  aim: -0.01854654296562614
  direction: -6.846770847355895e-05
- contact_speed: 0.6
  distance: 0.7097188226225629
  ball:
  - 0.19
  - -0.05
  aim: -0.006436284596859995
  direction: -0.008777491256677351
- contact_speed: 0.8
  distance: 1.2128124653268135
  ball:
  - 0.19
  - -0.05
  aim: 0.005673896707609633
  direction: -0.004892922242115172
- contact_speed: 1.0
  distance: 2.113257970668737
  ball:
  - 0.19
  - -0.05
  aim: 0.017784145947913565
  direction: -0.003251396171802694
- contact_speed: 1.13
  distance: 2.865833366787583
  ball:
  - 0.19
  - -0.05
  aim: 0.025655913072442468
  direction: -0.002134937120872723
- contact_speed: 0.3
  distance: 0.20327341185303216
  ball:
  - 0.185
  - -0.04
  aim: -0.024601746363709695
  direction: 0.004783805498731847
- contact_speed: 0.4
  distance: 0.32670726905544084
  ball:
  - 0.185
  - -0.04
  aim: -0.01854654296562614
  direction: -0.0029608826755239113
- contact_speed: 0.6
  distance: 0.7459869453092481
  ball:
  - 0.185
  - -0.04
  aim: -0.006436284596859995
  direction: -0.010161901182351215
- contact_speed: 0.8
  distance: 1.2473085451818045
  ball:
  - 0.185
  - -0.04
  aim: 0.005673896707609633
  direction: -0.006860678695295632
- contact_speed: 1.0
  distance: 2.200696598436311
  ball:
  - 0.185
  - -0.04
  aim: 0.017784145947913565
  direction: -0.0029625283415269537
- contact_speed: 1.2
  distance: 3.4383074225363672
  ball:
  - 0.185
  - -0.04
  aim: 0.0298946081323172
  direction: 0.00010724039902748118
- contact_speed: 1.3
  distance: 4.318860060537148
  ball:
  - 0.185
  - -0.04
  aim: 0.035949964400136904
  direction: 0.003336455603887861
- contact_speed: 1.32
  distance: 3.8698764899799367
  ball:
  - 0.185
  - -0.04
  aim: 0.03716104798859236
  direction: 0.005171363948896598
- contact_speed: 0.3
  distance: 0.24552062652545656
  ball:
  - 0.17
  - -0.05
  aim: -0.024601746363709695
  direction: 0.009614681924482501
- contact_speed: 0.4
  distance: 0.39273953710913323
  ball:
  - 0.17
  - -0.05
  aim: -0.01854654296562614
  direction: -0.0007548110784761507
- contact_speed: 0.6
  distance: 0.7519496609428377
  ball:
  - 0.17
  - -0.05
  aim: -0.006436284596859995
  direction: -0.005619426224508256
- contact_speed: 0.8
  distance: 1.514803888011179
  ball:
  - 0.17
  - -0.05
  aim: 0.005673896707609633
  direction: -0.008488503453470244
- contact_speed: 1.0
  distance: 2.250474006139367
  ball:
  - 0.17
  - -0.05
  aim: 0.017784145947913565
  direction: -0.0034595847765381787
- contact_speed: 1.2
  distance: 3.1452089799603997
  ball:
  - 0.17
  - -0.05
  aim: 0.0298946081323172
  direction: -0.0030842998835268498
- contact_speed: 1.3
  distance: 3.739307175059173
  ball:
  - 0.17
  - -0.05
  aim: 0.035949964400136904
  direction: -0.002071051669621428
- contact_speed: 1.4
  distance: 4.499714194518674
  ball:
  - 0.17
  - -0.05
  aim: 0.04200542829458539
  direction: 0.00236765962074753
- contact_speed: 0.3
  distance: 0.22162022839312995
  ball:
  - 0.175
  - -0.04
  aim: -0.024601746363709695
  direction: 0.006703878339504528
- contact_speed: 0.4
  distance: 0.35071304441346
  ball:
  - 0.175
  - -0.04
  aim: -0.01854654296562614
  direction: -0.0025938898805406008
- contact_speed: 0.6
  distance: 0.7682278941972238
  ball:
  - 0.175
  - -0.04
  aim: -0.006436284596859995
  direction: -0.00937907198519495
- contact_speed: 0.8
  distance: 1.3682572359880463
  ball:
  - 0.175
  - -0.04
  aim: 0.005673896707609633
  direction: -0.0069564833087991836
- contact_speed: 1.0
  distance: 2.1830366249057205
  ball:
  - 0.175
  - -0.04
  aim: 0.017784145947913565
  direction: -0.0049900927964447546
- contact_speed: 1.2
  distance: 3.369563381856137
  ball:
  - 0.175
  - -0.04
  aim: 0.0298946081323172
  direction: -0.0012814029338896957
- contact_speed: 1.3
  distance: 4.237115797204288
  ball:
  - 0.175
  - -0.04
  aim: 0.035949964400136904
  direction: 0.0016596719564406272
- contact_speed: 1.4
  distance: 4.867809513563586
  ball:
  - 0.175
  - -0.04
  aim: 0.04200542829458539
  direction: 0.004228597943034985
- contact_speed: 0.3
  distance: 0.2664700677168128
  ball:
  - 0.16
  - -0.055
  aim: -0.024601746363709695
  direction: 0.015900085146956615
- contact_speed: 0.4
  distance: 0.41837689927494537
  ball:
  - 0.16
  - -0.055
  aim: -0.01854654296562614
  direction: 0.00498436500446074
- contact_speed: 0.6
  distance: 0.8689911594449152
  ball:
  - 0.16
  - -0.055
  aim: -0.006436284596859995
  direction: -0.006888659943999134
- contact_speed: 0.8
  distance: 1.4756969349217557
  ball:
  - 0.16
  - -0.055
  aim: 0.005673896707609633
  direction: -0.007125363400224491
- contact_speed: 1.0
  distance: 2.392830421961477
  ball:
  - 0.16
  - -0.055
  aim: 0.017784145947913565
  direction: -0.0072182489544806005
- contact_speed: 1.2
  distance: 3.822421453650446
  ball:
  - 0.16
  - -0.055
  aim: 0.0298946081323172
  direction: -0.005661333790065671
- contact_speed: 1.3
  distance: 4.506456769720335
  ball:
  - 0.16
  - -0.055
  aim: 0.035949964400136904
  direction: -0.004332042744028501
- contact_speed: 1.4
  distance: 4.882803250172613
  ball:
  - 0.16
  - -0.055
  aim: 0.04200542829458539
  direction: -0.001767834137838246
- contact_speed: 0.3
  distance: 0.18885489758022486
  ball:
  - 0.185
  - -0.045
  aim: -0.024601746363709695
  direction: 0.012170490164258444
- contact_speed: 0.4
  distance: 0.30588246974966526
  ball:
  - 0.185
  - -0.045
  aim: -0.01854654296562614
  direction: 0.0009531617268295624
- contact_speed: 0.6
  distance: 0.7140827742184443
  ball:
  - 0.185
  - -0.045
  aim: -0.006436284596859995
  direction: -0.009716253345188936
- contact_speed: 0.8
  distance: 1.228367004550307
  ball:
  - 0.185
  - -0.045
  aim: 0.005673896707609633
  direction: -0.007582570365023175
- contact_speed: 1.0
  distance: 2.1159009360058665
  ball:
  - 0.185
  - -0.045
  aim: 0.017784145947913565
  direction: -0.003952564879064863
- contact_speed: 1.2
  distance: 3.30079592109698
  ball:
  - 0.185
  - -0.045
  aim: 0.0298946081323172
  direction: -0.0014940220997163634
- contact_speed: 1.3
  distance: 4.138308301152613
  ball:
  - 0.185
  - -0.045
  aim: 0.035949964400136904
  direction: 0.0018642554094208698
glancing: []
