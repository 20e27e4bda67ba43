#!/usr/bin/python3
"""The flight-test neutral point for `fdmkit stability AIRCRAFT.toml --plot FILE.png`.

Usage: /usr/bin/python3 stability_plot.py DATA.json OUT.png

DATA.json is the object `fdmkit stability --json` prints. Left: elevator to trim against the
lift coefficient, one line per CG position. Right: the slopes d(elevator)/dCL against the CG
position, the fitted line extrapolated to zero slope, which is the stick-fixed neutral point.
Only matplotlib's Agg backend is used, so no display is needed.
"""
import json
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

INK = "#1f3b73"
MARK = "#b03a2e"
GREY = "0.45"


def main(data_path, png):
    with open(data_path) as f:
        draw(json.load(f), png)


def draw(d, png):
    """Draws a stability result (the --json object, or fdmkit.stability(...)) to png."""
    d = _plain(d)
    ft = d["flight_test"]
    chord = d["chord_m"]
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11.5, 5.0), dpi=130)
    cmap = plt.get_cmap("viridis")
    lines = ft["lines"]
    xs, slopes = [], []
    for i, line in enumerate(lines):
        pts = line["points"]
        if not pts:
            continue
        colour = cmap(i / max(len(lines) - 1, 1))
        cl = [p["cl"] for p in pts]
        de = [p["elevator_deg"] for p in pts]
        label = f"CG {line['cg_shift_aft_frac_chord']:+.2f} c (x = {line['cg_x_m']:.3f} m)"
        ax1.plot(cl, de, "o-", color=colour, label=label, markersize=4)
        if len(pts) >= 2:
            xs.append(line["cg_x_m"])
            slopes.append(line["slope_deg_per_cl"])
    ax1.set_xlabel("lift coefficient $C_L = W / (\\bar{q} S)$")
    ax1.set_ylabel("elevator to trim $\\delta_e$ (deg)")
    ax1.set_title("Elevator to trim against $C_L$")
    ax1.grid(True, color="0.88", linewidth=0.7)
    ax1.legend(fontsize=8)

    # Slope against CG position, aft of the body origin as a fraction of the chord (textbook h).
    h = [-x / chord for x in xs]
    ax2.plot(h, slopes, "o", color=INK, label="$d\\delta_e/dC_L$ of each CG")
    if ft["valid"]:
        h_np = -ft["neutral_point_x_m"] / chord
        lo, hi = min(h + [h_np]), max(h + [h_np])
        pad = 0.05 * (hi - lo + 1e-9)
        a, b = np.polyfit(h, slopes, 1)  # the same least-squares line as fdmkit's
        hh = np.array([lo - pad, hi + pad])
        ax2.plot(hh, a * hh + b, "--", color=GREY, label="fit, extrapolated")
        ax2.plot([h_np], [0.0], "D", color=MARK, markersize=8,
                 label=f"neutral point $h_n$ = {h_np:.3f} (x = {ft['neutral_point_x_m']:.3f} m)")
        h_cg = -d["cg_x_m"] / chord
        ax2.axvline(h_cg, color="0.7", linewidth=0.8)
        ax2.text(h_cg, ax2.get_ylim()[1], " model CG", va="top", fontsize=8, color=GREY)
    ax2.axhline(0.0, color="0.3", linewidth=0.8)
    ax2.set_xlabel("CG position aft of the body origin, $h = -x_{cg} / \\bar{c}$")
    ax2.set_ylabel("$d\\delta_e / dC_L$ (deg per unit $C_L$)")
    ax2.set_title("Stick-fixed neutral point")
    ax2.grid(True, color="0.88", linewidth=0.7)
    ax2.legend(fontsize=8)
    sm = ft.get("static_margin_frac_chord", 0.0)
    fig.text(0.5, 0.005, footer(d, sm), ha="center", va="bottom", fontsize=8.5, color=GREY)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    fig.savefig(png)
    plt.close(fig)
    return png


def footer(d, sm_flight_test):
    """The footer line: both estimates of the static margin h_n - h = -dCm/dCL, in chords."""
    st = d["static"]
    return (f"{d['aircraft']}: {d['tas_mps']:.2f} m/s at {d['alt_m']:.0f} m; static margin $h_n - h$ = "
            f"{sm_flight_test:.3f} c (flight test), {st['static_margin_frac_chord']:.3f} c "
            f"($-C_{{m_\\alpha}} / C_{{L_\\alpha}}$ = {-st['cm_alpha_per_rad']:.3f} / {st['cl_alpha_per_rad']:.3f})")


def _plain(v):
    # NumPy arrays (from Python results) back to lists, as in the command's JSON.
    if hasattr(v, "tolist"):
        return v.tolist()
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_plain(x) for x in v]
    return v


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
