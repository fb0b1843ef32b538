"""Run the smoke profile's tables in a scratch folder and gather its global figures."""

import os
import subprocess
import sys
from pathlib import Path

import pandas as pd

REPO = Path(__file__).resolve().parents[2]
TABLES = ("accuracy", "instability", "robustness", "scaling", "ablation")


def run_smoke_tables(directory, cores=2):
    """``snakemake`` the smoke profile's metric tables into ``directory``; return the tables folder."""
    targets = [f"results/tables/{name}.csv" for name in TABLES]
    command = [sys.executable, "-m", "snakemake", *targets, "-s", str(REPO / "Snakefile"),
               "--directory", str(directory), "--cores", str(cores), "--quiet", "rules",
               "--configfile", str(REPO / "config" / "smoke.yaml")]
    done = subprocess.run(command, capture_output=True, text=True, env=dict(os.environ), check=False)
    if done.returncode != 0:
        raise RuntimeError(f"smoke run failed:\n{done.stdout[-3000:]}\n{done.stderr[-3000:]}")
    return Path(directory) / "results" / "tables"


def global_figures(tables):
    """One row per (mesh, distortion, level), one column per (metric, method)."""
    tables = Path(tables)
    parts = []
    for name, column in (("accuracy", "value"), ("instability", "value"),
                         ("robustness", "value"), ("scaling", "relative_error")):
        frame = pd.read_csv(tables / f"{name}.csv")
        frame["level"] = frame["level"].map(lambda x: "" if pd.isna(x) else f"{x:g}")
        frame["case"] = frame["mesh"] + "/" + frame["distortion"] + "/" + frame["level"]
        parts.append(_wide(frame, name, column))
    ablation = pd.read_csv(tables / "ablation.csv")
    ablation["level"] = ablation["level"].map(lambda x: "" if pd.isna(x) else f"{x:g}")
    # the variants' rows; those of the base methods repeat robustness.csv and accuracy.csv
    ablation = ablation[ablation["method"] != ablation["base"]]
    ablation["case"] = ("ablation " + ablation["experiment"] + ": " + ablation["mesh"] + "/"
                        + ablation["distortion"] + "/" + ablation["level"])
    parts.append(_wide(ablation, "ablation", "value"))
    frame = pd.concat(parts, axis=1)
    frame = frame.reset_index().rename(columns={"index": "case"})
    return frame.sort_values("case", kind="stable").reset_index(drop=True)


def _wide(frame, name, column):
    """One row per case, one column ``{name}_{method}`` per method."""
    wide = frame.pivot(index="case", columns="method", values=column)
    wide.columns = [f"{name}_{method}" for method in wide.columns]
    return wide
