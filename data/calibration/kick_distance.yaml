format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- 0.035138010913511104
- 1.0965166993417714
- 0.04712294737210698
- 1.168864911626668
- 0.008003292288921876
- -0.1517331850691687
- -0.21175686435212052
- -0.04124740848688463
- -0.12218463568522227
- -15.362577154508458
- 3.5103577435722446
- 10.270293445989422
- -1.4022784559928247
direction_coefficients:
- 0.03239406336145438
- 0.8782538333952291
- -0.024831596783803218
- -0.04826424623079062
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 2.1719511895606742
min_speed: 0.3
max_speed: 1.5
reference_ball:
- 0.17
- -0.045
min_distance: 0.22611666482396234
max_distance: 5.315967636205017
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
residual_rms: 0.16568195931202137
residual_max: 0.5966013987761736
relative_residual_max: 0.33148637953545046
kicks:
- contact_speed: 0.3
  distance: 0.3585970246098099
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.013165251544165205
- contact_speed: 0.4
  distance: 0.5422487773462676
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.004925667632074505
- contact_speed: 0.6
  distance: 1.0949341285817176
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.006631476704574828
- contact_speed: 0.8
  distance: 1.8506442754377894
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.013727290503862514
- contact_speed: 1.0
  distance: 2.8054353056442913
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02020746051458216
- contact_speed: 1.2
  distance: 4.220272946902099
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.026449765956767648
- contact_speed: 1.34
  distance: 4.273813330670595
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.028262358456627758
- contact_speed: 0.3
  distance: 0.18194717187068224
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.019902538074153733
- contact_speed: 0.4
  distance: 0.3033061065743674
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.007031476629861507
- contact_speed: 0.6
  distance: 0.7194744385127857
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.006012811386295176
- contact_speed: 0.8
  distance: 1.2734094367024085
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01082947450762345
- contact_speed: 1.0
  distance: 2.2101042685953884
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.017294962365387672
- contact_speed: 1.2
  distance: 3.256213764748527
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.020351690880770056
- contact_speed: 0.3
  distance: 0.2853378071783371
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.04291907219258408
- contact_speed: 0.4
  distance: 0.4447585048714139
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.02948911473372411
- contact_speed: 0.6
  distance: 0.9227478591935757
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.003339197440936516
- contact_speed: 0.66
  distance: 1.2144247121434308
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: -0.004445123488908899
- contact_speed: 0.3
  distance: 0.3168887069217805
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.01452477433731672
- contact_speed: 0.4
  distance: 0.4945476134316844
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.005142509443576866
- contact_speed: 0.6
  distance: 1.0189814408906166
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.008632689940940762
- contact_speed: 0.8
  distance: 1.6467915936419943
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.015725756686119086
- contact_speed: 1.0
  distance: 2.9684823073844897
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.022938714559523926
- contact_speed: 1.2
  distance: 4.204339072088331
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02782883891757347
- contact_speed: 1.35
  distance: 4.381248745391729
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.029482616568448177
- contact_speed: 1.41
  distance: 4.323643552532572
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.030538499527364454
- contact_speed: 0.3
  distance: 0.2462896265809741
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.01881752058752432
- contact_speed: 0.4
  distance: 0.38541142652938193
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.008685289481288027
- contact_speed: 0.6
  distance: 0.828915212523438
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.004876116645912605
- contact_speed: 0.8
  distance: 1.450487344286272
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.010910891892070947
- contact_speed: 1.0
  distance: 2.427138889558568
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.018192301942828244
- contact_speed: 1.2
  distance: 3.8449819978062307
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.02345967950779678
- contact_speed: 1.35
  distance: 4.682362122414502
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.027265220888150532
- contact_speed: 1.5
  distance: 4.91021704271699
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.029144868843259415
- contact_speed: 0.3
  distance: 0.27533094609481595
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.015304952971052208
- contact_speed: 0.4
  distance: 0.44520480721753036
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.004960368672149284
- contact_speed: 0.6
  distance: 0.841997822529461
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.006772325062058453
- contact_speed: 0.8
  distance: 1.6042789163287776
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.014534173299680748
- contact_speed: 1.0
  distance: 2.4712052778000397
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.020799356770863843
- contact_speed: 1.2
  distance: 3.6285025427287607
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.025696778137216696
- contact_speed: 1.35
  distance: 4.324675533911537
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.029543201190707205
- contact_speed: 1.5
  distance: 5.186219455501309
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.030573238137027014
- contact_speed: 0.3
  distance: 0.23912808151639553
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.03549781799686955
- contact_speed: 0.4
  distance: 0.38913729438004613
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.01700669164802011
- contact_speed: 0.6
  distance: 0.7487757826090904
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.0013093265480935497
- contact_speed: 0.8
  distance: 1.44917589879209
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.012869677147546207
- contact_speed: 1.0
  distance: 2.2044538019675413
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.020119714146844842
- contact_speed: 1.2
  distance: 3.2459295268385877
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.028485277697327175
- contact_speed: 1.35
  distance: 4.2431324301586475
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03329587323904609
- contact_speed: 1.5
  distance: 4.871984182918939
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03630764861187593
- contact_speed: 0.3
  distance: 0.2823032837434973
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.018646835507918076
- contact_speed: 0.4
  distance: 0.4511762073530897
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.007243769306970047
- contact_speed: 0.6
  distance: 0.8250294677534808
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.003202676187521954
- contact_speed: 0.8
  distance: 1.6126967630174909
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.013137781262250995
- contact_speed: 1.0
  distance: 2.3993311864229176
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.020172783413773744
- contact_speed: 1.2
  distance: 3.6687691990278357
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02542409644234396
- contact_speed: 1.35
  distance: 4.362204044620397
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.029933578816931226
- contact_speed: 1.5
  distance: 5.876609606663305
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.031170220486761234
- contact_speed: 0.3
  distance: 0.20228282331813718
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.050241432690707216
- contact_speed: 0.4
  distance: 0.3327083905563702
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.024118216312271883
- contact_speed: 0.6
  distance: 0.6729710108546052
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.0035196656056940283
- contact_speed: 0.8
  distance: 1.3409336235781506
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.010697108415164518
- contact_speed: 1.0
  distance: 1.9840821733340719
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.019436190656145456
- contact_speed: 1.2
  distance: 3.03833874913682
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.027968925854073703
- contact_speed: 1.35
  distance: 4.041000936352008
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03472171709950153
- contact_speed: 1.4
  distance: 4.583620203858087
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.035398913166220465
- contact_speed: 0.3
  distance: 0.2997331157023805
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.03582644206053861
- contact_speed: 0.4
  distance: 0.4310231702552908
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.02436484897707674
- contact_speed: 0.6
  distance: 0.8531618320915609
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.0018454014553668163
- contact_speed: 0.8
  distance: 1.7245224611690755
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.014213434447673244
- contact_speed: 1.0
  distance: 2.358168123064516
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.023141612556921133
- contact_speed: 1.2
  distance: 3.5857320813869373
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.0323316234510299
- contact_speed: 1.35
  distance: 4.504259296217619
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03658842018129509
- contact_speed: 1.5
  distance: 4.663213543229018
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03793632042110496
- contact_speed: 0.3
  distance: 0.29447764744031146
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.0290886736166942
- contact_speed: 0.4
  distance: 0.45567577752753763
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.01512658672654676
- contact_speed: 0.6
  distance: 0.9292618348118384
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.004920244119170307
- contact_speed: 0.8
  distance: 1.5302075032718858
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.01511444735892162
- contact_speed: 1.0
  distance: 2.7019248290111983
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.023346868797959292
- contact_speed: 1.2
  distance: 4.090721549431106
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.030502309068954306
- contact_speed: 1.35
  distance: 4.794042232292289
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.033442477087180705
- contact_speed: 1.49
  distance: 4.636847893047678
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.0347476142698834
- contact_speed: 0.3
  distance: 0.1713137260021151
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.04473278350965596
- contact_speed: 0.4
  distance: 0.2798948325897259
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.020528731874576697
- contact_speed: 0.6
  distance: 0.6707518688595431
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.0026788356385168853
- contact_speed: 0.8
  distance: 1.197391184255036
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.010483262811342101
- contact_speed: 1.0
  distance: 2.019489785633648
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.019507014790749313
- contact_speed: 1.13
  distance: 2.8871208443619465
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.02436671043620942
- contact_speed: 0.3
  distance: 0.19269831337754187
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.03199793579895121
- contact_speed: 0.4
  distance: 0.3109928560686465
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.01485883235742099
- contact_speed: 0.6
  distance: 0.7164178694419323
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.003704988659396805
- contact_speed: 0.8
  distance: 1.2506824315602165
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.01046740415479559
- contact_speed: 1.0
  distance: 2.1048385273465233
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.019727313114718408
- contact_speed: 1.2
  distance: 3.511739986577391
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02559078987564067
- contact_speed: 1.32
  distance: 3.9790377470540785
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.026701565391288467
- contact_speed: 0.3
  distance: 0.23147162224917522
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.03846034989260061
- contact_speed: 0.4
  distance: 0.37293370385990776
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.01853218072733977
- contact_speed: 0.6
  distance: 0.8496768437210157
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.005920229352763552
- contact_speed: 0.8
  distance: 1.411405157069567
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.014162575869554087
- contact_speed: 1.0
  distance: 2.5002019428100466
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.023931439390451663
- contact_speed: 1.2
  distance: 3.2341760821883483
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.029177442715919287
- contact_speed: 1.35
  distance: 4.12621410849332
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.034304627260590394
- contact_speed: 1.5
  distance: 4.939180089590806
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03595357398289553
- contact_speed: 0.3
  distance: 0.22570761871854372
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.02649615048716094
- contact_speed: 0.4
  distance: 0.3773583618867828
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.009894839890763266
- contact_speed: 0.6
  distance: 0.7417188599375037
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.005283694492480233
- contact_speed: 0.8
  distance: 1.4668580378413918
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.014239623758117928
- contact_speed: 1.0
  distance: 2.164924160396352
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.021689446714221537
- contact_speed: 1.2
  distance: 3.432881627124303
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.02720029565442896
- contact_speed: 1.35
  distance: 4.508933717436049
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03157432582066069
- contact_speed: 1.5
  distance: 5.1919363026683225
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.0330442245442036
- contact_speed: 0.3
  distance: 0.27899094735383984
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.03292824702592538
- contact_speed: 0.4
  distance: 0.408779155243378
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.02015432174679256
- contact_speed: 0.6
  distance: 0.8468670244946817
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.0019972734829418787
- contact_speed: 0.8
  distance: 1.434134696956746
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.013601081246949375
- contact_speed: 1.0
  distance: 2.4062827091205126
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.023345981663622933
- contact_speed: 1.2
  distance: 3.7157371497214116
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03280164006770178
- contact_speed: 1.35
  distance: 4.7428967554922306
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03652490226389873
- contact_speed: 1.5
  distance: 5.004469779318912
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03677616765241176
- contact_speed: 0.3
  distance: 0.19952264913753637
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.03147941980169518
- contact_speed: 0.4
  distance: 0.3036734130612234
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.018200410601925697
- contact_speed: 0.6
  distance: 0.6855182948754724
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.0031208880222046314
- contact_speed: 0.8
  distance: 1.2226064182822594
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.01104319706811817
- contact_speed: 1.0
  distance: 2.0010949396937683
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.021683722365324135
- contact_speed: 1.2
  distance: 3.315003820264875
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.02734300123994647
- contact_speed: 1.3
  distance: 4.043711830497525
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.0311500429823789
- contact_speed: 0.5
  distance: 0.31999362194782865
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8425354293924473
- contact_speed: 0.7
  distance: 0.593541578646644
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8171706131399035
- contact_speed: 0.9
  distance: 1.1156947040636558
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8428835898349273
- contact_speed: 1.1
  distance: 1.6539933642118212
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8371592603802371
- contact_speed: 0.5
  distance: 0.3327973962902225
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7306342959260835
- contact_speed: 0.7
  distance: 0.7196531670927813
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7325132948580043
- contact_speed: 0.9
  distance: 1.1327346013154693
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7230547250087003
- contact_speed: 1.1
  distance: 1.8994472762984758
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7431464692232785
- contact_speed: 0.5
  distance: 0.3754548632720911
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6007268864985083
- contact_speed: 0.7
  distance: 0.748781968505938
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5987075616254629
- contact_speed: 0.9
  distance: 1.3114796454352127
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6114175079708954
- contact_speed: 0.5
  distance: 0.4029453710168954
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.46172284755876747
- contact_speed: 0.7
  distance: 0.8262698369870203
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.46216733679965155
- contact_speed: 0.9
  distance: 1.4617420855751397
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4681621269651207
- contact_speed: 1.1
  distance: 2.379102296074042
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4815477945615186
- contact_speed: 0.5
  distance: 0.47475790864737966
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.2986482154973475
- contact_speed: 0.7
  distance: 0.9866949734276321
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3120404367278086
- contact_speed: 0.9
  distance: 1.863554926533153
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3258163634667307
- contact_speed: 1.1
  distance: 2.577904602405487
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3254169397529884
- contact_speed: 1.3
  distance: 3.646351381958435
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3302141924144408
- contact_speed: 0.5
  distance: 0.3679731997881863
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.28619698690709056
- contact_speed: 0.7
  distance: 0.7555653780206084
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.2902361658918574
- contact_speed: 0.9
  distance: 1.3205625675305193
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.29604672480542843
- contact_speed: 1.1
  distance: 2.0132092343094365
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.30247971991595984
- contact_speed: 1.3
  distance: 3.286540565388684
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3093347060128733
- contact_speed: 0.5
  distance: 0.4800869314136514
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6102233557245919
- contact_speed: 0.7
  distance: 0.9245056611899631
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5981548831609973
- contact_speed: 0.9
  distance: 1.440628071087816
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.588522197058981
- contact_speed: 1.1
  distance: 2.1999668607612057
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5791033832552818
- contact_speed: 1.3
  distance: 3.120272612933393
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5772478738375436
- contact_speed: 0.5
  distance: 0.28950306710398876
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8358752443301981
- contact_speed: 0.7
  distance: 0.5827213527783136
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.834575765740686
- contact_speed: 0.9
  distance: 0.9916910873377612
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8239368086198978
- contact_speed: 1.1
  distance: 1.4688230151404125
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8123691111785866
- contact_speed: 1.3
  distance: 2.048589834845333
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.7857504069585223
- contact_speed: 0.5
  distance: 0.40953703844985084
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.615110952603006
- contact_speed: 0.7
  distance: 0.747356367634632
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6002914970519513
- contact_speed: 0.9
  distance: 1.325240507336016
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6137154425744586
- contact_speed: 0.5
  distance: 0.5142660048040129
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.30793528478957993
- contact_speed: 0.7
  distance: 0.9596473360070571
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31194461602526846
- contact_speed: 0.9
  distance: 1.733705333264114
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32233474834621706
- contact_speed: 1.1
  distance: 2.600626050775956
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3264410297021639
- contact_speed: 1.3
  distance: 3.651915997602197
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.331168780313755
- contact_speed: 0.5
  distance: 0.5145518285925081
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6161635538162382
- contact_speed: 0.7
  distance: 0.9000090990541927
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5960015564584246
- contact_speed: 0.9
  distance: 1.408943062694624
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5853315308489903
- contact_speed: 1.1
  distance: 2.471787093972647
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5881853255293107
- contact_speed: 1.3
  distance: 3.1224821145796144
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5761514211495586
glancing: []
