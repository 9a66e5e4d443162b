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
