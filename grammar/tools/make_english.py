#!/usr/bin/env python3
"""Writes the English lexicon of the Constraint Translator (grammar/english.hpp) as C++ source.

Usage: make_english.py WORDNET_DIR HUNSPELL_DIC OUTPUT.cpp

From WordNet (Debian's wordnet-base): every one-word lemma with its parts of speech, whether it
is common (tagged at least once in WordNet's sense-tagged corpus), whether it names a colour
(a hyponym of WordNet's first sense of "color"), whether a noun can name a thing (a sense in
the lexicographer files of artifacts, objects, substances and the like, THING_FILES), and the irregular forms of the four *.exc
lists. From Hunspell's en_US dictionary (hunspell-en-us): the lower-case words WordNet lacks
(function words, interjections, slang such as "hey", "gonna", "whatever"), as known English
words without a part of speech. The output is sorted string blobs with offset arrays, looked up by
binary search: nothing is read or built when Heed starts.
"""
import os, re, sys

NOUN, VERB, ADJ, ADV, COLOUR, COMMON, OTHER, THING = 1, 2, 4, 8, 16, 32, 64, 128
# WordNet's lexicographer files of nouns that name something one could hold, fit or pack: an
# animal (05), an artifact (06), a body part (08), a communication, which may be printed
# ("leaflet", "booklet", "instructions": 10), food (13), a natural object (17), a plant (20), a
# possession such as a coin (21), a shape (25), a substance (27). A noun with no sense in these
# ("customer", "foreman": noun.person; "concern", "audit") can be no part of an assembly.
THING_FILES = {"05", "06", "08", "10", "13", "17", "20", "21", "25", "27"}
POS = {"noun": NOUN, "verb": VERB, "adj": ADJ, "adv": ADV}
WORD = re.compile(r"^[a-z][a-z'-]*[a-z]$|^[a-z]$")


def read_index(wn, pos, flags, offsets_of):
    for line in open(os.path.join(wn, "index." + pos), encoding="latin-1"):
        if line.startswith(" "):
            continue
        f = line.split()
        lemma, p_cnt = f[0], int(f[3])
        sense_cnt, tagsense = int(f[4 + p_cnt]), int(f[5 + p_cnt])
        offsets_of[(pos, lemma)] = f[6 + p_cnt:6 + p_cnt + sense_cnt]
        if not WORD.match(lemma):
            continue
        flags[lemma] = flags.get(lemma, 0) | POS[pos] | (COMMON if tagsense > 0 else 0)


def colour_words(wn, offsets_of):
    """Lemmas of every synset below the first noun sense of "color" (red, magenta, grey, navy...)."""
    data = {}
    with open(os.path.join(wn, "data.noun"), encoding="latin-1") as fh:
        for line in fh:
            if line.startswith(" "):
                continue
            head, _, _ = line.partition(" | ")
            f = head.split()
            w_cnt = int(f[3], 16)
            words = [f[4 + 2 * i] for i in range(w_cnt)]
            p = 4 + 2 * w_cnt
            p_cnt = int(f[p])
            ptrs = [(f[p + 1 + 4 * i], f[p + 2 + 4 * i], f[p + 3 + 4 * i]) for i in range(p_cnt)]
            data[f[0]] = (words, [off for sym, off, pos in ptrs if sym in ("~", "~i") and pos == "n"])
    todo, seen, out = [offsets_of[("noun", "color")][0]], set(), set()
    while todo:
        off = todo.pop()
        if off in seen or off not in data:
            continue
        seen.add(off)
        words, below = data[off]
        out |= {w.lower() for w in words if WORD.match(w.lower())}
        todo += below
    return out


def thing_nouns(wn, offsets_of):
    """Noun lemmas with at least one sense in THING_FILES."""
    lexfile = {}
    with open(os.path.join(wn, "data.noun"), encoding="latin-1") as fh:
        for line in fh:
            if not line.startswith(" "):
                f = line.split(" ", 2)
                lexfile[f[0]] = f[1]
    return {lemma for (pos, lemma), offs in offsets_of.items()
            if pos == "noun" and any(lexfile.get(o) in THING_FILES for o in offs)}


def exceptions(wn):
    out = {}
    for pos in POS:
        for line in open(os.path.join(wn, pos + ".exc"), encoding="latin-1"):
            f = line.split()
            if len(f) >= 2 and WORD.match(f[0]) and WORD.match(f[1]):
                out.setdefault((f[0], pos), f[1])
    return out


def hunspell_words(dic):
    out = set()
    with open(dic, encoding="utf-8", errors="replace") as fh:
        next(fh)  # the word count
        for line in fh:
            w = line.split("/", 1)[0].strip()
            if WORD.match(w):  # lower case only: names and acronyms are not ordinary words
                out.add(w)
    return out


def cpp_blob(words):
    """One string literal of the words, each followed by a newline, split into lines of source."""
    lines, cur = [], ""
    for w in words:
        cur += w + "\\n"
        if len(cur) > 100:
            lines.append(f'    "{cur}"\n')
            cur = ""
    if cur:
        lines.append(f'    "{cur}"\n')
    return "".join(lines) or '    ""\n'


def cpp_numbers(values):
    out = []
    for i in range(0, len(values), 16):
        out.append("    " + ", ".join(str(v) for v in values[i:i + 16]) + ",\n")
    return "".join(out)


def offsets(words):
    out, at = [], 0
    for w in words:
        out.append(at)
        at += len(w) + 1
    return out + [at]


def main():
    wn, dic, output = sys.argv[1:4]
    flags, offsets_of = {}, {}
    for pos in POS:
        read_index(wn, pos, flags, offsets_of)
    for w in colour_words(wn, offsets_of):
        if w in flags:
            flags[w] |= COLOUR
    for w in thing_nouns(wn, offsets_of):
        if w in flags:
            flags[w] |= THING
    for w in hunspell_words(dic):
        if w not in flags:
            flags[w] = OTHER | COMMON
    words = sorted(flags)
    exc = sorted(exceptions(wn).items())
    forms = [w for (w, p), b in exc]
    bases = [b for (w, p), b in exc]
    text = ("// Generated by grammar/tools/make_english.py from WordNet and Hunspell en_US. Do not edit.\n"
            "// Plain arrays and one string literal each, so that it compiles in a second.\n"
            "#include \"english.hpp\"\n\n"
            "namespace heed::grammar::english::detail {\n\n"
            f"const std::size_t kWordCount = {len(words)};\n"
            f"const char kWords[] =\n{cpp_blob(words)};\n"
            f"const std::uint32_t kWordOffsets[] = {{\n{cpp_numbers(offsets(words))}}};\n"
            f"const std::uint8_t kWordFlags[] = {{\n{cpp_numbers([flags[w] for w in words])}}};\n\n"
            f"const std::size_t kIrregularCount = {len(exc)};\n"
            f"const char kForms[] =\n{cpp_blob(forms)};\n"
            f"const std::uint32_t kFormOffsets[] = {{\n{cpp_numbers(offsets(forms))}}};\n"
            f"const char kBases[] =\n{cpp_blob(bases)};\n"
            f"const std::uint32_t kBaseOffsets[] = {{\n{cpp_numbers(offsets(bases))}}};\n"
            f"const std::uint8_t kFormPos[] = {{\n{cpp_numbers([POS[p] for (w, p), b in exc])}}};\n\n"
            "}  // namespace heed::grammar::english::detail\n")
    tmp = output + ".tmp"
    with open(tmp, "w") as fh:
        fh.write(text)
    os.replace(tmp, output)


if __name__ == "__main__":
    main()
