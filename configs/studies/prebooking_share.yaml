# The seed study's pre-booking share study on the Manhattan base case
# (configs/manhattan_base.yaml: one day, 20,000 requests, FBO + Alonso-Mora):
# 6 shares x 3 fleet sizes x repositioning off/on x 3 seeds = 108 runs.
# Build the net and the request file first (see configs/manhattan_base.yaml), then e.g.
#   prebook-sumo sweep configs/studies/prebooking_share.yaml --workers 8
#   prebook-sumo sweep configs/studies/prebooking_share.yaml --ray auto
name: prebooking_share
base: ../manhattan_base.yaml
output: ../../output/studies/prebooking_share
grid:
  demand.prebooking_share: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
  fleet.size: [150, 200, 250]
  operator.repositioning: [false, true]
seeds: [42, 43, 44]
