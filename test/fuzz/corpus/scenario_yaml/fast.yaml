# A fast hand-held motion: up to 1.2 Hz, peak speeds about three times the default's. Its snap
# is larger too: the EKF's prior is 5 m/s^4/sqrt(Hz) (0.511 mm RMS, seeds 1-5, against 0.528
# with the default 3, whose worst seed is off (EKF 0.40 mm), 0.584 with 10 and 0.646 with a
# white-jerk prior of 1 m/s^3/sqrt(Hz); 1 loses the target).
description: fast hand-held motion
scenario:
  duration_s: 30
  motion: hand-held
  hand_held:
    translation_amplitude_m: [0.06, 0.04, 0.03]
    rotation_amplitude_deg: [12, 12, 12]
    min_frequency_hz: 0.3
    max_frequency_hz: 1.2
  occlusions: []
filter:
  acceleration_model: jerk-state
  snap_density: 5
