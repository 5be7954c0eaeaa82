"""Run one GMAT script under the Python that has gmatpy (3.12), for dyncomp's GMAT adapter.

This file is executed as a script by another interpreter; it must not import dyncomp.

    python3.12 _gmat_runner.py JOB.json

JOB.json: {"work_dir": folder, "script": GMAT script text, "eop_file": path of the EOP file
to use instead of gmatpy's bundled one, "report_file": path the script's ReportFile writes,
"columns": [names in the order of the report's columns], "result": path to write}.

The result is a JSON file: {"ok": true, "gmatpy_version", "engine", "startup": startup file
text, "timings_s": {"import", "setup", "load_script", "run_script"}, "columns": {name: [...]},
"report_rows": n} or {"ok": false, "error": message, "engine_log": tail of GMAT's log}.
GMAT's own startup file of gmatpy is replaced by ours (written into work_dir): the same bundled
data files, except EOP_FILE (and nothing is downloaded).
"""

from __future__ import annotations

import json
import os
import sys
import time
import traceback
from pathlib import Path

# gmatpy's data files, relative to its data folder (the set its own startup file names)
_FILES = {
    "DE405_FILE": "planetary_ephem/de/gmatpy_de405_1941_2201.405",
    "PLANETARY_SPK_FILE": "planetary_ephem/spk/gmatpy_de405_all_planets.bsp",
    "NUTATION_COEFF_FILE": "planetary_coeff/NUTATION.DAT",
    "PLANETARY_PCK_FILE": "planetary_coeff/SPICEPlanetaryConstantsKernel.tpc",
    "EARTH_LATEST_PCK_FILE": "planetary_coeff/earth_latest_high_prec.bpc",
    "EARTH_PCK_PREDICTED_FILE": "planetary_coeff/SPICEEarthPredictedKernel.bpc",
    "EARTH_PCK_CURRENT_FILE": "planetary_coeff/SPICEEarthCurrentKernel.bpc",
    "LUNA_PCK_CURRENT_FILE": "planetary_coeff/SPICELunaCurrentKernel.bpc",
    "LUNA_FRAME_KERNEL_FILE": "planetary_coeff/SPICELunaFrameKernel.tf",
    "LEAP_SECS_FILE": "time/tai-utc.dat",
    "LSK_FILE": "time/SPICELeapSecondKernel.tls",
    "EGM96_FILE": "gravity/earth/EGM96.cof",
    "JGM2_FILE": "gravity/earth/JGM2.cof",
    "JGM3_FILE": "gravity/earth/JGM3.cof",
    "EARTH_EXPONENTIAL_FILE": "atmosphere/earth/EarthExponentialAtmosphereData.txt",
    "ICRF_FILE": "icrf/ICRF_Table.txt",
}
_DIRS = {
    "DATA_PATH": "",
    "TIME_PATH": "time",
    "PLANETARY_COEFF_PATH": "planetary_coeff",
    "PLANETARY_EPHEM_DE_PATH": "planetary_ephem/de",
    "PLANETARY_EPHEM_SPK_PATH": "planetary_ephem/spk",
    "EARTH_POT_PATH": "gravity/earth",
    "ATMOSPHERE_PATH": "atmosphere/earth",
}
# paths GMAT's FileManager checks although a headless run never uses them
_UNUSED_DIRS = (
    "VEHICLE_EPHEM_PATH VEHICLE_EPHEM_SPK_PATH VEHICLE_EPHEM_CCSDS_PATH LUNA_POT_PATH "
    "VENUS_POT_PATH MARS_POT_PATH OTHER_POT_PATH TEXTURE_PATH BODY_3D_MODEL_PATH "
    "MEASUREMENT_PATH GUI_CONFIG_PATH SPLASH_PATH ICON_PATH STAR_PATH VEHICLE_MODEL_PATH "
    "SPAD_PATH IONOSPHERE_PATH MARS_ATMOSPHERE_PATH FILE_UPDATE_PATH HELP_PATH OUTPUT_PATH"
).split()


def _startup_text(root: Path, work: Path, eop_file: str) -> str:
    data = root / "data"
    lines = [
        "MATLAB_MODE = NO_MATLAB",
        "RUN_MODE = TESTING_NO_PLOTS",
        "WRITE_PERSONALIZATION_FILE = OFF",
        f"LOG_FILE = {(work / 'engine.log').as_posix()}",
        f"ROOT_PATH = {root.as_posix()}/",
    ]
    lines += [f"{k} = {(data / v).as_posix()}/" for k, v in _DIRS.items()]
    lines += [f"{k} = {work.as_posix()}/" for k in _UNUSED_DIRS]
    missing = [str(data / v) for v in _FILES.values() if not (data / v).is_file()]
    if missing:
        raise RuntimeError("gmatpy's bundled data files are missing: " + ", ".join(missing))
    lines += [f"{k} = {(data / v).as_posix()}" for k, v in _FILES.items()]
    lines.append(f"EOP_FILE = {Path(eop_file).as_posix()}")
    # space-weather files are named because GMAT requires the keys; no drag model reads them
    lines.append(f"CSSI_FLUX_FILE = {(work / 'no-space-weather.txt').as_posix()}")
    lines.append(f"SCHATTEN_FILE = {(work / 'no-schatten.txt').as_posix()}")
    return "\n".join(lines) + "\n"


def _read_report(path: Path, names: list[str]) -> dict[str, list[float]]:
    cols: dict[str, list[float]] = {n: [] for n in names}
    with open(path, encoding="utf-8") as fh:
        for lineno, line in enumerate(fh, start=1):
            cells = line.split()
            if not cells:
                continue
            if len(cells) != len(names):
                raise RuntimeError(
                    f"{path}, line {lineno}: {len(cells)} values, expected {len(names)}"
                )
            for n, c in zip(names, cells, strict=True):
                cols[n].append(float(c))
    return cols


def _engine_log_tail(work: Path) -> str:
    log = work / "engine.log"
    if not log.is_file():
        return ""
    text = log.read_text(encoding="utf-8", errors="replace")
    return text[-4000:]


def main(job_path: str) -> int:
    job = json.loads(Path(job_path).read_text(encoding="utf-8"))
    work = Path(job["work_dir"]).resolve()
    result_path = Path(job["result"])
    out: dict = {"ok": False}
    try:
        t0 = time.perf_counter()
        import gmatpy
        from gmatpy._native import gmat_py as gmat

        t1 = time.perf_counter()
        root = Path(gmatpy.__file__).resolve().parent
        startup = work / "startup.txt"
        text = _startup_text(root, work, job["eop_file"])
        startup.write_text(text, encoding="utf-8")
        gmat.FileManager.Instance().SetBinDirectory("startup.txt", str(work) + os.sep)
        gmat.EchoLogFile(False)
        gmat.Setup(str(startup))
        if not gmat.Moderator.Instance().IsInitialized():
            raise RuntimeError("GMAT did not initialise (see engine.log)")
        check = job.get("check_tai_minus_utc")
        gmat_tai_minus_utc = None
        if check is not None:
            conv = gmat.TimeSystemConverter.Instance()
            tai = float(check["epoch_tai_gmat_mjd"])
            utc = conv.Convert(tai, conv.TAIMJD, conv.UTCMJD)
            gmat_tai_minus_utc = (tai - utc) * 86400.0
            if abs(gmat_tai_minus_utc - float(check["expected_s"])) > 1e-3:
                raise RuntimeError(
                    f"GMAT's TAI-UTC at the epoch is {gmat_tai_minus_utc:.6f} s, the adapter "
                    f"expected {check['expected_s']} s (leap-second tables disagree)"
                )
        t2 = time.perf_counter()
        script = work / "run.script"
        script.write_text(job["script"], encoding="utf-8")
        if not gmat.LoadScript(str(script)):
            raise RuntimeError(f"GMAT could not load the script {script}")
        t3 = time.perf_counter()
        if not gmat.RunScript():
            raise RuntimeError(f"GMAT's mission run of {script} did not complete")
        t4 = time.perf_counter()
        gmat.Clear()  # closes the ReportFile
        cols = _read_report(Path(job["report_file"]), list(job["columns"]))
        out = {
            "ok": True,
            "gmatpy_version": getattr(gmatpy, "__version__", "unknown"),
            "engine": _engine_version(root),
            "python": sys.version.split()[0],
            "startup": text,
            "timings_s": {
                "import": t1 - t0,
                "setup": t2 - t1,
                "load_script": t3 - t2,
                "run_script": t4 - t3,
            },
            "gmat_tai_minus_utc_s": gmat_tai_minus_utc,
            "columns": cols,
            "report_rows": len(next(iter(cols.values()))) if cols else 0,
        }
    except Exception as exc:
        out = {
            "ok": False,
            "error": f"{type(exc).__name__}: {exc}",
            "traceback": traceback.format_exc(),
            "engine_log": _engine_log_tail(work),
        }
    tmp = result_path.with_suffix(".tmp")
    tmp.write_text(json.dumps(out), encoding="utf-8")
    os.replace(tmp, result_path)
    return 0 if out["ok"] else 1


def _engine_version(root: Path) -> str:
    native = root / "_native"
    tags = sorted(p.name.rsplit(".", 1)[-1] for p in native.glob("libGmatBase.so.*"))
    rev = ""
    prov = root / "BUILD_PROVENANCE.json"
    if prov.is_file():
        rev = json.loads(prov.read_text(encoding="utf-8")).get("source_revision", "")
    tag = tags[0] if tags else "unknown"
    return f"GMAT {tag}" + (f" (source revision {rev})" if rev else "")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        print("usage: _gmat_runner.py JOB.json", file=sys.stderr)
        sys.exit(2)
    sys.exit(main(sys.argv[1]))
