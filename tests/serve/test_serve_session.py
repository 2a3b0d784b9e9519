#!/usr/bin/env python3
"""heed serve drives the REPL's own session: --db persistence, the assembly's own words.

Usage: test_serve_session.py HEED
A session served with --db keeps its advice (heed export reads it, a second heed serve on the
same file is refused while the first runs, a restart resumes it); --assembly pyramid serves
the pyramid with its own examples; the REPL's commands answer through the page's API.
"""
import json
import os
import subprocess
import tempfile

from harness import DEADLINE, Server, check, run


def main(heed, args):
    with tempfile.TemporaryDirectory() as tmp:
        db = os.path.join(tmp, "session.heed")
        s = Server(heed, "--db", db)
        try:
            check(s.line("Start with one yellow block")["advice_id"] == 1, "advice 1")
            check(s.line("End with a yellow block")["advice_id"] == 2, "advice 2")
            r = s.line(":undo")
            check(r["ok"] and r["retracted"] == 2, f":undo: {r}")
            r = s.line(":why shaft")
            check(r["ok"] and r["part"] == "shaft" and r["reasons"], f":why shaft: {r}")
            r = s.line(":help")
            check(r["ok"] and "yellow" in r["help"], ":help in the assembly's words")
            # The file is this server's while it runs.
            p = subprocess.run([heed, "serve", "--port", "0", "--db", db], capture_output=True, text=True,
                               timeout=DEADLINE)
            check(p.returncode == 2 and "another heed is already writing" in p.stderr,
                  f"a second server on the same file: {p.returncode} {p.stderr!r}")
        finally:
            s.stop()
        exported = subprocess.run([heed, "export", "--db", db, "--json"], capture_output=True, text=True, timeout=DEADLINE)
        check(exported.returncode == 0, f"heed export: {exported.stderr}")
        history = json.loads(exported.stdout)["advice"]
        check([(a["id"], a["retracted"]) for a in history] == [(1, False), (2, True)], f"the stored advice: {history}")
        # A restart resumes the session.
        s = Server(heed, "--db", db)
        try:
            advice = s.state()["knowledge"]["advice"]
            check([(a["id"], a["sentence"], a["retracted"]) for a in advice] ==
                  [(1, "Start with one yellow block", False), (2, "End with a yellow block", True)],
                  f"the resumed advice: {advice}")
            # The plan is the trainer's, published once it has trained on the resumed advice.
            st = s.state_when(lambda st: st["trainer"]["plan"]["parts"], "a plan after the restart")
            check(st["trainer"]["plan"]["parts"][0] == "plate1", "the resumed plan")
        finally:
            s.stop()

    s = Server(heed, "--assembly", "pyramid")
    try:
        a = s.state()["assembly"]
        check(a["name"] == "pyramid", f"the assembly: {a['name']}")
        names = {p["name"] for p in a["parts"]} | {p["colour"] for p in a["parts"]}
        check(a["examples"] and all(any(n in e.lower() for n in names) for e in a["examples"]),
              f"the examples speak of the pyramid's parts: {a['examples']}")
        check(not any("faceplate" in e or "shaft" in e for e in a["examples"]), "Cranfield's words on the pyramid")
        for e in a["examples"]:
            r = s.line(e)
            check(r["ok"], f"the example {e!r} is understood: {r.get('error')}")
    finally:
        s.stop()


if __name__ == "__main__":
    run(main)
