# Manhattan traffic-impact case: coordinated signals (90 s cycle, green waves along the
# avenues), the TLC-complement background day, learned travel times, the Alonso-Mora operator,
# emissions of the fleet and of the city.
#
# Build the net and the background day first (from the repository root; both git-ignored):
#
#   prebook-sumo build-net --matsim ../shared/data/manhattan/manhattan_matsim_network.xml \
#       --output sumo_net/manhattan_coord --traffic-lights coordinated        # ~2 min
#   prebook-sumo demand --net sumo_net/manhattan_coord/manhattan_coord.net.xml \
#       --zones ../shared/data/nyc_tlc/taxi_zones \
#       --empirical ../shared/data/nyc_tlc/trips_sample_2019-03.csv --n 182569 --seed 43 \
#       --output sumo_net/manhattan_coord/background_day.csv
#
# The ride-pooling requests are those of the base case (sumo_net/manhattan/requests_day_20k.csv:
# the coordinated net has the same edges, both are built from the same MATSim network).
#
# Warm start (learned travel times from an earlier run): every run writes the hourly sums of
# its fleet's edge and turn drives to learned_times.npz in its output folder; a later run on
# the same net starts from them instead of warming up on the hourly factors, e.g. a day that
# learns from the previous day's run, or the morning peak from a run of the hour before
# (paths on the command line are relative to this file's folder):
#
#   prebook-sumo run configs/manhattan_traffic.yaml --output output/day1
#   prebook-sumo run configs/manhattan_traffic.yaml --output output/day2 \
#       --set network.learned_warm_start=../output/day1/learned_times.npz
#
# or set network.learned_warm_start below. Measured on the morning peak: see the README
# (learned travel times).
simulation:
  start: 0
  end: 86400
  seed: 42
network:
  net_file: ../sumo_net/manhattan_coord/manhattan_coord.net.xml
  factors_file: ../../shared/data/nyc_tlc/travel_time_factors_2018-11-12_hourly.csv  # pre-booking plan only
  # per-edge and per-turn times learnt from the fleet's own drives (red-light waits
  # included), planned on their 0.9-quantile; ETAs and detour promises on the mean
  travel_times: learned
  learned_quantile: 0.9
  # a ride alone must fit the detour limit on its 0.94-quantile: on the morning peak this
  # kept 98.4-98.9 % of the promises on three seeds (96.6-97.6 % without, 97.9-98.8 % with
  # 0.93) at 92-94 % of the no-signal net's customers served (README, learned travel times)
  learned_detour_quantile: 0.94
  live_interval: 300
background:
  file: ../sumo_net/manhattan_coord/background_day.csv
  scale: 1.0
  # morning peak calibrated so that the background's slowdown follows the hourly TLC factor
  # (python -m prebook_sumo.data.background_scale RUN_DIR proposes the next step)
  hourly_scale_file: manhattan_coord_background_hourly.csv
  # a window that starts later in the day: SUMO starts with the background alone this long
  # before it, so the fleet meets full streets (--set background.warmup=900; <= start)
  warmup: 0
fleet:
  size: 200
  capacity: 4
demand:
  source: file
  file: ../sumo_net/manhattan/requests_day_20k.csv
  prebooking_share: 0.25
operator:
  online: alonso_mora
  prebooking: fbo
  repositioning: true
  alonso_mora:
    candidate_vehicles: 20
emissions:
  enabled: true
  fleet_class: HBEFA4/PC_petrol_Euro-6ab
  background_class: HBEFA4/PC_petrol_Euro-4
output:
  dir: ../output/manhattan_traffic
  progress: true
