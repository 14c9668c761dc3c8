"""The co-simulation loop: SUMO steps, the fleet, the request ledger."""
