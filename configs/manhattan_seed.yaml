# The seed study's own regime on the whole-island Manhattan net (base of
# configs/studies/seed_grid.yaml and of the N90 fleet calibration):
#
# * travel times: the seed's single daily-average factor 2.53 of 2018-11-12 (constant all
#   day) instead of the hourly factors of configs/manhattan_base.yaml (1.64-3.32; 3.1-3.3
#   from 9 to 17 h, so the hourly midday fleet is ~25 % slower);
# * request sets: the seed sub-sampled 10 % of the 202,569 Manhattan taxi trips of the day
#   with three seeds. Here: one whole day of requests (requests_day_full.csv) sub-sampled by
#   demand.sample_share: 0.1 with demand.seed (a study writes its seeds there, seed_keys);
# * repositioning, when on, every delta_t (the seed's rule; 600 s is the project default);
# * base parameters of the seed (delta_t 60 s, max wait 6 min, max detour 40 %, c_dis
#   0.25 EUR/km, VOT 16.2 EUR/h, P 10,000 EUR, N_batch^c 2, N_batch^max,s 20, N_insert 25,
#   T_short = T_rev = 720 s, T_repo 3600 s); 0 % pre-booked and fleet.size are set by the
#   study (fleet.size below is only a start value).
#
# Build the net (configs/manhattan_base.yaml says how) and the whole day of requests, from
# the repository root (both git-ignored; ~35 s):
#
#   prebook-sumo demand --net sumo_net/manhattan/manhattan.net.xml \
#       --zones ../shared/data/nyc_tlc/taxi_zones \
#       --empirical ../shared/data/nyc_tlc/trips_sample_2019-03.csv --n 202569 --seed 42 \
#       --output sumo_net/manhattan/requests_day_full.csv
#
# (202,569 = the seed's Manhattan trips of 2018-11-12, drawn from the empirical hour x zone
# x zone distribution of the TLC sample; a 10 % sub-sample is ~20,257 requests, the size of
# requests_day_20k.csv.) With real TLC records write the whole day instead:
#   prebook-sumo demand --net sumo_net/manhattan/manhattan.net.xml \
#       --trips yellow_tripdata_2018-11.parquet --date 2018-11-12 --fraction 1 \
#       --output sumo_net/manhattan/requests_day_full.csv
#
# N90 (the smallest fleet serving 90 % of on-demand customers without pre-booking, on the
# first request set, no repositioning):
#   prebook-sumo calibrate-fleet configs/manhattan_seed.yaml --set demand.seed=42 \
#       --min 250 --max 600 --output output/calibrate_fleet_seed
simulation:
  start: 0
  end: 86400
  seed: 42
network:
  net_file: ../sumo_net/manhattan/manhattan.net.xml
  # the net's shortest-time rows, built on disk by the first run (1.7 GB), read by every later one
  row_cache: ../sumo_net/manhattan/rows
  travel_time_factor: 2.53  # the seed's daily mean of 2018-11-12 (no factors_file: constant)
fleet:
  size: 200
  capacity: 4
demand:
  source: file
  file: ../sumo_net/manhattan/requests_day_full.csv
  sample_share: 0.1
  prebooking_share: 0.0
service:
  max_wait: 360
  max_detour: 0.40
  c_dis: 0.25
  c_vot: 16.2
  penalty: 10000
operator:
  online: alonso_mora
  prebooking: fbo
  repositioning: false
  repositioning_period: 60  # every delta_t, as the seed
  delta_t: 60
  t_short: 720
  t_rev: 720
  t_repo: 3600
  alonso_mora:
    # as in configs/manhattan_base.yaml: each request offered to its 20 soonest-arriving
    # vehicles (all-vehicle bundle growth made the day ~12x slower)
    candidate_vehicles: 20
  fbo:
    n_batch_c: 2
    n_batch_max_s: 20
  insertion:
    n_insert_max_v: 25
output:
  dir: ../output/manhattan_seed
  progress: true
