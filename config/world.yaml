# The default simulated world: Table 1 of the paper (config/paper.yaml) made geometrically
# consistent. Units are in the key names. Missing keys take these same defaults; unknown
# keys are errors. `mdock calibrate` measures flist and seu in this world and writes them
# to the calibration file named below; `mdock simulate` reads both.
#
# The one change from Table 1: h (H_GS above the camera) is 12 cm, not 23 cm. With
# theta = 15 deg and a 61 deg diagonal field of view (f = 679 px), H_GS at h = 23 cm is in
# view only from 33.5 cm, so eq. 7 could never hold at de = 22 cm. Here H_GS hangs 0.20 m
# above the floor and the camera sits 0.08 m above it, which keeps H_GS in view down to
# about 18 cm. seu then follows from the world (it is measured, not given).
camera:
  width_px: 640               # W
  height_px: 480              # H
  tilt_deg: 15                # theta, upward tilt of the camera
  fov_diagonal_deg: 61        # theta_f, across the image diagonal
  optical_deviation_deg: 1.5  # d_delta
geometry:
  benchmark_height_cm: 12     # h = world.benchmark.hgs_height_m - world.child.camera_height_m
  entrance_width_cm: 19       # be, between the station walls
  child_width_cm: 17          # bc
docking:
  tolerance_u_px: 5           # du of eq. 7
  tolerance_k: 0.02           # dk of eq. 7
  criterion_distance_cm: 22   # de; seu is measured there by `mdock calibrate`
world:
  mother:
    body_length_m: 0.60
    body_width_m: 0.50
    body_height_m: 0.35
    max_angular_speed_radps: 0.6
    max_angular_accel_radps2: 2.0
    proximity:                # her ring of range sensors, measuring from her centre
      beams: 36               # 10 deg apart
      max_range_m: 1.0
      noise_sigma_m: 0.003
  station:                    # sticks out behind the mother's body (her -x side)
    depth_m: 0.26             # length of the platform and of the two walls
    wall_thickness_m: 0.02
    wall_height_m: 0.12
    platform_thickness_m: 0.012
    capsules: 3               # storing capsules the platform lifts children to
  benchmark:                  # on the mother's rear face, centred on the entry axis
    width_m: 0.12             # length of H_GS
    height_m: 0.10
    hgs_height_m: 0.20        # H_GS above the floor
    plate_margin_m: 0.02
    standoff_m: 0.005
  child:
    length_m: 0.20
    height_m: 0.10
    wheel_base_m: 0.15
    camera_forward_m: 0.095   # camera ahead of the footprint's centre
    camera_height_m: 0.08
    max_speed_mps: 0.30
    max_accel_mps2: 0.6
    max_angular_speed_radps: 1.5
    max_angular_accel_radps2: 4.0
    proximity:                # its ring, measuring clearance from its footprint
      beams: 16
      max_range_m: 0.6
      noise_sigma_m: 0.005
  room:
    half_size_m: 4.0          # the room is [-4, 4]^2 m around the mother
    wall_height_m: 1.2
    clutter:                  # red and green among them, to tempt the detector; all beyond 3.3 m
      - {x_m: -3.6, y_m: 1.5, yaw_deg: 10, length_m: 0.5, width_m: 0.4, height_m: 0.45, colour: [185, 35, 35]}  # red box
      - {x_m: -3.5, y_m: -1.8, yaw_deg: -20, length_m: 0.4, width_m: 0.4, height_m: 0.6, colour: [40, 150, 60]}  # green box
      - {x_m: -2.2, y_m: 3.65, yaw_deg: 0, length_m: 0.9, width_m: 0.4, height_m: 0.7, colour: [120, 85, 55]}  # brown cabinet
      - {x_m: 1.0, y_m: 3.6, yaw_deg: 30, length_m: 0.35, width_m: 0.35, height_m: 0.35, colour: [200, 40, 40]}  # red crate
      - {x_m: 3.3, y_m: 3.3, yaw_deg: 0, length_m: 0.6, width_m: 0.6, height_m: 0.8, colour: [60, 60, 160]}  # blue shelf
      - {x_m: 3.6, y_m: -0.5, yaw_deg: 0, length_m: 0.4, width_m: 0.8, height_m: 0.5, colour: [45, 160, 70]}  # green bin
      - {x_m: 1.6, y_m: -3.65, yaw_deg: -15, length_m: 0.7, width_m: 0.4, height_m: 0.4, colour: [170, 160, 150]}  # grey box
      - {x_m: -1.2, y_m: -3.6, yaw_deg: 5, length_m: 0.5, width_m: 0.5, height_m: 0.3, colour: [190, 60, 40]}  # orange-red box
      - {x_m: -3.5, y_m: -3.5, yaw_deg: 0, length_m: 0.5, width_m: 0.5, height_m: 1.0, colour: [50, 140, 50]}  # green plant stand
simulation:
  camera_rate_hz: 15          # one control step per frame
  physics_substeps: 4
  max_time_s: 180
  platform_lift_time_s: 1.5
  calibration_file: calibration.yaml   # relative to this file
calibration:                  # how `mdock calibrate` records flist (Remark 2)
  matching_distance_m: 0.45   # C2's criterion distance
  max_angle_deg: 60
  angle_step_deg: 5
profiles:
  realistic:
    pixel_noise_sigma: 4      # 8-bit units (4/255)
    gain_min: 0.6             # per-trial light gain
    gain_max: 1.3
    colour_cast: 0.15         # per-trial, per channel, +-15 %
    blur_max_px: 1.0          # per-trial blur sigma up to 1 px
    latency_frames: 1         # between capture and command
    mount_angle_error_deg: 1.0   # camera yaw, pitch, roll each +-1 deg
    mount_offset_error_mm: 3.0   # camera position each +-3 mm
    wheel_speed_noise: 0.05   # relative, fresh every step
    wheel_speed_bias: 0.02    # relative, per wheel per trial
    wheel_radius_error_fraction: 0  # wheels on the floor as the odometry assumes them
    wheel_slip_max_fraction: 0
    link_loss: 0.05           # features messages lost
    link_delay_min_ms: 0
    link_delay_max_ms: 50
  harsh:
    pixel_noise_sigma: 8      # 8-bit units (8/255)
    gain_min: 0.4
    gain_max: 1.6
    colour_cast: 0.25         # +-25 %
    blur_max_px: 2.0
    latency_frames: 2
    mount_angle_error_deg: 2.0
    mount_offset_error_mm: 5.0
    wheel_speed_noise: 0.05
    wheel_speed_bias: 0.02
    wheel_radius_error_fraction: 0.02  # each wheel's true radius nominal x U[0.98, 1.02], per trial
    wheel_slip_max_fraction: 0.05      # each wheel loses U[0, 5 %] of its travel, every step
    link_loss: 0.2
    link_delay_min_ms: 0
    link_delay_max_ms: 100
  ideal:
    pixel_noise_sigma: 0
    gain_min: 1
    gain_max: 1
    colour_cast: 0
    blur_max_px: 0
    latency_frames: 0
    mount_angle_error_deg: 0
    mount_offset_error_mm: 0
    wheel_speed_noise: 0
    wheel_speed_bias: 0
    wheel_radius_error_fraction: 0
    wheel_slip_max_fraction: 0
    link_loss: 0
    link_delay_min_ms: 0
    link_delay_max_ms: 0
control:                      # the robots' tuning (README, "Task model and control laws")
  child:
    k_bearing_per_s: 2.0          # omega = k atan((u0 - uh) / kx): turn toward Ih
    max_omega_radps: 1.0
    bearing_slowdown_rad: 0.6     # v scaled by 1 - |bearing| / this: turn before advancing
    k_advance_per_s: 0.5          # v = k (seu / su - 1) de: slow down as su grows
    approach_min_speed_mps: 0.05
    approach_max_speed_mps: 0.25
    matching_min_speed_mps: 0.03
    matching_max_speed_mps: 0.08
    matching_centre_first_px: 15  # matching advances only with |uh - u0| below this
    gate_band_m: 0.04             # wait inside the gate circle within this, reverse deeper
    gate_dk_ratio: 0.5            # pass the gate only with |kh seu / su| < this * dk
    lookahead_fraction: 0.3       # independent: aim at the axis this far ahead (of the way to E)
    lookahead_min_m: 0.15
    fov_margin_px: 40             # independent: keep Ih and half of H_GS this far inside the image
    reposition_angle_rad: 0.35    # independent: farther off the axis, drive to the pre-dock point
    predock_distance_m: 0.8
    reposition_range_m: 1.0       # ... checked within this range of E, and at C2
    reposition_backoff_m: 0.25    # ... first straight back this far, then turn
    reposition_speed_mps: 0.2
    c1_frames: 2
    c2_frames: 2
    c3_frames: 2
    lost_frames_for_c4: 5
    c4_move_on_m: 0.15            # move on this far after C4 before linking (experiment II)
    c4_move_on_matching_m: 0.05   # ... backwards, near the station
    link_turn_speed_radps: 0.6
    matching_stuck_s: 10          # at the gate this long without eq. 7: back off and retry
    backoff_distance_m: 0.5
    max_retries: 3
    directed_speed_mps: 0.10
    directed_heading_gain_per_s: 2.0  # directed: hold the heading C3 was met at (encoders)
    directed_centring_gain_per_m_s: 20  # ... or, the ring seeing both walls 45 deg ahead, steer between them
    directed_wall_range_m: 0.05   # ... each seen this near
    directed_wall_time_constant_s: 0.3  # ... their gaps low-passed
    entry_check_range_m: 0.10     # matching: the ring sees the walls' ends 22.5 deg ahead this near
    entry_margin_m: 0.0015        # ... the body further off the axis than the entrance's spare less this: back off, retry with the body aligned
    entry_time_constant_s: 0.3    # ... low-passed
    entry_lateral_gain: 0.54      # ... lateral offset per (right - left) / 2 (sin 32.5 deg: the beams' cones)
    trim_time_constant_s: 2.0     # wheel-bias trim learned in matching, fed forward when directed
    undock_distance_m: 0.4
    park_lateral_m: 0.45          # team deploy: backed out, then this far to its clearer side
    timeouts: {linking_s: 60, approaching_s: 90, matching_s: 60, directed_s: 15,
               backing_off_s: 10, repositioning_s: 40, undocking_s: 20, parking_s: 20}
  mother:
    k_align_radps: 1.5            # omega = -k kh seu / su (Remark 1), saturated
    max_omega_radps: 0.3
    min_omega_radps: 0.02
    dead_band: 0.005              # |kh seu / su| below this: aligned, hold still
    max_su_scale: 3.0
    link_omega_radps: 0.15        # linking: slower than the child
    feature_timeout_s: 0.3        # no features arrived this long: stop turning
    lift_delay_s: 0.5
    relink_s: 15                  # child linking this long: link (turn) again
    timeouts: {linking_s: 75, aligning_s: 240, directing_s: 30, lifting_s: 15, lowering_s: 15}
  margins:                        # what the robots keep from the station (robot::SafetyMargins)
    gate_margin_m: 0.08           # the gate circle lies this far outside the station's sweep
    mother_hold_inside_gate_m: 0.02  # the mother holds still once the child is this far inside it
    directed_stop_margin_m: 0.015 # directed: the child's front stops this short of the plate
    sweep_clearance_m: 0.02       # she does not turn while her ring sees a robot this near her sweep
    standoff_beyond_gate_m: 0.25  # a child waiting for her grant holds this far outside the gate
  watchdogs:
    input_timeout_s: 0.2          # the child: no frame this long, zero velocity (--input-timeout)
