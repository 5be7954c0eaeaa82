"""Importers: other tools' logs -> :class:`dyncomp.logio.FederateLog`."""

from dyncomp.importers.jeod import import_jeod_csv, merge_logs

__all__ = ["import_jeod_csv", "merge_logs"]
