#!/usr/bin/env python3
"""Merges two blind annotators' labels of one writer's batch into a scored corpus file.

Usage: merge_labels.py HEED ASSEMBLY OUT.jsonl A1.jsonl B1.jsonl [A2.jsonl B2.jsonl ...]

Each pair (A, B) is the same batch labelled by two annotators who never saw each other's work
(tests/corpus/briefs/annotator.md). A line is scored when both agree: the same kind and, for
order, soft and retract, the same pairs once identical parts may be swapped (the shared judge's
own comparison, ../shared/language-scoring/gold.py) and the same target. A line on which they
disagree, or that either calls ambiguous, is kept in the dialogue (it still reaches Heed, so
the context stays as the writer meant it) but marked "skip" with both labels: unscored. Prints
the agreement per batch.
"""
import json, os, subprocess, sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(os.path.dirname(here)))
sys.path.insert(0, os.path.join(os.path.dirname(root), "shared", "language-scoring"))
import gold  # noqa: E402


def agree(a, b):
    if a["kind"] != b["kind"] or a["kind"] == "ambiguous":
        return False
    if a["kind"] == "retract" and a.get("target") != b.get("target"):
        return False
    if a["kind"] in ("order", "soft", "retract"):
        try:
            return gold.same(gold.pairs(a.get("atoms")), gold.pairs(b.get("atoms")))
        except (KeyError, ValueError):
            return False  # an atom naming no part of the assembly
    return True


def merge(pa, pb):
    da = [json.loads(l) for l in open(pa) if l.strip()]
    db = [json.loads(l) for l in open(pb) if l.strip()]
    if [d["dialogue"] for d in da] != [d["dialogue"] for d in db]:
        sys.exit(f"merge_labels.py: {pa} and {pb} hold different dialogues")
    out, kept, total = [], 0, 0
    for x, y in zip(da, db):
        if [r["s"] for r in x["lines"]] != [r["s"] for r in y["lines"]]:
            sys.exit(f"merge_labels.py: dialogue {x['dialogue']} differs between {pa} and {pb}")
        lines = []
        for r, q in zip(x["lines"], y["lines"]):
            total += 1
            line = {"s": r["s"], "typo": bool(r.get("typo")) or bool(q.get("typo")), "label": r["label"]}
            if agree(r["label"], q["label"]):
                kept += 1
            else:
                line["skip"] = "the annotators disagree"
                line["labels"] = [r["label"], q["label"]]
            lines.append(line)
        out.append({"dialogue": x["dialogue"], "writer": x.get("writer"), "persona": x.get("persona"),
                    "lines": lines})
    return out, kept, total


def main():
    heed, assembly, target = sys.argv[1:4]
    files = sys.argv[4:]
    if assembly != "cranfield":
        info = subprocess.run([heed, "info", "--assembly", assembly, "--json"], capture_output=True, check=True)
        gold.use_assembly(json.loads(info.stdout))
    dialogues = []
    for pa, pb in zip(files[0::2], files[1::2]):
        out, kept, total = merge(pa, pb)
        dialogues += out
        print(f"{os.path.basename(pa)} ~ {os.path.basename(pb)}: {kept}/{total} lines agreed")
    with open(target, "w") as fh:
        for d in dialogues:
            fh.write(json.dumps(d, ensure_ascii=False) + "\n")


if __name__ == "__main__":
    main()
