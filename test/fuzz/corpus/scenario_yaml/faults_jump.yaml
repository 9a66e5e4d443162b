description: faults, a jump and a blackout (fuzz seed)
scenario:
  duration_s: 6
  hand_held: {rotation_amplitude_deg: [5, 5, 5], sines_per_axis: 2}
  blackout: {start_s: 2, duration_s: 0.2}
  jump: {start_s: 3, duration_s: 0.5, offset_m: [0.01, 0, 0]}
  faults:
    - {kind: ots-late, start_s: 1, duration_s: 1, magnitude: 0.05}
    - {kind: imu-dropout, start_s: 4, duration_s: 0.1}
