"""The only package that talks to SUMO (libsumo headless, traci for sumo-gui)."""

from prebook_sumo.sumo.session import StopPlacement, SumoSession, SumoState

__all__ = ["StopPlacement", "SumoSession", "SumoState"]
