# The seed study's horizon sensitivity on Manhattan (issue 17, item 5): T_short x T_rev over
# 360-1080 s on the 3 hours that hold the morning peak (07:00-10:00, then the drain), in the
# seed's regime (configs/manhattan_seed.yaml: daily factor 2.53, 10 % request sets), 25 %
# pre-booked, the N90 fleet (420 vehicles, results/seed_study/n90/). The seed's big step is
# T_short 360 -> 540 s. Pairs with T_rev < T_short are not part of the study (the config
# refuses them): 15 runs per request set.
#
# Each finished run's small files are recorded in results/seed_horizons/runs/<run>/; a sweep
# skips recorded runs. The report (results/seed_horizons/report.html) has the heat maps of
# objective, operator time and on-demand service rate over the two horizons (horizons.png):
#   prebook-sumo sweep configs/studies/seed_horizons.yaml --workers 1
name: seed_horizons
base: ../manhattan_seed.yaml
output: ../../output/studies/seed_horizons
results: ../../results/seed_horizons
set:
  simulation.start: 25200
  simulation.end: 36000
  demand.prebooking_share: 0.25
  fleet.size: 420
grid:
  operator.t_short: [360, 540, 720, 900, 1080]
  operator.t_rev: [360, 540, 720, 900, 1080]
require:
  - operator.t_rev >= operator.t_short
seeds: [42, 43, 44]
seed_keys: [simulation.seed, demand.seed]
