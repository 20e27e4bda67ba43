"""The plot of `fdmkit compare --plot F.png`: per compared channel, the reference with its
tolerance band shaded, the run resampled at the reference's times, and the worst sample marked.

    python3 -m fdmkit.compare_plot COMPARE.json --out F.png

COMPARE.json is the `--json` object of `fdmkit compare` with each channel's `series` (time_s, run,
reference, band), as the command writes it for this module. Only NumPy and matplotlib are needed.
"""
import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .plot import label  # noqa: E402

RUN = "#b03a2e"
REF = "#1f3b73"


def plot(result, out=None, columns=2):
    """Draws the comparison `result` (a dict as fdmkit.compare returns with series); returns the Figure."""
    channels = [c for c in result["channels"] if c.get("series")]
    if not channels:
        raise ValueError("the comparison holds no series to plot (run fdmkit compare with --plot)")
    n = len(channels)
    cols = min(columns, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(6.0 * cols, 2.6 * rows), squeeze=False, sharex=True)
    for ax, c in zip(axes.flat, channels):
        s = c["series"]
        t = np.asarray(s["time_s"], float)
        ref = np.asarray(s["reference"], float)
        band = np.asarray(s["band"], float)
        run = np.asarray(s["run"], float)
        period = c.get("wrap_period", 0.0)
        if period:  # draw the run on the reference's side of the wrap
            run = ref + (np.remainder(run - ref + period / 2, period) - period / 2)
        ax.fill_between(t, ref - band, ref + band, color=REF, alpha=0.15, lw=0, label="band")
        ax.plot(t, ref, color=REF, lw=1.2, label="reference")
        ax.plot(t, run, color=RUN, lw=1.0, ls="--", label="run")
        if c["samples"] > 0 and c["worst_excess"] > 0:
            ax.plot([c["worst_time_s"]], [c["worst_run"]], "o", color=RUN, ms=5, mfc="none")
        verdict = "pass" if c["pass"] else f"FAIL ({c['outside']} outside)"
        ax.set_title(f"{c['channel']}: {verdict}, max |diff| {c['max_abs_diff']:.4g}", fontsize=9,
                     color="black" if c["pass"] else RUN)
        ax.set_ylabel(label(c["channel"]), fontsize=8)
        ax.grid(True, lw=0.3)
    for ax in list(axes.flat)[n:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("Time (s)")
    axes.flat[0].legend(fontsize=7, loc="best")
    fig.suptitle(f"{result['run']} against {result['reference']}: {result['verdict']}", fontsize=10)
    fig.tight_layout()
    if out:
        fig.savefig(out, dpi=110)
    return fig


def main(argv=None):
    p = argparse.ArgumentParser(prog="fdmkit compare --plot", description=__doc__.splitlines()[0])
    p.add_argument("json")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv)
    try:
        with open(a.json) as f:
            result = json.load(f)
        plot(result, a.out)
    except (OSError, ValueError, KeyError) as e:
        print(f"fdmkit: error: compare --plot: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
