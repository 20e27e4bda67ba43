"""The plot of `fdmkit compare --plot F.png`: per compared channel, the reference with its
tolerance band shaded and the run resampled at the reference's times, then their difference
against the band, the worst sample circled.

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
    """Draws the comparison `result` (a dict as fdmkit.compare returns with series); returns the Figure.

    Per channel two panels: the values (reference, its band shaded, the run) and, below, the
    difference run - reference (wrapped for angles) against +-band, where small differences show.
    """
    channels = [c for c in result["channels"] if c.get("series")]
    if not channels:
        raise ValueError("the comparison holds no series to plot (run fdmkit compare with --plot)")
    n = len(channels)
    cols = min(columns, n)
    rows = math.ceil(n / cols)
    fig, axes = plt.subplots(2 * rows, cols, figsize=(6.0 * cols, 3.4 * rows), squeeze=False, sharex=True,
                             gridspec_kw={"height_ratios": [2, 1] * rows})
    for i, c in enumerate(channels):
        top, bottom = axes[2 * (i // cols), i % cols], axes[2 * (i // cols) + 1, i % cols]
        s = c["series"]
        t = np.asarray(s["time_s"], float)
        ref = np.asarray(s["reference"], float)
        band = np.asarray(s["band"], float)
        diff = np.asarray(s["run"], float) - ref
        period = c.get("wrap_period", 0.0)
        if period:  # the difference as compared, and the run drawn on the reference's side of the wrap
            diff = np.remainder(diff + period / 2, period) - period / 2
        top.fill_between(t, ref - band, ref + band, color=REF, alpha=0.15, lw=0, label="band")
        top.plot(t, ref, color=REF, lw=1.2, label="reference")
        top.plot(t, ref + diff, color=RUN, lw=1.0, ls="--", label="run")
        bottom.fill_between(t, -band, band, color=REF, alpha=0.15, lw=0)
        bottom.axhline(0.0, color=REF, lw=0.6)
        bottom.plot(t, diff, color=RUN, lw=1.0)
        if c["samples"] > 0 and c["worst_excess"] > 0:
            k = int(np.argmin(np.abs(t - c["worst_time_s"])))
            top.plot([t[k]], [ref[k] + diff[k]], "o", color=RUN, ms=5, mfc="none")
            bottom.plot([t[k]], [diff[k]], "o", color=RUN, ms=5, mfc="none")
        verdict = "pass" if c["pass"] else f"FAIL ({c['outside']} outside)"
        top.set_title(f"{c['channel']}: {verdict}, max |diff| {c['max_abs_diff']:.4g}", fontsize=9,
                      color="black" if c["pass"] else RUN)
        top.set_ylabel(label(c["channel"]), fontsize=8)
        bottom.set_ylabel("run − ref", fontsize=8)
        for ax in (top, bottom):
            ax.grid(True, lw=0.3)
            ax.tick_params(labelsize=7)
    for i in range(n, rows * cols):
        axes[2 * (i // cols), i % cols].set_visible(False)
        axes[2 * (i // cols) + 1, i % cols].set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("Time (s)")
    axes[0, 0].legend(fontsize=7, loc="best")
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
