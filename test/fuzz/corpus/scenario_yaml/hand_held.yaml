# The default scenario of `mocomp simulate` (built in; this file states it): a hand-held target
# platform moved by 50-150 mm and +-15 deg for 30 s, occlusions down to one marker, no blackout.
description: hand-held platform, paper V.B
scenario:
  duration_s: 30
  settle_s: 3
  motion: hand-held
  hand_held:
    translation_amplitude_m: [0.075, 0.04, 0.03]
    rotation_amplitude_deg: [15, 15, 15]
    min_frequency_hz: 0.1
    max_frequency_hz: 0.5
  occlusions:
    - {start_s: 8, end_s: 11, visible: [0, 1]}
    - {start_s: 15, end_s: 17, visible: [2]}
    - {start_s: 21, end_s: 24, visible: [1, 3]}
# The EKF's model of the motion: the acceleration and the jerk as states with a white-snap prior
# (3 m/s^4/sqrt(Hz): the optimum of scripts/studies/accel_state_1d.py for hand-held motion).
filter:
  acceleration_model: jerk-state
  snap_density: 3
