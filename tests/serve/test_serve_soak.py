#!/usr/bin/env python3
"""A bounded soak of heed serve: several clients at once on loopback, then the state is checked.

Usage: test_serve_soak.py HEED [--iterations N] [--check-memory]
Each of four clients gives its own piece of advice, reads the state, lists the advice, asks a
question, says something not understood, and forgets its advice again, N times (6 requests an
iteration), each on its own keep-alive connection, while two pages follow the event stream.
At the end: every request was answered 200, every piece of advice was recorded exactly once
under the number its client was told (none lost, none duplicated), all of it is retracted, the
event streams saw increasing versions, the server stops cleanly, and (--check-memory, the
release build) its resident memory grew by less than 12 MiB over the second half of the run
(it grows only with the advice history, which the session keeps, as the REPL does: about
4 MiB for the 250 sentences of the second half, their constraints and the larger state).
"""
import json
import threading
import time

from harness import DEADLINE, Server, check, fail, run

# Four pieces of advice that fit together and with the physics, none implied by the others.
SENTENCES = [
    "The shaft before the spacer",
    "The red pegs before the lever",
    "The square pegs before the shaft",
    "The spacer before the lever",
]


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


class Follower(threading.Thread):
    """A page following /api/events: the versions it saw."""

    def __init__(self, server):
        super().__init__(daemon=True)
        self.server, self.versions, self.error = server, [], None
        self.conn = server.connection()

    def run(self):
        try:
            self.conn.request("GET", "/api/events", headers={"Host": f"127.0.0.1:{self.server.port}"})
            r = self.conn.getresponse()
            if r.status != 200:
                self.error = f"status {r.status}"
                return
            for raw in r:
                line = raw.decode().rstrip("\n")
                if line.startswith("data: "):
                    self.versions.append(json.loads(line[6:])["version"])
        except Exception as e:  # the connection closed under it at the end is no failure
            if not stopping.is_set():
                self.error = repr(e)


stopping = threading.Event()


def main(heed, args):
    iterations = int(args[args.index("--iterations") + 1]) if "--iterations" in args else 100
    s = Server(heed, "--rate", "1000000")
    results = [dict(ids=[], statuses=[], error=None) for _ in SENTENCES]
    rss = {}
    progress = [0] * len(SENTENCES)

    def client(k):
        out = results[k]
        conn = s.connection()
        try:
            for i in range(iterations):
                r = s.line(SENTENCES[k], conn=conn)
                if not r["ok"] or "advice_id" not in r:
                    raise RuntimeError(f"advice not taken: {r}")
                mine = r["advice_id"]
                out["ids"].append(mine)
                st = s.state(conn=conn)
                if not any(a["id"] == mine and not a["retracted"] for a in st["knowledge"]["advice"]):
                    raise RuntimeError(f"advice {mine} is not in the state")
                listed = s.line(":advice", conn=conn)
                if not any(a["id"] == mine and not a["retracted"] for a in listed["advice"]):
                    raise RuntimeError(f"advice {mine} is not listed by :advice")
                q = s.line("how many sequences are left?", conn=conn)
                if not (q["ok"] and q["kind"] == "question"):
                    raise RuntimeError(f"the question: {q}")
                bad = s.line("Put the flux capacitor on top", conn=conn)
                if bad["ok"]:
                    raise RuntimeError(f"nonsense was taken: {bad}")
                f = s.line(f":forget {mine}", conn=conn)
                if not f["ok"] or f.get("retracted") != mine:
                    raise RuntimeError(f":forget {mine}: {f}")
                progress[k] = i + 1
                if k == 0 and i + 1 == iterations // 2:
                    rss["half"] = rss_kib(s.proc.pid)
        except SystemExit:
            out["error"] = "a request failed (see above)"
        except Exception as e:  # reported below, with the client's number
            out["error"] = repr(e)
        finally:
            conn.close()

    followers = [Follower(s), Follower(s)]
    try:
        for f in followers:
            f.start()
        started = time.monotonic()
        threads = [threading.Thread(target=client, args=(k,)) for k in range(len(SENTENCES))]
        for t in threads:
            t.start()
        for t in threads:
            t.join(DEADLINE * 4)
            check(not t.is_alive(), f"a client did not finish within {DEADLINE * 4} s (progress {progress})")
        elapsed = time.monotonic() - started
        rss["end"] = rss_kib(s.proc.pid)
        for k, r in enumerate(results):
            check(r["error"] is None, f"client {k}: {r['error']}")
        requests = 6 * iterations * len(SENTENCES)
        print(f"{requests} requests from {len(SENTENCES)} clients in {elapsed:.1f} s; "
              f"resident memory {rss.get('half', 0)} KiB at half time, {rss['end']} KiB at the end")

        # None lost, none duplicated: the history is exactly the advice the clients were told.
        final = s.state()
        history = final["knowledge"]["advice"]
        given = {i: k for k, r in enumerate(results) for i in r["ids"]}
        check(len(given) == iterations * len(SENTENCES), "an advice number was given to two lines")
        check(sorted(a["id"] for a in history) == sorted(given), "the history is not the advice given")
        for a in history:
            check(a["sentence"] == SENTENCES[given[a["id"]]], f"advice {a['id']} has another client's sentence")
            check(a["retracted"], f"advice {a['id']} is still in force")
        check(final["knowledge"]["part_constraints"] == 0, "constraints are left in force")
        for f in followers:
            check(f.error is None, f"an event stream failed: {f.error}")
            check(len(f.versions) >= 2 and f.versions == sorted(set(f.versions)), "the event stream's versions")
        if "--check-memory" in args:
            growth = rss["end"] - rss["half"]
            check(growth < 12 * 1024, f"resident memory grew by {growth} KiB over the second half")
    finally:
        stopping.set()
        s.stop()  # ends the event streams too
        for f in followers:
            f.join(DEADLINE)
            f.conn.close()


if __name__ == "__main__":
    run(main)
