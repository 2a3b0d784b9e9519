#!/usr/bin/env python3
"""Man pages and bash completion for heed, made at build time from its own --help.

    from_help.py man HEED OUTDIR INCLUDES VERSION   heed.1.gz and heed-SUBCOMMAND.1.gz
    from_help.py completion HEED OUTFILE            the bash completion script
    from_help.py gzip IN OUT                        IN compressed as Debian ships man pages

Both read what `heed --help` and `heed SUBCOMMAND --help` print (the CLI11 definitions in
src/cli), so that neither can drift from the options (docs/design.md, "Install"). The man
pages are help2man's, with the hand-written sections of INCLUDES/heed[-SUBCOMMAND].h2m
(examples, files); a subcommand without one stops the build.
"""
import gzip
import os
import re
import subprocess
import sys


def help_text(heed, *args):
    return subprocess.run([heed, *args, "--help"], check=True, capture_output=True, text=True).stdout


def section(text, title):
    """The lines of one section of a CLI11 help ("Options:", "Subcommands:"), unindented."""
    lines, inside = [], False
    for line in text.splitlines():
        if line == title:
            inside = True
        elif inside and line and not line.startswith(" "):
            break
        elif inside and line:
            lines.append(line)
    return lines


def subcommands(heed):
    """[(name, description)] in the order of `heed --help`."""
    out = []
    for line in section(help_text(heed), "Subcommands:"):
        name, description = line.split(None, 1)
        out.append((name, description.strip()))
    if not out:
        sys.exit("from_help.py: `heed --help` lists no subcommands")
    return out


def options(text):
    """{option name: takes a value} for every option of one --help ("-a", "--assembly", ...)."""
    out = {}
    for line in section(text, "Options:"):
        m = re.match(r"  (-[^ ]+)( [A-Z]+)?", line)
        if m:
            for name in m.group(1).split(","):
                out[name] = m.group(2) is not None
    return out


def source_date():
    """SOURCE_DATE_EPOCH, or the time of the checkout's commit: the date of the pages, the
    same in every build of a commit (None outside git: help2man then takes today)."""
    if "SOURCE_DATE_EPOCH" in os.environ:
        return os.environ["SOURCE_DATE_EPOCH"]
    git = subprocess.run(["git", "-C", os.path.dirname(os.path.abspath(__file__)), "log", "-1", "--format=%ct"],
                         capture_output=True, text=True)
    return git.stdout.strip() if git.returncode == 0 and git.stdout.strip().isdigit() else None


def man(heed, outdir, includes, version):
    env = dict(os.environ)
    date = source_date()
    if date is not None:
        env["SOURCE_DATE_EPOCH"] = date
    pages = [("heed", None, "teach a cobot an assembly sequence with plain-English advice")]
    pages += [(f"heed-{name}", name, description[0].lower() + description[1:]) for name, description in subcommands(heed)]
    for page, sub, name in pages:
        include = os.path.join(includes, page + ".h2m")
        if not os.path.exists(include):
            sys.exit(f"from_help.py: {include} is missing: every subcommand's man page has examples and files")
        program = heed if sub is None else f"{heed} {sub}"
        roff = subprocess.run(["help2man", "--no-info", "--no-discard-stderr", f"--version-string={version}",
                               f"--name={name}", f"--include={include}", program],
                              check=True, capture_output=True, text=True, env=env).stdout
        if sub is not None:
            # The page's own name, for man heed-serve and whatis.
            roff = roff.replace('.TH HEED "1"', f'.TH HEED\\-{sub.upper()} "1"', 1)
            roff = roff.replace(f"heed {sub} \\- ", f"heed\\-{sub} \\- ", 1)
        write_gzip(roff, os.path.join(outdir, page + ".1.gz"))


def write_gzip(text, path):
    """`text` gzipped reproducibly (no name, no time stamp)."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as f:
        f.write(gzip.compress(text.encode(), compresslevel=9, mtime=0))


def completion(heed, outfile):
    top = help_text(heed)
    subs = [name for name, _ in subcommands(heed)]
    table = {"": options(top)}
    for sub in subs:
        table[sub] = options(help_text(heed, sub))
    m = re.search(r"A built-in assembly \(([^)]*)\)", top)
    methods = re.search(r"--methods TEXT=([a-z,-]+)", help_text(heed, "experiment"))
    if not m or not methods:
        sys.exit("from_help.py: the built-in assemblies or the methods are no longer in --help")
    assemblies = m.group(1).replace(",", " ").split()
    lines = []
    for sub, opts in table.items():
        flags = " ".join(sorted(o for o, v in opts.items() if not v))
        valued = " ".join(sorted(o for o, v in opts.items() if v))
        lines.append(f'    "{sub}") flags="{flags}"; valued="{valued}" ;;')
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "heed.bash.in")) as f:
        script = f.read()
    script = (script.replace("@SUBCOMMANDS@", " ".join(subs))
                    .replace("@ASSEMBLIES@", " ".join(assemblies))
                    .replace("@METHODS@", methods.group(1).replace(",", " "))
                    .replace("@OPTIONS@", "\n".join(lines)))
    with open(outfile, "w") as f:
        f.write(script)


if __name__ == "__main__":
    if len(sys.argv) == 6 and sys.argv[1] == "man":
        man(*sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "completion":
        completion(*sys.argv[2:])
    elif len(sys.argv) == 4 and sys.argv[1] == "gzip":
        with open(sys.argv[2]) as f:
            write_gzip(f.read(), sys.argv[3])
    else:
        sys.exit(__doc__)
