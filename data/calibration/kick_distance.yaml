format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- 0.0848552223725409
- 0.9191268686874677
- 0.17647999903674882
- -1.4101261484807197
- -0.9590503555981458
- -0.05271724230563765
- -0.3232509115620421
- -0.01662030901137874
- -0.1456162790796195
- -5.516584228881131
- 5.818893412432374
- 3.404750423300941
- -2.7212858742565884
direction_coefficients:
- 0.037354841373586294
- 0.8734540732398639
- -0.011885006260444395
- -0.05288840924133853
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 3.3200407671894054
min_speed: 0.3
max_speed: 1.4
reference_ball:
- 0.17
- -0.045
min_distance: 0.2362242369513285
max_distance: 4.916536321689915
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
residual_rms: 0.1308855675016189
residual_max: 0.6709930601021341
relative_residual_max: 0.3970540723359735
kicks:
- contact_speed: 0.3
  distance: 0.3532209711152564
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.014932553439025763
- contact_speed: 0.4
  distance: 0.5413757787993215
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.00700045685635317
- contact_speed: 0.6
  distance: 1.0012785294710884
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.004550274112110694
- contact_speed: 0.8
  distance: 1.8802169281468235
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.012437282547033114
- contact_speed: 1.0
  distance: 2.759577801100902
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.019496051093057742
- contact_speed: 1.2
  distance: 3.8498272059839387
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.024699416130419583
- contact_speed: 1.3
  distance: 4.741507294804907
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02708695587357573
- contact_speed: 1.33
  distance: 4.7574397620369355
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02718262627363312
- contact_speed: 0.3
  distance: 0.1804362677482363
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.020279152624012888
- contact_speed: 0.4
  distance: 0.3084961947636259
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.008489604863681641
- contact_speed: 0.6
  distance: 0.7506524537754972
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.0056004738100244806
- contact_speed: 0.8
  distance: 1.2851052478124765
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01022450443878739
- contact_speed: 1.0
  distance: 2.338467483367353
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.016354502345215738
- contact_speed: 1.2
  distance: 3.140213039077377
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.02008066140053006
- contact_speed: 0.3
  distance: 0.2930247421167971
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.04791330979001239
- contact_speed: 0.4
  distance: 0.45346664823958827
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.029520803830910297
- contact_speed: 0.6
  distance: 1.0135747868576492
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.0013176956041557012
- contact_speed: 0.72
  distance: 1.2645026742505125
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: -0.004879827297956276
- contact_speed: 0.3
  distance: 0.15794094201378062
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.07633646553127015
- contact_speed: 0.4
  distance: 0.2554705934906969
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.041323176088480386
- contact_speed: 0.6
  distance: 0.6439441657102429
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.0016580414574433443
- contact_speed: 0.61
  distance: 0.6705659924545533
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.00037416764205516404
- contact_speed: 0.3
  distance: 0.31290310399742455
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.015671019082180344
- contact_speed: 0.4
  distance: 0.49300872674203877
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.006946425068950972
- contact_speed: 0.6
  distance: 1.0399293850085978
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.006403709662014622
- contact_speed: 0.8
  distance: 1.7680639440509949
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.013580743811552805
- contact_speed: 1.0
  distance: 2.668897132551742
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.020664460301977373
- contact_speed: 1.2
  distance: 3.7181702481997636
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02577882313010989
- contact_speed: 1.3
  distance: 4.819765089522973
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.028969531585484865
- contact_speed: 1.4
  distance: 4.867810486311804
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02913934746185886
- contact_speed: 0.3
  distance: 0.1546357599054872
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.07943396128907838
- contact_speed: 0.4
  distance: 0.25194680702564526
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.04154209127590125
- contact_speed: 0.6
  distance: 0.6339922523265143
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.0007061640448414615
- contact_speed: 0.61
  distance: 0.6602689190328309
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: -0.0004754879914408243
- contact_speed: 0.3
  distance: 0.24119780436543514
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.020100277849438575
- contact_speed: 0.4
  distance: 0.38406553130086185
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.009844305761217394
- contact_speed: 0.6
  distance: 0.8547522446973215
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.004774494494708205
- contact_speed: 0.8
  distance: 1.457240763427854
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.011023934963708893
- contact_speed: 1.0
  distance: 2.4654438494383815
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.016879662291412263
- contact_speed: 1.2
  distance: 4.0322654566441924
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.022604787428294294
- contact_speed: 1.3
  distance: 4.787120814846051
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.024824624209290023
- contact_speed: 1.4
  distance: 5.352136043150108
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.02638735695689296
- contact_speed: 0.3
  distance: 0.2726434919968944
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.015317678922829462
- contact_speed: 0.4
  distance: 0.4475223752232502
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.006006832352249915
- contact_speed: 0.6
  distance: 0.8515065215872815
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.004840979659879574
- contact_speed: 0.8
  distance: 1.7234150520524056
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.013358416963952846
- contact_speed: 1.0
  distance: 2.429753758256335
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.019880610378479883
- contact_speed: 1.2
  distance: 3.696595447419203
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.0246955521364157
- contact_speed: 1.3
  distance: 4.416381251894544
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.026535976099303565
- contact_speed: 1.4
  distance: 4.477831723272006
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.030182786739448145
- contact_speed: 0.3
  distance: 0.23982022902662484
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.03426863788414866
- contact_speed: 0.4
  distance: 0.3936249230541785
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.016703434286775537
- contact_speed: 0.6
  distance: 0.7710061278831509
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.00029449466754128225
- contact_speed: 0.8
  distance: 1.5572359549503882
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.01294760707155134
- contact_speed: 1.0
  distance: 2.2223079100776038
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.019001878524154758
- contact_speed: 1.2
  distance: 3.2930714501971234
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.02747948455769153
- contact_speed: 1.3
  distance: 4.145821007812623
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.029852855944457708
- contact_speed: 1.4
  distance: 4.842245870803282
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.033062336060093
- contact_speed: 0.3
  distance: 0.256054737900213
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.023232317862438234
- contact_speed: 0.4
  distance: 0.4085821400090099
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.012230866082611523
- contact_speed: 0.6
  distance: 0.8585662599095343
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.003130263343815247
- contact_speed: 0.8
  distance: 1.5086512875325733
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.010921517899209006
- contact_speed: 1.0
  distance: 2.405949132809111
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.018859616748739823
- contact_speed: 1.2
  distance: 3.878480545218906
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.024148749462143657
- contact_speed: 1.3
  distance: 4.553473796474714
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.026676221223334746
- contact_speed: 1.4
  distance: 4.945086236597291
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02922239890010624
- contact_speed: 0.3
  distance: 0.20328531532865704
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.048256442157304257
- contact_speed: 0.4
  distance: 0.30810956771765424
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.03283822548621657
- contact_speed: 0.6
  distance: 0.7024126463575886
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.0012659164903439024
- contact_speed: 0.8
  distance: 1.2272408951067832
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.008042839721629775
- contact_speed: 1.0
  distance: 2.0173517816624384
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.01801712616545647
- contact_speed: 1.2
  distance: 3.1206971575923594
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.027866549193607856
- contact_speed: 1.3
  distance: 3.9262177145589034
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.030595540209928062
- contact_speed: 1.4
  distance: 4.704918979123715
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03376509287872648
- contact_speed: 0.3
  distance: 0.27728227288653706
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.04273441362049842
- contact_speed: 0.4
  distance: 0.4308245342473486
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.02513512636611201
- contact_speed: 0.6
  distance: 0.8637068632504145
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.0009389544769851942
- contact_speed: 0.8
  distance: 1.455526335052032
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.011594484473245417
- contact_speed: 1.0
  distance: 2.40717776384465
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.02209346460752535
- contact_speed: 1.2
  distance: 3.8333457440906407
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03129934005238803
- contact_speed: 1.3
  distance: 4.499805557416089
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03542158118806869
- contact_speed: 1.4
  distance: 4.8861653408378265
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03816242555620675
- contact_speed: 0.3
  distance: 0.2988787864229327
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.028361780046367652
- contact_speed: 0.4
  distance: 0.4586430842885765
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.015924325242723518
- contact_speed: 0.6
  distance: 0.94997928298893
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.0033263282188048114
- contact_speed: 0.8
  distance: 1.630375862886064
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.01274008396941254
- contact_speed: 1.0
  distance: 2.757084037082129
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.022885915542670117
- contact_speed: 1.2
  distance: 3.6412322395372883
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.02744814726534142
- contact_speed: 1.3
  distance: 4.202524417408374
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.03046951022195761
- contact_speed: 1.4
  distance: 5.164602382164279
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.033743653061731146
- contact_speed: 0.3
  distance: 0.17127041701911055
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.042541641110499885
- contact_speed: 0.4
  distance: 0.2897445949177791
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.01983649427282497
- contact_speed: 0.6
  distance: 0.703748126203704
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.00305290474628487
- contact_speed: 0.8
  distance: 1.222373727168043
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.009733513795120583
- contact_speed: 1.0
  distance: 2.162802556807796
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.01883852428890907
- contact_speed: 1.13
  distance: 2.6303694101578055
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.019449187754737713
- contact_speed: 0.3
  distance: 0.19115428017570224
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.03185730709502664
- contact_speed: 0.4
  distance: 0.31329825417206375
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.01569779104125731
- contact_speed: 0.6
  distance: 0.7407066482514061
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.004208100140314247
- contact_speed: 0.8
  distance: 1.2528349322160883
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.011538913994557332
- contact_speed: 1.0
  distance: 2.2478967560543035
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.018150124133800856
- contact_speed: 1.2
  distance: 3.1896136574516802
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.021798945223022288
- contact_speed: 1.3
  distance: 3.7467192849409057
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.026006365594138044
- contact_speed: 1.32
  distance: 3.907687801610982
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.025058637614055506
- contact_speed: 0.3
  distance: 0.22900280706681972
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.0362233539478769
- contact_speed: 0.4
  distance: 0.3798804079069281
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.017640302908544802
- contact_speed: 0.6
  distance: 0.7456864190245424
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.00031562987209267373
- contact_speed: 0.8
  distance: 1.5207509234263694
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.013599211473646775
- contact_speed: 1.0
  distance: 2.2419091416707846
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.019500426972169325
- contact_speed: 1.2
  distance: 3.222673296067016
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.028585604803084495
- contact_speed: 1.3
  distance: 4.058712304465
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03051266824393321
- contact_speed: 1.4
  distance: 4.700078860574611
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03348029506035166
- contact_speed: 0.3
  distance: 0.22758841088233828
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.025598913856810752
- contact_speed: 0.4
  distance: 0.38132210614260725
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.009985730943502543
- contact_speed: 0.6
  distance: 0.7584554713395529
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.00328886466613475
- contact_speed: 0.8
  distance: 1.367640341104066
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.011877516600767253
- contact_speed: 1.0
  distance: 2.221734699246361
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.01962047742107911
- contact_speed: 1.2
  distance: 3.4896515198437097
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.026759294536589137
- contact_speed: 1.3
  distance: 4.409177955567529
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.028945513783899552
- contact_speed: 1.4
  distance: 5.165404706950346
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.030365781506393085
- contact_speed: 0.3
  distance: 0.281129439003144
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.03138434916682259
- contact_speed: 0.4
  distance: 0.40464453741395884
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.0233385988255453
- contact_speed: 0.6
  distance: 0.8598478312377623
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.0011165111378679824
- contact_speed: 0.8
  distance: 1.4795001482886978
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.012024910615746424
- contact_speed: 1.0
  distance: 2.446534382378556
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.022799005847405625
- contact_speed: 1.2
  distance: 3.9572919721001503
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03129196334242015
- contact_speed: 1.3
  distance: 4.015411731162539
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03204078839921658
- contact_speed: 1.4
  distance: 5.160450513484602
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03811462163479992
- contact_speed: 0.3
  distance: 0.18632518331684217
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.03857549271399743
- contact_speed: 0.4
  distance: 0.30562745291627447
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.01889046706735877
- contact_speed: 0.6
  distance: 0.7088059466171444
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.003717870462980782
- contact_speed: 0.8
  distance: 1.227669359079674
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.012448169103004843
- contact_speed: 1.0
  distance: 2.1357220489893916
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.01937614774465211
- contact_speed: 1.2
  distance: 3.3616569590399155
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.027098511454098105
- contact_speed: 1.3
  distance: 4.23606725385603
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.028978270796743012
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
glancing: []
