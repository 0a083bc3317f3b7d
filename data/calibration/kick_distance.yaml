format_version: 2
kind: dmp_kick/DistanceModel
coefficients:
- -0.1272882988012967
- 1.6520101142969756
- -0.2959386493738785
- -3.7894970833764217
- 1.8469691994091566
- -0.11022358217188549
- -0.28870769689702835
- -0.12722009111337168
- -0.002360608168986384
direction_coefficients:
- 0.02938349828179479
- 0.8659255161735094
- -0.0178085690065839
- -0.04636501312220387
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 2.8259050106574404
min_speed: 0.4
max_speed: 1.5
reference_ball:
- 0.17
- -0.045
min_distance: 0.39392825777381846
max_distance: 4.73128295030383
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
residual_rms: 0.16800898883569704
residual_max: 0.5046572410283878
relative_residual_max: 0.4605583938976138
kicks:
- contact_speed: 0.4
  distance: 0.3683978278750549
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.005165984964352979
- contact_speed: 0.6
  distance: 0.993213723577598
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.0001281521739441502
- contact_speed: 0.8
  distance: 1.6688029544490153
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.013117136716685187
- contact_speed: 1.0
  distance: 2.368812611115876
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03189756550579356
- contact_speed: 1.2
  distance: 3.216800490804293
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03625921241012113
- contact_speed: 1.35
  distance: 3.7365679281618416
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03745425599022305
- contact_speed: 1.5
  distance: 5.153186824323873
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03900901621934245
- contact_speed: 0.4
  distance: 0.41995896793792314
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.0017497244214258055
- contact_speed: 0.6
  distance: 1.0889227540840682
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.0012401535979638854
- contact_speed: 0.8
  distance: 1.9497912683533234
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.016252173343856684
- contact_speed: 1.0
  distance: 2.534988290837045
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.027993985313046366
- contact_speed: 1.2
  distance: 3.37435489430672
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.03460605026611262
- contact_speed: 1.35
  distance: 4.5193871535154715
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.03609896316089263
- contact_speed: 1.5
  distance: 4.659503047509241
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.035218773195359335
- contact_speed: 0.4
  distance: 0.276324279337891
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.01759120746546
- contact_speed: 0.6
  distance: 0.9275889936970962
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.0029980037075632376
- contact_speed: 0.8
  distance: 1.5128923348520564
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.009982317198294038
- contact_speed: 1.0
  distance: 2.381672681821018
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.0309108863959354
- contact_speed: 1.2
  distance: 3.004421356522564
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03544223399505471
- contact_speed: 1.35
  distance: 4.042592535266724
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.04340554613244591
- contact_speed: 0.4
  distance: 0.4000723608397828
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.011849221802361223
- contact_speed: 0.6
  distance: 1.1833458645863253
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.003169376128741026
- contact_speed: 0.8
  distance: 1.9139144134093486
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.014769096653075676
- contact_speed: 1.0
  distance: 2.6281577046354214
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.032891664837824464
- contact_speed: 1.2
  distance: 3.485083890467788
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.0385783719708929
- contact_speed: 1.35
  distance: 4.23954737165842
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.037258875192932486
- contact_speed: 1.5
  distance: 4.471611479230858
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03855416280966381
- contact_speed: 0.4
  distance: 0.4301076320671351
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.006055039104381417
- contact_speed: 0.6
  distance: 1.093588464015611
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.0008260626975974996
- contact_speed: 0.8
  distance: 2.0787758714244986
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.015612162056887105
- contact_speed: 1.0
  distance: 2.9866413570532155
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.030301958324421962
- contact_speed: 1.2
  distance: 3.5534072841718305
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.037552040477757384
- contact_speed: 1.35
  distance: 4.369875171329017
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.03513286795535818
- contact_speed: 0.4
  distance: 0.2546196468343067
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.004147882918501658
- contact_speed: 0.6
  distance: 0.9208610459224068
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.0009240053271509429
- contact_speed: 0.8
  distance: 1.3158647189242105
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.019383674689509273
- contact_speed: 1.0
  distance: 2.0478683459837947
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.02680257296528881
- contact_speed: 0.4
  distance: 0.3158848621491726
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.0011571207066974388
- contact_speed: 0.6
  distance: 0.9403383205481926
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.00011286961621739153
- contact_speed: 0.8
  distance: 1.5138985870548152
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.015796768047734784
- contact_speed: 1.0
  distance: 2.2262301450697994
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02812225615429993
- contact_speed: 1.2
  distance: 3.0614712295938893
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.03392793271666576
- contact_speed: 0.4
  distance: 0.32122157628447
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.006683719570251
- contact_speed: 0.6
  distance: 0.9613456229276528
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.002031049650360344
- contact_speed: 0.8
  distance: 1.7196443213915544
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.010513314381365707
- contact_speed: 1.0
  distance: 2.4511295079410873
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03235632053730784
- contact_speed: 1.2
  distance: 3.272910497144568
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.037054840828201825
- contact_speed: 1.35
  distance: 3.7357840542543723
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.038123432065212855
- contact_speed: 1.5
  distance: 5.063186774160702
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.039689626234921394
- contact_speed: 0.4
  distance: 0.34040763411914243
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.0026324240245061688
- contact_speed: 0.6
  distance: 0.9695595948862448
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.000532301430765191
- contact_speed: 0.8
  distance: 1.7016906140737227
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.011365822886413654
- contact_speed: 1.0
  distance: 2.363538504326094
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.028504677943022413
- contact_speed: 1.2
  distance: 3.587025847725974
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03793899125158151
- contact_speed: 1.35
  distance: 4.197743715877949
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.04081033098377149
- contact_speed: 1.5
  distance: 4.495970432310812
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.040541305978687124
- contact_speed: 0.4
  distance: 0.3725892713508278
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.007240444817619394
- contact_speed: 0.6
  distance: 1.009164994687424
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.002158017224534103
- contact_speed: 0.8
  distance: 1.882051326334371
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.012666290288711671
- contact_speed: 1.0
  distance: 3.10136444448362
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.02978458511098174
- contact_speed: 1.2
  distance: 3.756100503079047
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03956410346281672
- contact_speed: 1.35
  distance: 3.8517393605662247
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03842622040452564
- contact_speed: 1.5
  distance: 4.991953219300577
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03816559993099889
- contact_speed: 0.4
  distance: 0.27549390533747803
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.0007877856864945389
- contact_speed: 0.6
  distance: 0.8890442230112496
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.0009516383124863876
- contact_speed: 0.8
  distance: 1.5557470188584204
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.010736473680215727
- contact_speed: 1.0
  distance: 2.1804866136970755
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.0287790417905412
- contact_speed: 1.2
  distance: 3.0743260408670197
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.034972687982205056
- contact_speed: 0.5
  distance: 0.35309116246086175
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8060245706291252
- contact_speed: 0.7
  distance: 0.6489503161068312
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.7951927750823097
- contact_speed: 0.9
  distance: 1.1062405003075422
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8190218871675924
- contact_speed: 1.1
  distance: 1.7481025600229445
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.7985326271376553
- contact_speed: 0.5
  distance: 0.36992682284775463
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7153931986575873
- contact_speed: 0.7
  distance: 0.7462635154139837
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7485160452033597
- contact_speed: 0.9
  distance: 1.1383521744672418
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.742295137532934
- contact_speed: 1.1
  distance: 1.9328041852688287
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7614137917035888
- contact_speed: 0.5
  distance: 0.5128030507069165
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5938299572827352
- contact_speed: 0.7
  distance: 0.8129117347965295
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6079299084427998
- contact_speed: 0.9
  distance: 1.2796787628537338
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5997698870649093
- contact_speed: 0.5
  distance: 0.5326047820659843
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.43752856825045267
- contact_speed: 0.7
  distance: 0.9562898712387772
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.44050284516812205
- contact_speed: 0.9
  distance: 1.4551208154854327
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.42675344550091815
- contact_speed: 1.1
  distance: 2.678874052763989
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4441310944328044
- contact_speed: 0.5
  distance: 0.6203277018017483
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.28958583109139774
- contact_speed: 0.7
  distance: 1.2866241681095227
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31410660032475257
- contact_speed: 0.9
  distance: 1.6479438061563934
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3181067012436443
- contact_speed: 1.1
  distance: 2.5456177605555546
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32670433351937644
- contact_speed: 1.3
  distance: 3.85717995351032
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.33545461022422446
- contact_speed: 0.5
  distance: 0.3673249920694965
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.30984111423405303
- contact_speed: 0.7
  distance: 0.7896004286739899
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.33394636912268766
- contact_speed: 0.9
  distance: 1.6180021625496974
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.33278681265105986
- contact_speed: 1.1
  distance: 2.113528654223907
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3231634851517108
- contact_speed: 0.5
  distance: 0.5106480330583815
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6102074914149068
- contact_speed: 0.7
  distance: 1.1325758187998431
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5939058538668344
- contact_speed: 0.9
  distance: 1.800263715727369
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5905802537987526
- contact_speed: 1.1
  distance: 2.3678000262713215
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5698138488083595
- contact_speed: 1.3
  distance: 2.8947492364743197
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5627917028639366
- contact_speed: 0.5
  distance: 0.37641518623572096
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8030235771342772
- contact_speed: 0.7
  distance: 0.5984733661553824
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8242220649953427
- contact_speed: 0.9
  distance: 1.076943239398219
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8474369686071714
- contact_speed: 1.1
  distance: 1.5311751819525767
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8280260311682848
- contact_speed: 1.3
  distance: 2.132879945079225
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8339066620394222
- contact_speed: 0.5
  distance: 0.4410050850195052
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5800547908385879
- contact_speed: 0.7
  distance: 0.8267507341532392
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6072035057342408
- contact_speed: 0.9
  distance: 1.2898172139701498
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.601350888292198
- contact_speed: 0.5
  distance: 0.6291805290093706
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.29754540952329184
- contact_speed: 0.7
  distance: 1.1876865479393917
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.30642186698273066
- contact_speed: 0.9
  distance: 1.7043469254379113
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3187558858467197
- contact_speed: 1.1
  distance: 2.6702934508671308
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3268091644771595
- contact_speed: 1.3
  distance: 3.806395509610696
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3363360809679639
- contact_speed: 0.5
  distance: 0.4781928458663556
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6020996311586525
- contact_speed: 0.7
  distance: 1.105073700290969
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5937743267271455
- contact_speed: 0.9
  distance: 1.7648170942623918
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.587675453526718
- contact_speed: 1.1
  distance: 2.508316611124836
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5796599772818024
- contact_speed: 1.3
  distance: 2.8875882429046067
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5594478064584384
glancing: []
