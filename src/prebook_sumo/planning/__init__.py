"""Pure planners: schedule feasibility, bundles, planner interfaces, the operator;
online (Alonso-Mora, insertion, repositioning) and offline (insertion, FBO) methods."""
