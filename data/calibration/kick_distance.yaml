format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- 0.014848213813173769
- 1.1435541831304168
- 0.021533053682392334
- 1.1896085877852125
- -0.608320780288909
- -0.13890486745240657
- -0.2317074449786515
- -0.05308396837167671
- -0.11109600409475505
- -14.795933869870462
- 5.0532802430512405
- 9.952846079547104
- -2.2083541532262316
direction_coefficients:
- 0.03403179573170148
- 0.8780218758585789
- -0.022980396106626888
- -0.04933507263989301
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 2.595401231497184
min_speed: 0.3
max_speed: 1.5
reference_ball:
- 0.17
- -0.045
min_distance: 0.21582296858861683
max_distance: 5.272534365190205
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
residual_rms: 0.17058390926377257
residual_max: 0.7334083878183448
relative_residual_max: 0.36586787951914496
kicks:
- contact_speed: 0.3
  distance: 0.3215017394394459
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.016336358691831684
- contact_speed: 0.4
  distance: 0.5361839791933305
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.005520635281929598
- contact_speed: 0.6
  distance: 1.0856064573203446
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.005810833699994377
- contact_speed: 0.8
  distance: 1.8360418185344431
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.01274426853496251
- contact_speed: 1.0
  distance: 2.7912977947419058
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.0196130029309348
- contact_speed: 1.2
  distance: 4.368309197189708
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02575653652296686
- contact_speed: 1.34
  distance: 4.2402700902081385
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02792328488357946
- contact_speed: 0.3
  distance: 0.1829146228469004
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.01646359073335744
- contact_speed: 0.4
  distance: 0.30513932530481785
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.006417116559863909
- contact_speed: 0.6
  distance: 0.7193371550868678
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.0050395241769610665
- contact_speed: 0.8
  distance: 1.2753255180671454
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.010369737486419799
- contact_speed: 1.0
  distance: 2.2805522410937273
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.016410234544566117
- contact_speed: 1.2
  distance: 3.2140025522447977
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01995076931290634
- contact_speed: 0.3
  distance: 0.29094408584833115
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.04751083364214182
- contact_speed: 0.4
  distance: 0.45524782345516307
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.028118591375011534
- contact_speed: 0.6
  distance: 0.9217969893449584
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.004197293772611035
- contact_speed: 0.71
  distance: 1.1905407288601886
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: -0.003932208579321171
- contact_speed: 0.4
  distance: 0.25569283638311185
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.03926431457326889
- contact_speed: 0.6
  distance: 0.6127110992100312
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.004519627984087301
- contact_speed: 0.3
  distance: 0.3151598975510265
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.013846062218606153
- contact_speed: 0.4
  distance: 0.4925153005664899
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.005296499978860224
- contact_speed: 0.6
  distance: 1.0051990923529146
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.006950704554713861
- contact_speed: 0.8
  distance: 1.7210881946724574
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.014051808371738242
- contact_speed: 1.0
  distance: 2.912928601818796
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02220106137805364
- contact_speed: 1.2
  distance: 4.155172804373418
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.027525791805361632
- contact_speed: 1.35
  distance: 4.341259346019858
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02911850022016048
- contact_speed: 1.41
  distance: 4.29475787702002
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.030323028569557015
- contact_speed: 0.4
  distance: 0.250387770422884
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.039353183172747025
- contact_speed: 0.6
  distance: 0.6044726442548811
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.003799478553848613
- contact_speed: 0.3
  distance: 0.23523301622882428
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.018565641009384678
- contact_speed: 0.4
  distance: 0.372711339350285
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.008553510850265202
- contact_speed: 0.6
  distance: 0.8305666065240861
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.004265668689464525
- contact_speed: 0.8
  distance: 1.487620848548745
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.010758264249595209
- contact_speed: 1.0
  distance: 2.4031043185559735
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.01762344112617632
- contact_speed: 1.2
  distance: 3.7965602845179625
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.023031626812195023
- contact_speed: 1.35
  distance: 4.894701881049424
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.02630598211693663
- contact_speed: 1.5
  distance: 4.917221739043892
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.029067409111809956
- contact_speed: 0.3
  distance: 0.25355762409761773
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.017432641922704814
- contact_speed: 0.4
  distance: 0.4446199951135506
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.004555368706279452
- contact_speed: 0.6
  distance: 0.838579171063349
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.005956526840020223
- contact_speed: 0.8
  distance: 1.604086983493298
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.013676369245993275
- contact_speed: 1.0
  distance: 2.437712282634284
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.020302156372905472
- contact_speed: 1.2
  distance: 3.592616602704424
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.02546018733027361
- contact_speed: 1.35
  distance: 4.242790557409046
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.029384909765672713
- contact_speed: 1.5
  distance: 5.440656381899635
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.030192574311111695
- contact_speed: 0.3
  distance: 0.22496035206919293
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.04077579221328809
- contact_speed: 0.4
  distance: 0.3904304613995338
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.015532510393119993
- contact_speed: 0.6
  distance: 0.7454732705418301
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.0005638476191414988
- contact_speed: 0.8
  distance: 1.4427138456273099
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.012089244846311051
- contact_speed: 1.0
  distance: 2.177177399174119
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.019627327656179108
- contact_speed: 1.2
  distance: 3.2108061220685635
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.027981462359346336
- contact_speed: 1.35
  distance: 4.36481469801393
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03151906014639076
- contact_speed: 1.5
  distance: 4.9843090034431405
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.034420447837176196
- contact_speed: 0.3
  distance: 0.2507926950275334
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.02342352838191219
- contact_speed: 0.4
  distance: 0.3962962103517651
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.011675649392423933
- contact_speed: 0.6
  distance: 0.8208700626284696
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.0024586288812768575
- contact_speed: 0.8
  distance: 1.6811635463796006
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.012595734722791966
- contact_speed: 1.0
  distance: 2.368462432254696
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.01966905428241792
- contact_speed: 1.2
  distance: 3.6350034089255856
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02500756064227875
- contact_speed: 1.35
  distance: 4.346329515635197
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02965691855677079
- contact_speed: 1.5
  distance: 5.013037920519833
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.029847207675017487
- contact_speed: 0.3
  distance: 0.18865454337697019
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.05910490556088331
- contact_speed: 0.4
  distance: 0.3010597139560691
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.03241953151693652
- contact_speed: 0.6
  distance: 0.6736979616911182
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.004116926141965683
- contact_speed: 0.8
  distance: 1.3472765072313533
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.009954956973624626
- contact_speed: 1.0
  distance: 2.0241820066310785
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.017310650594137833
- contact_speed: 1.2
  distance: 3.021538269169868
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.027416416571678
- contact_speed: 1.35
  distance: 4.16026493298476
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03278112022419438
- contact_speed: 1.4
  distance: 4.542152362044013
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03515672884141963
- contact_speed: 0.3
  distance: 0.2742732131528277
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.043142096787146485
- contact_speed: 0.4
  distance: 0.4198364685008091
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.02739366513780464
- contact_speed: 0.6
  distance: 0.8414811330489534
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.0011586547680154775
- contact_speed: 0.8
  distance: 1.7196819993921646
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.013584340346519062
- contact_speed: 1.0
  distance: 2.33452923625673
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.02246349906559497
- contact_speed: 1.2
  distance: 3.5487924191973037
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03191616334056995
- contact_speed: 1.35
  distance: 4.471429292051571
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03643347767303655
- contact_speed: 1.5
  distance: 4.5232919696202645
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.038385409082137556
- contact_speed: 0.3
  distance: 0.29770010869284913
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.027490297518204206
- contact_speed: 0.4
  distance: 0.4610732943687972
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.014847480287409195
- contact_speed: 0.6
  distance: 0.915262944220555
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.0034893933789097407
- contact_speed: 0.8
  distance: 1.5239371412109568
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.014319189251904306
- contact_speed: 1.0
  distance: 2.673646624547208
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.022830915902996123
- contact_speed: 1.2
  distance: 4.245419282064248
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.029508798955262025
- contact_speed: 1.35
  distance: 4.7763773939251
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.033109048785631694
- contact_speed: 1.49
  distance: 4.636554912975046
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.03462997764700767
- contact_speed: 0.3
  distance: 0.16354395904398394
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.04551124349074783
- contact_speed: 0.4
  distance: 0.28559399384740203
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.018585358240820193
- contact_speed: 0.6
  distance: 0.6738109071355932
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.0017322431369580717
- contact_speed: 0.8
  distance: 1.1851951849068003
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.010342188254273972
- contact_speed: 1.0
  distance: 2.0951318483508783
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.018320590385624672
- contact_speed: 1.13
  distance: 2.86580236005467
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.024012642836890367
- contact_speed: 0.3
  distance: 0.19214515278835817
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.02881150567986978
- contact_speed: 0.4
  distance: 0.3091526226954096
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.013912984024991514
- contact_speed: 0.6
  distance: 0.7140258983414955
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.0028258664845435314
- contact_speed: 0.8
  distance: 1.2449173876204518
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.009992260463810083
- contact_speed: 1.0
  distance: 2.181136338816632
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.01793328126502833
- contact_speed: 1.2
  distance: 3.4758611764130714
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02525616507934852
- contact_speed: 1.32
  distance: 3.9341153663251203
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02618982373009256
- contact_speed: 0.3
  distance: 0.23076161606985438
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.034696496993839254
- contact_speed: 0.4
  distance: 0.3766123404623155
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.01675095344400112
- contact_speed: 0.6
  distance: 0.8428141929829389
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.005093015701363594
- contact_speed: 0.8
  distance: 1.4040951720422254
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.013388187396225572
- contact_speed: 1.0
  distance: 2.4637125291863984
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.02348162921429478
- contact_speed: 1.2
  distance: 3.1766110654866675
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.028754994705320638
- contact_speed: 1.35
  distance: 4.080313987902395
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.034110344957468376
- contact_speed: 1.5
  distance: 4.820474399681969
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03619525969285208
- contact_speed: 0.3
  distance: 0.21440703363991775
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.030063920747759657
- contact_speed: 0.4
  distance: 0.34369659422272014
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.014167951064499435
- contact_speed: 0.6
  distance: 0.7382491153924639
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.004446386572647892
- contact_speed: 0.8
  distance: 1.4662277735271727
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.013428511616492783
- contact_speed: 1.0
  distance: 2.212491663007844
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.020083354188450496
- contact_speed: 1.2
  distance: 3.4008262903404907
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.026691164551726338
- contact_speed: 1.35
  distance: 4.634849494971511
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03032549628409956
- contact_speed: 1.5
  distance: 5.202630577395561
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.032964719168533635
- contact_speed: 0.3
  distance: 0.2565384299486384
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.03907614680645897
- contact_speed: 0.4
  distance: 0.3990634005984265
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.023303795746638538
- contact_speed: 0.6
  distance: 0.8340506691610629
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.001019052476313714
- contact_speed: 0.8
  distance: 1.420878542281475
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.012881525565597829
- contact_speed: 1.0
  distance: 2.358509053553682
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.022657005594237684
- contact_speed: 1.2
  distance: 3.852214613212397
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.031278283544859155
- contact_speed: 1.35
  distance: 4.708744752724403
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03640613905353231
- contact_speed: 1.5
  distance: 4.989364183684493
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03688406455987004
- contact_speed: 0.3
  distance: 0.18245759926470262
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.03767259734922011
- contact_speed: 0.4
  distance: 0.29532138375809275
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.017661423119487582
- contact_speed: 0.6
  distance: 0.6857416569155198
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.002226866480211424
- contact_speed: 0.8
  distance: 1.2116140491069727
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.010471261879679075
- contact_speed: 1.0
  distance: 2.0702590964021756
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.019391125202583664
- contact_speed: 1.2
  distance: 3.2774501932790967
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.02697430693277069
- contact_speed: 1.3
  distance: 4.128841222089607
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.029045399835113915
- contact_speed: 0.5
  distance: 0.30411429836779075
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.835215886424527
- contact_speed: 0.7
  distance: 0.5896833257720064
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8180809425575601
- contact_speed: 0.9
  distance: 1.0631084031345674
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8388976777496452
- contact_speed: 1.1
  distance: 1.6009206101365037
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8315577642333031
- contact_speed: 0.5
  distance: 0.35002732290310157
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7502965556923505
- contact_speed: 0.7
  distance: 0.6788898523717031
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7355802309919159
- contact_speed: 0.9
  distance: 1.1292119908902796
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7272566111885269
- contact_speed: 1.1
  distance: 1.8284567694135894
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.740678134349605
- contact_speed: 0.5
  distance: 0.3785403138830246
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.598983934461626
- contact_speed: 0.7
  distance: 0.7459502576051296
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5981001165921752
- contact_speed: 0.9
  distance: 1.2977238689246529
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.610893574317625
- contact_speed: 0.5
  distance: 0.43418837829668633
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4693205046621447
- contact_speed: 0.7
  distance: 0.9003814712539666
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4775849910100953
- contact_speed: 0.9
  distance: 1.44288829837956
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4737778415937619
- contact_speed: 1.1
  distance: 2.3258090365597863
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4827486780239353
- contact_speed: 0.5
  distance: 0.4753255832826419
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.2977158547248342
- contact_speed: 0.7
  distance: 0.9881060326385268
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3117559434760195
- contact_speed: 0.9
  distance: 1.6204646925145234
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3166560527374653
- contact_speed: 1.1
  distance: 2.5278780626955997
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3248946002381362
- contact_speed: 1.3
  distance: 3.5968635313419135
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3303056054325609
- contact_speed: 0.5
  distance: 0.35149470811561323
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.26957599892616024
- contact_speed: 0.7
  distance: 0.7649853879107653
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.28426921445769554
- contact_speed: 0.9
  distance: 1.336553644898881
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.28649660547062744
- contact_speed: 1.1
  distance: 2.007757274062633
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.29269085480935636
- contact_speed: 1.3
  distance: 3.2777017416010876
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3053666055087259
- contact_speed: 0.5
  distance: 0.47128280084381624
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6180728378590912
- contact_speed: 0.7
  distance: 0.9330396008794967
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5995708728903476
- contact_speed: 0.9
  distance: 1.4367456257461528
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5897337425108603
- contact_speed: 1.1
  distance: 2.1806031739457015
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5796043522555103
- contact_speed: 1.3
  distance: 3.089115543614073
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5778606671584048
- contact_speed: 0.5
  distance: 0.27589853520936963
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8286436254080823
- contact_speed: 0.7
  distance: 0.6086265574612154
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8383735403459871
- contact_speed: 0.9
  distance: 0.9243319099840042
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8147225520837658
- contact_speed: 1.1
  distance: 1.5111877481733724
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8157473854437878
- contact_speed: 1.3
  distance: 1.9867295960703593
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8032015700056401
- contact_speed: 0.5
  distance: 0.4081712565604962
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6134414153861626
- contact_speed: 0.7
  distance: 0.7451646148838089
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5996608958985186
- contact_speed: 0.9
  distance: 1.314273959933889
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6132292809551902
- contact_speed: 0.5
  distance: 0.5122742022044878
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.30680346460747027
- contact_speed: 0.7
  distance: 0.9592028195480434
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31164463414562543
- contact_speed: 0.9
  distance: 1.8058938542268321
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3258930331748107
- contact_speed: 1.1
  distance: 2.562172328920671
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32589860496241463
- contact_speed: 1.3
  distance: 3.5825204399358874
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.33066354650889807
- contact_speed: 0.5
  distance: 0.46792963734136717
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6171254446929425
- contact_speed: 0.7
  distance: 0.9053942202533575
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5972329784062518
- contact_speed: 0.9
  distance: 1.4032456960135353
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5865478176275221
- contact_speed: 1.1
  distance: 2.4703537742718007
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5889961623874379
- contact_speed: 1.3
  distance: 3.0773021213022322
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5759726355005537
glancing: []
