"""Point-mass performance from Python: the analyses of `fdmkit perf` with the same results.

    import fdmkit
    jet = fdmkit.perf.load("aircraft/perf/jet_transport.toml")
    r = fdmkit.perf.thrust_curve(jet, alt_m=5000.0)
    print(r["summary"]["min_thrust_speed_mps"], r["summary"]["min_thrust_n"])
    fdmkit.perf.plot(r, "out/thrust_curve.png")

Each function returns the object `fdmkit perf KIND MODEL --json` prints, as a dict with the same
unit-suffixed keys, number lists as NumPy arrays. `model` is a PerformanceModel (perf.load), a
parameter file (aircraft/perf/*.toml, docs/performance_parameters.md) or a dict with its keys.
Keyword options are the command's flags (--alt-m -> alt_m); None means the command's default.
Only parameter sets are read: performance from a full aircraft model (route 1a of issue 5) is
not built yet.
"""
from . import native as _native

__all__ = ["load", "report", "kinds", "plot", "thrust_curve", "power_curve", "stall", "ld",
           "range", "endurance", "glide", "turn", "pullup", "vn", "climb", "ceiling"]


def load(source, file="<dict>"):
    """A PerformanceModel from a parameter file or a dict (errors: fdmkit.ModelError naming the key).
    An aircraft model file is refused with that reason: route 1a is not built yet."""
    fm = _native()
    if not isinstance(source, (dict, fm.PerformanceModel)):
        d = fm.read_toml(source)
        if "mass" in d or "aero" in d:
            raise fm.ModelError(f"{source}: an aircraft model, not a performance parameter set; performance "
                                "from a full aircraft model (route 1a) is not built yet: use a parameter set "
                                "(aircraft/perf/*.toml, docs/performance_parameters.md)")
    return fm.load_performance_model(source, file)


def kinds():
    """The analyses: thrust-curve, power-curve, stall, ld, range, endurance, glide, turn, ..."""
    return list(_native().perf_kinds())


def report(kind, model, **options):
    """The result of `fdmkit perf KIND` for `model` (see the module docstring)."""
    return _native().perf_report(kind, model, **options)


def thrust_curve(model, alt_m=None, weight_n=None, tas_mps=None, points=200, temperature_offset_k=0.0):
    """Thrust required and available against speed; minimum-thrust and minimum-power speeds, level
    speed limits, best range and endurance speeds; at_tas when tas_mps is given."""
    return report("thrust-curve", model, alt_m=alt_m, weight_n=weight_n, tas_mps=tas_mps, points=points,
                  temperature_offset_k=temperature_offset_k)


def power_curve(model, alt_m=None, weight_n=None, tas_mps=None, points=200, temperature_offset_k=0.0):
    """As thrust_curve, drawn as power required and available."""
    return report("power-curve", model, alt_m=alt_m, weight_n=weight_n, tas_mps=tas_mps, points=points,
                  temperature_offset_k=temperature_offset_k)


def stall(model, alt_m=None, weight_n=None, max_alt_m=None, temperature_offset_k=0.0):
    """Stall speeds, clean and per flap setting, and their sweep over altitude (to max_alt_m,
    default 12000 m) at the gross and zero-fuel weights."""
    return report("stall", model, alt_m=alt_m, weight_n=weight_n, max_alt_m=max_alt_m,
                  temperature_offset_k=temperature_offset_k)


def ld(model, alt_m=None, weight_n=None, points=200, temperature_offset_k=0.0):
    """(L/D)max with its CL and speed, best range and endurance CLs, and the drag polar."""
    return report("ld", model, alt_m=alt_m, weight_n=weight_n, points=points,
                  temperature_offset_k=temperature_offset_k)


def range(model, alt_m=None, weight_n=None, schedule="constant-cl", cl=None, tas_mps=None, dt_s=60.0,
          fuel_kg=0.0, temperature_offset_k=0.0):  # noqa: A001 (the command's name)
    """Breguet range in closed form and integrated with fuel burn, with the difference. alt_m
    default: the file's cruise altitude; schedule constant-cl (cl, default best range CL) or
    constant-speed (tas_mps, default best range speed); fuel_kg 0: all the fuel."""
    return report("range", model, alt_m=alt_m, weight_n=weight_n, schedule=schedule, cl=cl, tas_mps=tas_mps,
                  dt_s=dt_s, fuel_kg=fuel_kg, temperature_offset_k=temperature_offset_k)


def endurance(model, alt_m=None, weight_n=None, schedule="constant-cl", cl=None, tas_mps=None, dt_s=60.0,
              fuel_kg=0.0, temperature_offset_k=0.0):
    """As range, at the best endurance CL or speed."""
    return report("endurance", model, alt_m=alt_m, weight_n=weight_n, schedule=schedule, cl=cl, tas_mps=tas_mps,
                  dt_s=dt_s, fuel_kg=fuel_kg, temperature_offset_k=temperature_offset_k)


def glide(model, alt_m=None, weight_n=None, height_m=1000.0, points=200, temperature_offset_k=0.0):
    """Minimum glide angle, best glide speed, minimum sink and the distance from height_m above alt_m."""
    return report("glide", model, alt_m=alt_m, weight_n=weight_n, height_m=height_m, points=points,
                  temperature_offset_k=temperature_offset_k)


def turn(model, alt_m=None, weight_n=None, bank_deg=None, load_factor=None, tas_mps=None, points=200,
         temperature_offset_k=0.0):
    """Level turn at a bank angle or load factor (default n = 2): radius and rate against speed,
    limits by stall, structure and thrust, the corner speed."""
    return report("turn", model, alt_m=alt_m, weight_n=weight_n, bank_deg=bank_deg, load_factor=load_factor,
                  tas_mps=tas_mps, points=points, temperature_offset_k=temperature_offset_k)


def pullup(model, alt_m=None, weight_n=None, load_factor=None, push_load_factor=None, points=200,
           temperature_offset_k=0.0):
    """Pull-up, push-over and pull-down radius and rate (defaults: the limit load factors)."""
    return report("pullup", model, alt_m=alt_m, weight_n=weight_n, load_factor=load_factor,
                  push_load_factor=push_load_factor, points=points, temperature_offset_k=temperature_offset_k)


def vn(model, alt_m=None, weight_n=None, points=200, temperature_offset_k=0.0):
    """V-n diagram: stall lines, limit load factors, corner and dive speeds, gust lines."""
    return report("vn", model, alt_m=alt_m, weight_n=weight_n, points=points,
                  temperature_offset_k=temperature_offset_k)


def climb(model, alt_m=None, weight_n=None, points=200, temperature_offset_k=0.0):
    """Rate of climb and climb angle against speed; best-climb and best-angle speeds."""
    return report("climb", model, alt_m=alt_m, weight_n=weight_n, points=points,
                  temperature_offset_k=temperature_offset_k)


def ceiling(model, weight_n=None, max_alt_m=None, temperature_offset_k=0.0):
    """Absolute and service ceilings (searched to max_alt_m, default 30000 m), time to climb."""
    return report("ceiling", model, weight_n=weight_n, max_alt_m=max_alt_m,
                  temperature_offset_k=temperature_offset_k)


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
