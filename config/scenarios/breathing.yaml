# Breathing: the target follows a real chest marker (Krilavicius et al. 2013, CC BY 4.0; read from
# shared/data/real, not copied), 8/4/23 mm peak to peak at about 0.25 Hz.
description: real respiratory trace 201205101519-LAC
scenario:
  duration_s: 30
  settle_s: 3
  motion: breathing-trace
  trace:
    file: ../../../shared/data/real/resp_krilavicius_extmarkers/201205101519-LAC-1-T-222-6.csv
    start_s: 10
  occlusions:
    - {start_s: 12, end_s: 15, visible: [0, 2]}
# A chest moves smoothly: the EKF's jerk prior is 0.1 m/s^3/sqrt(Hz) (EKF error 0.244 against
# 0.295 mm RMS with 0.5, seeds 1-5; the hand-held default's jerk state with a snap prior does not
# suit the real chest's irregular motion: 0.282 mm at best), and the prediction horizon is shorter:
# a command cutoff of 5 Hz (32 ms instead of 40 ms), because the velocity of a 4-8 mm/s motion
# is known only to a few mm/s and the prediction carries that noise (README). 6 Hz gains a
# little more but lets the EKF's steps drive the command into the 5 m/s^2 bound. The process
# noise is matched to the innovations as on recordings (0.05 s, their default): it opens the
# stiff prior on irregular breathing (the worst of the 21 shared traces 0.506 -> 0.452 mm
# predictive, 0.428 -> 0.387 mm paper mode) and moves the other traces' RMS by 0.002 mm or less.
filter:
  acceleration_model: acceleration-state
  jerk_density: 0.1
  process_noise_time_constant_s: 0.05
# The compensator predicts the chest across its whole delay (the OTS latency, the command's
# low-pass) with a respiratory model learnt online from the filter's position at each frame,
# weighed against the velocity's prediction (docs/breathing.md: 0.287 -> 0.260 mm RMS here, the
# median of the 21 shared traces 0.254 -> 0.211 mm). Not the default: on hand-held motion it
# lowers the RMS but raises the maxima, and on the fast scenario it loses.
compensator:
  predictive_cutoff_hz: 5
  respiratory_prediction: true
