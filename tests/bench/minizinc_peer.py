#!/usr/bin/env python3
"""The independent check of Heed's exact optimum (docs/performance.md, "The exact optimum").

For each size, generated assemblies with costs (heed generate --costs): the dynamic
programme's optimum (optimum_peer) against a MiniZinc model of the same problem solved by
Gecode (tests/bench/minizinc/sequence.mzn). Costs are rounded to milliseconds for MiniZinc;
the two agree when MiniZinc's optimum equals the DP sequence's rounded cost, or is at most
n/2 ms away from the DP's exact seconds (rounding can make another order optimal by less
than that). Prints one line per instance and the medians per size.

  tests/bench/minizinc_peer.py BUILD_DIR [--sizes 9,15,20,25] [--seeds 1-15] [--time-limit 60]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def seeds(spec):
    a, _, b = spec.partition("-")
    return int(a), int(b or a)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build")
    ap.add_argument("--sizes", default="9,15,20,25")
    ap.add_argument("--seeds", default="1-15")
    ap.add_argument("--time-limit", type=float, default=60.0, help="seconds per MiniZinc solve")
    ap.add_argument("--relations", default="1")
    ap.add_argument("--solver", default="gecode")
    args = ap.parse_args()
    peer = os.path.join(args.build, "tests", "bench", "optimum_peer")
    model = os.path.join(HERE, "minizinc", "sequence.mzn")
    lo, hi = seeds(args.seeds)
    agree = disagree = unfinished = 0
    summary = []
    with tempfile.TemporaryDirectory() as tmp:
        for n in [int(x) for x in args.sizes.split(",")]:
            out = subprocess.run([peer, str(n), str(lo), str(hi), tmp, args.relations], check=True,
                                 capture_output=True, text=True).stdout
            dp_times, mzn_times, count = [], [], 0
            for line in out.splitlines():
                d = json.loads(line)
                count += 1
                dp_times.append(d["dp_seconds_median"])
                t0 = time.monotonic()
                r = subprocess.run(["minizinc", "--solver", args.solver, "--time-limit", str(int(args.time_limit * 1000)),
                                    model, d["dzn"]], capture_output=True, text=True)
                wall = time.monotonic() - t0
                total = None
                finished = "==========" in r.stdout  # MiniZinc's mark of a proven optimum
                for l in r.stdout.splitlines():
                    if l.startswith("total="):
                        total = int(l[len("total="):])
                if not d["exact"] or not finished or total is None:
                    unfinished += 1
                    status = "unfinished (dp exact: %s, minizinc proved: %s)" % (d["exact"], finished)
                else:
                    ok = total == d["rounded_ms"] or abs(total / 1000.0 - d["seconds"]) <= n * 0.0005 + 1e-9
                    agree += ok
                    disagree += not ok
                    status = "agree" if ok else "DISAGREE"
                    mzn_times.append(wall)
                print("n=%d seed=%d dp=%.3f s (%.3g s, %d states) minizinc=%s (%.2f s) %s" % (
                    n, d["seed"], d["seconds"], d["dp_seconds_median"], d["states"],
                    "%.3f s" % (total / 1000.0) if total is not None else "-", wall, status), flush=True)
            summary.append((n, count, len(mzn_times), statistics.median(dp_times) if dp_times else None,
                            statistics.median(mzn_times) if mzn_times else None))
    print("\nsize  instances  MiniZinc proved  DP median (all)  MiniZinc+Gecode median (proved ones, wall)")
    for n, c, k, dp, mz in summary:
        print("%4d  %9d  %15d  %15s  %s" % (n, c, k, "%.3g s" % dp if dp is not None else "-",
                                          "%.3g s" % mz if mz is not None else "- (none within the limit)"))
    print("\nagree: %d, disagree: %d, not finished by both: %d" % (agree, disagree, unfinished))
    return 1 if disagree else 0


if __name__ == "__main__":
    sys.exit(main())
