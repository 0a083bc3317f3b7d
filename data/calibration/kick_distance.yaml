format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- 0.051130357142616115
- 1.0371490125602838
- 0.08957575276445084
- -0.16430740837135377
- -0.33305121017388084
- -0.11034533638622901
- -0.2520830475215048
- -0.03944739371146146
- -0.12850404785515104
- -10.39465045180315
- 4.610551684383292
- 7.211129620431087
- -2.145215251449857
direction_coefficients:
- 0.03449676186688664
- 0.8771165877396538
- -0.018129476207358254
- -0.049325016873291494
aims:
- -0.9599310885968813
- 0.9599310885968813
direction_residual_max_deg: 2.252799924920122
min_speed: 0.3
max_speed: 1.5
reference_ball:
- 0.17
- -0.045
min_distance: 0.2285823394921043
max_distance: 5.4505134991707935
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
residual_rms: 0.15318128986622326
residual_max: 0.5971577592459587
relative_residual_max: 0.3099525866021636
kicks:
- contact_speed: 0.3
  distance: 0.3488759132242736
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.015611048071147115
- contact_speed: 0.4
  distance: 0.5402465999641834
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: 0.006764219475347277
- contact_speed: 0.6
  distance: 0.9565061097304911
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.003860772814191872
- contact_speed: 0.8
  distance: 1.8690712980924733
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.012563559732892044
- contact_speed: 1.0
  distance: 2.758971891126595
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.019470949507299003
- contact_speed: 1.2
  distance: 3.8475878843188114
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.02462576026125534
- contact_speed: 1.34
  distance: 4.442843100883011
  ball:
  - 0.15
  - -0.03
  aim: 0.0
  direction: -0.027225508090821103
- contact_speed: 0.3
  distance: 0.18204288796364074
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.021264219307321343
- contact_speed: 0.4
  distance: 0.3027839468464435
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: 0.008892786431751641
- contact_speed: 0.6
  distance: 0.736062482893503
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.005700863302590084
- contact_speed: 0.8
  distance: 1.2957558397932107
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01075415374676613
- contact_speed: 1.0
  distance: 2.331861205270768
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01632256178399228
- contact_speed: 1.2
  distance: 3.171875962055902
  ball:
  - 0.19
  - -0.03
  aim: 0.0
  direction: -0.01994987632522394
- contact_speed: 0.3
  distance: 0.283571475331188
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.04411069605226704
- contact_speed: 0.4
  distance: 0.44650560207778944
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.0302273492983205
- contact_speed: 0.6
  distance: 0.9531658140955893
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: 0.004320430252266716
- contact_speed: 0.71
  distance: 1.1806737561754188
  ball:
  - 0.15
  - -0.07
  aim: 0.0
  direction: -0.004310665200492431
- contact_speed: 0.4
  distance: 0.25190301609408716
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.042917839430919355
- contact_speed: 0.6
  distance: 0.6252936017709321
  ball:
  - 0.19
  - -0.07
  aim: 0.0
  direction: 0.0026094526199398707
- contact_speed: 0.3
  distance: 0.30575501697117896
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.016454096825383582
- contact_speed: 0.4
  distance: 0.4892007408067014
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: 0.006878936850558264
- contact_speed: 0.6
  distance: 1.03164416701251
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.006807640220677894
- contact_speed: 0.8
  distance: 1.7577205520320427
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.013636539595975293
- contact_speed: 1.0
  distance: 2.663533732747422
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.020633619956584637
- contact_speed: 1.2
  distance: 3.7444021856394505
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.02578824866801541
- contact_speed: 1.35
  distance: 4.734584633743238
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.028700656280310845
- contact_speed: 1.41
  distance: 4.489683514182003
  ball:
  - 0.155
  - -0.03
  aim: -0.0
  direction: -0.029632445668683293
- contact_speed: 0.4
  distance: 0.24996758983818468
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.04239673542355066
- contact_speed: 0.6
  distance: 0.6218488906856695
  ball:
  - 0.19
  - -0.07
  aim: -0.0
  direction: 0.0010478862616624958
- contact_speed: 0.3
  distance: 0.26284246302655256
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.016379803195256674
- contact_speed: 0.4
  distance: 0.38548362765103533
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: 0.009332126260816363
- contact_speed: 0.6
  distance: 0.8437744192929969
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.004668804888362238
- contact_speed: 0.8
  distance: 1.469559553929966
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.010861681821200841
- contact_speed: 1.0
  distance: 2.4596809304387914
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.016863113486389202
- contact_speed: 1.2
  distance: 3.853696236103865
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.023146337761449903
- contact_speed: 1.35
  distance: 5.004127016990967
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.02596224193085809
- contact_speed: 1.5
  distance: 5.325394068986891
  ball:
  - 0.17
  - -0.03
  aim: 0.0
  direction: -0.027463812073578397
- contact_speed: 0.3
  distance: 0.2681928019260366
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.016511428608018595
- contact_speed: 0.4
  distance: 0.44314681468489564
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: 0.006252560755268147
- contact_speed: 0.6
  distance: 0.8379548290609848
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.005056106146228276
- contact_speed: 0.8
  distance: 1.7117615892575848
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.013340895662973872
- contact_speed: 1.0
  distance: 2.4225599612069786
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.019929352206345702
- contact_speed: 1.2
  distance: 3.660346880565686
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.024848338574053244
- contact_speed: 1.35
  distance: 4.276589024471751
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.029382480116325282
- contact_speed: 1.5
  distance: 5.670064768883335
  ball:
  - 0.165
  - -0.03
  aim: -0.0
  direction: -0.030095590871711906
- contact_speed: 0.3
  distance: 0.2338616394992179
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.03711074168272894
- contact_speed: 0.4
  distance: 0.38935825726461093
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.017386627461321982
- contact_speed: 0.6
  distance: 0.759363701123033
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.0008520179546165048
- contact_speed: 0.8
  distance: 1.551281964551217
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.012677292264383104
- contact_speed: 1.0
  distance: 2.2315183959224623
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.018679975324673675
- contact_speed: 1.2
  distance: 3.2678539054218416
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.027401281786857593
- contact_speed: 1.35
  distance: 4.450983551282951
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.031396055159442084
- contact_speed: 1.5
  distance: 5.127152574010164
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.034670413639336595
- contact_speed: 0.3
  distance: 0.27642441131249545
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.02016858779688267
- contact_speed: 0.4
  distance: 0.44776594425635086
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: 0.008484337747725721
- contact_speed: 0.6
  distance: 0.841769719641127
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.002976281362729698
- contact_speed: 0.8
  distance: 1.7179575964352147
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.012561261674184697
- contact_speed: 1.0
  distance: 2.4036657660367626
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.01899758442018705
- contact_speed: 1.2
  distance: 3.686520778815136
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02462303653872907
- contact_speed: 1.35
  distance: 4.660623351287274
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.028049976323517776
- contact_speed: 1.5
  distance: 4.945467443794652
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.03018957348275807
- contact_speed: 0.3
  distance: 0.196392668713524
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.05278209138688605
- contact_speed: 0.4
  distance: 0.33194732538374505
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.02445701190983772
- contact_speed: 0.6
  distance: 0.690248333391391
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.002650722078943213
- contact_speed: 0.8
  distance: 1.2365550041657174
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.007406222259136303
- contact_speed: 1.0
  distance: 2.001291366351127
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.01768354887427086
- contact_speed: 1.2
  distance: 3.0790565347955363
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.02737010841186236
- contact_speed: 1.35
  distance: 4.230476033878186
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03271271493362981
- contact_speed: 1.4
  distance: 4.6066475679270225
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03490604547042579
- contact_speed: 0.3
  distance: 0.2989013862447601
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.036405732794984325
- contact_speed: 0.4
  distance: 0.47645066249351437
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.018467236029331265
- contact_speed: 0.6
  distance: 0.8588934238404775
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: 0.0009960082585377486
- contact_speed: 0.8
  distance: 1.459735856293354
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.011256294299140794
- contact_speed: 1.0
  distance: 2.392408486766064
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.02185259429513011
- contact_speed: 1.2
  distance: 3.7927090265194594
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.031013047532321654
- contact_speed: 1.35
  distance: 4.627776027202038
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.0365765570218207
- contact_speed: 1.5
  distance: 4.908071532029834
  ball:
  - 0.155
  - -0.06
  aim: 0.0
  direction: -0.03721417319179955
- contact_speed: 0.3
  distance: 0.29441303615729825
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.03057370298843798
- contact_speed: 0.4
  distance: 0.45783097886232105
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: 0.016111313157178533
- contact_speed: 0.6
  distance: 0.9429556246623276
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.003447942236281854
- contact_speed: 0.8
  distance: 1.6207116234970351
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.01280018105429062
- contact_speed: 1.0
  distance: 2.740076168073246
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.022721276753996298
- contact_speed: 1.2
  distance: 3.655180462906747
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.027180395997044558
- contact_speed: 1.35
  distance: 4.960432726489037
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.0333490298969106
- contact_speed: 1.49
  distance: 5.073851645736073
  ball:
  - 0.155
  - -0.045
  aim: 0.0
  direction: -0.03313574387357221
- contact_speed: 0.3
  distance: 0.17003869346425143
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.04586793869033748
- contact_speed: 0.4
  distance: 0.2822201063323729
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: 0.02072685546053849
- contact_speed: 0.6
  distance: 0.6875786257915988
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.002914821786975492
- contact_speed: 0.8
  distance: 1.2128314745630075
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.009688763966842122
- contact_speed: 1.0
  distance: 2.1525213412075908
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.01857577905695707
- contact_speed: 1.13
  distance: 2.633926948895811
  ball:
  - 0.19
  - -0.05
  aim: 0.0
  direction: -0.019202318739601685
- contact_speed: 0.3
  distance: 0.19242244928637972
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.03282571280168188
- contact_speed: 0.4
  distance: 0.31196301909917884
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: 0.01577526333025937
- contact_speed: 0.6
  distance: 0.7294806596820486
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.0038136119966701303
- contact_speed: 0.8
  distance: 1.2511557419874881
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.011535765331782048
- contact_speed: 1.0
  distance: 2.2350976584026387
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.017977228870557357
- contact_speed: 1.2
  distance: 3.528336111830116
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02518031658540894
- contact_speed: 1.32
  distance: 3.932822019394385
  ball:
  - 0.185
  - -0.04
  aim: 0.0
  direction: -0.02494782012937363
- contact_speed: 0.3
  distance: 0.22873254042586327
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.03664917815913401
- contact_speed: 0.4
  distance: 0.3770085747065087
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.018166754613540767
- contact_speed: 0.6
  distance: 0.7388139011148314
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.00048501833169596885
- contact_speed: 0.8
  distance: 1.4497943580159627
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.012583199069247639
- contact_speed: 1.0
  distance: 2.2472039282271994
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.019152184925771257
- contact_speed: 1.2
  distance: 3.1959874623454003
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.028491726766091133
- contact_speed: 1.35
  distance: 4.338337085213123
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.031925524730101074
- contact_speed: 1.5
  distance: 4.936775611645958
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.034381695002592715
- contact_speed: 0.3
  distance: 0.22116590728271132
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.027907560920995358
- contact_speed: 0.4
  distance: 0.37854930682034577
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: 0.010468512301742207
- contact_speed: 0.6
  distance: 0.7497528712393866
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.0031969585595948403
- contact_speed: 0.8
  distance: 1.3702606672024928
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.01168198675439441
- contact_speed: 1.0
  distance: 2.207456177704999
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.01971356005029189
- contact_speed: 1.2
  distance: 3.451360443253823
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.026591154324712235
- contact_speed: 1.35
  distance: 4.737374512103209
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03008420693689289
- contact_speed: 1.5
  distance: 5.412821684324006
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03206544235734975
- contact_speed: 0.3
  distance: 0.27901783625521404
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.032968257851527266
- contact_speed: 0.4
  distance: 0.40500262845882573
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: 0.023938132774574523
- contact_speed: 0.6
  distance: 0.8538428074299894
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.0011143052441409855
- contact_speed: 0.8
  distance: 1.3996913999860123
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.013261030519524139
- contact_speed: 1.0
  distance: 2.4247774829995223
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.022672658809720195
- contact_speed: 1.2
  distance: 3.919172887887724
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.031100848550314038
- contact_speed: 1.35
  distance: 4.853461897148913
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03644767903407511
- contact_speed: 1.5
  distance: 5.182963785541121
  ball:
  - 0.16
  - -0.055
  aim: -0.0
  direction: -0.03733320429354799
- contact_speed: 0.3
  distance: 0.19572006250767596
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.032342894622434906
- contact_speed: 0.4
  distance: 0.30291578382461676
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: 0.018849971344770823
- contact_speed: 0.6
  distance: 0.7051601280841634
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.0038717846198118738
- contact_speed: 0.8
  distance: 1.2298343445590991
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.012242915630374445
- contact_speed: 1.0
  distance: 2.129719297232717
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.019162859626954045
- contact_speed: 1.2
  distance: 3.3372899189584637
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.026919829710321322
- contact_speed: 1.3
  distance: 4.200921372563683
  ball:
  - 0.185
  - -0.045
  aim: -0.0
  direction: -0.02884712700727546
- contact_speed: 0.5
  distance: 0.3299588736941323
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8437801093239357
- contact_speed: 0.7
  distance: 0.6780191068268945
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8388065112439009
- contact_speed: 0.9
  distance: 1.0936296768138034
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.840221191897133
- contact_speed: 1.1
  distance: 1.6828141210385597
  ball:
  - 0.15
  - -0.12
  aim: -0.9599310885968813
  direction: -0.8464684023407654
- contact_speed: 0.5
  distance: 0.32931966284764963
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7320810776724427
- contact_speed: 0.7
  distance: 0.7128911244958633
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7352019022940554
- contact_speed: 0.9
  distance: 1.1060366247457734
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7239572518571091
- contact_speed: 1.1
  distance: 1.8842697780283415
  ball:
  - 0.15
  - -0.12
  aim: -0.8726646259971648
  direction: -0.7443048436413797
- contact_speed: 0.5
  distance: 0.3744934230604702
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6001627119434436
- contact_speed: 0.7
  distance: 0.7409403156757806
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6017401573030228
- contact_speed: 0.9
  distance: 1.281530314560538
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6102846115320092
- contact_speed: 0.5
  distance: 0.41238983438034355
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4610768606977232
- contact_speed: 0.7
  distance: 0.8130450733819583
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4639580413457087
- contact_speed: 0.9
  distance: 1.4789414963778138
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.47904131690663143
- contact_speed: 1.1
  distance: 2.3670732451475067
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4843187704173285
- contact_speed: 0.5
  distance: 0.4756275887708684
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.2987504997236315
- contact_speed: 0.7
  distance: 1.00447072348448
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3130795522013258
- contact_speed: 0.9
  distance: 1.6104577481820677
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31684519280097007
- contact_speed: 1.1
  distance: 2.4889818375617936
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32480278165590054
- contact_speed: 1.3
  distance: 3.7811124813077535
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3339834514068017
- contact_speed: 0.5
  distance: 0.3730106382545165
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.285913369930076
- contact_speed: 0.7
  distance: 0.757502180702653
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.29465786776470815
- contact_speed: 0.9
  distance: 1.3235451798663271
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.2959165555175229
- contact_speed: 1.1
  distance: 1.9968874686136526
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.30221966595765576
- contact_speed: 1.3
  distance: 3.266273597534749
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3099104356000652
- contact_speed: 0.5
  distance: 0.47769793061210103
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6175206323723982
- contact_speed: 0.7
  distance: 0.9297982502459602
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5993770956424394
- contact_speed: 0.9
  distance: 1.4872721152671797
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5936257197737058
- contact_speed: 1.1
  distance: 2.1356253015369075
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5787144843108848
- contact_speed: 1.3
  distance: 3.1334224935064814
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5816091643800846
- contact_speed: 0.5
  distance: 0.29936876004292856
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8384527869603482
- contact_speed: 0.7
  distance: 0.5788565427138911
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8345579699845974
- contact_speed: 0.9
  distance: 0.9982450313055261
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8252976780202097
- contact_speed: 1.1
  distance: 1.4650875117068034
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.8129024274664909
- contact_speed: 1.3
  distance: 1.9873734461997883
  ball:
  - 0.16
  - 0.01
  aim: 0.9599310885968813
  direction: 0.803409543772406
- contact_speed: 0.5
  distance: 0.3733456192893234
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6018948870009871
- contact_speed: 0.7
  distance: 0.7410055116051353
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6001203443096299
- contact_speed: 0.9
  distance: 1.2991742866723548
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6126210334202464
- contact_speed: 0.5
  distance: 0.46843103402025993
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.2997771181844321
- contact_speed: 0.7
  distance: 0.9798191530929544
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3131695868466515
- contact_speed: 0.9
  distance: 1.8404599988211896
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32645500387763215
- contact_speed: 1.1
  distance: 2.536617326778768
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32600458266279453
- contact_speed: 1.3
  distance: 3.54671026402032
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3304830045365254
- contact_speed: 0.5
  distance: 0.4762181810132082
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6171176196638631
- contact_speed: 0.7
  distance: 0.9351158606251972
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5988827202912502
- contact_speed: 0.9
  distance: 1.4465353175034976
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5903783194392566
- contact_speed: 1.1
  distance: 2.144028445015675
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5783172372611597
- contact_speed: 1.3
  distance: 3.063362843637515
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5776022170715459
glancing: []
