#!/usr/bin/python3
"""Reproduce the paper's section 6 studies and write docs/reproduction/REPORT.md.

    /usr/bin/python3 tools/reproduce.py --binary build/lcmsph [--jobs 2] [--only NAME ...] [--runs-only]

Finished runs are cached in runs/reproduction/ (see tools/reproduction/runner.py): a second call
resumes where the first stopped and only regenerates the figures and the report.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, HERE)

from reproduction import runner, studies  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--binary", default=os.path.join(ROOT, "build", "lcmsph"))
    parser.add_argument("--runs", default=os.path.join(ROOT, "runs", "reproduction"))
    parser.add_argument("--out", default=os.path.join(ROOT, "docs", "reproduction"))
    parser.add_argument("--jobs", type=int, default=2, help="runs at a time (one thread each)")
    parser.add_argument("--only", nargs="*", help="study names to run (default: all)")
    parser.add_argument("--runs-only", action="store_true", help="run the studies, do not write the report")
    args = parser.parse_args()
    if not os.access(args.binary, os.X_OK):
        sys.exit(f"reproduce: error: no lcmsph binary at {args.binary} (build first, or give --binary)")
    selected = studies.STUDIES if not args.only else [studies.by_name(n) for n in args.only]
    # STUDIES lists the longest runs first, so that the pool is not left waiting on one at the end.
    dirs = runner.run_all(selected, os.path.abspath(args.binary), ROOT, args.runs, args.jobs)
    failed = [name for name, d in dirs.items() if d is None]
    if args.runs_only:
        return 1 if failed else 0
    from reproduction import report  # noqa: E402  (matplotlib only needed here)
    report.write_report(studies.STUDIES, args.runs, args.out)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
