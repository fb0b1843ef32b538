"""Runtime figure: seconds per run of each method against the facet count."""

import matplotlib.pyplot as plt

from pipeline.read_table import read_table
from reports.style import METHOD_COLOR, METHOD_LABEL, legend_below, save_figure


def fig_runtime(table, png, pdf):
    """Scatter of the estimator's seconds per seeded run (from the estimate jobs' info).

    Parameters
    ----------
    table : str or Path
        ``runtime.csv``.
    png, pdf : str or Path
    """
    data = read_table(table)
    figure, ax = plt.subplots(figsize=(7.5, 5.4))
    for method, rows in data.groupby("method", sort=False):
        ax.scatter(rows["facets"], rows["seconds_per_run"], s=14, alpha=0.7,
                   color=METHOD_COLOR[method],
                   label=f"{METHOD_LABEL[method]}: median {rows['seconds_per_run'].median():.2f} s "
                         f"per run over {len(rows)} jobs")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("facets of the mesh")
    ax.set_ylabel("seconds per run (one core, this machine)")
    ax.set_title("Run time of the estimators (timings, not deterministic)")
    legend_below(ax, columns=1, offset=0.13)
    figure.tight_layout()
    save_figure(figure, png, pdf)
