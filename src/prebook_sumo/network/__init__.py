"""The network: travel-time and distance oracle, live edge times, SUMO speed calibration."""
