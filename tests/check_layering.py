#!/usr/bin/env python3
"""Usage: check_layering.py SOURCE_DIR

The architecture's two rules, on every #include "..." (the file system, not git: it runs on a release tarball):
  - the library (include/ompl_ext/, ompl_ext/) includes only the library: each quoted include resolves to a file
    under include/ or ompl_ext/ (beside the including file, or from include/ or the source root);
  - reference/ includes no validity checker or motion validator of the library (no include naming one), so that
    its re-checks share no code with what they re-check. Only direct includes are checked.
Exits 1 naming each include that breaks a rule."""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)
VALIDATOR = re.compile(r"(ValidityChecker|MotionValidator)\.h$")


def sources(folder):
    return sorted(p for p in folder.rglob("*") if p.suffix in (".h", ".cpp"))


def includes(path):
    return INCLUDE.findall(path.read_text(encoding="utf-8"))


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = pathlib.Path(sys.argv[1]).resolve()
    library = [root / "include" / "ompl_ext", root / "ompl_ext"]
    problems = []
    for folder in library:
        for path in sources(folder):
            for name in includes(path):
                candidates = [(path.parent / name).resolve(), (root / "include" / name).resolve(),
                              (root / name).resolve()]
                if not any(c.is_file() and any(c.is_relative_to(top) for top in library) for c in candidates):
                    problems.append(f"{path.relative_to(root)}: #include \"{name}\" is not part of the library")
    for path in sources(root / "reference"):
        for name in includes(path):
            if name.startswith("ompl_ext/") and VALIDATOR.search(name):
                problems.append(f"{path.relative_to(root)}: #include \"{name}\": reference/ includes no validator "
                                "of the library")
    print("\n".join(problems) or "layering: the library includes only itself; reference/ includes no validator")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
