"""Monte Carlo campaigns on Dask: dispersed runs of one scenario, gathered into a table.

    result = fdmkit.montecarlo("scenarios/sphere_launch.toml",
                               [{"key": "initial.ground_speed_mps", "distribution": "normal", "sigma": 2.0}],
                               n=10000, seed=1)
    result.runs        # pandas DataFrame, one row per run: draws, status, end-of-run values
    result.summary     # mean, std, percentiles of every column

Dispersions (fdmkit.dispersions) act on any scenario key (initial condition, wind, turbulence
settings, inputs) or aircraft key (mass, CG, coefficients) by editing the file's dict before it
is compiled. Run i draws from its own stream numpy.random.SeedSequence(seed).spawn(n)[i] and
flies on turbulence stream i of the scenario's turbulence seed, so the table is identical
whatever the number of workers or the chunk size. The end-of-run values are the metrics channels
at the last step, linearly interpolated to the stop-altitude crossing when the run stopped there
(the impact point).

Parallelism: a dask.distributed LocalCluster of processes on this machine when no client is
given (workers=N), or any scheduler when `client` is a dask Client or a scheduler address
("tcp://host:8786"; its workers must be able to import fdmkit). Runs go in chunks of chunk_size
per task so the scheduling overhead stays small.

Command line (also `fdmkit montecarlo`):
    python3 -m fdmkit.montecarlo CAMPAIGN.toml [--workers N] [--scheduler ADDRESS] [--out DIR]
"""
import argparse
import contextlib
import json
import math
import os
import sys
import time
import types
from dataclasses import dataclass, field

import numpy as np

from . import dispersions as _disp

DEFAULT_METRICS = ("time_s", "x_north_m", "y_east_m", "alt_msl_m", "lat_deg", "lon_deg", "tas_mps")
STATUS_NAMES = ("ok", "non_finite_state", "below_stop_altitude", "ground_contact")


@dataclass
class CampaignResult:
    """runs: DataFrame (run, draws, status, metrics); summary: DataFrame of statistics per column;
    footprint: mean, covariance and sigma-ellipse axes of the impact points; files: written paths."""
    runs: object
    summary: object
    footprint: dict
    n: int
    seed: int
    workers: int
    chunk_size: int
    wall_time_s: float
    files: dict = field(default_factory=dict)

    @property
    def flights_per_s(self):
        return self.n / self.wall_time_s if self.wall_time_s > 0 else float("nan")


# ------------------------------------------------------------------------------------------
# Work done on the Dask workers.

def _run_chunk(spec, indices, values):
    """Runs one chunk; returns (k, 1 + len(metrics)): status code, end-of-run metrics."""
    from . import native
    fm = native()
    metrics = list(spec["metrics"])
    channels = fm.ChannelSet(metrics + ["alt_msl_m"])
    trees = {"scenario": spec["scenario"], "aircraft": spec["aircraft"]}
    targets = spec["targets"]
    out = np.empty((len(indices), 1 + len(metrics)))
    for row, (i, vals) in enumerate(zip(indices, values)):
        edited = {k: v for k, v in trees.items()}
        for t in ("scenario", "aircraft"):
            if t in targets and trees[t] is not None:
                edited[t] = _disp.copy.deepcopy(trees[t])
        for (target, path), v in zip(spec["paths"], vals):
            _disp.set_path(edited[target], path, float(v))
        scenario = fm.load_scenario(edited["scenario"], base_dir=spec["base_dir"],
                                    aircraft=edited["aircraft"] if "aircraft" in targets else None,
                                    file=f"{spec['label']} (run {int(i)})")
        scenario.turbulence_stream = int(i)  # independent, reproducible gusts per run
        sim = fm.Simulation(scenario)
        before, after = sim.run_final(channels)
        status = int(sim.status)
        end = after
        stop = scenario.stop_below_alt_msl_m
        if status == 2 and stop is not None:  # interpolate to the stop-altitude crossing
            da = before[-1] - after[-1]
            f = (before[-1] - stop) / da if da != 0.0 else 1.0
            end = before + min(max(f, 0.0), 1.0) * (after - before)
        out[row, 0] = status
        out[row, 1:] = end[:-1]
    return out


# ------------------------------------------------------------------------------------------
# The campaign, on the client.

def _export_pythonpath():
    # Worker processes find fdmkit where this process found it.
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parts = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    if here not in parts:
        os.environ["PYTHONPATH"] = os.pathsep.join([here] + parts)


@contextlib.contextmanager
def _workers_do_not_import_the_main_script():
    """While worker processes start, the calling script is not named as their __main__.

    multiprocessing's spawn runs the parent's main script again in every child it starts. Called
    from a script's top level (the README's example, with no `if __name__ == "__main__":`), each
    worker would start a campaign of its own while still bootstrapping, and Dask would respawn them
    endlessly. The workers need only fdmkit, which they import by name, so the script is hidden
    from them as it is for an interactive session."""
    main = sys.modules.get("__main__")
    saved = {k: getattr(main, k) for k in ("__file__", "__spec__") if main is not None and hasattr(main, k)}
    try:
        if main is not None:
            for k in saved:
                setattr(main, k, None) if k == "__spec__" else delattr(main, k)
        yield
    finally:
        for k, v in saved.items():
            setattr(main, k, v)


def _connect(client, workers, processes):
    """(client, things to close afterwards)."""
    if client is not None and not isinstance(client, str):
        return client, []
    import logging
    from dask.distributed import Client, LocalCluster
    if isinstance(client, str):
        c = Client(client)
        return c, [c]
    _export_pythonpath()
    n = int(workers) if workers else (os.cpu_count() or 1)
    with _workers_do_not_import_the_main_script():
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=processes,
                               dashboard_address=":0", silence_logs=logging.ERROR)
    c = Client(cluster)
    return c, [c, cluster]


def _load_trees(scenario, base_dir):
    """(scenario dict, aircraft dict or None, base_dir, label, aircraft_inline)."""
    from . import native
    fm = native()
    if isinstance(scenario, dict):
        sdict = scenario
        base = os.path.abspath(base_dir or os.getcwd())
        label = "<scenario dict>"
    else:
        path = os.fspath(scenario)
        fm.load_scenario(path)  # errors with file and line before anything is dispersed
        sdict = fm.read_toml(path)
        base = os.path.dirname(os.path.abspath(path))
        label = path
    ac = sdict.get("aircraft")
    if isinstance(ac, dict):
        return sdict, ac, base, label, True
    if isinstance(ac, str):
        apath = ac if os.path.isabs(ac) else os.path.join(base, ac)
        return sdict, (fm.read_toml(apath) if os.path.exists(apath) else None), base, label, False
    return sdict, None, base, label, False


def montecarlo(scenario, dispersions, n, seed, client=None, chunk_size=None, workers=None,
               processes=True, metrics=DEFAULT_METRICS, footprint=("y_east_m", "x_north_m"),
               out=None, plots=True, base_dir=None, name=None):
    """Runs n dispersed flights of `scenario` (path or dict) on Dask; returns a CampaignResult.

    dispersions: list of dicts {"key": ..., "distribution": ..., parameters} (fdmkit.dispersions).
    seed: the campaign seed (SeedSequence(seed).spawn(n) gives one stream per run).
    client: None (a LocalCluster of `workers` processes, or threads if processes=False), a
        dask.distributed.Client, or a scheduler address string.
    chunk_size: runs per task (default about 4 tasks per worker, at most 500 runs).
    metrics: output channels recorded at the end of each run (interpolated to the impact).
    footprint: the (x, y) metric pair of the impact footprint (east, north by default).
    out: a directory for runs.csv, summary.csv, summary.json and the plots (None: write nothing).
    """
    n = int(n)
    if n < 1:
        raise ValueError("n: expected at least one run")
    sdict, adict, base, label, inline = _load_trees(scenario, base_dir)
    trees = {"scenario": sdict, "aircraft": adict}
    disp = [_disp.Dispersion(d, trees, label=f"{name or label}: dispersion[{k}]") for k, d in enumerate(dispersions)]
    keys = [d.key for d in disp]
    if len(set(keys)) != len(keys):
        raise ValueError(f"{name or label}: a key is dispersed twice: {keys}")
    if inline:  # an inline aircraft lives inside the scenario dict
        for d in disp:
            if d.target == "aircraft":
                d.target, d.path = "scenario", ["aircraft"] + d.path
    for d in disp:
        if d.target == "aircraft" and adict is None:
            raise ValueError(f"{d.label}: the scenario's aircraft file could not be read for '{d.key}'")
    metrics = list(metrics)
    from . import native
    native().ChannelSet(metrics)  # unknown channel names fail here, with the list of known ones
    spec = {"scenario": sdict, "aircraft": adict, "base_dir": base, "metrics": metrics,
            "paths": [(d.target, d.path) for d in disp], "targets": sorted({d.target for d in disp}),
            "label": name or label}

    t0 = time.perf_counter()
    draws = _disp.draw_all(disp, seed, n)
    c, owned = _connect(client, workers, processes)
    try:
        n_workers = max(1, len(c.scheduler_info().get("workers", {})))
        k = int(chunk_size) if chunk_size else max(1, min(500, math.ceil(n / (4 * n_workers))))
        spec_f = c.scatter(spec, broadcast=True)
        futures = [c.submit(_run_chunk, spec_f, np.arange(b, min(b + k, n)), draws[b:b + k], pure=False)
                   for b in range(0, n, k)]
        rows = np.concatenate(c.gather(futures))
    finally:
        for o in owned:
            o.close()
    wall = time.perf_counter() - t0

    import pandas as pd
    runs = pd.DataFrame({"run": np.arange(n)})
    for j, key in enumerate(keys):
        runs[key] = draws[:, j]
    runs["status"] = [STATUS_NAMES[int(s)] for s in rows[:, 0]]
    for j, m in enumerate(metrics):
        runs[m] = rows[:, 1 + j]
    numeric = [c_ for c_ in runs.columns if c_ not in ("run", "status")]
    summary = runs[numeric].describe(percentiles=[0.01, 0.05, 0.5, 0.95, 0.99]).T
    fp = _footprint(runs, footprint)
    result = CampaignResult(runs=runs, summary=summary, footprint=fp, n=n, seed=int(seed),
                            workers=n_workers, chunk_size=k, wall_time_s=wall)
    if out:
        _write(result, out, disp, metrics, footprint, plots, name or label)
    return result


def _footprint(runs, pair):
    if not pair or any(p not in runs.columns for p in pair):
        return {}
    xy = runs[list(pair)].to_numpy()
    xy = xy[np.isfinite(xy).all(axis=1)]
    if len(xy) < 3:
        return {}
    mean = xy.mean(axis=0)
    cov = np.cov(xy.T)
    w, v = np.linalg.eigh(cov)
    return {"x": pair[0], "y": pair[1], "mean": mean.tolist(), "covariance": cov.tolist(),
            "sigma_axes": np.sqrt(np.clip(w, 0, None)).tolist(), "axis_directions": v.T.tolist(),
            "ellipses": {f"{k}_sigma": {"semi_axes": (k * np.sqrt(np.clip(w, 0, None))).tolist(),
                                        "expected_fraction": _disp.ellipse_fraction(k)} for k in (1, 2, 3)}}


def _write(result, out, disp, metrics, footprint, plots, title):
    os.makedirs(out, exist_ok=True)
    files = {"runs": os.path.join(out, "runs.csv"), "summary": os.path.join(out, "summary.csv"),
             "summary_json": os.path.join(out, "summary.json")}
    result.runs.to_csv(files["runs"], index=False, float_format="%.12g")
    result.summary.to_csv(files["summary"], float_format="%.12g")
    counts = result.runs["status"].value_counts().to_dict()
    info = {"campaign": title, "runs": result.n, "seed": result.seed, "workers": result.workers,
            "chunk_size": result.chunk_size, "wall_time_s": result.wall_time_s,
            "flights_per_s": result.flights_per_s, "status_counts": counts,
            "dispersions": [d.describe() for d in disp],
            "statistics": {k: {s: float(v) for s, v in row.items()} for k, row in result.summary.iterrows()},
            "footprint": result.footprint}
    with open(files["summary_json"], "w") as f:
        json.dump(info, f, indent=2)
    if plots:
        from . import plot
        cols = [d.key for d in disp] + [m for m in metrics if m in result.runs.columns]
        files["histograms"] = os.path.join(out, "histograms.png")
        plot.dispersion(result.runs, cols, out=files["histograms"], title=f"{title}: {result.n} runs",
                        densities={d.key: d.pdf for d in disp})
        if result.footprint:
            files["footprint"] = os.path.join(out, "footprint.png")
            plot.footprint(result.runs[footprint[0]].to_numpy(), result.runs[footprint[1]].to_numpy(),
                           out=files["footprint"], xlabel=plot.label(footprint[0]),
                           ylabel=plot.label(footprint[1]), title=f"{title} ({result.n} runs)")
    result.files = files


# ------------------------------------------------------------------------------------------
# Campaign files and the command line.

_CAMPAIGN_KEYS = {"name", "description", "scenario", "runs", "seed", "chunk_size", "metrics",
                  "footprint", "dispersion", "output"}


def load_campaign(path):
    """Reads a campaign TOML file into montecarlo() keyword arguments (paths resolved)."""
    import tomllib
    try:
        with open(path, "rb") as f:
            c = tomllib.load(f)
    except tomllib.TOMLDecodeError as e:
        raise ValueError(f"{path}: {e}") from None
    except OSError as e:
        raise ValueError(f"{path}: cannot read the campaign file: {e.strerror}") from None
    unknown = sorted(set(c) - _CAMPAIGN_KEYS)
    if unknown:
        raise ValueError(f"{path}: key '{unknown[0]}': unknown campaign key; expected one of "
                         f"{', '.join(sorted(_CAMPAIGN_KEYS))}")
    for key in ("scenario", "runs", "seed"):
        if key not in c:
            raise ValueError(f"{path}: key '{key}': missing required key")
    here = os.path.dirname(os.path.abspath(path))
    scen = c["scenario"] if os.path.isabs(c["scenario"]) else os.path.join(here, c["scenario"])
    out = c.get("output", {})
    bad = sorted(set(out) - {"dir"})
    if bad:
        raise ValueError(f"{path}: key 'output.{bad[0]}': unknown; expected output.dir")
    kwargs = {"scenario": os.path.normpath(scen), "dispersions": c.get("dispersion", []),
              "n": c["runs"], "seed": c["seed"], "name": c.get("name", os.path.basename(path))}
    if "chunk_size" in c:
        kwargs["chunk_size"] = c["chunk_size"]
    if "metrics" in c:
        kwargs["metrics"] = c["metrics"]
    if "footprint" in c:
        kwargs["footprint"] = tuple(c["footprint"])
    if "dir" in out:
        kwargs["out"] = out["dir"]
    return kwargs


def main(argv=None):
    p = argparse.ArgumentParser(prog="fdmkit montecarlo", description="Run a Monte Carlo campaign on Dask.")
    p.add_argument("campaign", help="campaign file (TOML)")
    p.add_argument("--workers", type=int, help="local worker processes (default: every core)")
    p.add_argument("--scheduler", help="address of a running Dask scheduler (instead of a local cluster)")
    p.add_argument("--out", help="output directory (default: the campaign's output.dir, else out/<campaign>)")
    p.add_argument("--runs", type=int, help="override the number of runs")
    p.add_argument("--seed", type=int, help="override the seed")
    p.add_argument("--chunk-size", type=int, help="runs per Dask task")
    p.add_argument("--no-plots", action="store_true", help="write the tables only")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    a = p.parse_args(argv)
    try:
        kw = load_campaign(a.campaign)
        if a.runs:
            kw["n"] = a.runs
        if a.seed is not None:
            kw["seed"] = a.seed
        if a.chunk_size:
            kw["chunk_size"] = a.chunk_size
        kw["out"] = a.out or kw.get("out") or os.path.join("out", os.path.splitext(os.path.basename(a.campaign))[0])
        r = montecarlo(**kw, client=a.scheduler, workers=a.workers, plots=not a.no_plots)
    except ValueError as e:
        print(f"fdmkit: error: {e}", file=sys.stderr)
        return 2
    except RuntimeError as e:
        print(f"fdmkit: error: {e}", file=sys.stderr)
        return 1
    counts = r.runs["status"].value_counts().to_dict()
    if a.json:
        print(json.dumps({"campaign": a.campaign, "runs": r.n, "seed": r.seed, "workers": r.workers,
                          "chunk_size": r.chunk_size, "wall_time_s": r.wall_time_s,
                          "flights_per_s": r.flights_per_s, "status_counts": counts,
                          "files": r.files, "footprint": r.footprint}, indent=2))
    else:
        print(f"{kw['name']}: {r.n} runs on {r.workers} workers in {r.wall_time_s:.2f} s "
              f"({r.flights_per_s:.0f} flights/s); status {counts}")
        cols = [c_ for c_ in r.summary.index]
        print(r.summary.loc[cols, ["mean", "std", "min", "max"]].to_string(float_format=lambda v: f"{v:.6g}"))
        for k, v in r.files.items():
            print(f"  wrote {v}")
    return 0


class _CallableModule(types.ModuleType):
    """fdmkit.montecarlo is this module and also the function montecarlo()."""

    def __call__(self, *args, **kwargs):
        return montecarlo(*args, **kwargs)


sys.modules[__name__].__class__ = _CallableModule

if __name__ == "__main__":
    # Run the copy imported under its package name, so Dask pickles fdmkit.montecarlo._run_chunk
    # (which workers can import) rather than __main__._run_chunk.
    from fdmkit import montecarlo as _mc
    sys.exit(_mc.main())
