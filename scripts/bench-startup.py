#!/usr/bin/env python3
"""Benchmarks process start (BENCHMARKS.md, "Process start"): the wall time of short hashire commands,
most of which used to be the dynamic loader's. Each binary given runs each command in turn, the
binaries alternating run by run, so that a shared, noisy machine slows them alike. Not a test: it
prints the median and the minimum of the runs.

    python3 scripts/bench-startup.py [--runs 20] [--live] build/tools/hashire [/tmp/old/hashire ...]

--live also times `live` (a 320x180 view): to its "open http://" line, and to its first frame
(GET /frame.jpg), which needs the JPEG encoder, the image library's.
"""
import argparse, http.client, os, re, signal, statistics, subprocess, sys, tempfile, time, unicodedata

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

def commands(out):
    return {
        "--version": ["--version"],
        "plan --command 走れ": ["plan", "--command", "走れ"],
        "render-geometry 64x36 png": ["render-geometry", os.path.join(ROOT, "scenes/bench/pose.json"), "-o", os.path.join(out, "x.png"),
                                      "--width", "64", "--height", "36", "--spp", "1"],
    }

def columns(text):
    """Its width in a terminal: 走れ takes four columns."""
    return sum(2 if unicodedata.east_asian_width(c) in "WF" else 1 for c in text)

def time_command(hashire, argv):
    start = time.perf_counter()
    subprocess.run([hashire] + argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    return time.perf_counter() - start

def time_live(hashire):
    """Seconds to the URL line and to the first frame."""
    start = time.perf_counter()
    server = subprocess.Popen([hashire, "live", "--port", "0", "--width", "320", "--height", "180"], stdout=subprocess.PIPE, text=True)
    try:
        line = server.stdout.readline()
        ready = time.perf_counter() - start
        port = int(re.search(r":(\d+)/", line).group(1))
        conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
        conn.request("GET", "/frame.jpg")
        response = conn.getresponse()
        response.read()
        if response.status != 200:
            raise RuntimeError(f"GET /frame.jpg: {response.status}")
        first = time.perf_counter() - start
        conn.close()
    finally:
        server.send_signal(signal.SIGINT)
        server.wait(timeout=30)
    return ready, first

def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("hashire", nargs="+", help="the binaries to compare")
    parser.add_argument("--runs", type=int, default=20)
    parser.add_argument("--live", action="store_true", help="also time `live` to its URL line and its first frame")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as out:
        cases = commands(out)
        names = list(cases) + (["live: URL line", "live: first frame"] if args.live else [])
        times = {(b, n): [] for b in args.hashire for n in names}
        for _ in range(args.runs):
            for name, argv in cases.items():
                for b in args.hashire:
                    times[(b, name)].append(time_command(b, argv))
            if args.live:
                for b in args.hashire:
                    ready, first = time_live(b)
                    times[(b, "live: URL line")].append(ready)
                    times[(b, "live: first frame")].append(first)
    print(f"{args.runs} runs each, binaries alternating; wall seconds, median / min")
    width = max(columns(n) for n in names)
    for name in names:
        row = "  ".join(f"{statistics.median(times[(b, name)]):6.3f} / {min(times[(b, name)]):6.3f}" for b in args.hashire)
        print(name + " " * (width - columns(name)) + "  " + row)
    for i, b in enumerate(args.hashire):
        print(f"column {i + 1}: {b}")

if __name__ == "__main__":
    sys.exit(main())
