"""The HTML report is one self-contained page: figures embedded, numbers from the tables."""

import datetime
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from reports.report_html import report_html


def test_the_report_embeds_its_figures_and_reads_its_numbers_from_the_tables(tmp_path):
    figure, ax = plt.subplots()
    ax.plot([0, 1], [0, 1])
    figure.savefig(tmp_path / "fig_runtime.png")
    plt.close(figure)
    pd.DataFrame([
        {"quantity": "sphere: global instability I^q", "method": "sdf", "paper": "~2.5%",
         "ours": 1.2345, "unit": "%", "note": ""},
        {"quantity": "sphere: global instability I^q", "method": "t", "paper": "~1.6%",
         "ours": 0.0321, "unit": "%", "note": "a note"},
    ]).to_csv(tmp_path / "summary.csv", index=False)
    out = tmp_path / "report.html"
    started = tmp_path / ".invocation_started"
    began = datetime.datetime.now() - datetime.timedelta(minutes=7, seconds=3)
    started.write_text(began.isoformat())
    report_html({"fig_runtime": tmp_path / "fig_runtime.png"},
                {"summary": tmp_path / "summary.csv"}, {"q": 4}, {}, out, ["config/config.yaml"],
                started)
    page = out.read_text()
    assert "data:image/png;base64," in page
    assert not re.search(r"""(src|href)=['"]?(https?:|file:|/)""", page)  # nothing outside
    assert "1.23%" in page and "0.0321%" in page and "~2.5%" in page
    assert "Config used" in page and "snakemake" in page and "numpy" in page
    assert re.search(rf"<b>7 min [3-9] s \(since {began:%H:%M:%S}\)</b>", page)
