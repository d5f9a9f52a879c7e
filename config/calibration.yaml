# Written by `mdock calibrate --config config/world.yaml`: the child's camera put at calibration.matching_distance_m from Ih at each angle from
# the entry axis, looking at Ih (flist, Remark 2), and head-on at de (seu, eq. 7); ideal
# images, fast detector. A calibration measured with real images uses the same format.
calibration:
  source: "simulation"
  matching_distance_m: 0.45
  criterion_distance_m: 0.22
  seu_px: 334.2444041
  flist:
    - {angle_deg: -60, kh: -0.4463062835, su_px: 88.90416667}
    - {angle_deg: -55, kh: -0.3678980304, su_px: 101.276891}
    - {angle_deg: -50, kh: -0.3070285823, su_px: 114.0872504}
    - {angle_deg: -45, kh: -0.2576031217, su_px: 125.0616246}
    - {angle_deg: -40, kh: -0.2161937795, su_px: 135.3140056}
    - {angle_deg: -35, kh: -0.1804712372, su_px: 145.0854103}
    - {angle_deg: -30, kh: -0.1487203056, su_px: 151.9509208}
    - {angle_deg: -25, kh: -0.1201261026, su_px: 158.8411462}
    - {angle_deg: -20, kh: -0.09378427217, su_px: 164.8235253}
    - {angle_deg: -15, kh: -0.06903147857, su_px: 169.0889685}
    - {angle_deg: -10, kh: -0.04541107232, su_px: 172.1403249}
    - {angle_deg: -5, kh: -0.02261127205, su_px: 174.1002601}
    - {angle_deg: 0, kh: 2.828231043e-05, su_px: 174.5203291}
    - {angle_deg: 5, kh: 0.02261968249, su_px: 174.0977146}
    - {angle_deg: 10, kh: 0.04541888931, su_px: 172.1458333}
    - {angle_deg: 15, kh: 0.0690390459, su_px: 169.0009164}
    - {angle_deg: 20, kh: 0.09379000919, su_px: 164.826675}
    - {angle_deg: 25, kh: 0.1201321672, su_px: 158.9032624}
    - {angle_deg: 30, kh: 0.1487258035, su_px: 152.0163635}
    - {angle_deg: 35, kh: 0.180478279, su_px: 145.4852921}
    - {angle_deg: 40, kh: 0.216205915, su_px: 136.1860071}
    - {angle_deg: 45, kh: 0.2576056, su_px: 126.2155894}
    - {angle_deg: 50, kh: 0.3070488856, su_px: 114.6177405}
    - {angle_deg: 55, kh: 0.3679088863, su_px: 102.5537644}
    - {angle_deg: 60, kh: 0.4463235115, su_px: 89.63174931}
