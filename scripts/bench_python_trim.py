#!/usr/bin/python3
"""Trims and linearisations per second from Python (fdmkit.trim, fdmkit.linearize).

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench_python_trim.py [SCENARIO] [SECONDS]

Trims the scenario (default scenarios/aerosonde_trim.toml, loaded once as a Scenario) straight
and level at speeds cycling over 20-30 m/s, then linearises about one trim, each for about
SECONDS (default 2) of wall time, and prints the rates. Timing only: nothing is asserted.
"""
import pathlib
import sys
import time

import fdmkit


def rate(fn, seconds):
    n, t0 = 0, time.perf_counter()
    while True:
        fn(n)
        n += 1
        dt = time.perf_counter() - t0
        if dt >= seconds:
            return n / dt, n


def main(argv):
    root = pathlib.Path(__file__).resolve().parents[1]
    path = argv[1] if len(argv) > 1 else str(root / "scenarios" / "aerosonde_trim.toml")
    seconds = float(argv[2]) if len(argv) > 2 else 2.0
    scenario = fdmkit.load_scenario(path)
    speeds = [20.0 + 0.5 * i for i in range(21)]
    trims, n = rate(lambda i: fdmkit.trim(scenario, tas_mps=speeds[i % len(speeds)]), seconds)
    print(f"trim:      {trims:9.1f} per second ({n} trims, {scenario.aircraft.name})")
    t = fdmkit.trim(scenario)
    lins, n = rate(lambda i: fdmkit.linearize(t), seconds)
    print(f"linearize: {lins:9.1f} per second ({n} linear models, 12 states, 4 inputs)")
    modes, n = rate(lambda i: fdmkit.modes(t), seconds)
    print(f"modes:     {modes:9.1f} per second (linearize + eigen-analysis)")


if __name__ == "__main__":
    main(sys.argv)
