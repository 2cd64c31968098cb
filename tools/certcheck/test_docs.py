#!/usr/bin/env python3
"""certcheck_docs: the examples of tools/certcheck/README.md and of README.md's
"Checking a robust answer yourself" run as shown. A command is followed by a
`# -> ` line with the first line it prints (a FAILED line: exit code 1).
Usage: test_docs.py DEXROT REPO_ROOT SCRATCH_DIR"""
import os
import re
import shutil
import subprocess
import sys


def blocks(text):
    return re.findall(r"```sh\n(.*?)```", text, re.S)


def main():
    dexrot, root, scratch = sys.argv[1:4]
    shutil.rmtree(scratch, ignore_errors=True)
    os.makedirs(os.path.join(scratch, "build", "release", "tools"))
    os.symlink(os.path.abspath(dexrot), os.path.join(scratch, "build", "release", "tools", "dexrot"))
    for d in ("tools", "corpus"):
        os.symlink(os.path.join(os.path.abspath(root), d), os.path.join(scratch, d))
    readme = open(os.path.join(root, "README.md")).read()
    section = readme.split("## Checking a robust answer yourself", 1)[1].split("\n## ", 1)[0]
    docs = blocks(open(os.path.join(root, "tools", "certcheck", "README.md")).read()) + blocks(section)
    bad = ran = 0
    for block in docs:
        lines = block.splitlines()
        for n, line in enumerate(lines):
            if not line.strip() or line.startswith("#"):
                continue
            want = lines[n + 1][len("# -> "):] if n + 1 < len(lines) and lines[n + 1].startswith("# -> ") else None
            r = subprocess.run(["bash", "-c", line], cwd=scratch, capture_output=True, text=True,
                               env=dict(os.environ, PYTHONDONTWRITEBYTECODE="1"))
            ran += 1
            code = 1 if want and want.startswith("certcheck: FAILED") else 0
            first = r.stdout.splitlines()[0] if r.stdout else ""
            if r.returncode != code or (want is not None and first != want):
                print("FAIL: %s\n  exit %d (want %d)\n  got:  %s\n  want: %s\n%s" % (line, r.returncode, code, first, want,
                                                                                    r.stderr))
                bad += 1
    print("%d documented commands run, %d differ from the page" % (ran, bad))
    return 1 if bad or ran < 6 else 0


if __name__ == "__main__":
    sys.exit(main())
