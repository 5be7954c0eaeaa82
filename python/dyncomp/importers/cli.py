"""``dyncomp import jeod-csv FILE [FILE ...] --scenario RUN_X --out OUT.parquet``."""

from __future__ import annotations

import argparse
import sys

from dyncomp import DyncompInputError
from dyncomp.importers.jeod import import_jeod_csv, merge_logs
from dyncomp.logio import write_log


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="dyncomp import", description="Import other tools' logs.")
    sub = p.add_subparsers(dest="format", required=True)
    j = sub.add_parser("jeod-csv", help="JEOD/Trick SIM_dyncomp ASCII log(s)")
    j.add_argument("files", nargs="+", metavar="FILE", help="one or more logs of one run")
    j.add_argument("--scenario", required=True, help="scenario id, e.g. RUN_3B")
    j.add_argument("--kind", choices=("state", "earth_rnp", "aero"), default=None)
    j.add_argument("--out", required=True, help="output log (.parquet or .csv)")
    return p


def main_import(argv: list[str]) -> int:
    """Exit 0 on success, 2 on bad input or usage (message on stderr)."""
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    try:
        logs = [import_jeod_csv(f, args.scenario, args.kind) for f in args.files]
        log = logs[0]
        for other in logs[1:]:
            log = merge_logs(log, other)
        write_log(log, args.out)
    except DyncompInputError as e:
        print(f"dyncomp import: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        from dyncomp.cli import os_error_line

        print(f"dyncomp import: error: {os_error_line(e, args.out)}", file=sys.stderr)
        return 2
    print(f"wrote {args.out}: {len(log)} rows, {len(log.columns)} columns")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main_import(sys.argv[1:]))
