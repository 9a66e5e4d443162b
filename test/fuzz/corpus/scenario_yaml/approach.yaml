# The default hand-held motion while the virtual tool approaches the target: 0.15 m away for
# the first 8 s of motion, 0.05 m from 12 s (tilted by 20 deg about the target's x), back to
# 0.15 m at 24-28 s. The desired relative pose O_T_M_des is a trajectory of waypoints
# (motion time, s after settle_s), followed along the geodesic between them.
description: hand-held platform, virtual tool approaching and backing off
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
    - {start_s: 15, end_s: 17, visible: [2]}
  O_T_M_des:
    - {t_s: 8, pose: {translation: [0, 0, 0.15], rotation_xyzw: [0, 0, 0, 1]}}
    - {t_s: 12, pose: {translation: [0, 0, 0.05], rotation_xyzw: [0.173648, 0, 0, 0.984808]}}
    - {t_s: 24, pose: {translation: [0, 0, 0.05], rotation_xyzw: [0.173648, 0, 0, 0.984808]}}
    - {t_s: 28, pose: {translation: [0, 0, 0.15], rotation_xyzw: [0, 0, 0, 1]}}
