# The embedded default scenario: a Manhattan-like grid (sumo_net/demo), 20 vehicles,
# one hour of synthetic on-demand requests. Every key not given takes the seed study's
# base value (see README, "Config keys").
simulation:
  start: 0
  end: 3600
  seed: 42
network:
  net_file: ../sumo_net/demo/demo.net.xml
fleet:
  size: 20
demand:
  source: synthetic
  prebooking_share: 0.0
  synthetic:
    requests_per_hour: 240
operator:
  online: alonso_mora
  prebooking: fbo
  repositioning: false
output:
  dir: ../output/demo
