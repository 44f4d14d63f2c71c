#!/usr/bin/env python3
"""Checks the CLI's JSON against the schemas in docs/schema (python3-jsonschema).

- every design document in tests/app/designs and every one `vfd demo` writes is
  valid against design.schema.json;
- every report `vfd design` and `vfd demo` write is valid against
  report.schema.json;
- every bad document in tests/data/bad/designs is rejected by the schema too,
  except those marked "run" in expected.tsv (only a run can tell), which the
  schema must accept (so the marks stay honest).
"""
import argparse
import json
import pathlib
import shutil
import subprocess
import sys

import jsonschema


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vfd", required=True)
    ap.add_argument("--source", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--demo", help="a gallery `vfd demo` wrote (the suite's fixture); "
                    "without it the demo runs here")
    args = ap.parse_args()
    src = pathlib.Path(args.source)
    work = pathlib.Path(args.work)
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)

    design_schema = jsonschema.Draft202012Validator(load(src / "docs/schema/design.schema.json"))
    report_schema = jsonschema.Draft202012Validator(load(src / "docs/schema/report.schema.json"))
    failures = []
    counts = {"designs": 0, "reports": 0, "bad": 0}

    def check(validator, path, what):
        errors = sorted(validator.iter_errors(load(path)), key=lambda e: list(e.path))
        for e in errors[:3]:
            failures.append(f"{path}: not a valid {what}: {'/'.join(map(str, e.path))}: {e.message}")
        counts[what + "s"] += 1

    def vfd(*cmd):
        r = subprocess.run([args.vfd, *cmd, "--quiet"], capture_output=True, text=True)
        if r.returncode != 0:
            failures.append(f"vfd {' '.join(cmd)}: exit {r.returncode}: {r.stderr.strip()}")

    for doc in sorted((src / "tests/app/designs").glob("*.json")):
        check(design_schema, doc, "design")
        report = work / (doc.stem + "_report.json")
        vfd("design", str(doc), "--report", str(report))
        if report.exists():
            check(report_schema, report, "report")

    if args.demo:
        demo = pathlib.Path(args.demo)
    else:
        demo = work / "demo"
        vfd("demo", "-o", str(demo))
    for path in sorted(demo.rglob("*.json")):
        if "report" in path.name:
            check(report_schema, path, "report")
        elif "design" in path.name:
            check(design_schema, path, "design")
    if not any(demo.rglob("*report*.json")):
        failures.append(f"{demo}: vfd demo wrote no report")

    bad = src / "tests/data/bad/designs"
    for line in (bad / "expected.tsv").read_text(encoding="utf-8").splitlines():
        if not line or line.startswith("#"):
            continue
        cols = line.split("\t")
        name, run_only = cols[0], len(cols) > 2 and cols[2] == "run"
        try:
            doc = load(bad / name)
            valid = design_schema.is_valid(doc)
        except (ValueError, UnicodeDecodeError):
            valid = False  # not even JSON
        counts["bad"] += 1
        if run_only and not valid:
            failures.append(f"{name}: marked 'run' in expected.tsv but the schema rejects it")
        if not run_only and valid:
            failures.append(f"{name}: the schema accepts it but vfd rejects it")

    for f in failures:
        print("FAIL:", f)
    print(f"checked {counts['designs']} design documents, {counts['reports']} reports, "
          f"{counts['bad']} bad documents: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
