# Table 1 of the paper: the experimental marsupial robotic system.
# Units are in the key names. Missing keys take these same defaults; unknown keys are errors.
camera:
  width_px: 640               # W, image width
  height_px: 480              # H, image height
  tilt_deg: 15                # theta, upper obliquity angle of the camera
  fov_diagonal_deg: 61        # theta_f, field of view across the image diagonal
  optical_deviation_deg: 1.5  # d_delta, optical deviation angle (< 1.5 deg)
geometry:
  benchmark_height_cm: 23     # h, altitude difference between H_GS and the camera
  entrance_width_cm: 19       # be, width of the docking station's entrance
  child_width_cm: 17          # bc, width of the child robot
docking:
  tolerance_u_px: 5           # du, tolerance margin of uh (eq. 7)
  tolerance_k: 0.02           # dk, tolerance margin of kh (eq. 7)
  criterion_distance_cm: 22   # de, visual perception criterion distance
  criterion_su_px: 203        # seu, su measured at de
detector:
  min_group_size: 32          # TN, threshold used to extract the midpoint
  check_offset_px: 8          # offset of the four-pixel candidate check (section 3.1)
  group_radius_px: 8          # a passing pixel joins a group whose centroid is this near
  border_offset_px: 2         # vertical offset of the lateral border check (section 3.1)
  border_search_rows: 4       # rows searched around the predicted border row
  border_max_gap_px: 2        # columns without a border point before a side stops
  min_border_points_per_side: 3
  max_fit_rms_px: 1.2         # border points must fit one line to this RMS
  colours: paper              # section 3.1's colour rule: one ratio, one minimum
  rotated_check: false        # section 3.1's check is axis-aligned ...
  small_check_offset_px: 0    # ... at one offset
  large_check_offset_px: 0
  subpixel_ends: false        # su: columns of border points
  check_blocks: false
  second_look: false          # one look, with the paper's colours
  max_fit_rms_per_su: 1000    # max_fit_rms_px alone
  dominance_ratio: 1.5        # main component exceeds both others by this ratio
  min_intensity: 40           # main component at least this bright (0-255)
  max_candidates: 8192        # fixed capacities: no allocation per frame
  max_groups: 512
  tracking_window_scale: 1.5  # tracking window half-size in multiples of su
  tracking_min_half_size_px: 48
