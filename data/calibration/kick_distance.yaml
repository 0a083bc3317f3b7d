format_version: 1
kind: dmp_kick/DistanceModel
coefficients:
- -0.3038184661929461
- 2.1086890593527734
- -0.5183038312230328
- -5.591829438124441
- -0.7445469234311468
min_speed: 0.4
max_speed: 1.5
reference_ball:
- 0.17
- 0.045
min_distance: 0.34766827234837494
max_distance: 4.777259447905264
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
residual_rms: 0.18673591231873699
residual_max: 0.4781021942614805
relative_residual_max: 0.1273481815710872
kicks:
- contact_speed: 0.4
  distance: 0.3168537538480068
  ball:
  - 0.17
  - -0.05
- contact_speed: 0.6
  distance: 1.034930550246253
  ball:
  - 0.17
  - -0.05
- contact_speed: 0.8
  distance: 1.737496034275946
  ball:
  - 0.17
  - -0.05
- contact_speed: 1.0
  distance: 2.528727988389213
  ball:
  - 0.17
  - -0.05
- contact_speed: 1.2
  distance: 3.5487173706468815
  ball:
  - 0.17
  - -0.05
- contact_speed: 1.35
  distance: 3.844507631940687
  ball:
  - 0.17
  - -0.05
- contact_speed: 1.5
  distance: 5.154512613171057
  ball:
  - 0.17
  - -0.05
- contact_speed: 0.4
  distance: 0.35806010969342955
  ball:
  - 0.165
  - -0.035
- contact_speed: 0.6
  distance: 1.1619719771584744
  ball:
  - 0.165
  - -0.035
- contact_speed: 0.8
  distance: 1.9920582527404702
  ball:
  - 0.165
  - -0.035
- contact_speed: 1.0
  distance: 3.104418706390532
  ball:
  - 0.165
  - -0.035
- contact_speed: 1.2
  distance: 4.034713305242928
  ball:
  - 0.165
  - -0.035
- contact_speed: 1.35
  distance: 4.473776996037323
  ball:
  - 0.165
  - -0.035
- contact_speed: 1.5
  distance: 4.501050168231877
  ball:
  - 0.165
  - -0.035
- contact_speed: 0.4
  distance: 0.2584093721434759
  ball:
  - 0.18
  - -0.06
- contact_speed: 0.6
  distance: 0.8995985170787489
  ball:
  - 0.18
  - -0.06
- contact_speed: 0.8
  distance: 1.7085542685973445
  ball:
  - 0.18
  - -0.06
- contact_speed: 1.0
  distance: 2.2359970794570256
  ball:
  - 0.18
  - -0.06
- contact_speed: 1.2
  distance: 3.2347680701299906
  ball:
  - 0.18
  - -0.06
- contact_speed: 1.35
  distance: 4.043342893595231
  ball:
  - 0.18
  - -0.06
- contact_speed: 0.4
  distance: 0.3267510489172651
  ball:
  - 0.17
  - 0.05
- contact_speed: 0.6
  distance: 1.0218252899124218
  ball:
  - 0.17
  - 0.05
- contact_speed: 0.8
  distance: 1.9293699682737986
  ball:
  - 0.17
  - 0.05
- contact_speed: 1.0
  distance: 2.655902210352193
  ball:
  - 0.17
  - 0.05
- contact_speed: 1.2
  distance: 3.8991401204905354
  ball:
  - 0.17
  - 0.05
- contact_speed: 1.35
  distance: 4.0010520084272345
  ball:
  - 0.17
  - 0.05
- contact_speed: 1.5
  distance: 5.207281181904873
  ball:
  - 0.17
  - 0.05
- contact_speed: 0.4
  distance: 0.32249196841129807
  ball:
  - 0.175
  - 0.04
- contact_speed: 0.6
  distance: 0.8802557557246725
  ball:
  - 0.175
  - 0.04
- contact_speed: 0.8
  distance: 1.8503746464140625
  ball:
  - 0.175
  - 0.04
- contact_speed: 1.0
  distance: 2.5850778411461395
  ball:
  - 0.175
  - 0.04
- contact_speed: 1.2
  distance: 3.5437321858161446
  ball:
  - 0.175
  - 0.04
- contact_speed: 1.35
  distance: 4.247924631722646
  ball:
  - 0.175
  - 0.04
- contact_speed: 1.5
  distance: 4.524369996331168
  ball:
  - 0.175
  - 0.04
