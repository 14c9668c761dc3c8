"""The assignment ILP's solver backends: CP-SAT, HiGHS and SCIP, and their registry.

One module per concern: each backend translates the solver-agnostic
:class:`~prebook_sumo.planning.online.ilp_model.AssignmentModel` into its solver's API;
:func:`prebook_sumo.planning.online.ilp.solve` decides how to call them (split, fall back,
check). The solvers are imported inside each backend's call (optional heavy dependencies).
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from prebook_sumo.planning.highs import quiet_highs, run_highs
from prebook_sumo.planning.online.ilp_model import AssignmentModel, AssignmentSolution, Backend, SolverOptions


def _pick(model: AssignmentModel, values: np.ndarray) -> tuple[int, ...]:
    return tuple(max(model.by_vehicle[v], key=lambda k: values[k]) for v in model.vehicles)


# -- CP-SAT ----------------------------------------------------------------------------


@dataclass(frozen=True)
class CpSatBackend:
    """OR-Tools CP-SAT. ``tuned`` (measured on a 2-core machine, 11k-column batch of the
    benchmark): the default portfolio with 2 workers often fails to close the gap in 20 s,
    and presolve probing alone took ~5 s; with probing off and 2+ workers running only the
    LP-heavy subsolvers (``max_lp``, ``default_lp``), or 1 worker with
    ``linearization_level=2``, it proves the optimum in ~1 s.

    ``use_hint``: the hint (previous plans, every new request rejected) made the tuned
    CP-SAT 3-4x slower on the same batch (1.3 s -> 4-5 s), so it is off by default; HiGHS
    and SCIP are indifferent to it and always get it."""

    tuned: bool = True
    use_hint: bool = False

    def __call__(self, model: AssignmentModel, options: SolverOptions) -> AssignmentSolution | None:
        from ortools.sat.python import cp_model

        t0 = time.perf_counter()
        m = cp_model.CpModel()
        # variables
        z = [m.new_bool_var(f"z_{c.vehicle}_{k}") for k, c in enumerate(model.columns)]
        # constraints
        for v in model.vehicles:
            m.add_exactly_one(z[k] for k in model.by_vehicle[v])
        for r, cols in model.by_request.items():
            if r in model.must:
                m.add_exactly_one(z[k] for k in cols)
            elif len(cols) > 1:
                m.add_at_most_one(z[k] for k in cols)
        if model.min_may > 0:
            w = model.may_counts()
            m.add(sum(int(w[k]) * z[k] for k in np.flatnonzero(w)) >= model.min_may)
        # objective
        m.minimize(cp_model.LinearExpr.weighted_sum(z, [c.cost for c in model.columns]))
        if self.use_hint:
            hinted = set(model.hint)
            for k, var in enumerate(z):
                m.add_hint(var, k in hinted)
        # solve
        solver = cp_model.CpSolver()
        solver.parameters.max_time_in_seconds = options.time_limit
        solver.parameters.num_workers = options.num_workers
        if self.tuned:
            solver.parameters.cp_model_probing_level = 0
            if options.num_workers >= 2:
                solver.parameters.subsolvers.extend(["max_lp", "default_lp"])
            else:
                solver.parameters.linearization_level = 2
        status = solver.solve(m)
        name = solver.status_name(status)
        if status not in (cp_model.OPTIMAL, cp_model.FEASIBLE):
            return None
        values = np.array([solver.boolean_value(var) for var in z], dtype=float)
        chosen = _pick(model, values)
        return AssignmentSolution(
            chosen, model.cost(chosen), status == cp_model.OPTIMAL, f"cpsat:{name}", time.perf_counter() - t0
        )


# -- HiGHS -----------------------------------------------------------------------------


@dataclass(frozen=True)
class HighsBackend:
    """HiGHS (highspy) branch-and-cut; gap limits set so the integer optimum is proved."""

    def __call__(self, model: AssignmentModel, options: SolverOptions) -> AssignmentSolution | None:
        import highspy

        t0 = time.perf_counter()
        h = quiet_highs(highspy)
        h.setOptionValue("output_flag", False)
        h.setOptionValue("time_limit", float(options.time_limit))
        h.setOptionValue("threads", int(options.num_workers))
        h.setOptionValue("mip_rel_gap", 0.0)
        h.setOptionValue("mip_abs_gap", 0.5)  # integer costs: a gap below 1 is optimal
        # measured on the 40 biggest batches of the demo at 50 % pre-booked (3,300-21,200
        # columns), one thread: 12.5-13.3 s with the defaults, 7.4-7.9 s without presolve,
        # 6.1 s without the root's analytic centre too (an interior-point solve of the whole
        # LP for one heuristic); the same optimal objective in every batch
        h.setOptionValue("presolve", "off")
        h.setOptionValue("mip_find_analytic_centre", False)
        n = len(model.columns)
        # variables: binary columns
        cost = np.array([c.cost for c in model.columns], dtype=np.float64)
        h.addCols(
            n,
            cost,
            np.zeros(n),
            np.ones(n),
            0,
            np.array([], np.int32),
            np.array([], np.int32),
            np.array([], np.float64),
        )
        h.changeColsIntegrality(n, np.arange(n, dtype=np.int32), np.ones(n, dtype=np.uint8))
        # constraints, row-wise
        rows: list[tuple[float, float, tuple[int, ...]]] = [
            (1.0, 1.0, model.by_vehicle[v]) for v in model.vehicles
        ]
        for r, cols in model.by_request.items():
            if r in model.must:
                rows.append((1.0, 1.0, cols))
            elif len(cols) > 1:
                rows.append((-highspy.kHighsInf, 1.0, cols))
        weights = [np.ones(len(cols)) for _, _, cols in rows]
        if model.min_may > 0:
            w = model.may_counts()
            nz = np.flatnonzero(w)
            rows.append((float(model.min_may), highspy.kHighsInf, tuple(int(k) for k in nz)))
            weights.append(w[nz].astype(np.float64))
        lower = np.array([lo for lo, _, _ in rows], dtype=np.float64)
        upper = np.array([hi for _, hi, _ in rows], dtype=np.float64)
        starts = np.cumsum([0] + [len(c) for _, _, c in rows[:-1]]).astype(np.int32)
        index = np.array([k for _, _, cols in rows for k in cols], dtype=np.int32)
        h.addRows(len(rows), lower, upper, len(index), starts, index, np.concatenate(weights))
        if model.hint and not model.min_may:
            # Not with a min_may row: HiGHS 1.16 then mapped the start wrongly through its
            # presolve and stopped at it as "optimal" (27 of 400 random models; without the
            # start it was right on all). A complete 0/1 vector: given only the ones, HiGHS
            # treats the other columns as unknown and searches for a completion, which
            # failed within 2 s on 5,000 columns
            start = highspy.HighsSolution()
            x = np.zeros(n)
            x[list(model.hint)] = 1.0
            start.col_value = x.tolist()
            start.value_valid = True
            h.setSolution(start)
        # solve
        run_highs(highspy, h)
        status = h.getModelStatus()
        has_solution = h.getInfo().primal_solution_status == highspy.SolutionStatus.kSolutionStatusFeasible
        if not has_solution:
            return None
        values = np.asarray(h.getSolution().col_value)
        chosen = _pick(model, values)
        optimal = status == highspy.HighsModelStatus.kOptimal
        return AssignmentSolution(
            chosen,
            model.cost(chosen),
            optimal,
            f"highs:{h.modelStatusToString(status)}",
            time.perf_counter() - t0,
        )


# -- SCIP ------------------------------------------------------------------------------


@dataclass(frozen=True)
class ScipBackend:
    """SCIP through OR-Tools' ``pywraplp`` (bundled with ortools; single-threaded)."""

    def __call__(self, model: AssignmentModel, options: SolverOptions) -> AssignmentSolution | None:
        from ortools.linear_solver import pywraplp

        t0 = time.perf_counter()
        s = pywraplp.Solver.CreateSolver("SCIP")
        if s is None:
            raise RuntimeError("this OR-Tools build has no SCIP; choose solver cpsat or highs")
        # variables
        z = [s.BoolVar(f"z_{c.vehicle}_{k}") for k, c in enumerate(model.columns)]
        # constraints
        for v in model.vehicles:
            s.Add(sum(z[k] for k in model.by_vehicle[v]) == 1)
        for r, cols in model.by_request.items():
            if r in model.must:
                s.Add(sum(z[k] for k in cols) == 1)
            elif len(cols) > 1:
                s.Add(sum(z[k] for k in cols) <= 1)
        if model.min_may > 0:
            w = model.may_counts()
            s.Add(sum(int(w[k]) * z[k] for k in np.flatnonzero(w)) >= model.min_may)
        # objective
        s.Minimize(sum(c.cost * z[k] for k, c in enumerate(model.columns)))
        if model.hint:
            s.SetHint([z[k] for k in model.hint], [1.0] * len(model.hint))
        # solve
        s.SetTimeLimit(max(1, round(options.time_limit * 1000)))
        s.SetNumThreads(options.num_workers)
        params = pywraplp.MPSolverParameters()
        params.SetDoubleParam(params.RELATIVE_MIP_GAP, 0.0)
        status = s.Solve(params)
        if status not in (pywraplp.Solver.OPTIMAL, pywraplp.Solver.FEASIBLE):
            return None
        values = np.array([var.solution_value() for var in z])
        chosen = _pick(model, values)
        name = {pywraplp.Solver.OPTIMAL: "OPTIMAL", pywraplp.Solver.FEASIBLE: "FEASIBLE"}[status]
        return AssignmentSolution(
            chosen,
            model.cost(chosen),
            status == pywraplp.Solver.OPTIMAL,
            f"scip:{name}",
            time.perf_counter() - t0,
        )


BACKENDS: Mapping[str, Backend] = {"cpsat": CpSatBackend(), "highs": HighsBackend(), "scip": ScipBackend()}
"""The solver registry, keyed by ``operator.alonso_mora.solver`` of the config."""
