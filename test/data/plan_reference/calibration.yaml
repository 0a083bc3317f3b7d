format_version: 3
kind: dmp_kick/DistanceModel
coefficients:
- -0.15055762738688905
- 1.704909855180463
- -0.3191079366722962
- 0.4739500609953433
- 4.162563752329684
- 0.08277283996138857
- -0.5367393824230403
- -0.30173093750666413
- -0.03458569526707908
- 0.0
- 0.0
- 0.0
- 0.0
direction_coefficients:
- 0.029903261876032722
- 0.866463740224615
- -0.016366863978433704
- -0.04669556526870766
aims:
- -0.6981317007977318
- 0.9599310885968813
direction_residual_max_deg: 2.4724729140085966
min_speed: 0.4
max_speed: 1.5
reference_ball:
- 0.17
- -0.045
min_distance: 0.38455867476217404
max_distance: 4.753489554489981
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
residual_rms: 0.20727550871358844
residual_max: 0.5156892815791627
relative_residual_max: 0.40512549573205797
kicks:
- contact_speed: 0.4
  distance: 0.36545837578768836
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: 0.0052154505889295015
- contact_speed: 0.6
  distance: 1.1385631220194843
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.003379183940771562
- contact_speed: 0.8
  distance: 1.6816464682925765
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.013316257847099383
- contact_speed: 1.0
  distance: 2.3705028295536192
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03188530928102158
- contact_speed: 1.2
  distance: 3.23671554584156
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03627332959521887
- contact_speed: 1.35
  distance: 3.737226482048372
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.03756831630311043
- contact_speed: 1.5
  distance: 5.152737505431578
  ball:
  - 0.17
  - -0.05
  aim: 0.0
  direction: -0.039007045531410114
- contact_speed: 0.4
  distance: 0.419810902004327
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.0017470417851254984
- contact_speed: 0.6
  distance: 1.0876329555551
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.0010894639818032972
- contact_speed: 0.8
  distance: 1.9446130802023844
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.016230264133468543
- contact_speed: 1.0
  distance: 2.5389137600218823
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.02796475756058993
- contact_speed: 1.2
  distance: 3.370391376739054
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.03461544194810982
- contact_speed: 1.35
  distance: 3.81201519766952
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.03705293930991626
- contact_speed: 1.5
  distance: 4.659369729561074
  ball:
  - 0.165
  - -0.035
  aim: 0.0
  direction: -0.035215773591562576
- contact_speed: 0.4
  distance: 0.2763011305923293
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.01760380294594177
- contact_speed: 0.6
  distance: 0.9378888418338835
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: 0.0020899634359971154
- contact_speed: 0.8
  distance: 1.5123452752577475
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.009997886707952087
- contact_speed: 1.0
  distance: 2.3595977567321986
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.030698084214121697
- contact_speed: 1.2
  distance: 3.0093373328806807
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.03550420471641495
- contact_speed: 1.35
  distance: 4.042102111559268
  ball:
  - 0.18
  - -0.06
  aim: 0.0
  direction: -0.04342904330160561
- contact_speed: 0.4
  distance: 0.32046848195342054
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.006755068931219435
- contact_speed: 0.6
  distance: 0.9677289337688003
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: 0.0015741287430319237
- contact_speed: 0.8
  distance: 1.7256302610773302
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.010166636441035671
- contact_speed: 1.0
  distance: 2.427399029750852
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.02579018893513305
- contact_speed: 1.2
  distance: 3.2735237699821345
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03705219782182994
- contact_speed: 1.35
  distance: 3.734303241372146
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.038132545160795644
- contact_speed: 1.5
  distance: 5.061200530277059
  ball:
  - 0.17
  - -0.05
  aim: -0.0
  direction: -0.03968891766607989
- contact_speed: 0.4
  distance: 0.3402602907574548
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.0026298044330474854
- contact_speed: 0.6
  distance: 0.976074638991467
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.0005916418502713545
- contact_speed: 0.8
  distance: 1.6993783689961428
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.011387830581165137
- contact_speed: 1.0
  distance: 2.364799283281482
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.028497475776726237
- contact_speed: 1.2
  distance: 3.6066149432600807
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.03785452166305907
- contact_speed: 1.35
  distance: 4.194102178125094
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.040792163617297025
- contact_speed: 1.5
  distance: 4.495752040822204
  ball:
  - 0.175
  - -0.04
  aim: -0.0
  direction: -0.0405391604236531
- contact_speed: 0.5
  distance: 0.5127036838430958
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5938300160208397
- contact_speed: 0.7
  distance: 0.8128113271113161
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6079299368353507
- contact_speed: 0.9
  distance: 1.2795795888915718
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5997699027117638
- contact_speed: 0.5
  distance: 0.5325053824294648
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4375286014169594
- contact_speed: 0.7
  distance: 0.9561897391493412
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.44050285595913535
- contact_speed: 0.9
  distance: 1.5273361758868962
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.4355256082815906
- contact_speed: 1.1
  distance: 2.6787735229302183
  ball:
  - 0.17
  - -0.1
  aim: -0.5235987755982988
  direction: -0.44413109885289426
- contact_speed: 0.5
  distance: 0.6202273616633803
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.2895858489255091
- contact_speed: 0.7
  distance: 1.1431788493566297
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.30478434951888317
- contact_speed: 0.9
  distance: 1.6478437398450232
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3181067039886824
- contact_speed: 1.1
  distance: 2.5455181433940384
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.326704335711147
- contact_speed: 1.3
  distance: 3.8570794073067525
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.33545461138364635
- contact_speed: 0.5
  distance: 0.36732499206950764
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.30984111423406674
- contact_speed: 0.7
  distance: 0.7895012734926037
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3339463973608971
- contact_speed: 0.9
  distance: 1.6179022426660286
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.3327868229392073
- contact_speed: 1.1
  distance: 2.1134283213216807
  ball:
  - 0.17
  - -0.035
  aim: 0.3490658503988659
  direction: 0.32316349207724976
- contact_speed: 0.5
  distance: 0.5105487104219122
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6102075437725007
- contact_speed: 0.7
  distance: 1.1324756593298944
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5939058763836382
- contact_speed: 0.9
  distance: 1.800163350631625
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5905802655147296
- contact_speed: 1.1
  distance: 2.365000205176606
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5694825649656095
- contact_speed: 1.3
  distance: 2.894648933709115
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5627917133409176
- contact_speed: 0.5
  distance: 0.3245846137957232
  ball:
  - 0.15
  - 0.03
  aim: 0.9599310885968813
  direction: 0.8067834835687724
- contact_speed: 0.7
  distance: 0.6349432543867078
  ball:
  - 0.15
  - 0.03
  aim: 0.9599310885968813
  direction: 0.8059490858906609
- contact_speed: 0.9
  distance: 0.8373647715758964
  ball:
  - 0.15
  - 0.03
  aim: 0.9599310885968813
  direction: 0.8088156221868777
- contact_speed: 1.1
  distance: 1.111419861058832
  ball:
  - 0.15
  - 0.03
  aim: 0.9599310885968813
  direction: 0.8103992331066182
- contact_speed: 1.3
  distance: 1.0253430160202204
  ball:
  - 0.15
  - 0.03
  aim: 0.9599310885968813
  direction: 0.8168780220417287
- contact_speed: 0.5
  distance: 0.4409053499742172
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.5800548561659987
- contact_speed: 0.7
  distance: 0.8266502335910378
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6072035338970204
- contact_speed: 0.9
  distance: 1.2897177481808826
  ball:
  - 0.17
  - -0.1
  aim: -0.6981317007977318
  direction: -0.6013509024929445
- contact_speed: 0.5
  distance: 0.6290809878306683
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.2975454264063482
- contact_speed: 0.7
  distance: 1.1589135339881587
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.3053823698610639
- contact_speed: 0.9
  distance: 1.704247247455694
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.31875588862209653
- contact_speed: 1.1
  distance: 2.670193784167993
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.32680916700270357
- contact_speed: 1.3
  distance: 3.8062957127262638
  ball:
  - 0.17
  - -0.08
  aim: -0.3490658503988659
  direction: -0.33633608230283263
- contact_speed: 0.5
  distance: 0.4780925712651282
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.6020996976875378
- contact_speed: 0.7
  distance: 1.1049745125513546
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5937743511622928
- contact_speed: 0.9
  distance: 1.7647174366800953
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5876754656409803
- contact_speed: 1.1
  distance: 2.503003119908432
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5794857339488179
- contact_speed: 1.3
  distance: 2.8874887752684297
  ball:
  - 0.16
  - 0.02
  aim: 0.6981317007977318
  direction: 0.5594478181183891
glancing:
- contact_speed: 0.5
  distance: 0.22826863892172602
  ball:
  - 0.17
  - -0.1
  aim: -0.9599310885968813
  direction: -0.6267738482927945
- contact_speed: 0.7
  distance: 0.6483399279549243
  ball:
  - 0.17
  - -0.1
  aim: -0.9599310885968813
  direction: -0.6954165303714903
