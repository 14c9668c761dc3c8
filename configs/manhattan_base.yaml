# Manhattan base case of the seed study, on the whole-island network:
# 200 vehicles of capacity 4, 25 % of the requests pre-booked, base parameters
# (every key not given takes the seed study's base value; see README, "Config keys").
#
# Build the net and the demand first (from the repository root; both are git-ignored):
#
#   prebook-sumo build-net --matsim ../shared/data/manhattan/manhattan_matsim_network.xml \
#       --output sumo_net/manhattan --traffic-lights none
#   prebook-sumo demand --net sumo_net/manhattan/manhattan.net.xml \
#       --zones ../shared/data/nyc_tlc/taxi_zones \
#       --empirical ../shared/data/nyc_tlc/trips_sample_2019-03.csv --n 20000 --seed 42 \
#       --output sumo_net/manhattan/requests_day_20k.csv
#
# Why no traffic lights: with the 1,193 guessed, uncoordinated signals SUMO's times scatter
# widely around the plan (one-hour morning peak: ETA error p90 67 %, 44 % of served customers
# with a broken promise); without them (speeds calibrated to the TLC factors) the ETA error
# p90 is 9 % and 98 % of promises hold. For traffic-impact studies build a second net with
# `--traffic-lights default --output sumo_net/manhattan_tls` and point network.net_file at it.
# (`python -m prebook_sumo.cli_data ...` runs the same commands.) The first takes ~15 s, the
# second ~7 s. The day of 20,000 requests is drawn from the empirical hour x pick-up zone x
# drop-off zone distribution of the 2019-03 TLC sample (~10 % of a Manhattan taxi day, as
# in the seed study). With real TLC records use instead, e.g.:
#   prebook-sumo demand --net sumo_net/manhattan/manhattan.net.xml \
#       --trips yellow_tripdata_2018-11.parquet --date 2018-11-12 --fraction 0.1 --seed 42 \
#       --output sumo_net/manhattan/requests_2018-11-12.csv
#
# The request file is written all on-demand; demand.prebooking_share below makes 25 % of
# it pre-booked (seeded by simulation.seed). A file with the split already applied is
# made with `--prebooked-share 0.25` (then set prebooking_share: 0 here).
simulation:
  start: 0
  end: 86400
  seed: 42
network:
  net_file: ../sumo_net/manhattan/manhattan.net.xml
  # the net's shortest-time rows, built on disk by the first run (1.7 GB), read by every later one
  row_cache: ../sumo_net/manhattan/rows
  # hourly factors of real taxi travel times over free flow on 2018-11-12 (daily mean 2.53);
  # without the shared data use `travel_time_factor: 2.53` (the seed study's daily mean)
  factors_file: ../../shared/data/nyc_tlc/travel_time_factors_2018-11-12_hourly.csv
fleet:
  size: 200
  capacity: 4
demand:
  source: file
  file: ../sumo_net/manhattan/requests_day_20k.csv
  prebooking_share: 0.25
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
  delta_t: 60
  t_short: 720
  t_rev: 720
  t_repo: 3600
  alonso_mora:
    # offer each request to its 20 soonest-arriving vehicles only (plus its current one):
    # with 5,000 pre-bookings in the plans and idle vehicles at night, all-vehicle bundle
    # growth made the day run ~12x slower (5.6 vs 65 simulated s per wall s at 0-0:15 h)
    candidate_vehicles: 20
  fbo:
    n_batch_c: 2
    n_batch_max_s: 20
  insertion:
    n_insert_max_v: 25
output:
  dir: ../output/manhattan_base
  progress: true
