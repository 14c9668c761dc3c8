simulation:
  start: 0.0
  end: 86400.0
  step_length: 1.0
  seed: 43
  drain: 3600.0
network:
  net_file: /work/main/sumo_net/manhattan/manhattan.net.xml
  travel_time_factor: 2.53
  factors_file: null
  leg_overhead: 5.0
  minor_link_penalty: 1.5
  calibrate_sumo: true
  travel_times: factors
  learned_quantile: 0.9
  learned_calibrate_quantile: true
  learned_min_drives: 2000
  row_cache: /work/main/sumo_net/manhattan/rows
  learned_warm_start: null
  learned_warm_start_z: saved
  learned_z_drives: all
  learned_z_update: oracle
  learned_initial_z: null
  learned_z_prior_errors: 0
  live_interval: 300.0
  live_smoothing: 0.3
  live_correction: true
fleet:
  size: 525
  capacity: 4
demand:
  source: file
  file: /work/main/sumo_net/manhattan/requests_day_full.csv
  prebooking_share: 0.75
  seed: 43
  sample_share: 0.1
  prebooking_lead: day_before
  prebooking_lead_min: 900.0
  prebooking_lead_max: 43200.0
  synthetic:
    requests_per_hour: 240.0
    min_direct_distance: 400.0
background:
  file: null
  scale: 1.0
  hourly_scale_file: null
service:
  max_wait: 360.0
  max_detour: 0.4
  boarding_time: 30.0
  c_dis: 0.25
  c_vot: 16.2
  penalty: 10000.0
  planning_buffer: 10.0
operator:
  online: alonso_mora
  prebooking: fbo
  repositioning: true
  delta_t: 60.0
  t_short: 720.0
  t_rev: 720.0
  t_repo: 3600.0
  repositioning_period: 60.0
  reoptimization_period: 3600.0
  offline_travel_times: hourly
  offline_travel_time_factor: null
  alonso_mora:
    max_grade: 8
    max_bundles_per_vehicle: 100000
    candidate_vehicles: 20
    solver: highs
    time_limit: 10.0
    num_workers: 2
    kernel: compiled
  fbo:
    n_batch_c: 2
    n_batch_max_s: 20
    time_limit: 30.0
    num_workers: 2
    solver: highs
    latest_start: false
    start_step: 60.0
    max_grade: 3
    max_bundles: 5000
    max_in_edges: 25
  insertion:
    n_insert_max_v: 25
  lns:
    start: insertion
    time_limit: 300.0
    max_iterations: 1000000
    max_stall: 1000
    seed: 0
    min_remove: 2
    max_remove: 6
    retry_rejected: 30
    regret_k: 2
    candidate_vehicles: 50
    acceptance: improve
    temperature: 50.0
    cooling: 0.999
  forecast:
    method: none
    file: null
    ghost_share: 0.5
    seed: 1
    require_plain_answers: true
    reinsert_vehicles: 50
output:
  dir: /work/wt/grid/output/manhattan_seed
  edgedata_period: 900.0
  fcd_period: 0.0
  table_format: csv
  progress: true
  checkpoint_every: 0.0
emissions:
  enabled: false
  fleet_class: HBEFA4/PC_petrol_Euro-6ab
  background_class: HBEFA4/PC_petrol_Euro-4
