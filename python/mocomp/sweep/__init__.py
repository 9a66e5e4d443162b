"""mocomp.sweep: studies of many motion-compensation runs on a Dask cluster.

A grid file names the scenarios, the parameters and their values, the modes and the seeds; every
combination is one run of the main job (one mode, one seed) through the bindings, in a Dask
worker process: a local cluster on all cores by default, or an existing one
(``scheduler="tcp://HOST:PORT"``; its workers need mocomp installed). Each finished run is
written at once as one row of Parquet under ``OUT/runs/``, so an interrupted sweep resumes where
it stopped; a failed run is recorded with its error under ``OUT/failures/`` (and run again on
resume). At the end ``OUT/runs.parquet`` holds one row per run: the cell's parameters, the seed
and every figure of the run's summary (``tool_error_mm.rms``, ... as in ``summary.json``).

The grid (YAML; paths relative to the grid file)::

    scenarios: [default, ../config/scenarios/breathing.yaml]   # default: the built-in main job
    parameters:                       # every combination of the values
      accel_noise_density: [0.006, 0.02]   # an option of `mocomp simulate` (see OPTIONS)
      ots_latency_s: [0.0, 0.03]
      compensator.predictive_cutoff_hz: [2, 4]   # a scenario key, by its dotted path
    modes: [paper, predictive]
    seeds: [1, 2, 3]                  # or {first: 1, count: 3}
    duration_s: 30                    # optional: the scenarios' own

From the shell: ``python -m mocomp.sweep GRID.yaml --out DIR [--workers N] [--scheduler ADDR]``;
plots with ``python -m mocomp.sweep.plot DIR``.
"""
import copy
import dataclasses
import hashlib
import itertools
import json
import os
import pathlib
import tempfile
import time

import yaml

# The options of `mocomp simulate` a grid may sweep, as the bindings name them.
OPTIONS = ("accel_noise_density", "ots_latency_s", "acceleration_model", "jerk_density",
           "snap_density", "motion_bank", "process_noise_time_constant_s",
           "command_per_imu_sample")
_GRID_KEYS = {"scenarios", "parameters", "modes", "seeds", "duration_s"}


@dataclasses.dataclass(frozen=True)
class Run:
    """One run of a sweep: a scenario file ("" for the default), its parameters, mode and seed."""
    scenario: str
    parameters: tuple  # ((name, value), ...) in the grid's order
    mode: str
    seed: int
    duration_s: float = 0.0  # 0: the scenario's

    @property
    def run_id(self):
        text = json.dumps([self.scenario, self.parameters, self.mode, self.seed, self.duration_s])
        return hashlib.sha1(text.encode()).hexdigest()[:16]


def _fail(path, what):
    raise ValueError(f"{path}: {what}")


class _RepeatedKey(Exception):
    pass


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice in a map (PyYAML keeps the last without a
    word), as mocomp's C++ reader does."""

    def construct_mapping(self, node, deep=False):
        first = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in first:
                raise _RepeatedKey(
                    f"{line}: key '{key}' is given twice (first on line {first[key]})")
            first[key] = line
        return super().construct_mapping(node, deep)


def _load_yaml(path):
    """The YAML file's document; ValueError "PATH:LINE: ..." for a key given twice."""
    try:
        return yaml.load(pathlib.Path(path).read_text(), Loader=_StrictLoader)
    except _RepeatedKey as e:
        raise ValueError(f"{path}:{e}") from None


def read_grid(path):
    """The runs of a grid file, in order; ValueError naming the file and the problem."""
    path = pathlib.Path(path)
    try:
        grid = _load_yaml(path)
    except (OSError, yaml.YAMLError) as e:
        raise ValueError(f"{path}: {e}") from None
    if not isinstance(grid, dict):
        _fail(path, "a map with scenarios, parameters, modes and seeds expected")
    unknown = set(grid) - _GRID_KEYS
    if unknown:
        _fail(path, f"unknown key(s) {sorted(unknown)} (known: {sorted(_GRID_KEYS)})")
    scenarios = grid.get("scenarios", ["default"])
    if not isinstance(scenarios, list) or not scenarios:
        _fail(path, "scenarios: a non-empty list expected")
    files = []
    for s in scenarios:
        if s == "default":
            files.append("")
            continue
        f = (path.parent / str(s)).resolve()
        if not f.is_file():
            _fail(path, f"scenarios: no such file {f}")
        files.append(str(f))
    parameters = grid.get("parameters", {}) or {}
    if not isinstance(parameters, dict):
        _fail(path, "parameters: a map of name: [values] expected")
    for name, values in parameters.items():
        if "." not in name and name not in OPTIONS:
            _fail(path, f"parameters: '{name}' is neither an option ({', '.join(OPTIONS)}) "
                        "nor a scenario key (a dotted path such as compensator.arm_delay_s)")
        if not isinstance(values, list) or not values:
            _fail(path, f"parameters: {name}: a non-empty list of values expected")
    modes = grid.get("modes", ["paper", "predictive"])
    if not isinstance(modes, list) or not modes or any(m not in ("paper", "predictive")
                                                        for m in modes):
        _fail(path, "modes: a list of paper and predictive expected")
    seeds = grid.get("seeds", [1])
    if isinstance(seeds, dict):
        if set(seeds) != {"first", "count"}:
            _fail(path, "seeds: a list or {first: N, count: K} expected")
        seeds = list(range(int(seeds["first"]), int(seeds["first"]) + int(seeds["count"])))
    if not isinstance(seeds, list) or not seeds or any(int(s) != s or s < 0 for s in seeds):
        _fail(path, "seeds: a list of non-negative integers expected")
    duration_s = float(grid.get("duration_s", 0.0))
    names = list(parameters)
    runs = []
    for scenario in files:
        for values in itertools.product(*(parameters[n] for n in names)):
            for mode in modes:
                for seed in seeds:
                    runs.append(Run(scenario, tuple(zip(names, values)), mode, int(seed),
                                    duration_s))
    return runs


def _set_dotted(tree, dotted, value):
    node = tree
    keys = dotted.split(".")
    for k in keys[:-1]:
        node = node.setdefault(k, {})
        if not isinstance(node, dict):
            raise ValueError(f"scenario key {dotted}: {k} is not a map")
    node[keys[-1]] = value


def _scenario_file(run, workdir):
    """The run's scenario file: the grid's own, or a copy with the run's scenario keys set."""
    keys = [(n, v) for n, v in run.parameters if "." in n]
    if not keys:
        return run.scenario
    tree = _load_yaml(run.scenario) if run.scenario else {}
    tree = copy.deepcopy(tree or {})
    trace = tree.get("scenario", {}).get("trace", {})
    if run.scenario and isinstance(trace, dict) and "file" in trace:
        # The copy lives elsewhere: its trace is found from the original's folder.
        trace["file"] = str((pathlib.Path(run.scenario).parent / trace["file"]).resolve())
    for name, value in keys:
        _set_dotted(tree, name, value)
    out = pathlib.Path(workdir) / f"scenario_{run.run_id}.yaml"
    out.write_text(yaml.safe_dump(tree))
    return str(out)


def _flatten(prefix, value, row):
    if isinstance(value, dict):
        for k, v in value.items():
            _flatten(f"{prefix}.{k}" if prefix else k, v, row)
    elif isinstance(value, bool):
        row[prefix] = float(value)
    elif isinstance(value, (int, float)):
        row[prefix] = float(value)


def run_one(run, workdir=None):
    """Runs one run in this process and returns its row (a dict); raises on bad settings."""
    from mocomp._mocomp import sim  # in the worker: the extension is loaded there

    options = {n: v for n, v in run.parameters if "." not in n}
    started = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        scenario = _scenario_file(run, workdir or tmp)
        result = sim.RunMotionCompensation(scenario, run.mode, run.seed, run.duration_s,
                                           **options)
    row = {"run_id": run.run_id, "scenario": run.scenario or "default", "mode": run.mode,
           "seed": run.seed}
    for name, value in run.parameters:
        row[name] = value
    figures = {k: v for k, v in result.items() if not hasattr(v, "shape") and k != "hold_reasons"}
    _flatten("", figures, row)
    row["hold_reasons"] = ";".join(result["hold_reasons"])
    row["wall_s"] = time.perf_counter() - started
    row["error"] = ""
    return row


def _check_scenarios(runs, workdir):
    """Every distinct scenario file of the sweep read once here: a bad key fails before the
    cluster starts, with the file and line."""
    from mocomp._mocomp import sim

    seen = set()
    for run in runs:
        keys = tuple((n, v) for n, v in run.parameters if "." in n)
        if (run.scenario, keys) in seen:
            continue
        seen.add((run.scenario, keys))
        f = _scenario_file(run, workdir)
        if f:
            sim.CheckMotionCompensationScenario(f)


def _write_row(path, row):
    import pandas as pd

    tmp = path.with_suffix(".tmp")
    pd.DataFrame([row]).to_parquet(tmp, index=False)
    os.replace(tmp, path)  # a part is whole or absent, also when the sweep is killed


def run_sweep(grid, out, workers=None, scheduler=None, retries=1, progress=True):
    """Runs every run of `grid` (a grid file, or a list of Run) not yet in `out`, on Dask, and
    returns the table of all runs (pandas.DataFrame, also in OUT/runs.parquet). Failed runs have
    their error in the column `error` and NaN figures; they are run again on the next call."""
    import dask
    import pandas as pd
    from dask.distributed import Client, LocalCluster, as_completed

    runs = read_grid(grid) if not isinstance(grid, list) else grid
    out = pathlib.Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = list(dict.fromkeys(n for r in runs for n, _ in r.parameters))
    (out / "sweep.json").write_text(json.dumps({"parameters": names, "runs": len(runs)}))
    parts, failures, scenarios = out / "runs", out / "failures", out / "scenarios"
    for d in (parts, failures, scenarios):
        d.mkdir(parents=True, exist_ok=True)
    _check_scenarios(runs, scenarios)
    todo = [r for r in runs if not (parts / f"{r.run_id}.parquet").is_file()]
    if todo:
        cluster = None
        if scheduler:
            client = Client(scheduler)
        else:
            n = workers or os.cpu_count() or 1
            # Without the workers' statistical profiler: its thread samples every 10 ms while
            # the run holds a core, and on a machine with as many workers as cores it competes
            # with the runs (measured 3-8 % per run on 2 cores).
            with dask.config.set({"distributed.worker.profile.enabled": False}):
                cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                       dashboard_address=None)
            client = Client(cluster)
        try:
            futures = {client.submit(run_one, r, str(scenarios), key=f"mocomp-run-{r.run_id}",
                                     pure=False, retries=retries): r for r in todo}
            bar = _progress(len(todo), progress)
            for future in as_completed(futures):
                run = futures[future]
                if future.status == "error":
                    error = f"{type(future.exception()).__name__}: {future.exception()}"
                    (failures / f"{run.run_id}.json").write_text(json.dumps(
                        {"run": dataclasses.asdict(run), "error": error}, indent=1))
                else:
                    _write_row(parts / f"{run.run_id}.parquet", future.result())
                    (failures / f"{run.run_id}.json").unlink(missing_ok=True)
                bar.update(1)
                future.release()
            bar.close()
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    wanted = {r.run_id for r in runs}
    frames = [pd.read_parquet(p) for p in sorted(parts.glob("*.parquet")) if p.stem in wanted]
    for f in sorted(failures.glob("*.json")):
        if f.stem in wanted:
            failed = json.loads(f.read_text())
            r = failed["run"]
            row = {"run_id": f.stem, "scenario": r["scenario"] or "default", "mode": r["mode"],
                   "seed": r["seed"], "error": failed["error"]}
            row.update({n: v for n, v in r["parameters"]})
            frames.append(pd.DataFrame([row]))
    table = pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()
    if not table.empty:
        order = ["scenario", "mode", *[n for n in names if n in table], "seed"]
        table = table.sort_values(order, ignore_index=True, na_position="last")
    table.to_parquet(out / "runs.parquet", index=False)
    return table


class _NoBar:
    def update(self, n):
        pass

    def close(self):
        pass


def _progress(total, enabled):
    if not enabled:
        return _NoBar()
    try:
        from tqdm import tqdm
    except ImportError:
        return _NoBar()
    return tqdm(total=total, unit="run", desc="mocomp.sweep")


def parameter_names(out):
    """The swept parameters of the sweep in folder `out`, in the grid's order."""
    return json.loads((pathlib.Path(out) / "sweep.json").read_text())["parameters"]
