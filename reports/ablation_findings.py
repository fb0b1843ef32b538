"""What the ablation table shows, in sentences computed from it (for the report)."""

import numpy as np


def ablation_findings(frame, labels=None):
    """One sentence per (variant, distortion, level) and per variant's accuracy.

    Each sentence compares a variant with its base method over the ablation's meshes: the
    mean R of each, on how many meshes the variant's R is the lower, and the mean floors,
    so that a difference within the floors is read as such.

    Parameters
    ----------
    frame : pandas.DataFrame
        ``ablation.csv`` (columns ``experiment, mesh, distortion, level, method, base,
        value``).
    labels : dict, optional
        Method -> its name in the sentences (default: the method's name).

    Returns
    -------
    list of str
    """
    labels = labels or {}

    def name(method):
        return labels.get(method, method)

    bases = dict(zip(frame["method"], frame["base"]))
    variants = [m for m in dict.fromkeys(frame["method"]) if bases[m] != m]
    robust = frame[frame["experiment"] == "robustness"]
    floor = frame[frame["experiment"] == "floor"].set_index(["mesh", "method"])["value"]
    accurate = frame[frame["experiment"] == "accuracy"]
    sentences = []
    for variant in variants:
        base = bases[variant]
        if _same_everywhere(frame, variant, base):
            sentences.append(
                f"{name(variant)} gives exactly the values of {name(base)} on every cell of the "
                f"ablation ({int((frame['method'] == variant).sum())} cells: every R, floor and "
                "accuracy): the setting it changes has no effect.")
            continue
        for (distortion, level), cell in robust.groupby(["distortion", "level"], sort=False):
            mine = cell[cell["method"] == variant].set_index("mesh")["value"]
            theirs = cell[cell["method"] == base].set_index("mesh")["value"]
            meshes = mine.index.intersection(theirs.index)
            if not len(meshes):
                continue
            lower = int((mine[meshes] < theirs[meshes]).sum())
            floors = [_mean(floor, meshes, m) for m in (variant, base)]
            per_mesh = ", ".join(f"{m} {100 * theirs[m]:.2f}% to {100 * mine[m]:.2f}%"
                                 for m in meshes)
            sentences.append(
                f"{name(variant)} against {name(base)}, {distortion} {level:g}: mean R "
                f"{100 * mine[meshes].mean():.2f}% against {100 * theirs[meshes].mean():.2f}%, "
                f"lower on {lower} of {len(meshes)} meshes ({per_mesh}); mean floors "
                f"{100 * floors[0]:.2f}% and {100 * floors[1]:.2f}%.")
        mine = accurate[accurate["method"] == variant].set_index("mesh")["value"]
        theirs = accurate[accurate["method"] == base].set_index("mesh")["value"]
        meshes = mine.index.intersection(theirs.index)
        if len(meshes):
            lower = int((mine[meshes] < theirs[meshes]).sum())
            sentences.append(
                f"{name(variant)} against {name(base)}, accuracy on {len(meshes)} analytic "
                f"meshes: mean error {100 * mine[meshes].mean():.2f}% against "
                f"{100 * theirs[meshes].mean():.2f}%, more accurate on {lower} of "
                f"{len(meshes)}.")
    return sentences


def _same_everywhere(frame, variant, base):
    """Whether ``variant``'s every row of the table has exactly ``base``'s value."""
    keys = ["experiment", "mesh", "distortion", "level"]
    mine = frame[frame["method"] == variant].set_index(keys)["value"]
    theirs = frame[frame["method"] == base].set_index(keys)["value"]
    if not len(mine) or not mine.index.isin(theirs.index).all():
        return False
    theirs = theirs[mine.index]
    return bool(((mine == theirs) | (mine.isna() & theirs.isna())).all())


def _mean(series, meshes, method):
    values = [series.get((mesh, method), np.nan) for mesh in meshes]
    return float(np.nanmean(values)) if np.isfinite(values).any() else np.nan
