"""Point-mass performance from Python: the analyses of `fdmkit perf` with the same results.

    import fdmkit
    jet = fdmkit.perf.load("aircraft/perf/jet_transport.toml")
    r = fdmkit.perf.thrust_curve(jet, alt_m=5000.0)
    print(r["summary"]["min_thrust_speed_mps"], r["summary"]["min_thrust_n"])
    fdmkit.perf.plot(r, "out/thrust_curve.png")

    aero = fdmkit.perf.load("aircraft/aerosonde.toml")      # route 1a: from the full model
    print(fdmkit.perf.stall(aero)["model"]["from_aircraft"]["cl_max_trimmed"])
    run = fdmkit.perf.simulate("scenarios/perf/jet_climb.toml", csv="")

Each function returns the object `fdmkit perf KIND MODEL --json` prints, as a dict with the same
unit-suffixed keys, number lists as NumPy arrays (both are built by the same C++ function).
`model` is a PerformanceModel (perf.load), a parameter file (aircraft/perf/*.toml,
docs/performance_parameters.md), an aircraft file (aircraft/*.toml: route 1a, the trimmed polar,
CL limits and thrust of the full model) or a dict with a parameter file's keys. Keyword options
are the command's flags (--alt-m -> alt_m); None means the command's default. Every function
also takes the limit overrides limit_load_factor_positive, limit_load_factor_negative,
max_speed_mps and max_dive_speed_mps (the --limit-... and --max-...-speed-mps flags).
An aircraft model's tables are built for one temperature offset: load it with
load(path, temperature_offset_k=...) and leave the reports' temperature_offset_k at None.
"""
import warnings as _warnings

from . import native as _native

__all__ = ["load", "report", "kinds", "plot", "simulate", "thrust_curve", "power_curve", "stall", "ld",
           "range", "endurance", "glide", "turn", "pullup", "vn", "climb", "ceiling"]


def load(source, file="<dict>", temperature_offset_k=0.0):
    """A PerformanceModel from a parameter file, an aircraft file (route 1a, its tables built for
    temperature_offset_k) or a dict with a parameter file's keys (errors: fdmkit.ModelError
    naming the key). model.aircraft tells what route 1a took from the aircraft model."""
    return _native().load_performance_model(source, file, temperature_offset_k)


def kinds():
    """The analyses: thrust-curve, power-curve, stall, ld, range, endurance, glide, turn, ..."""
    return list(_native().perf_kinds())


def report(kind, model, **options):
    """The result of `fdmkit perf KIND` for `model` (see the module docstring). An altitude outside
    the US 1976 atmosphere raises fdmkit.ModelError, as the command refuses it; one outside the
    aircraft's own data is listed under "warnings" and issued as a Python warning."""
    r = _native().perf_report(kind, model, **options)
    for w in r.get("warnings", []):
        _warnings.warn(w, stacklevel=2)
    return r


def simulate(scenario, csv=None):
    """Runs a point-mass scenario (model = "point_mass", scenarios/perf/) and returns what
    `fdmkit perf simulate SCENARIO --json` prints. csv: None writes the scenario's [output] csv
    as the command does, "" writes no file, a path writes the history there."""
    return _native().perf_simulate(str(scenario), None if csv is None else str(csv))


def thrust_curve(model, alt_m=None, weight_n=None, tas_mps=None, points=200, temperature_offset_k=None, **limits):
    """Thrust required and available against speed; minimum-thrust and minimum-power speeds, level
    speed limits, best range and endurance speeds; at_tas when tas_mps is given."""
    return report("thrust-curve", model, alt_m=alt_m, weight_n=weight_n, tas_mps=tas_mps, points=points,
                  temperature_offset_k=temperature_offset_k, **limits)


def power_curve(model, alt_m=None, weight_n=None, tas_mps=None, points=200, temperature_offset_k=None, **limits):
    """As thrust_curve, drawn as power required and available."""
    return report("power-curve", model, alt_m=alt_m, weight_n=weight_n, tas_mps=tas_mps, points=points,
                  temperature_offset_k=temperature_offset_k, **limits)


def stall(model, alt_m=None, weight_n=None, max_alt_m=None, temperature_offset_k=None, **limits):
    """Stall speeds, clean and per flap setting, and their sweep over altitude (to max_alt_m,
    default 12000 m) at the gross and zero-fuel weights."""
    return report("stall", model, alt_m=alt_m, weight_n=weight_n, max_alt_m=max_alt_m,
                  temperature_offset_k=temperature_offset_k, **limits)


def ld(model, alt_m=None, weight_n=None, points=200, temperature_offset_k=None, **limits):
    """(L/D)max with its CL and speed, best range and endurance CLs, and the drag polar."""
    return report("ld", model, alt_m=alt_m, weight_n=weight_n, points=points,
                  temperature_offset_k=temperature_offset_k, **limits)


def range(model, alt_m=None, weight_n=None, schedule="constant-cl", cl=None, tas_mps=None, dt_s=60.0,
          fuel_kg=0.0, temperature_offset_k=None, **limits):  # noqa: A001 (the command's name)
    """Breguet range in closed form and integrated with fuel burn, with the difference. alt_m
    default: the file's cruise altitude; schedule constant-cl (cl, default best range CL) or
    constant-speed (tas_mps, default best range speed); fuel_kg 0: all the fuel."""
    return report("range", model, alt_m=alt_m, weight_n=weight_n, schedule=schedule, cl=cl, tas_mps=tas_mps,
                  dt_s=dt_s, fuel_kg=fuel_kg, temperature_offset_k=temperature_offset_k, **limits)


def endurance(model, alt_m=None, weight_n=None, schedule="constant-cl", cl=None, tas_mps=None, dt_s=60.0,
              fuel_kg=0.0, temperature_offset_k=None, **limits):
    """As range, at the best endurance CL or speed."""
    return report("endurance", model, alt_m=alt_m, weight_n=weight_n, schedule=schedule, cl=cl, tas_mps=tas_mps,
                  dt_s=dt_s, fuel_kg=fuel_kg, temperature_offset_k=temperature_offset_k, **limits)


def glide(model, alt_m=None, weight_n=None, height_m=1000.0, points=200, temperature_offset_k=None, **limits):
    """Minimum glide angle, best glide speed, minimum sink and the distance from height_m above alt_m."""
    return report("glide", model, alt_m=alt_m, weight_n=weight_n, height_m=height_m, points=points,
                  temperature_offset_k=temperature_offset_k, **limits)


def turn(model, alt_m=None, weight_n=None, bank_deg=None, load_factor=None, tas_mps=None, points=200,
         temperature_offset_k=None, **limits):
    """Level turn at a bank angle or load factor (default n = 2): radius and rate against speed,
    limits by stall, structure and thrust, the corner speed."""
    return report("turn", model, alt_m=alt_m, weight_n=weight_n, bank_deg=bank_deg, load_factor=load_factor,
                  tas_mps=tas_mps, points=points, temperature_offset_k=temperature_offset_k, **limits)


def pullup(model, alt_m=None, weight_n=None, load_factor=None, push_load_factor=None, points=200,
           temperature_offset_k=None, **limits):
    """Pull-up, push-over and pull-down radius and rate (defaults: the limit load factors)."""
    return report("pullup", model, alt_m=alt_m, weight_n=weight_n, load_factor=load_factor,
                  push_load_factor=push_load_factor, points=points, temperature_offset_k=temperature_offset_k, **limits)


def vn(model, alt_m=None, weight_n=None, points=200, temperature_offset_k=None, **limits):
    """V-n diagram: stall lines, limit load factors, corner and dive speeds, gust lines."""
    return report("vn", model, alt_m=alt_m, weight_n=weight_n, points=points,
                  temperature_offset_k=temperature_offset_k, **limits)


def climb(model, alt_m=None, weight_n=None, points=200, temperature_offset_k=None, **limits):
    """Rate of climb and climb angle against speed; best-climb and best-angle speeds."""
    return report("climb", model, alt_m=alt_m, weight_n=weight_n, points=points,
                  temperature_offset_k=temperature_offset_k, **limits)


def ceiling(model, weight_n=None, max_alt_m=None, temperature_offset_k=None, **limits):
    """Absolute and service ceilings (searched to max_alt_m, default 30000 m), time to climb."""
    return report("ceiling", model, weight_n=weight_n, max_alt_m=max_alt_m,
                  temperature_offset_k=temperature_offset_k, **limits)


def _plain(v):
    # NumPy arrays back to lists: the plotting code is written for the command's JSON.
    if hasattr(v, "tolist"):
        return v.tolist()
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


def plot(result, png):
    """Draws a result as `fdmkit perf KIND --plot PNG` does (matplotlib, Agg); returns png."""
    from . import perf_plots
    kind = result["command"].split(" ", 1)[1]
    perf_plots.KINDS[kind](_plain(result), str(png))
    return png
