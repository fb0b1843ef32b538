"""The report's sentences on the ablation are computed from the table."""

import pandas as pd

from reports.ablation_findings import ablation_findings


def _frame():
    rows = []
    for mesh, base_r, variant_r in (("a", 0.10, 0.02), ("b", 0.05, 0.06)):
        rows += [("robustness", mesh, "noise", 0.001, "t", "t", base_r),
                 ("robustness", mesh, "noise", 0.001, "t_v", "t", variant_r),
                 ("robustness", mesh, "noise", 0.001, "sdf", "sdf", 0.5),
                 ("floor", mesh, "floor", float("nan"), "t", "t", 0.01),
                 ("floor", mesh, "floor", float("nan"), "t_v", "t", 0.03)]
    rows += [("accuracy", "sphere", "none", float("nan"), "t", "t", 0.07),
             ("accuracy", "sphere", "none", float("nan"), "t_v", "t", 0.01)]
    return pd.DataFrame(rows, columns=["experiment", "mesh", "distortion", "level", "method",
                                       "base", "value"])


def test_a_variant_is_compared_with_its_base_over_the_meshes():
    sentences = ablation_findings(_frame(), labels={"t_v": "t, vertex normals"})
    assert len(sentences) == 2  # delta_SDF is a base method: nothing to compare it with
    noise, accuracy = sentences
    assert noise.startswith("t, vertex normals against t, noise 0.001: mean R 4.00% against 7.50%")
    assert "lower on 1 of 2 meshes" in noise
    assert "a 10.00% to 2.00%, b 5.00% to 6.00%" in noise
    assert "mean floors 3.00% and 1.00%" in noise
    assert "mean error 1.00% against 7.00%, more accurate on 1 of 1" in accuracy


def test_a_variant_that_changes_nothing_is_said_to_in_one_sentence():
    frame = _frame()
    same = frame[frame["method"] == "t"].assign(method="t_same")
    sentences = ablation_findings(pd.concat([frame, same]), labels={"t_same": "t, again"})
    assert sentences[-1] == ("t, again gives exactly the values of t on every cell of the "
                             "ablation (5 cells: every R, floor and accuracy): the setting it "
                             "changes has no effect.")
    # one value off is a difference, compared as any other
    same.loc[same.index[0], "value"] += 1e-12
    sentences = ablation_findings(pd.concat([frame, same]))
    assert not any("no effect" in s for s in sentences)
