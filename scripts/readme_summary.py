#!/usr/bin/env python3
"""The README's verification summary: the table and the overview plot of the last full run of
the suite, between the README's markers, written by the main job and checked by a test.

usage:
  readme_summary.py update REPORT_DIR README.md   # the block from REPORT_DIR/summary.md; the
                                                  # overview plot copied to docs/img/
  readme_summary.py check BEDSHEAR README.md      # fails when the block's cases (names and
                                                  # titles, in order) differ from
                                                  # `BEDSHEAR verify --list`
"""
import difflib
import os
import shutil
import subprocess
import sys

BEGIN = "<!-- verification-summary:begin (written by scripts/main.sh; do not edit) -->"
END = "<!-- verification-summary:end -->"
IMAGE = "docs/img/verification_overview.png"


def split_block(text):
    if BEGIN not in text or END not in text:
        sys.exit(f"readme_summary: the README has no block between\n  {BEGIN}\n  {END}")
    head, rest = text.split(BEGIN, 1)
    block, tail = rest.split(END, 1)
    return head, block, tail


def update(report_dir, readme):
    with open(os.path.join(report_dir, "summary.md")) as f:
        table = f.read()
    root = os.path.dirname(os.path.abspath(readme))
    os.makedirs(os.path.join(root, os.path.dirname(IMAGE)), exist_ok=True)
    shutil.copyfile(os.path.join(report_dir, "plots", "overview.png"), os.path.join(root, IMAGE))
    with open(readme) as f:
        head, _, tail = split_block(f.read())
    block = ("\n" + table + "\n![Worst error / tolerance of every verification case against its "
             f"wall time]({IMAGE})\n")
    with open(readme, "w") as f:
        f.write(head + BEGIN + block + END + tail)
    print(f"readme_summary: {readme} updated from {report_dir}")


def block_cases(block):
    cases = []
    for line in block.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) >= 2 and cells[0].startswith("`") and cells[0].endswith("`"):
            cases.append(f"{cells[0].strip('`')} {cells[1]}")
    return cases


def check(bedshear, readme):
    out = subprocess.run([bedshear, "verify", "--list"], check=True, capture_output=True,
                         text=True).stdout
    listed = [" ".join(line.split(None, 1)) for line in out.splitlines() if line.strip()]
    with open(readme) as f:
        _, block, _ = split_block(f.read())
    shown = block_cases(block)
    if shown == listed:
        print(f"readme_summary: the README's table lists the suite's {len(listed)} cases")
        return 0
    print("readme_summary: the README's verification table differs from `bedshear verify "
          "--list`; run scripts/main.sh (the full suite) to regenerate it:")
    sys.stdout.writelines(difflib.unified_diff([c + "\n" for c in shown],
                                               [c + "\n" for c in listed],
                                               "README.md", "bedshear verify --list"))
    return 1


if __name__ == "__main__":
    if len(sys.argv) != 4 or sys.argv[1] not in ("update", "check"):
        sys.exit(__doc__)
    if sys.argv[1] == "update":
        update(sys.argv[2], sys.argv[3])
    else:
        sys.exit(check(sys.argv[2], sys.argv[3]))
