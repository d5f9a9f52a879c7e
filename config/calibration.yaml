# Written by `mdock calibrate --config config/world.yaml`: the child's camera put at calibration.matching_distance_m from Ih at each angle from
# the entry axis, looking at Ih (flist, Remark 2), and head-on at de (seu, eq. 7); ideal
# images, fast detector. A calibration measured with real images uses the same format.
calibration:
  source: "simulation"
  matching_distance_m: 0.45
  criterion_distance_m: 0.22
  seu_px: 334.3809524
  flist:
    - {angle_deg: -60, kh: -0.4463062835, su_px: 88.39902898}
    - {angle_deg: -55, kh: -0.3678980304, su_px: 101.3982684}
    - {angle_deg: -50, kh: -0.3070285823, su_px: 113.3203463}
    - {angle_deg: -45, kh: -0.2576031217, su_px: 125}
    - {angle_deg: -40, kh: -0.2161937795, su_px: 134.9956585}
    - {angle_deg: -35, kh: -0.1804712372, su_px: 144.1298701}
    - {angle_deg: -30, kh: -0.1487203056, su_px: 152.1861472}
    - {angle_deg: -25, kh: -0.1201261026, su_px: 159.1731602}
    - {angle_deg: -20, kh: -0.09378427217, su_px: 165}
    - {angle_deg: -15, kh: -0.06903147857, su_px: 169.2337662}
    - {angle_deg: -10, kh: -0.04541107232, su_px: 172.2699707}
    - {angle_deg: -5, kh: -0.02261127205, su_px: 174.1864604}
    - {angle_deg: 0, kh: 2.828231043e-05, su_px: 174.6839827}
    - {angle_deg: 5, kh: 0.02261968249, su_px: 174.1688437}
    - {angle_deg: 10, kh: 0.04541888931, su_px: 172.2380952}
    - {angle_deg: 15, kh: 0.0690390459, su_px: 169.1601732}
    - {angle_deg: 20, kh: 0.09379000919, su_px: 165}
    - {angle_deg: 25, kh: 0.1201321672, su_px: 159.2294372}
    - {angle_deg: 30, kh: 0.1487258035, su_px: 152.2337662}
    - {angle_deg: 35, kh: 0.180478279, su_px: 144.0519481}
    - {angle_deg: 40, kh: 0.216205915, su_px: 135.073913}
    - {angle_deg: 45, kh: 0.2576056, su_px: 125}
    - {angle_deg: 50, kh: 0.3070488856, su_px: 113.2900433}
    - {angle_deg: 55, kh: 0.3679088863, su_px: 101.3982684}
    - {angle_deg: 60, kh: 0.4463235115, su_px: 88.34628254}
