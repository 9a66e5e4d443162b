# A long occlusion: one marker for 6 s, then a total blackout of 1 s, which the supervisor must
# ride out by holding and resuming smoothly.
description: long occlusion and a blackout
scenario:
  duration_s: 30
  motion: hand-held
  occlusions:
    - {start_s: 6, end_s: 12, visible: [1]}
  blackout: {start_s: 18, duration_s: 1.0}
