#!/usr/bin/env python3
"""Benchmarks `hashire live` as a browser meets it (BENCHMARKS.md): frames per second reaching a
client of /stream while the runner moves, and the latency from POST /command to the first frame
whose headers show that command (X-Hashire-Commands). Not a test: it prints numbers.

    python3 scripts/bench-live.py [--hashire build/tools/hashire] [--seconds 10] [--width 640 --height 360]
                                  [--script long.txt --at end]
"""
import argparse, http.client, json, statistics, subprocess, sys, threading, time

def stream_frames(port, on_frame, stop):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.request("GET", "/stream")
    response = conn.getresponse()
    buffer = b""
    while not stop.is_set():
        chunk = response.read1(65536)
        if not chunk:
            break
        buffer += chunk
        while True:
            head_end = buffer.find(b"\r\n\r\n")
            if head_end < 0:
                break
            head = buffer[:head_end].decode("latin-1")
            fields = dict(line.split(": ", 1) for line in head.split("\r\n") if ": " in line)
            size = int(fields["Content-Length"])
            if len(buffer) < head_end + 4 + size + 2:
                break
            on_frame(time.monotonic(), int(fields["X-Hashire-Frame"]), int(fields["X-Hashire-Commands"]))
            buffer = buffer[head_end + 4 + size + 2:]
    conn.close()

def get_state(port):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.request("GET", "/state")
    state = json.loads(conn.getresponse().read())
    conn.close()
    return state

def post(port, path, body):
    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=10)
    conn.request("POST", path, body=body.encode("utf-8"), headers={"Content-Type": "text/plain; charset=utf-8"})
    reply = json.loads(conn.getresponse().read())
    conn.close()
    return reply

def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--hashire", default="build/tools/hashire")
    parser.add_argument("--seconds", type=float, default=10.0)
    parser.add_argument("--width", type=int, default=640)
    parser.add_argument("--height", type=int, default=360)
    parser.add_argument("--port", type=int, default=18765)
    parser.add_argument("--script", help="start the session from this script")
    parser.add_argument("--at", help="start that far into --script (`end`: at its last command): a long script then shows what a "
                                     "command costs late in a long session")
    args = parser.parse_args()
    server = subprocess.Popen([args.hashire, "live", "--port", str(args.port), "--width", str(args.width), "--height", str(args.height)]
                              + ([args.script] if args.script else []) + (["--at", args.at] if args.at else []),
                              stdout=subprocess.PIPE, text=True)
    server.stdout.readline()  # "hashire live: open …" once it listens
    frames, stop = [], threading.Event()
    reader = threading.Thread(target=stream_frames, args=(args.port, lambda t, n, c: frames.append((t, n, c)), stop))
    reader.start()
    commands = post(args.port, "/command", "走れ") and get_state(args.port)["commands"]
    time.sleep(2.0)  # running at speed
    # Frames per second while it moves, and latencies of commands typed meanwhile.
    start = time.monotonic()
    latencies = []
    for text in ["045左折", "加速", "090右折", "減速", "045左折", "加速", "跳躍", "045右折"]:
        if time.monotonic() - start > args.seconds:
            break
        sent = time.monotonic()
        post(args.port, "/command", text)
        commands += 1
        while time.monotonic() - sent < 3.0:
            shown = [t for (t, n, c) in frames if t >= sent and c >= commands]
            if shown:
                latencies.append(shown[0] - sent)
                break
            time.sleep(0.002)
        time.sleep(max(0.0, 1.2 - (time.monotonic() - sent)))
    while time.monotonic() - start < args.seconds:
        time.sleep(0.05)
    end = time.monotonic()
    moving = [f for f in frames if start <= f[0] <= end]
    stop.set()
    server.send_signal(2)
    server.wait(timeout=20)
    reader.join(timeout=5)
    fps = len(moving) / (end - start)
    print(f"live {args.width}x{args.height}: {fps:.1f} frames/s reached the client while the runner moved ({len(moving)} in {end - start:.1f} s)")
    if latencies:
        print(f"command → first frame showing it: median {1000 * statistics.median(latencies):.0f} ms, "
              f"max {1000 * max(latencies):.0f} ms over {len(latencies)} commands")
    return 0

if __name__ == "__main__":
    sys.exit(main())
