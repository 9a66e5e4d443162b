# A fast hand-held motion: up to 1.2 Hz, peak speeds about three times the default's.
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
