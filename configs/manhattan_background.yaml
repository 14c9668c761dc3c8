# Manhattan base case among background traffic, for traffic-impact studies: the fleet
# shares the streets of the whole-island net WITH its traffic lights with private cars,
# and the operator plans on SUMO's measured (smoothed) edge times instead of the TLC
# factors, because the congestion now comes from the interaction, not a calibration.
#
# Build the signalled net and the background demand first (repository root; git-ignored):
#
#   prebook-sumo build-net --matsim ../shared/data/manhattan/manhattan_matsim_network.xml \
#       --output sumo_net/manhattan_tls --traffic-lights default
#   prebook-sumo demand --net sumo_net/manhattan_tls/manhattan_tls.net.xml \
#       --zones ../shared/data/nyc_tlc/taxi_zones \
#       --empirical ../shared/data/nyc_tlc/trips_sample_2019-03.csv --n 182569 --seed 43 \
#       --output sumo_net/manhattan_tls/background_day.csv
#
# The 182,569 background trips are the Manhattan taxi trips of the day that are not in the
# 10 % ride-pooling sample (202,569 - 20,000), drawn from the same empirical distribution
# (with real TLC records: `--trips FILE --date D --fraction 0.1 --seed 42 --complement`
# writes exactly the trips the ride-pooling sample did not draw). Taxis are only part of
# Manhattan's traffic: raise background.scale to add the rest (SUMO duplicates trips).
# The requests of manhattan_base.yaml are reused: both nets have the same edge ids.
simulation:
  start: 0
  end: 86400
  seed: 42
network:
  net_file: ../sumo_net/manhattan_tls/manhattan_tls.net.xml
  factors_file: ../../shared/data/nyc_tlc/travel_time_factors_2018-11-12_hourly.csv  # pre-booking plan only
  travel_times: live
  live_interval: 300
  live_smoothing: 0.3
background:
  file: ../sumo_net/manhattan_tls/background_day.csv
  scale: 1.0
fleet:
  size: 200
  capacity: 4
demand:
  source: file
  file: ../sumo_net/manhattan/requests_day_20k.csv
  prebooking_share: 0.25
operator:
  # Alonso-Mora again: with live times it once simulated only 9 minutes in 9 minutes of wall
  # time (bundle growth on ~2.5x "faster" vehicles, rows recomputed leg by leg); since the
  # speed work the morning peak with live times, coordinated signals and background
  # (configs/manhattan_traffic.yaml, travel_times=live, 7-8 h plus drain) took 424 s of
  # wall with Alonso-Mora against 497 s with insertion, 744 vs 730 served (measured Dec 24;
  # SUMO was 75-89 % of both, online: insertion remains a choice)
  online: alonso_mora
  prebooking: fbo
  repositioning: true
  alonso_mora:
    candidate_vehicles: 20
output:
  dir: ../output/manhattan_background
  progress: true
