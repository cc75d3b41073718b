#!/usr/bin/env python3
"""The source tree's structure rules (issue #15), read from the files.

    check_structure.py SOURCE_DIR layering    # what each src/ folder may include
    check_structure.py SOURCE_DIR length      # no source file over 600 lines
    check_structure.py --self-test            # both checks catch what they must

Layering: a file under src/<folder> may include project headers of <folder>
itself and of the folders ALLOWED names for it, nothing else; the table is
acyclic (checked), so the libraries stack as app -> (io) -> model ->
(scene, solve, muscle, fem, contact, rigid, embed, render) -> util. A new
folder needs its line here (and in the README's Layout).

Length: no .cpp/.hpp under src/, tests/ or tools/ is over 600 lines, except
the files LONG_EXCEPTIONS names, each with the issue that splits it. An
exception that has come under the limit fails too, so the list only shrinks.
"""

import pathlib
import re
import sys
import tempfile

ALLOWED = {
    "util": set(),
    "fem": {"util"},
    "muscle": {"fem", "util"},
    "rigid": {"util"},
    "contact": {"fem", "util"},
    "embed": {"fem", "util"},
    # myofem cage: a muscle surface's C3D20 cage, its deck, scene text and report
    "cage": {"embed", "fem", "contact", "muscle", "util"},
    "render": {"util"},
    # numerics only: names no muscle, tendon or scene
    "solve": {"fem", "util"},
    # TOML into typed settings, nothing else (no solve/, no model/)
    "scene": {"fem", "muscle", "contact", "embed", "cage", "util"},
    # how a scene becomes the system the solvers run
    "model": {"scene", "solve", "fem", "muscle", "contact", "rigid", "embed", "util"},
    "io": {"model", "solve", "fem", "util"},
    "app": {"io", "model", "scene", "solve", "render", "embed", "cage", "fem", "muscle", "contact", "rigid", "util"},
}

MAX_LINES = 600

# file -> the issue whose work splits it; remove a line when its file is split
# (empty since #15 split cvode_integrator.cpp and #20 renderer.cpp)
LONG_EXCEPTIONS = {}

INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.MULTILINE)


def check_acyclic(table):
    state = {}

    def visit(folder, path):
        if state.get(folder) == "done":
            return
        if state.get(folder) == "open":
            raise SystemExit("layering table has a cycle: " + " -> ".join(path + [folder]))
        state[folder] = "open"
        for dependency in sorted(table[folder]):
            if dependency not in table:
                raise SystemExit(f"layering table: {folder} names unknown folder {dependency}")
            visit(dependency, path + [folder])
        state[folder] = "done"

    for folder in table:
        visit(folder, [])


def layering_violations(root, table=ALLOWED):
    check_acyclic(table)
    problems = []
    src = root / "src"
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        name = folder.name
        if name not in table:
            problems.append(f"src/{name}/: no layering rule (add it to ALLOWED in {pathlib.Path(__file__).name} "
                            "and to the README's Layout)")
            continue
        for path in sorted(folder.rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h", ".cc"):
                continue
            for header in INCLUDE.findall(path.read_text(errors="replace")):
                top = header.split("/")[0] if "/" in header else None
                if top is None or not (src / top).is_dir() or top == name:
                    continue  # a local or third-party header, or the folder's own
                if top not in table[name]:
                    problems.append(f"{path.relative_to(root)}: includes \"{header}\"; src/{name} may include only "
                                    + ", ".join(sorted(table[name] | {name})))
    return problems


def length_violations(root, exceptions=LONG_EXCEPTIONS, limit=MAX_LINES):
    problems = []
    seen = set()
    for top in ("src", "tests", "tools"):
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in (".cpp", ".hpp", ".h", ".cc") or not path.is_file():
                continue
            relative = path.relative_to(root).as_posix()
            lines = path.read_text(errors="replace").count("\n")
            if relative in exceptions:
                seen.add(relative)
                if lines <= limit:
                    problems.append(f"{relative}: {lines} lines, within the limit now: remove it from LONG_EXCEPTIONS")
            elif lines > limit:
                problems.append(f"{relative}: {lines} lines, over {limit} (split it: one concept per file)")
    for relative in sorted(set(exceptions) - seen):
        problems.append(f"{relative}: listed in LONG_EXCEPTIONS but gone: remove it")
    return problems


def self_test():
    """Each check fails on a tree that breaks its rule, passes on one that keeps it."""
    with tempfile.TemporaryDirectory() as directory:
        root = pathlib.Path(directory)
        for folder in ("solve", "scene", "util"):
            (root / "src" / folder).mkdir(parents=True)
        (root / "tests").mkdir()
        (root / "tools").mkdir()
        table = {"util": set(), "solve": {"util"}, "scene": {"util"}}
        (root / "src/solve/a.hpp").write_text('#include "util/x.hpp"\n#include "solve/b.hpp"\n#include <vector>\n')
        assert layering_violations(root, table) == [], "a clean tree passes"
        (root / "src/solve/b.cpp").write_text('#include "solve/b.hpp"\n#include "scene/scene.hpp"\n')
        found = layering_violations(root, table)
        assert len(found) == 1 and "src/solve/b.cpp" in found[0], found
        (root / "src/solve/b.cpp").write_text('#include "solve/b.hpp"\n')
        (root / "src/model").mkdir()
        assert any("no layering rule" in p for p in layering_violations(root, table))
        (root / "src/model").rmdir()
        try:
            layering_violations(root, {"util": {"solve"}, "solve": {"util"}, "scene": set()})
            raise AssertionError("a cycle must be refused")
        except SystemExit as e:
            assert "cycle" in str(e)

        (root / "src/util/long.cpp").write_text("x\n" * 601)
        found = length_violations(root, {})
        assert len(found) == 1 and "601 lines" in found[0], found
        assert length_violations(root, {"src/util/long.cpp": "#0"}) == []
        (root / "src/util/long.cpp").write_text("x\n" * 600)
        assert length_violations(root, {}) == []
        assert "remove it from LONG_EXCEPTIONS" in length_violations(root, {"src/util/long.cpp": "#0"})[0]
        assert "gone" in length_violations(root, {"src/util/gone.cpp": "#0"})[0]
    print("self-test passed")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    if len(argv) != 3 or argv[2] not in ("layering", "length"):
        sys.exit(__doc__)
    root = pathlib.Path(argv[1])
    problems = layering_violations(root) if argv[2] == "layering" else length_violations(root)
    for problem in problems:
        print(problem)
    if not problems:
        print(f"{argv[2]}: ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
