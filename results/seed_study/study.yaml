# The seed study's grid on Manhattan, in its own regime (configs/manhattan_seed.yaml: daily
# travel-time factor 2.53, 10 % request sets of one day, base parameters):
# 6 pre-booking shares x 3 fleets x repositioning off/on x 3 request sets = 108 runs.
#
# Fleets: 0.75, 1 and 1.25 x N90 (the seed's 150/200/250 around its 200), N90 = the smallest
# fleet serving 90 % of on-demand customers without pre-booking on our day, measured with
# the daily factor on request set 42: N90 = 420 (419 vehicles serve 89.7 %, 420 serve 90.1 %;
# results/seed_study/n90/README.md has every point and the commands), so 315 / 420 / 525.
#
# Seeds select request sets: each seed is written to simulation.seed (start positions,
# SUMO) and demand.seed (which 10 % of the day, who pre-books), see seed_keys.
# Each finished run's small files (kpis.json, resolved config, audit verdict, commit) are
# recorded in results/seed_study/runs/<run>/ (commit them); a sweep skips recorded runs.
# The order of the issue: one request set, then the N90 fleet of the others, then the rest:
#   prebook-sumo sweep configs/studies/seed_grid.yaml --workers 2 --only seed=42
#   prebook-sumo sweep configs/studies/seed_grid.yaml --workers 2 --only fleet.size=420
#   prebook-sumo sweep configs/studies/seed_grid.yaml --workers 2
# Each sweep rewrites results/seed_study/report.html (study table, findings side by side,
# missing cells) and output/studies/seed_grid/ (the full run folders, git-ignored).
name: seed_grid
base: ../manhattan_seed.yaml
output: ../../output/studies/seed_grid
results: ../../results/seed_study
grid:
  demand.prebooking_share: [0.0, 0.1, 0.25, 0.5, 0.75, 1.0]
  fleet.size: [315, 420, 525]  # 0.75 / 1 / 1.25 x N90 (N90 = 420, results/seed_study/n90/)
  operator.repositioning: [false, true]
seeds: [42, 43, 44]
seed_keys: [simulation.seed, demand.seed]
