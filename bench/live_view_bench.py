"""What the live view costs the simulation (issue 17, item 5: "live streaming costs the simulation
under 5 % of its step rate"): the Aerosonde cruise flown by `fdmkit run --realtime` at a time scale
high enough that the loop is CPU-bound, without --view, and with --view and pages reading the
stream (Python clients; `--browser` adds a headless chromium page, whose own CPU is not counted).

  /usr/bin/python3 bench/live_view_bench.py [--build build] [--duration-s 120] [--time-scale 40]
                                            [--repeat 5] [--readers 1] [--browser]

Step rate = simulated steps / CPU time (user + system) of the fdmkit process, its server threads
included; medians of the repetitions, and their ratio. A benchmark, not a test: nothing is asserted."""
import argparse
import http.client
import json
import os
import pathlib
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import threading

ROOT = pathlib.Path(__file__).resolve().parents[1]


def scenario(d, duration_s):
    text = (ROOT / "scenarios/aerosonde_cruise.toml").read_text()
    text = text.replace('"../aircraft/aerosonde.toml"', json.dumps(str(ROOT / "aircraft/aerosonde.toml")))
    text = re.sub(r"duration_s = [0-9.]+", f"duration_s = {duration_s}", text)
    text = re.sub(r"\[output\][^\[]*", "", text)  # no CSV: the loop and the stream alone
    p = pathlib.Path(d) / "bench.toml"
    p.write_text(text)
    return p


def read_stream(port, counts, k):
    try:
        c = http.client.HTTPConnection("127.0.0.1", port, timeout=120)
        c.request("GET", "/api/live/events")
        for raw in c.getresponse():
            if raw.startswith(b"data: "):
                counts[k] += 1
                if b'"ended":true' in raw:
                    break
    except ConnectionError:
        pass  # a run so short that it ended before this reader was served


def one(cli, scen, time_scale, view, readers, browser):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    args = [cli, "run", str(scen), "--realtime", "--time-scale", str(time_scale), "--json"]
    if view:
        args += ["--view", "127.0.0.1:0"]
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    threads, counts, page = [], [0] * readers, None
    if view:
        url = re.search(r"(http://[^/]+/)", p.stdout.readline()).group(1)
        port = int(url.rstrip("/").rsplit(":", 1)[1])
        for k in range(readers):
            threads.append(threading.Thread(target=read_stream, args=(port, counts, k)))
            threads[-1].start()
        if browser:
            modules = pathlib.Path(cli).resolve().parent / "web-npm" / "node_modules"
            page = subprocess.Popen(["node", str(ROOT / "web/test/live_driver.cjs"), url,
                                     json.dumps({"steps": [], "wait_for_end": True, "timeout_ms": 600000})],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                    env=dict(os.environ, NODE_PATH=str(modules), CHROMIUM="/usr/bin/chromium"))
    out, err = p.communicate()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)  # fdmkit only: the page is still running
    for t in threads:
        t.join()
    if page:
        page.wait()
    if p.returncode != 0:
        sys.exit(f"fdmkit run failed: {err}")
    s = json.loads(out)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    steps = s["end_time_s"] / 0.005
    return {"cpu_s": cpu, "steps_per_cpu_s": steps / cpu, "wall_s": s["wall_time_s"], "frames": s["frames"],
            "live_frames": s.get("live_frames", 0), "received": counts, "overruns": s["frame_overruns"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--duration-s", type=float, default=120.0)
    ap.add_argument("--time-scale", type=float, default=40.0)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--readers", type=int, default=1)
    ap.add_argument("--browser", action="store_true")
    a = ap.parse_args()
    cli = str(pathlib.Path(a.build) / "fdmkit")
    with tempfile.TemporaryDirectory() as d:
        scen = scenario(d, a.duration_s)
        runs = {False: [], True: []}
        for _ in range(a.repeat):  # interleaved, so a change in the machine's load hits both alike
            for view in (False, True):
                runs[view].append(one(cli, scen, a.time_scale, view, a.readers, a.browser))
    med = {v: statistics.median(r["steps_per_cpu_s"] for r in runs[v]) for v in runs}
    print(f"load average {os.getloadavg()[0]:.1f}; {a.duration_s} s simulated at x{a.time_scale}, "
          f"{a.repeat} repetitions, {a.readers} stream reader(s){' + chromium' if a.browser else ''}")
    for v in (False, True):
        r = runs[v]
        each = ", ".join(f"{x['steps_per_cpu_s']:,.0f}" for x in r)
        print(f"  {'with --view' if v else 'without   '}: {med[v]:,.0f} steps per CPU second (median; "
              f"{each}), wall {statistics.median(x['wall_s'] for x in r):.2f} s"
              + (f", frames streamed {r[0]['live_frames']}, read {r[0]['received']}" if v else ""))
    print(f"  ratio with / without: {med[True] / med[False]:.4f} ({100 * (1 - med[True] / med[False]):+.2f} % cost)")


if __name__ == "__main__":
    main()
