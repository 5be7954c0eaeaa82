"""``dyncomp export {oem,aem,trick-csv} LOG --out FILE``: our logs in other tools' formats."""

from __future__ import annotations

import argparse
import sys

from dyncomp import DyncompInputError


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="dyncomp export", description="Export a log.")
    sub = p.add_subparsers(dest="format", required=True)
    for name, what in (
        ("oem", "CCSDS OEM 3.0 (translational state)"),
        ("aem", "CCSDS AEM 2.0 (attitude)"),
    ):
        s = sub.add_parser(name, help=what)
        s.add_argument("log", metavar="LOG")
        s.add_argument("--out", required=True, help="file to write (.xml: XML, else KVN)")
        s.add_argument(
            "--encoding",
            choices=("kvn", "xml"),
            default=None,
            help="KVN or XML (default: from the suffix of --out)",
        )
        s.add_argument(
            "--time-system",
            choices=("TAI", "UTC", "TT", "GPS", "UT1"),
            default="TAI",
            help="time system of the labels (default TAI)",
        )
    s = sub.add_parser("trick-csv", help="Trick-style ASCII CSV (JEOD's variable names)")
    s.add_argument("log", metavar="LOG")
    s.add_argument("--out", required=True)
    return p


def main_export(argv: list[str]) -> int:
    """Exit 0 on success, 2 on bad input or usage."""
    try:
        args = _parser().parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    from dyncomp.exporters import export_aem, export_oem, export_trick_csv
    from dyncomp.logio import read_log

    try:
        log = read_log(args.log)
        if args.format == "oem":
            export_oem(log, args.out, args.encoding, args.time_system)
        elif args.format == "aem":
            export_aem(log, args.out, args.encoding, args.time_system)
        else:
            export_trick_csv(log, args.out)
    except DyncompInputError as e:
        print(f"dyncomp export: error: {e}", file=sys.stderr)
        return 2
    except OSError as e:
        from dyncomp.errors import os_error_line

        print(f"dyncomp export: error: {os_error_line(e, args.out)}", file=sys.stderr)
        return 2
    print(f"wrote {args.out}: {len(log)} rows ({args.format})")
    return 0
