"""Input data: request files, NYC TLC trip records, building SUMO nets."""
