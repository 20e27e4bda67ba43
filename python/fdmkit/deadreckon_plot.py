"""Error curves of `fdmkit deadreckon FLIGHT.csv --outage-s T1,T2 --plot FILE.png`.

Usage: /usr/bin/python3 -m fdmkit.deadreckon_plot DATA.json OUT.png

DATA.json is the object `fdmkit deadreckon --json` prints plus "series" (every CSV row from the
start fix to t2). Top: horizontal position error of the flight model and of pure IMU
integration against time; bottom: vertical error (estimate above the truth positive). The GPS
outage is shaded. Only matplotlib's Agg backend is used, so no display is needed.
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MODEL = "#1f3b73"
IMU = "#b03a2e"


def plot(d, out):
    s = d["series"]
    t = [p["time_s"] for p in s]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(9.0, 7.0), dpi=120, sharex=True)
    for ax, key, ylabel in ((ax1, "horizontal", "horizontal position error (m)"),
                            (ax2, "vertical", "vertical position error (m)")):
        ax.axvspan(d["t1_s"], d["t2_s"], color="0.93", label="GPS outage")
        ax.plot(t, [p["model_" + key + "_m"] for p in s], color=MODEL, label="flight model")
        ax.plot(t, [p["imu_" + key + "_m"] for p in s], color=IMU, label="pure IMU (strapdown)")
        ax.set_ylabel(ylabel)
        ax.grid(True, color="0.88", linewidth=0.7)
        ax.set_axisbelow(True)
    e = d["at_t2"]
    ax1.plot([e["time_s"]] * 2, [e["model_horizontal_m"], e["imu_horizontal_m"]], "o", color="k", markersize=4)
    ax1.set_title(f"Dead reckoning through the GPS outage: {d.get('aircraft', '')}")
    ax1.legend(fontsize=8)
    ax2.axhline(0.0, color="0.5", linewidth=0.7)
    ax2.set_xlabel("time (s)")
    fig.savefig(out, dpi=fig.dpi, bbox_inches="tight")
    return {"plot": out}


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print("usage: python3 -m fdmkit.deadreckon_plot DATA.json OUT.png", file=sys.stderr)
        return 2
    with open(argv[0]) as f:
        d = json.load(f)
    plot(d, argv[1])
    return 0


if __name__ == "__main__":
    sys.exit(main())
