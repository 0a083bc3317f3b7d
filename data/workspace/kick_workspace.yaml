format_version: 1
kind: dmp_kick/WorkspaceMap
legend:
  o: served
  s: the ball, or the kicking foot on its way to it, would hit the support foot
  l: out of reach of the kicking leg (its joint limits)
  v: out of reach at the kick's speed (a joint's speed limit)
  p: the pelvis cannot keep the ZMP in the support polygon for it
  d: the direction is outside the calibrated directions
  f: the simulated kick from there fell
  m: the simulated kick from there missed its contact point
  a: "the simulated ball from there left more than 5\xB0 off its direction"
  b: the simulated kick from there kept too little balance margin (CoP or sole tilt)
xs:
- 0.15
- 0.16
- 0.17
- 0.18
- 0.19
- 0.2
- 0.21
- 0.22
- 0.23
- 0.24
ys:
- -0.12
- -0.11
- -0.1
- -0.09
- -0.08
- -0.07
- -0.06
- -0.05
- -0.04
- -0.03
- -0.02
- -0.01
- 0.0
- 0.01
- 0.02
- 0.03
- 0.04
- 0.05
- 0.06
directions_deg:
- -45.0
- -30.0
- -20.0
- -10.0
- 0.0
- 10.0
- 20.0
- 30.0
- 45.0
served_area_cm2:
  '-45': 2.0
  '-30': 13.0
  '-20': 38.0
  '-10': 34.0
  '+0': 49.0
  '+10': 31.0
  '+20': 28.0
  '+30': 34.0
  '+45': 10.0
codes:
  '-45':
  - bmsssssssssssssssss
  - oasssssssssssssssss
  - omsssssssssssssssss
  - aasssssssssssssssss
  - aaassssssssssssssss
  - aaassssssssssssssss
  - aaassssssssssssssss
  - aaassssssssssssssss
  - aaassssssssssssssss
  - llvssssssssssssssss
  '-30':
  - bbbbsssssssssssssss
  - bboosssssssssssssss
  - oooasssssssssssssss
  - oooosssssssssssssss
  - oooosssssssssssssss
  - aaaasssssssssssssss
  - aaaasssssssssssssss
  - aaaasssssssssssssss
  - aaaasssssssssssssss
  - aaaasssssssssssssss
  '-20':
  - loooossssssssssssss
  - ooooossssssssssssss
  - ooooossssssssssssss
  - ooooossssssssssssss
  - ooooossssssssssssss
  - ooooossssssssssssss
  - ooooossssssssssssss
  - oaaaassssssssssssss
  - oaaaassssssssssssss
  - oaaaossssssssssssss
  '-10':
  - llloooossssssssssss
  - llloooossssssssssss
  - llloooossssssssssss
  - lllooooosssssssssss
  - lllooooosssssssssss
  - lllooooosssssssssss
  - lllloooosssssssssss
  - lllloooasssssssssss
  - llllaaaasssssssssss
  - llllaaaasssssssssss
  '+0':
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - lllllooooosssssssss
  - llllloooaosssssssss
  '+10':
  - lllllllooooosssssss
  - lllllllooooosssssss
  - lllllllloooosssssss
  - lllllllloooosssssss
  - lllllllloooosssssss
  - lllllllloooosssssss
  - llllllllloooassssss
  - lllllllllaoaossssss
  - lllllllllaaaassssss
  - lllllllllaaaassssss
  '+20':
  - llllllllaooosssssss
  - lllllllooooosssssss
  - lllllllooooosssssss
  - lllllllooooosssssss
  - llllllaooooosssssss
  - llllllaaoooosssssss
  - llllllaaaaaosssssss
  - llllllaaaaassssssss
  - llllllaaaaassssssss
  - llllllaaaaassssssss
  '+30':
  - llllllllllooooossss
  - llllllllllooooossss
  - llllllllllooooossss
  - llllllllllooooossss
  - llllllllllooooossss
  - llllllllllaaooossss
  - llllllllllaaaaossss
  - llllllllllaaaaassss
  - llllllllllooaaassss
  - lllllllllloooaassss
  '+45':
  - lllllllllllllooooss
  - lllllllllllllloooos
  - lllllllllllllloaaas
  - lllllllllllllloaaas
  - lllllllllllllllaaas
  - lllllllllllllllaaaa
  - lllllllllllllllaaaa
  - lllllllllllllllaaaa
  - llllllllllllllllaaa
  - llllllllllllllllvaa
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
direction_law:
- 0.036984470523232546
- 0.8715342079389423
- -0.009379564106297025
- -0.05321031264443454
