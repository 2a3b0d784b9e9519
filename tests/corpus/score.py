#!/usr/bin/env python3
"""Scores heed's language understanding on a corpus with the shared judge.

Usage: score.py HEED SET [--need SHARE] [--max-wrong SHARE] [--show]
SET is tests/corpus/dev or tests/corpus/measure: JSON Lines files named after their assembly,
ASSEMBLY.jsonl or ASSEMBLY.BATCH.jsonl (tests/corpus/README.md).
Runs ../shared/language-scoring/score_translate.py on every file, adds the lines up, prints one line
per file and a total, and exits 1 when the share right is below --need or the share accepted with a
wrong meaning is above --max-wrong. The measuring-only set (measure/) is never used for tuning.
"""
import os, re, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
judge = os.path.join(os.path.dirname(root), "shared", "language-scoring", "score_translate.py")
heed, corpus = sys.argv[1], sys.argv[2]
def opt(name, default):
    return float(sys.argv[sys.argv.index(name) + 1]) if name in sys.argv else default
need, max_wrong = opt("--need", 0.0), opt("--max-wrong", 1.0)
if not os.path.exists(judge):
    sys.exit(f"score.py: the judge {judge} is missing (shared/ must lie beside the checkout)")
total = right = wrong = 0
for name in sorted(os.listdir(corpus)):
    if not name.endswith(".jsonl"):
        continue
    assembly = name[:-len(".jsonl")].split(".")[0]
    args = [sys.executable, judge, heed, os.path.join(corpus, name), "--assembly", assembly, "--need", "0", "--max-wrong", "1"]
    if "--show" in sys.argv:
        args.append("--show")
    p = subprocess.run(args, capture_output=True, text=True)
    out = p.stdout.strip().splitlines()
    if p.returncode not in (0, 1) or not out:
        sys.exit(f"score.py: the judge failed on {name}: {p.stderr.strip()}")
    for line in out[:-1]:
        print(line)
    m = re.search(r": (\d+)/(\d+) lines right .*?, (\d+) accepted with a wrong meaning", out[-1])
    if not m:
        sys.exit(f"score.py: cannot read the judge's last line: {out[-1]}")
    right += int(m.group(1)); total += int(m.group(2)); wrong += int(m.group(3))
    print(out[-1])
n = max(total, 1)
print(f"{os.path.basename(corpus.rstrip('/'))}: {right}/{total} lines right ({right / n:.1%}), "
      f"{wrong} accepted with a wrong meaning ({wrong / n:.1%})")
sys.exit(0 if right / n >= need and wrong / n <= max_wrong else 1)
