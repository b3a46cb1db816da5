#!/usr/bin/env python3
"""Usage: check_style.py SOURCE_DIR

The repository's style: C++ formatted by its .clang-format (OMPL's style), and Python lines within the same
120 columns. Code under a third_party/ folder keeps its authors' format. Exits 1 naming each file that is not, 77
(skipped) if clang-format is not installed or the source tree is not a git work tree (it lists the tracked files)."""
import pathlib
import shutil
import subprocess
import sys

COLUMN_LIMIT = 120


def tracked(root, *patterns):
    out = subprocess.run(["git", "-C", root, "ls-files", *patterns], capture_output=True, text=True, check=True)
    return [pathlib.Path(root) / f for f in out.stdout.split() if "third_party/" not in f]


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    root = sys.argv[1]
    clang_format = shutil.which("clang-format-14") or shutil.which("clang-format")
    if clang_format is None:
        print("clang-format is not installed: skipped")
        return 77
    if subprocess.run(["git", "-C", root, "rev-parse", "--is-inside-work-tree"], capture_output=True).returncode != 0:
        print("not a git work tree (a release tarball or git archive?): the tracked files are unknown; skipped")
        return 77
    problems = []
    for f in tracked(root, "*.cpp", "*.h"):
        check = subprocess.run([clang_format, "--style=file", "--dry-run", "--Werror", str(f)],
                               capture_output=True, text=True)
        if check.returncode != 0:
            problems.append(f"{f}: not formatted (clang-format -i --style=file {f})")
    for f in tracked(root, "*.py"):
        for number, line in enumerate(f.read_text(encoding="utf-8").split("\n"), 1):
            if len(line) > COLUMN_LIMIT:
                problems.append(f"{f}:{number}: {len(line)} columns (limit {COLUMN_LIMIT})")
    print("\n".join(problems) or "style: every C++ and Python file conforms")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
