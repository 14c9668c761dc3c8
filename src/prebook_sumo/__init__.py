"""prebook-sumo: a SUMO co-simulation of ride-pooling with on-demand and pre-booking customers."""

__version__ = "0.1.0"
