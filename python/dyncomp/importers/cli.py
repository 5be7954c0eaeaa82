"""``dyncomp import FORMAT ...``: other tools' logs -> federate logs.

* ``jeod-csv FILE [FILE ...] --scenario RUN_X --out OUT``: JEOD SIM_dyncomp ASCII logs;
* ``ccsds FILE [FILE2] --scenario RUN_X --out OUT``: CCSDS OEM and/or AEM, KVN or XML;
* ``trick FILE --scenario RUN_X (--preset jeod | --map MAP.toml) --out OUT``: Trick binary
  ``.trk``, ASCII CSV or HDF5;
* ``csv FILE --map MAP.toml --out OUT``: any CSV or Parquet table through a map.

Exit 0 on success, 2 on bad input or usage (one line on stderr naming file, line and field).
"""

from __future__ import annotations

import argparse
import sys

from dyncomp import DyncompInputError
from dyncomp.logio import FederateLog, write_log


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="dyncomp import", description="Import other tools' logs.")
    sub = p.add_subparsers(dest="format", required=True)
    j = sub.add_parser("jeod-csv", help="JEOD/Trick SIM_dyncomp ASCII log(s)")
    j.add_argument("files", nargs="+", metavar="FILE", help="one or more logs of one run")
    j.add_argument("--scenario", required=True, help="scenario id, e.g. RUN_3B")
    j.add_argument("--kind", choices=("state", "earth_rnp", "aero"), default=None)
    j.add_argument("--out", required=True, help="output log (.parquet or .csv)")
    c = sub.add_parser("ccsds", help="CCSDS OEM and/or AEM (KVN or XML) of one run")
    c.add_argument("files", nargs="+", metavar="FILE", help="an OEM and/or an AEM")
    c.add_argument("--scenario", required=True, help="scenario id, e.g. RUN_2")
    c.add_argument("--federate", help="federate name (default: the file's ORIGINATOR)")
    c.add_argument("--out", required=True, help="output log (.parquet or .csv)")
    t = sub.add_parser("trick", help="Trick data recording (.trk binary, ASCII CSV, HDF5)")
    t.add_argument("file", metavar="FILE")
    t.add_argument("--scenario", required=True, help="scenario id, e.g. RUN_3B")
    g = t.add_mutually_exclusive_group(required=True)
    g.add_argument("--preset", choices=("jeod",), help="variable names of JEOD's SIM_dyncomp")
    g.add_argument("--map", help="map TOML ([time], [columns], [attitude])")
    t.add_argument("--federate", help="federate name (default: the preset's or the map's)")
    t.add_argument("--out", required=True, help="output log (.parquet or .csv)")
    m = sub.add_parser("csv", help="any CSV or Parquet table through a map TOML")
    m.add_argument("file", metavar="FILE")
    m.add_argument("--map", required=True, help="map TOML (scenario, federate, [time], ...)")
    m.add_argument("--out", required=True, help="output log (.parquet or .csv)")
    return p


def _run(args: argparse.Namespace) -> FederateLog:
    if args.format == "jeod-csv":
        from dyncomp.importers.jeod import import_jeod_csv, merge_logs

        logs = [import_jeod_csv(f, args.scenario, args.kind) for f in args.files]
        log = logs[0]
        for other in logs[1:]:
            log = merge_logs(log, other)
        return log
    if args.format == "ccsds":
        from dyncomp.importers.ccsds import import_ccsds

        if len(args.files) > 2:
            raise DyncompInputError("dyncomp import ccsds: give one OEM and/or one AEM")
        return import_ccsds(args.files, args.scenario, federate=args.federate)
    if args.format == "trick":
        from dyncomp.importers.trick import import_trick

        return import_trick(
            args.file, args.scenario, preset=args.preset, map_path=args.map, federate=args.federate
        )
    from dyncomp.importers.mapped import import_mapped

    return import_mapped(args.file, args.map)


def main_import(argv: list[str]) -> int:
    """Exit 0 on success, 2 on bad input or usage (message on stderr)."""
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    try:
        log = _run(args)
        write_log(log, args.out)
    except DyncompInputError as e:
        print(f"dyncomp import: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        from dyncomp.errors import os_error_line

        print(f"dyncomp import: error: {os_error_line(e, args.out)}", file=sys.stderr)
        return 2
    print(f"wrote {args.out}: {len(log)} rows, {len(log.columns)} columns")
    return 0


if __name__ == "__main__":  # pragma: no cover
    raise SystemExit(main_import(sys.argv[1:]))
