"""Campaigns: attribution reruns, Monte Carlo dispersions and whole-suite runs as a plan of
content-keyed jobs, executed serially or on Dask, with results in a Parquet dataset that an
interrupted campaign resumes from (docs/campaigns.md).

``load_spec`` -> ``make_plan`` -> ``execute`` -> ``summarize``."""

from dyncomp.campaign.execute import LOCAL, SERIAL, RunReport, execute, local_cluster
from dyncomp.campaign.plan import Job, Plan, apply_overrides, make_plan, sample_seed
from dyncomp.campaign.runner import JobOutput, run_job
from dyncomp.campaign.spec import EXAMPLE, CampaignSpec, load_spec
from dyncomp.campaign.store import Store
from dyncomp.campaign.summary import render, summarize

__all__ = [
    "EXAMPLE",
    "LOCAL",
    "SERIAL",
    "CampaignSpec",
    "Job",
    "JobOutput",
    "Plan",
    "RunReport",
    "Store",
    "apply_overrides",
    "execute",
    "load_spec",
    "local_cluster",
    "make_plan",
    "render",
    "run_job",
    "sample_seed",
    "summarize",
]
