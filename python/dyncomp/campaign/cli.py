"""`dyncomp campaign SPEC.toml`: plan, execute (resuming), summarise.

Exit codes: 0 every job finished, 1 the campaign is incomplete (interrupted, or jobs failed:
rerun the same command to resume), 2 a bad spec or option. A criterion that fails in a rerun
or a sample is a finding of the campaign, not a failure of it; suite verdicts are in the
summary."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def add_parser(sub) -> None:
    s = sub.add_parser(
        "campaign",
        help="attribution reruns, Monte Carlo dispersions, suite runs (serial or on Dask)",
        description="Run a campaign spec (docs/campaigns.md); an interrupted campaign resumes "
        "from its output folder.",
    )
    s.add_argument("spec", nargs="?", help="the campaign spec (TOML)")
    s.add_argument("--out", help="output folder (default: campaign-<name>)")
    how = s.add_mutually_exclusive_group()
    how.add_argument("--serial", action="store_true", help="run the jobs in this process")
    how.add_argument("--scheduler", help="address of an existing Dask scheduler (tcp://host:8786)")
    s.add_argument("--workers", type=int, help="workers of the local cluster (default: CPUs)")
    s.add_argument("--plan", action="store_true", help="print the plan and exit (runs nothing)")
    s.add_argument("--no-progress", action="store_true", help="no progress bar")
    s.add_argument("--json", action="store_true", help="print the summary as JSON")
    s.add_argument("--example", action="store_true", help="print an example spec and exit")
    s.set_defaults(func=campaign_main)


def campaign_main(args: argparse.Namespace) -> int:
    from dyncomp import DyncompInputError
    from dyncomp.campaign import EXAMPLE, LOCAL, SERIAL, Store, execute, load_spec, make_plan
    from dyncomp.campaign.summary import render, summarize

    if args.example:
        sys.stdout.write(EXAMPLE)
        return 0
    if not args.spec:
        raise DyncompInputError("give a campaign spec (TOML), or --example for one")
    if args.workers is not None and args.workers < 1:
        raise DyncompInputError(f"--workers {args.workers}: must be >= 1")
    spec = load_spec(args.spec)
    plan = make_plan(spec)
    store = Store(Path(args.out or f"campaign-{spec.name}"))
    if args.plan:
        done = sum(store.is_done(j) for j in plan.jobs.values())
        kinds: dict[str, int] = {}
        for j in plan.jobs.values():
            kinds[j.kind] = kinds.get(j.kind, 0) + 1
        print(f"campaign {plan.name}: {len(plan.jobs)} jobs ({done} done in {store.root})")
        print("  " + ", ".join(f"{n} {k}" for k, n in kinds.items()))
        for b in plan.blocks:
            print(f"  {b.kind:<10} {b.name}: {len(b.jobs)} jobs")
        for blk, sid, why in plan.skipped:
            print(f"NOT RUN: {blk}: {sid}: {why}")
        return 0
    scheduler = SERIAL if args.serial else (args.scheduler or LOCAL)
    rep = execute(plan, store, scheduler, n_workers=args.workers, progress=not args.no_progress)
    summary = summarize(plan, store)
    summary["run"] = rep.to_dict()
    store.write_json("summary.json", summary)
    if args.json:
        print(json.dumps(summary, indent=1))
    else:
        print(render(summary))
        print(
            f"\n{rep.computed} jobs computed, {rep.already_done} already done, "
            f"{len(rep.failed)} failed, in {rep.wall_s:.1f} s ({rep.executor}); results in "
            f"{store.root}"
        )
    for key, why in rep.failed.items():
        print(
            f"FAILED job {key[:12]} ({plan.jobs[key].kind} {plan.jobs[key].scenario}): {why}",
            file=sys.stderr,
        )
    if rep.interrupted:
        print(
            "interrupted: every finished job is kept; rerun the same command to resume",
            file=sys.stderr,
        )
    return 0 if rep.complete else 1
