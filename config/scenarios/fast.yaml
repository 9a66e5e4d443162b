# A fast hand-held motion: up to 1.2 Hz, peak speeds about three times the default's. Its jerk
# is larger too: the EKF's prior is 1 m/s^3/sqrt(Hz) (0.645 mm RMS against 0.710 with the
# default 0.5 and 0.662 with the paper's IMU input, seeds 1-5).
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
  acceleration_model: acceleration-state
  jerk_density: 1.0
