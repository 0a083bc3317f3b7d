format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- 0.05397840286299764
- 1.0238895889354005
- 0.10288816569906534
- -0.12727126962943486
- -0.9479743775216064
- -0.09679851330269418
- -0.27196984560360904
- -0.0346374128815419
- -0.13095042959627368
- -10.261509286474867
- 6.111754548437149
- 6.835420865754684
- -2.9325477915454483
direction_coefficients:
- 0.03381832687071827
- 0.8727590917872639
- -0.011271195623814304
- -0.049054843274180304
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 2.461480987656859
min_speed: 0.3
max_speed: 1.5
reference_ball:
- 0.17
- -0.045
min_distance: 0.2286667048276511
max_distance: 5.5286238970368355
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
residual_rms: 0.15033369064265073
residual_max: 0.6566652740479073
relative_residual_max: 0.3896376211330957
kicks:
- contact_speed: 0.3
  distance: 0.35292530929712607
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.015107147275468937
- contact_speed: 0.4
  distance: 0.5413460382404391
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.007027088969574338
- contact_speed: 0.6
  distance: 1.0019298360970927
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.004527729157551143
- contact_speed: 0.8
  distance: 1.8799293145574185
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.012436524686025416
- contact_speed: 1.0
  distance: 2.761475348756307
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.019487159081826688
- contact_speed: 1.2
  distance: 3.851679220110418
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.024686575388737347
- contact_speed: 1.34
  distance: 4.757646939265923
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02723014081026408
- contact_speed: 0.3
  distance: 0.1804261025372156
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.02024031155986365
- contact_speed: 0.4
  distance: 0.3082070361933214
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.008572224929864414
- contact_speed: 0.6
  distance: 0.7505074300346303
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.005609169024447553
- contact_speed: 0.8
  distance: 1.2850890744319141
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.010228419553953094
- contact_speed: 1.0
  distance: 2.3394018209638174
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01635463932096363
- contact_speed: 1.2
  distance: 3.1389120390007355
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.02008151662930432
- contact_speed: 0.3
  distance: 0.29255163801627787
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.04810734063616495
- contact_speed: 0.4
  distance: 0.4528480362786207
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.02967316286552129
- contact_speed: 0.6
  distance: 1.010971642977038
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.0014252119118567169
- contact_speed: 0.71
  distance: 1.2254139534241668
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: -0.0039762537473350635
- contact_speed: 0.4
  distance: 0.2550700816585059
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.04148893737174753
- contact_speed: 0.6
  distance: 0.6425592070578078
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.0017117543146415795
- contact_speed: 0.3
  distance: 0.31288823522743586
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.01578108151372211
- contact_speed: 0.4
  distance: 0.4928936260200106
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.006987635397084969
- contact_speed: 0.6
  distance: 1.0393797019405784
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.006391538577012521
- contact_speed: 0.8
  distance: 1.7675936146576017
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.013579534563650344
- contact_speed: 1.0
  distance: 2.6700444454868135
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02065820382219362
- contact_speed: 1.2
  distance: 3.720167515096618
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02576705441280786
- contact_speed: 1.35
  distance: 4.844987366634796
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02894769396078105
- contact_speed: 1.41
  distance: 4.875969117174564
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02918246537779565
- contact_speed: 0.4
  distance: 0.25195552819196315
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.04208459354906082
- contact_speed: 0.6
  distance: 0.6328210706313291
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.0007481416606480426
- contact_speed: 0.3
  distance: 0.24086936742465895
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.020072252543496115
- contact_speed: 0.4
  distance: 0.384030037854257
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.009861177813167634
- contact_speed: 0.6
  distance: 0.8548471411306039
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.00477965575727703
- contact_speed: 0.8
  distance: 1.457572540144016
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.011020911092274445
- contact_speed: 1.0
  distance: 2.466427078680723
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.016875339453548913
- contact_speed: 1.2
  distance: 4.034202206987319
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.022596075831875152
- contact_speed: 1.35
  distance: 5.155885158624192
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.024896031956358717
- contact_speed: 1.5
  distance: 5.5541525498271955
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.02719209084896853
- contact_speed: 0.3
  distance: 0.2725886821050663
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.015348669947352183
- contact_speed: 0.4
  distance: 0.4475312051993576
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.0060194618760870825
- contact_speed: 0.6
  distance: 0.8512981943063322
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.004843040915496239
- contact_speed: 0.8
  distance: 1.723539892884291
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.013357757245736299
- contact_speed: 1.0
  distance: 2.4303074572123546
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.019876196522841918
- contact_speed: 1.2
  distance: 3.6982152773425643
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.024687994659345014
- contact_speed: 1.35
  distance: 4.5697242640283235
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.027981958023550118
- contact_speed: 1.5
  distance: 5.024902784725687
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.029580923810095566
- contact_speed: 0.3
  distance: 0.23957195759248814
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.03420003264874377
- contact_speed: 0.4
  distance: 0.3932136283735104
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.0168023235186184
- contact_speed: 0.6
  distance: 0.7701203015730789
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.00033521781726685143
- contact_speed: 0.8
  distance: 1.5548225997927254
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.012938792732281374
- contact_speed: 1.0
  distance: 2.225483013562892
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.018956544085685898
- contact_speed: 1.2
  distance: 3.285901123071929
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.027529284775276754
- contact_speed: 1.35
  distance: 4.498886020975018
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.031546423753376164
- contact_speed: 1.5
  distance: 5.246487665170565
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.0354177726265236
- contact_speed: 0.3
  distance: 0.255731543800185
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.023149129776819342
- contact_speed: 0.4
  distance: 0.4087470687570035
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.012253763734179602
- contact_speed: 0.6
  distance: 0.8578246277997891
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.0031948459083807933
- contact_speed: 0.8
  distance: 1.508963721954042
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.010919147477683605
- contact_speed: 1.0
  distance: 2.4086978803073795
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.018905425252303844
- contact_speed: 1.2
  distance: 3.87630890225771
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02416496288059545
- contact_speed: 1.35
  distance: 4.814110498384217
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.027995041826166408
- contact_speed: 1.5
  distance: 5.102836542824624
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.029466750494082452
- contact_speed: 0.3
  distance: 0.20282888981014185
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.04861584611564394
- contact_speed: 0.4
  distance: 0.30777152995173046
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.03305136102581237
- contact_speed: 0.6
  distance: 0.701481660429769
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.0014141633244691243
- contact_speed: 0.8
  distance: 1.2276158402714739
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.007983067766342122
- contact_speed: 1.0
  distance: 2.0133183818688902
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.018051089437133985
- contact_speed: 1.2
  distance: 3.113686382142991
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.027879657585016912
- contact_speed: 1.35
  distance: 4.282335626032216
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.032903216806702475
- contact_speed: 1.4
  distance: 4.698416914194639
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03380769737777419
- contact_speed: 0.3
  distance: 0.2772381487435261
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.04291571581647813
- contact_speed: 0.4
  distance: 0.4310761455610593
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.025303382562343955
- contact_speed: 0.6
  distance: 0.8620805707851675
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.0010035902934853902
- contact_speed: 0.8
  distance: 1.4569528319006129
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.011533214247379048
- contact_speed: 1.0
  distance: 2.4012213858003855
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.022142607426353864
- contact_speed: 1.2
  distance: 3.8257811291386465
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03131278087300003
- contact_speed: 1.35
  distance: 4.704298010817588
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.037015928937499616
- contact_speed: 1.5
  distance: 5.063647260284216
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.038352798316647604
- contact_speed: 0.3
  distance: 0.29807622558504515
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.02872178930983897
- contact_speed: 0.4
  distance: 0.4578541283271889
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.016035375112492162
- contact_speed: 0.6
  distance: 0.9475599217604542
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.003304828606658828
- contact_speed: 0.8
  distance: 1.6282063387620966
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.012769657238759675
- contact_speed: 1.0
  distance: 2.752431016501325
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.02289095621340891
- contact_speed: 1.2
  distance: 3.646742316895524
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.027426605504416165
- contact_speed: 1.35
  distance: 5.065936583063924
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.033625200216750556
- contact_speed: 1.49
  distance: 5.2307624776786685
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.033731888122043294
- contact_speed: 0.3
  distance: 0.17109951777125043
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.04269406475959578
- contact_speed: 0.4
  distance: 0.2893650990940611
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.019951404567839132
- contact_speed: 0.6
  distance: 0.7029742343466098
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.0030557167340437737
- contact_speed: 0.8
  distance: 1.2216094066421608
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.009768824273052262
- contact_speed: 1.0
  distance: 2.1603764840592814
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.01886404754907859
- contact_speed: 1.13
  distance: 2.629732154098083
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.01942820985651983
- contact_speed: 0.3
  distance: 0.1913947114432208
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.0321008232976278
- contact_speed: 0.4
  distance: 0.31305379839462455
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.0156851043840206
- contact_speed: 0.6
  distance: 0.7402782125435913
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.004200281917869663
- contact_speed: 0.8
  distance: 1.2522282445466106
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.01157456829344164
- contact_speed: 1.0
  distance: 2.2461077520381645
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.018177948104984624
- contact_speed: 1.2
  distance: 3.189001865226434
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.021803519087537093
- contact_speed: 1.32
  distance: 3.907385536213371
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02508191029190515
- contact_speed: 0.3
  distance: 0.2282860249244517
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.03651096187033451
- contact_speed: 0.4
  distance: 0.3798041960525138
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.017691014720009515
- contact_speed: 0.6
  distance: 0.7445376962683204
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.00036004607600248977
- contact_speed: 0.8
  distance: 1.517348076126097
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.013575503426970007
- contact_speed: 1.0
  distance: 2.2433522678467224
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.019462692226744044
- contact_speed: 1.2
  distance: 3.2168445265279737
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.0286258105670146
- contact_speed: 1.35
  distance: 4.393540474074796
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03217919765517584
- contact_speed: 1.5
  distance: 5.05587711125422
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03539226999085153
- contact_speed: 0.3
  distance: 0.22757154095166615
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.02563270743360962
- contact_speed: 0.4
  distance: 0.38109773067467556
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.010000390790368689
- contact_speed: 0.6
  distance: 0.7577657331152925
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.003271640187182671
- contact_speed: 0.8
  distance: 1.367869237992774
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.01188015272052991
- contact_speed: 1.0
  distance: 2.219808275930343
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.019645519628853716
- contact_speed: 1.2
  distance: 3.4865329482584726
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.026775199943211
- contact_speed: 1.35
  distance: 4.797101778491577
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03012409632264269
- contact_speed: 1.5
  distance: 5.624429810489979
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03252487544460157
- contact_speed: 0.3
  distance: 0.28090555523899796
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.03168758607068185
- contact_speed: 0.4
  distance: 0.40509481027222893
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.02352492969901211
- contact_speed: 0.6
  distance: 0.8584678670813621
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.0010923574362529753
- contact_speed: 0.8
  distance: 1.4779453481804756
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.012026787861780996
- contact_speed: 1.0
  distance: 2.4420244653694745
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.022778998111990165
- contact_speed: 1.2
  distance: 3.9475463931978934
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03129412334808941
- contact_speed: 1.35
  distance: 4.281275546882265
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03377242708235411
- contact_speed: 1.5
  distance: 5.385837884323958
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03835186197039314
- contact_speed: 0.3
  distance: 0.1862572150963235
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.038683668931608406
- contact_speed: 0.4
  distance: 0.30546114152777964
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.019003729388762623
- contact_speed: 0.6
  distance: 0.7084922346769322
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.0037503336167949153
- contact_speed: 0.8
  distance: 1.2271008213269676
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.012464049925953074
- contact_speed: 1.0
  distance: 2.1333979473827935
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.019379595136487546
- contact_speed: 1.2
  distance: 3.3573293041767527
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.02712680904055046
- contact_speed: 1.3
  distance: 4.229319647605262
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.028998549462533895
- contact_speed: 0.5
  distance: 0.32582427468537273
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8419007172791109
- contact_speed: 0.7
  distance: 0.6699957763592543
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8403251648043821
- contact_speed: 0.9
  distance: 1.0606075617231816
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8353261545310988
- contact_speed: 1.1
  distance: 1.6646434037769051
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8437708981215326
- contact_speed: 0.5
  distance: 0.35549941437930166
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7541611246589834
- contact_speed: 0.7
  distance: 0.6746659250715622
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7453709617963481
- contact_speed: 0.9
  distance: 1.1110882279990766
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7266026569829833
- contact_speed: 1.1
  distance: 1.8363416846402911
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7440506992805653
- contact_speed: 0.5
  distance: 0.3753180511130997
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5992480348686318
- contact_speed: 0.7
  distance: 0.7446429845679547
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6015562194907836
- contact_speed: 0.9
  distance: 1.273452661936145
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.609730840475833
- contact_speed: 0.5
  distance: 0.4164968434434073
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.46421410338047114
- contact_speed: 0.7
  distance: 0.8128789762142811
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4642820686005722
- contact_speed: 0.9
  distance: 1.468061835512656
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4830131596827069
- contact_speed: 1.1
  distance: 2.371719081729835
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.48701398709603116
- contact_speed: 0.5
  distance: 0.4785787272685555
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.29887014408589685
- contact_speed: 0.7
  distance: 1.0077350272548362
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31303169349180726
- contact_speed: 0.9
  distance: 1.5976398014843531
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3166602819003544
- contact_speed: 1.1
  distance: 2.461891732391467
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3247411045418005
- contact_speed: 1.3
  distance: 3.821640376605573
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.33387613968500085
- contact_speed: 0.5
  distance: 0.3524348373082637
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.270500958662441
- contact_speed: 0.7
  distance: 0.7847140782998966
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.28234765092223535
- contact_speed: 0.9
  distance: 1.368588399514517
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.2858655352262095
- contact_speed: 1.1
  distance: 2.0315108800136854
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.2920986967897745
- contact_speed: 1.3
  distance: 3.341913582147708
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3046987077071808
- contact_speed: 0.5
  distance: 0.48704115767250417
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6172052013789756
- contact_speed: 0.7
  distance: 0.9726728154840176
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6009027042535937
- contact_speed: 0.9
  distance: 1.505615126417768
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5938215911199584
- contact_speed: 1.1
  distance: 2.1257872460592977
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5774923737565691
- contact_speed: 1.3
  distance: 3.1519837687845005
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5822331652205449
- contact_speed: 0.5
  distance: 0.2756956929369868
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8287248302609435
- contact_speed: 0.7
  distance: 0.6182867820847249
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8392404476960429
- contact_speed: 0.9
  distance: 1.0374873223891226
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8278865119027025
- contact_speed: 1.1
  distance: 1.5252495806945097
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.815652961421456
- contact_speed: 1.3
  distance: 1.9751471321165244
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8012687991510351
- contact_speed: 0.5
  distance: 0.37481212196732444
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.600951329987343
- contact_speed: 0.7
  distance: 0.7349149227628323
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6022663927523961
- contact_speed: 0.9
  distance: 1.2907904320688632
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6120108875210064
- contact_speed: 0.5
  distance: 0.4693472680033232
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.29955490058764916
- contact_speed: 0.7
  distance: 0.9736061014929526
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31353910470445945
- contact_speed: 0.9
  distance: 1.607086337610158
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31760815452463914
- contact_speed: 1.1
  distance: 2.511722954005475
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.325717751551797
- contact_speed: 1.3
  distance: 3.714480692377433
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3343352444053524
- contact_speed: 0.5
  distance: 0.47418175301625554
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.615689748145485
- contact_speed: 0.7
  distance: 0.9394877750474375
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5981387805979619
- contact_speed: 0.9
  distance: 1.4646872722626894
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.590599015907278
- contact_speed: 1.1
  distance: 2.1401484310213172
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5770833383576723
- contact_speed: 1.3
  distance: 3.0883303516253227
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5784364949671703
glancing: []
