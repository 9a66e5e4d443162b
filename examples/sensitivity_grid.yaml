# The sensor sensitivity study as one command: the main job's tool error against the target
# IMU's accelerometer noise and the tracker's latency, in both modes, seeds 1-3 (54 runs).
#
#   PYTHONPATH=python .venv/bin/python -m mocomp.sweep examples/sensitivity_grid.yaml --out sweep
#
# writes sweep/runs.parquet (a row per run), sweep/sweep_*.png and sweep/best_settings.md.
scenarios: [default]
parameters:
  accel_noise_density: [0.006, 0.02, 0.06]  # m/s^2/sqrt(Hz): 0.6, 2 (the design's), 6 mg/sqrt(Hz)
  ots_latency_s: [0.0, 0.03, 0.06]          # s: none, the design's 30 ms, twice that
modes: [paper, predictive]
seeds: [1, 2, 3]
