"""Exporters: our logs in other tools' formats (CCSDS OEM/AEM, Trick-style CSV).

Every exporter writes its file atomically and prints numbers so that the matching importer
gives back the log's values: exactly for positions, velocities, accelerations, quaternions and
times (decimal point moved, no rounding), to the printed 17 significant digits where a unit
changes by a non-decimal factor (deg/s).
"""

from dyncomp.exporters.ccsds import export_aem, export_oem
from dyncomp.exporters.trick_csv import export_trick_csv

__all__ = ["export_aem", "export_oem", "export_trick_csv"]
