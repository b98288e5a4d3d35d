"""Columns of the bench's run CSV: the bench's own, then the solver's stats row, then extras."""

# Which sweep / setting / baseline a row belongs to, and how it was run.
BENCH = ["run_id", "sweep", "table", "paper", "setting", "axes", "is_baseline", "baseline", "scen_kind", "scen_index",
         "memory_limit_mb", "exit_code", "wall_s", "engine", "host", "commit", "finished_at", "error",
         # which solver ran (solvers.KINDS), its exact flags (all but map, scen, agents and output files,
         # so a row can be rerun), the clock of runtime_s (cpu: process CPU seconds; wall), the process's
         # user + system CPU seconds (wait4) and the 1-minute load average when the run started
         "solver_kind", "flags", "clock", "cpu_s", "load_avg"]

# The solver's --stats columns (core/src/stats_csv.cpp) at the time of writing. Columns the solver
# adds later are kept in `extra` as name=value;..., so old CSVs and new solvers stay compatible.
SOLVER = ["map", "scen", "agents", "high_level", "low_level", "suboptimality", "r", "wh", "lb_mode",
          "target_conflicts", "prioritize", "bypass", "target_reasoning", "seed", "time_limit",
          "status", "runtime_s", "preprocess_s", "cost", "lb", "root_lb", "root_cost", "hl_expanded",
          "hl_generated", "ll_calls", "ll_expanded", "ll_generated", "bypasses", "cardinal", "semi",
          "non", "target_splits", "from_cleanup", "from_open", "from_focal"]

ALL = BENCH + SOLVER + ["extra"]

# Statuses that end a run for good. Anything else (no row at all) is retried on resume.
FAILED_RUN = ("error", "bad_input", "crash", "wall_timeout")
