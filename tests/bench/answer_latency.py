#!/usr/bin/env python3
"""How long a person waits at the terminal for each answer (issue 26, item 4).

Runs `heed -a ASSEMBLY` on a pseudo-terminal, types each line at a prompt and times from the
Enter key to the next prompt; prints the median of --runs runs per line. Usage:

    tests/bench/answer_latency.py BINARY ASSEMBLY [--runs 3] [BINARY2 ...]

Side by side: give the old binary and the new one (the same assembly, the same lines).
"""
import argparse, os, pty, re, select, statistics, sys, tempfile, time

LINES = ["how many are left?", "what comes first?", "what is the plan?", "is that too strict?",
         "what is still free?", ":help"]


def session(binary, assembly, deadline=120.0):
    pid, fd = pty.fork()
    if pid == 0:
        os.environ["TERM"] = "dumb"
        os.environ["XDG_STATE_HOME"] = tempfile.mkdtemp()
        os.execv(binary, [binary, "-a", assembly])
    buf = bytearray()

    def until(pattern, start, limit):
        end = time.monotonic() + limit
        while time.monotonic() < end:
            if re.search(pattern, bytes(buf[start:])):
                return True
            ready, _, _ = select.select([fd], [], [], 0.005)
            if ready:
                try:
                    buf.extend(os.read(fd, 1 << 16))
                except OSError:
                    return False
        return False

    until(rb"\]> ", 0, deadline)
    times = []
    for line in LINES:
        time.sleep(0.3)
        start = len(buf)
        t0 = time.monotonic()
        os.write(fd, (line + "\r").encode())
        until(re.escape(line.encode()) + rb"[^\n]*\n", start, deadline)
        mark = len(buf)
        ok = until(rb"heed \[[a-z]+\]> ", mark, deadline)
        times.append((time.monotonic() - t0) * 1000 if ok else float("inf"))
    os.write(fd, b"\x04")
    os.waitpid(pid, 0)
    return times


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binaries", nargs="+")
    ap.add_argument("--assembly", required=True)
    ap.add_argument("--runs", type=int, default=3)
    a = ap.parse_args()
    results = {b: [session(b, a.assembly) for _ in range(a.runs)] for b in a.binaries}
    print("| line | " + " | ".join(f"`{b}` (ms, median of {a.runs})" for b in a.binaries) + " |")
    print("|---|" + "---|" * len(a.binaries))
    for i, line in enumerate(LINES):
        cells = [f"{statistics.median(r[i] for r in results[b]):.0f}" for b in a.binaries]
        print(f"| {line} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    sys.exit(main())
