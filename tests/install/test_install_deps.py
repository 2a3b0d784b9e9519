#!/usr/bin/env python3
"""scripts/install-deps' two sets (docs/design.md, "Install sets").

Usage: test_install_deps.py INSTALL_DEPS BUILD_DIR SOURCE_DIR

Checks that the run set (what scripts/run installs) is a subset of the test set (what
scripts/test installs), that the two differ, and that the run set names nothing used only by
the tests. "Used by heed" is defined by what the heed target's build reads and runs, taken from
the Ninja build tree itself, and by the programs heed starts:
  - every file named in the commands that build the heed target (`ninja -t commands src/heed`:
    the compiler and ccache, the interpreter and the dictionaries of the generated lexicon, the
    libraries on the link line), every header those objects included (`ninja -t deps`), and the
    tools that configure and drive the build (cmake, ninja, pkg-config);
  - the programs heed's sources start (find_in_path("gnuplot"), posix_spawnp(..., "dot", ...)).
A run-set package is used if dpkg says one of those files is its own or belongs to a package it
depends on directly (libboost-dev and g++ own little themselves). A program that no package owns
(a pyenv python3 on a developer's PATH) counts as the one of its name in /usr/bin, which is what
a bare Debian system runs.
"""
import os
import re
import shlex
import subprocess
import sys


def fail(message):
    print(f"FAIL: {message}")
    sys.exit(1)


def check(condition, message):
    if not condition:
        fail(message)


def output(*args, cwd=None):
    return subprocess.run(args, cwd=cwd, check=True, capture_output=True, text=True).stdout


def listed(install_deps, purpose):
    names = output(install_deps, "--list", purpose).split()
    check(names, f"install-deps --list {purpose} printed nothing")
    check(len(names) == len(set(names)), f"the {purpose} set names a package twice: {names}")
    return names


def with_links(path):
    """The path and every link it goes through (/usr/bin/c++ -> /etc/alternatives/c++ -> g++)."""
    paths = [path]
    while os.path.islink(path) and len(paths) < 10:
        path = os.path.join(os.path.dirname(path), os.readlink(path))
        paths.append(os.path.normpath(path))
    paths.append(os.path.realpath(paths[0]))
    return paths


def heed_build_files(build_dir):
    """Absolute paths the commands building src/heed name, and the headers its objects read."""
    files, programs, objects = set(), set(), []
    for line in output("ninja", "-C", build_dir, "-t", "commands", "src/heed").splitlines():
        words = [w for w in shlex.split(line) if w not in ("cd", "&&")]
        for i, word in enumerate(words):
            if word == "-o" and i + 1 < len(words) and words[i + 1].endswith(".o"):
                objects.append(words[i + 1])
            if word.startswith("/") and os.path.exists(word):
                files.add(word)
        for word in words[:2]:  # the launcher (ccache) and the program
            if word.startswith("/") and os.access(word, os.X_OK):
                programs.add(word)
    check(objects, "ninja -t commands src/heed named no object file: is this a Ninja build tree?")
    for line in output("ninja", "-C", build_dir, "-t", "deps", *objects).splitlines():
        path = line.strip()
        if path.startswith("/usr/"):
            files.add(path)
    cache = open(os.path.join(build_dir, "CMakeCache.txt"), encoding="utf-8").read()
    for key in ("CMAKE_COMMAND", "CMAKE_MAKE_PROGRAM", "PKG_CONFIG_EXECUTABLE"):
        found = re.search(rf"^{key}:[A-Z]+=(.+)$", cache, re.M)
        check(found, f"{key} is not in {build_dir}/CMakeCache.txt")
        programs.add(found.group(1))
    return files, programs


def started_programs(source_dir):
    """The programs heed's sources start, by name."""
    names = set()
    patterns = (r'find_in_path\("([\w.+-]+)"\)', r'posix_spawnp\([^,]+,\s*"([\w.+-]+)"')
    for root, _, names_here in os.walk(os.path.join(source_dir, "src")):
        for name in names_here:
            if name.endswith((".cpp", ".hpp")):
                text = open(os.path.join(root, name), encoding="utf-8").read()
                for pattern in patterns:
                    names.update(re.findall(pattern, text))
    check(names, "found no program that heed starts (gnuplot, dot): the patterns are out of date")
    return names


def owners(paths):
    """Package of each path dpkg knows (dpkg -S), without the architecture."""
    run = subprocess.run(["dpkg", "-S", *sorted(paths)], capture_output=True, text=True)
    owned = {}
    for line in run.stdout.splitlines():
        if line.startswith("diversion ") or ": " not in line:
            continue
        packages, path = line.split(": ", 1)
        owned[path] = {p.strip().split(":")[0] for p in packages.split(",")}
    return owned


def direct_dependencies(package):
    fields = output("dpkg-query", "-W", "-f=${Depends}, ${Pre-Depends}", package)
    return {re.split(r"[\s:(]", alt.strip())[0] for alt in re.split(r"[,|]", fields) if alt.strip()}


def used_packages(build_dir, source_dir):
    files, programs = heed_build_files(build_dir)
    for name in started_programs(source_dir):
        found = next((os.path.join(d, name) for d in ("/usr/bin", "/bin") if os.path.exists(os.path.join(d, name))), None)
        check(found, f"heed starts {name}, which is not installed")
        programs.add(found)
    paths = set(files)
    for program in programs:
        paths.update(with_links(program))
    owned = owners(paths)
    for program in programs:  # a program no package owns: the one of its name in /usr/bin
        if not any(p in owned for p in with_links(program)):
            stand_in = os.path.join("/usr/bin", os.path.basename(program))
            paths.update(with_links(stand_in))
    owned = owners(paths)
    return set().union(*owned.values())


def main():
    install_deps, build_dir, source_dir = sys.argv[1:4]
    run, test = listed(install_deps, "run"), listed(install_deps, "test")
    check(set(run) <= set(test), f"the run set is not a subset of the test set: {sorted(set(run) - set(test))}")
    check(set(run) != set(test), "the run and test sets are the same: nothing is installed for the tests only")
    used = used_packages(build_dir, source_dir)
    unused = [p for p in run if p not in used and not (direct_dependencies(p) & used)]
    check(not unused, f"the run set names {unused}, but nothing the heed target's build reads or runs, "
                      f"and no program heed starts, comes from them or a package they depend on")
    print(f"run set: {len(run)} packages, each used by the heed target; test set: {len(test)}")


main()
