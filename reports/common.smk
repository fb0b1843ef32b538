# Stage 5 planning: what each figure shows and the files it reads.
# (Functions and lists only; the rules are in rules.smk.)

from reports.figures import figure as figure_entry, snakemake_captions

FIG = config["figures"]
#: The config files of the run, as the report names them: relative to the repository where
#: they lie in it, so that a clone elsewhere beside the same results/ names them alike.
CONFIG_FILES = [
    os.path.relpath(p, ROOT) if Path(p).resolve().is_relative_to(ROOT.resolve()) else str(p)
    for p in workflow.configfiles
]
#: The config's estimator variants: every figure colours and names them (reports/style.py).
VARIANTS = config["variants"]
#: The method of the panels the paper draws for t alone (Figure 6's gallery, the local
#: errors of Figures 12 to 16): t, or a run's first method when t is not among them.
FOCUS = "t" if "t" in METHODS else METHODS[0]
_NAMED = [
    m
    for m, e in MESHES.items()
    if e["kind"] != "analytic" or not e.get("grid") or m in config["analytic"]
]
GALLERY = FIG.get("gallery") or _NAMED
for _key, _value in (
    [
        ("figures.sphere", FIG["sphere"]),
        ("figures.torus", FIG["torus"]),
        ("figures.instability_mesh", FIG["instability_mesh"]),
        ("figures.closeup_mesh", FIG["closeup_mesh"]),
        ("figures.k_sweep.mesh", FIG["k_sweep"]["mesh"]),
        ("figures.poses.mesh", FIG["poses"]["mesh"]),
    ]
    + [("figures.gallery", m) for m in GALLERY]
    + [(f"figures.closeup.{d}", m) for d, m in FIG["closeup"].items()]
):
    if _value not in MESHES:
        sys.exit(f"config error: config key {_key}: unknown mesh {_value!r}")


def _figure(name):
    return {"png": f"results/figures/{name}.png", "pdf": f"results/figures/{name}.pdf"}


def _reference_runs(mesh):
    return {method: f"results/runs/{mesh}/reference/{method}.npy" for method in METHODS}


def _pair(mesh, distortion, level, method):
    return {
        "reference": f"results/runs/{mesh}/reference/{method}.npy",
        "distorted": f"results/runs/{mesh}/{distortion}/{level}/{method}.npy",
        "mapping": (
            f"results/mappings/{mesh}/{distortion}/{level}.npy"
            if needs_mapping(distortion)
            else None
        ),
    }


def _files(structure):
    """Every results/ path inside a params structure (the inputs of a figure job)."""
    if isinstance(structure, dict):
        return [p for v in structure.values() for p in _files(v)]
    if isinstance(structure, (list, tuple)):
        return [p for v in structure for p in _files(v)]
    return (
        [structure]
        if isinstance(structure, str)
        and structure.startswith("results/")
        and not structure.startswith("results/colored/")
        else []
    )


def _levels(mesh, distortion):
    return [l for m, d, l in DISTORTED if m == mesh and d == distortion]


def _closeup(distortion):
    mesh = FIG["closeup"].get(distortion, FIG["closeup_mesh"])
    levels = _levels(mesh, distortion)
    if not levels:  # the close-up mesh is not benchmarked: take the first one that is
        mesh = next((m for m, d, _ in DISTORTED if d == distortion), mesh)
        levels = _levels(mesh, distortion)
    return {
        "mesh": mesh,
        "reference_ply": f"results/meshes/{mesh}/reference.ply",
        "method": FOCUS,
        "levels": [
            {
                "level": l,
                "ply": f"results/meshes/{mesh}/{distortion}/{l}.ply",
                **_pair(mesh, distortion, l, FOCUS),
            }
            for l in levels
        ],
    }


GALLERY_PARAMS = [
    {
        "mesh": m,
        "ply": f"results/meshes/{m}/reference.ply",
        "runs": f"results/runs/{m}/reference/{FOCUS}.npy",
        "colored": f"results/colored/gallery/{m}_{FOCUS}.ply",
    }
    for m in GALLERY
]
FIG07_PANELS = [
    {
        "title": f"(a) unit sphere ({FIG['sphere']}, {MESHES[FIG['sphere']]['facets']:,} facets)",
        "truth": f"results/truth/{FIG['sphere']}.npy",
        "runs": _reference_runs(FIG["sphere"]),
    },
    {
        "title": f"(b) torus ({FIG['torus']}, {MESHES[FIG['torus']]['facets']:,} facets)",
        "truth": f"results/truth/{FIG['torus']}.npy",
        "runs": _reference_runs(FIG["torus"]),
    },
]
POSES = [
    {
        "mesh": m,
        "distortion": d,
        "level": l,
        "runs": {method: _pair(m, d, l, method) for method in METHODS},
    }
    for m, d, l in DISTORTED
    if d in _distortions.pose_distortions()
]
#: Figure -> (distortion, title): the robustness figure (Figures 12 to 15, and one for every
#: other distortion that is not a pose and shares no figure: distortions.own_figures) of each
#: distortion in the robustness table that is benchmarked on its close-up mesh.
_BENCHMARKED = {r["distortion"] for r in ROBUSTNESS_ROWS}
DISTORTION_FIGURES = {
    name: (d, title)
    for name, (d, title) in sorted(_distortions.own_figures().items())
    if d in _BENCHMARKED and _levels(_closeup(d)["mesh"], d)
}
_REMESH = [d for d in ("remeshing", "quad_remeshing") if any(x == d for _, x, _ in DISTORTED)]
_REMESH_MESH = FIG["closeup"].get("remeshing", FIG["closeup_mesh"])
REMESH_CASES = [
    {
        "distortion": d,
        "level": l,
        "runs": {method: _pair(_REMESH_MESH, d, l, method) for method in METHODS},
    }
    for d in _REMESH
    for l in _levels(_REMESH_MESH, d)
]
_SHOWN = next(
    (c for c in REMESH_CASES if c["distortion"] == FIG["remeshing"]),
    REMESH_CASES[0] if REMESH_CASES else None,
)

# Figure 5: t for each k of the sweep at one cloud size, on one mesh.
_K_SWEEP = FIG["k_sweep"]
K_SWEEP = (
    [
        {
            "k": int(k),
            "runs": f"results/runs/{_K_SWEEP['mesh']}/k_sweep/{int(k)}/t.npy",
            "info": f"results/runs/{_K_SWEEP['mesh']}/k_sweep/{int(k)}/t.json",
        }
        for k in _K_SWEEP["k"]
    ]
    if "t" in METHODS
    else []
)
# Figure 10: the reference and every pose of one pose distortion of one mesh.
_POSE_MESH, _POSE_DISTORTION = FIG["poses"]["mesh"], FIG["poses"]["distortion"]
FIG10_POSES = [
    {
        "label": "reference pose",
        "ply": f"results/meshes/{_POSE_MESH}/reference.ply",
        "runs": _reference_runs(_POSE_MESH),
    }
] + [
    {
        "label": (f"pose {l}" if _POSE_DISTORTION == POSE_SET else f"{_POSE_DISTORTION} {l}"),
        "ply": f"results/meshes/{_POSE_MESH}/{_POSE_DISTORTION}/{l}.ply",
        "runs": {
            method: _pair(_POSE_MESH, _POSE_DISTORTION, l, method)["distorted"]
            for method in METHODS
        },
    }
    for l in _levels(_POSE_MESH, _POSE_DISTORTION)
]
# Figure 17: the clean and the noisy mesh of the segmentation figure, segmented by each method.
_SEG_MESH = SEG_NOISY[0]
FIG17_CASES = {
    "clean": {
        "ply": f"results/meshes/{_SEG_MESH}/reference.ply",
        "segments": {
            m: {
                "labels": segment_path(_SEG_MESH, "none", "", m),
                "info": segment_path(_SEG_MESH, "none", "", m, "json"),
            }
            for m in METHODS
        },
    },
    "noisy": {
        "ply": f"results/meshes/{_SEG_MESH}/noise/{SEG_NOISY[2]}.ply",
        "segments": {
            m: {"labels": segment_path(*SEG_NOISY, m), "info": segment_path(*SEG_NOISY, m, "json")}
            for m in METHODS
        },
    },
}
FIG17_COLORED = {
    case: {m: f"results/colored/fig17_{case}_{m}.ply" for m in METHODS} for case in FIG17_CASES
}
_FIG18 = [d for d in SEG["distortions"] if any(x == d for _, x, _ in DISTORTED)]

FIGURE_NAMES = (
    (["fig05_k"] if K_SWEEP else [])
    + ["fig06_gallery", "fig07_sphere_torus"]
    + (["fig08_ellipsoids"] if GRID else [])
    + ["fig09_instability"]
    + (["fig10_poses"] if len(FIG10_POSES) > 1 else [])
    + (["fig11_pose"] if POSES else [])
    + list(DISTORTION_FIGURES)
    + (["fig16_remeshing"] if _SHOWN else [])
    + ["fig17_segmentation"]
    + (["fig18_segment_counts"] if _FIG18 else [])
    + (["fig_segmentation_parts"] if SEG.get("parts_mesh") else [])
    + (["fig_ablation"] if ABLATION_ROWS else [])
    + ["fig_runtime"]
)
FIGURES = [p for name in FIGURE_NAMES for p in _figure(name).values()]


# Every figure's arguments: what its module's function (reports/figures.py: the module, its
# title, category and caption) is called with besides png and pdf. Every results/ path in them,
# but the coloured PLYs the figure writes, is an input of its job.
_ROBUSTNESS = "results/tables/robustness.csv"
_SEGMENTATION = "results/tables/segmentation.csv"
_ARGS = {
    "fig05_k": {
        "mesh": _K_SWEEP["mesh"],
        "ply": f"results/meshes/{_K_SWEEP['mesh']}/reference.ply",
        "sweep": K_SWEEP,
    },
    "fig06_gallery": {"meshes": GALLERY_PARAMS, "method": FOCUS},
    "fig07_sphere_torus": {"panels": FIG07_PANELS},
    "fig08_ellipsoids": {
        "accuracy": "results/tables/accuracy.csv",
        "meshes": "results/tables/meshes.csv",
        "methods": METHODS,
    },
    "fig09_instability": {
        "table": "results/tables/instability.csv",
        "mesh": FIG["instability_mesh"],
        "runs": _reference_runs(FIG["instability_mesh"]),
        "meshes": "results/tables/meshes.csv",
    },
    "fig10_poses": {"mesh": _POSE_MESH, "poses": FIG10_POSES, "methods": METHODS},
    "fig11_pose": {"table": _ROBUSTNESS, "poses": POSES},
    **{
        name: {
            "title": title,
            "distortion": d,
            "table": _ROBUSTNESS,
            "closeup": _closeup(d),
            "colored": f"results/colored/{name}.ply",
        }
        for name, (d, title) in DISTORTION_FIGURES.items()
    },
    "fig16_remeshing": {
        "mesh": _REMESH_MESH,
        "reference_ply": f"results/meshes/{_REMESH_MESH}/reference.ply",
        "cases": REMESH_CASES,
        "shown": (
            {"distortion": _SHOWN["distortion"], "level": _SHOWN["level"], "method": FOCUS}
            if _SHOWN
            else {}
        ),
        "colored": "results/colored/fig16_remeshing.ply",
        "table": _ROBUSTNESS,
    },
    "fig17_segmentation": {
        "mesh": _SEG_MESH,
        "noise": SEG["figure"]["noise"],
        "cases": FIG17_CASES,
        "methods": METHODS,
        "colored": FIG17_COLORED,
    },
    "fig18_segment_counts": {
        "table": _SEGMENTATION,
        "meshes": PLANNED["benchmark_meshes"],
        "distortions": _FIG18,
    },
    "fig_segmentation_parts": {"table": _SEGMENTATION, "mesh": SEG.get("parts_mesh")},
    "fig_ablation": {"table": "results/tables/ablation.csv"},
    "fig_runtime": {"table": "results/tables/runtime.csv"},
}
FIGURE_ARGS = {name: _ARGS[name] for name in FIGURE_NAMES}


def _colored(structure):
    """Every coloured PLY (results/colored/) inside a figure's arguments: what it writes."""
    if isinstance(structure, dict):
        return [p for v in structure.values() for p in _colored(v)]
    if isinstance(structure, (list, tuple)):
        return [p for v in structure for p in _colored(v)]
    return (
        [structure]
        if isinstance(structure, str) and structure.startswith("results/colored/")
        else []
    )


# The figures by the rule that draws them: no PLY (rule figure), one PLY named after the
# figure (rule fig_distortion: the robustness figures of Figures 12 to 16), or PLYs named per
# mesh or case (a rule each, as their outputs have no {figure} in their names).
_PLYS = {name: _colored(args) for name, args in FIGURE_ARGS.items()}
PLAIN_FIGURES = [name for name, plys in _PLYS.items() if not plys]
ONE_PLY_FIGURES = [name for name, plys in _PLYS.items() if plys == [f"results/colored/{name}.ply"]]
OWN_PLY_FIGURES = [
    name for name in FIGURE_NAMES if name not in PLAIN_FIGURES and name not in ONE_PLY_FIGURES
]
COLORED = [p for plys in _PLYS.values() for p in plys]
# `snakemake --report`'s caption of every figure: from its caption in reports/figures.py, the
# one the HTML report opens with (written where the workflow keeps its own state).
FIGURE_CAPTIONS = Path(".snakemake/thickness-bench/figure_captions.rst").resolve()
_caption_text = snakemake_captions(FIGURE_NAMES)
if not FIGURE_CAPTIONS.is_file() or FIGURE_CAPTIONS.read_text() != _caption_text:
    FIGURE_CAPTIONS.parent.mkdir(parents=True, exist_ok=True)
    FIGURE_CAPTIONS.write_text(_caption_text)


def figure_report(png, name=None):
    """``png`` marked for ``snakemake --report``, with the figure's caption, category and
    subcategory (of the figure ``name``, or of the job's ``{figure}``)."""

    def entry(wildcards):
        return figure_entry(name or wildcards.figure)

    return report(
        png,
        caption=str(FIGURE_CAPTIONS),
        category=lambda wildcards: entry(wildcards).category,
        subcategory=lambda wildcards: entry(wildcards).subcategory,
    )


def figure_input(name):
    """The inputs of figure ``name``'s job: every results/ path of its arguments."""
    return _files(FIGURE_ARGS[name])


def figure_code(name):
    """The `entries` of figure ``name``'s code fingerprint: the module that draws it."""
    return [figure_entry(name).module]


# The same for a job of a rule with a {figure} wildcard.


def figure_files(wildcards):
    return figure_input(wildcards.figure)


def figure_name(wildcards):
    return wildcards.figure


def figure_module(wildcards):
    return figure_entry(wildcards.figure).module


def figure_args(wildcards):
    return FIGURE_ARGS[wildcards.figure]


def figure_modules(wildcards):
    return figure_code(wildcards.figure)


# The 3D viewer (results/viewer/, docs/viewer.md): one page per benchmark mesh from the runs
# that exist, and an index; the report links each figure to the pages of its meshes.
VIEWER = config["viewer"]
VIEWER_MESHES = list(
    dict.fromkeys(
        list(PLANNED["benchmark_meshes"])
        + [m for m in (SEG.get("parts_mesh"), SEG["figure"]["mesh"]) if m]
    )
)
VIEWER_INDEX = "results/viewer/index.html"


def _viewer_errors(mesh):
    return [
        {"label": f"{d} {l}", "method": method, **_pair(mesh, d, l, method)}
        for d, level in VIEWER["errors"].items()
        for m, dd, l in DISTORTED
        if m == mesh and dd == d and float(l) == float(level)
        for method in METHODS
    ]


def viewer_params(wildcards):
    """What the page of ``{mesh}`` shows: every method's runs, its segments, parts, errors."""
    mesh = wildcards.mesh
    segmented = (mesh, "none", "") in SEGMENTATION_CASES
    return {
        "mesh": mesh,
        "ply": f"results/meshes/{mesh}/reference.ply",
        "runs": _reference_runs(mesh),
        "truth": f"results/truth/{mesh}.npy" if MESHES[mesh]["kind"] == "analytic" else None,
        "segments": (
            {m: segment_path(mesh, "none", "", m) for m in METHODS} if segmented else None
        ),
        "parts": f"results/truth/{mesh}.parts.npy" if mesh == SEG.get("parts_mesh") else None,
        "errors": _viewer_errors(mesh),
        "max_facets": VIEWER["max_facets"],
        "links": [["the report", "../report.html"], ["every mesh", "index.html"]],
    }


def viewer_files(wildcards):
    return _files(viewer_params(wildcards))


VIEWER_PAGES = {m: f"results/viewer/{m}.html" for m in VIEWER_MESHES}
#: Figure -> the viewer pages of the benchmark meshes it reads (its report section links them).
FIGURE_VIEWERS = {
    name: [
        [m, f"viewer/{m}.html"]
        for m in VIEWER_MESHES
        if any(f"/{m}/" in p or p.endswith(f"/{m}.npy") for p in _files(FIGURE_ARGS.get(name, {})))
    ]
    for name in FIGURE_NAMES
}
