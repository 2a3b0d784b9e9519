#!/usr/bin/env python3
"""Builds tests/corpus/broad/{dev,measure}/ASSEMBLY.jsonl from the annotators' label files.

Usage: build_broad.py HEED LABELS_DIR. For every writer of briefs/writers.tsv whose batch has
both labels (LABELS_DIR/Wnn.a.jsonl and Wnn.b.jsonl), merges them (merge_labels.py) into the
file of its assembly in the set the table gives it. Writers without both labels are left out
and named.
"""
import os, subprocess, sys
from collections import defaultdict

here = os.path.dirname(os.path.abspath(__file__))
corpus = os.path.dirname(here)
heed, labels = sys.argv[1:3]
batches = defaultdict(list)
for row in open(os.path.join(corpus, "briefs", "writers.tsv")).read().splitlines()[1:]:
    writer, assembly, persona, split = row.split("\t")
    a, b = (os.path.join(labels, f"{writer}.{x}.jsonl") for x in "ab")
    if os.path.exists(a) and os.path.exists(b):
        batches[(split, assembly)] += [a, b]
    else:
        print(f"{writer} ({assembly}): not labelled twice yet, left out")
for (split, assembly), files in sorted(batches.items()):
    out = os.path.join(corpus, "broad", split, f"{assembly}.jsonl")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    subprocess.run([sys.executable, os.path.join(here, "merge_labels.py"), heed, assembly, out, *files], check=True)
