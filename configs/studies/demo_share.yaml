# Small version of the pre-booking share study on the demo net (configs/demo.yaml):
# 3 shares x repositioning off/on x 1 seed = 6 runs of 30 simulated minutes.
#   prebook-sumo sweep configs/studies/demo_share.yaml
# writes output/studies/demo_share/{runs/,study_table.csv,.parquet,figures/,report.html}.
name: demo_share
base: ../demo.yaml
output: ../../output/studies/demo_share
set:
  simulation.end: 1800
  operator.online: insertion     # the cheap online operator, so the study runs in minutes
  operator.fbo.time_limit: 5     # CP-SAT limit per FBO window (default 30 s)
grid:
  demand.prebooking_share: [0.0, 0.25, 0.5]
  operator.repositioning: [false, true]
seeds: [42]
