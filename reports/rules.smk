# Stage 5: the figures (results/figures/NAME.png and .pdf, marked for snakemake --report),
# the coloured PLYs for MeshLab (results/colored/) and the HTML report.

FIG = config["figures"]
_NAMED = [m for m, e in MESHES.items() if e["kind"] != "analytic" or not e.get("grid")
          or m in config["analytic"]]
GALLERY = FIG.get("gallery") or _NAMED
for _key, _value in [("figures.sphere", FIG["sphere"]), ("figures.torus", FIG["torus"]),
                     ("figures.instability_mesh", FIG["instability_mesh"]),
                     ("figures.closeup_mesh", FIG["closeup_mesh"])] + [
        ("figures.gallery", m) for m in GALLERY] + [
        (f"figures.closeup.{d}", m) for d, m in FIG["closeup"].items()]:
    if _value not in MESHES:
        sys.exit(f"config error: config key {_key}: unknown mesh {_value!r}")


def _figure(name):
    return {"png": f"results/figures/{name}.png", "pdf": f"results/figures/{name}.pdf"}


def _reference_runs(mesh):
    return {method: f"results/runs/{mesh}/reference/{method}.npy" for method in METHODS}


def _pair(mesh, distortion, level, method):
    return {"reference": f"results/runs/{mesh}/reference/{method}.npy",
            "distorted": f"results/runs/{mesh}/{distortion}/{level}/{method}.npy",
            "mapping": f"results/mappings/{mesh}/{distortion}/{level}.npy"
            if _needs_mapping(distortion) else None}


def _files(structure):
    """Every results/ path inside a params structure (the inputs of a figure job)."""
    if isinstance(structure, dict):
        return [p for v in structure.values() for p in _files(v)]
    if isinstance(structure, (list, tuple)):
        return [p for v in structure for p in _files(v)]
    return [structure] if isinstance(structure, str) and structure.startswith("results/") \
        and not structure.startswith("results/colored/") else []


def _levels(mesh, distortion):
    return [l for m, d, l in DISTORTED if m == mesh and d == distortion]


def _closeup(distortion):
    mesh = FIG["closeup"].get(distortion, FIG["closeup_mesh"])
    levels = _levels(mesh, distortion)
    if not levels:  # the close-up mesh is not benchmarked: take the first one that is
        mesh = next((m for m, d, _ in DISTORTED if d == distortion), mesh)
        levels = _levels(mesh, distortion)
    return {"mesh": mesh, "reference_ply": f"results/meshes/{mesh}/reference.ply",
            "levels": [{"level": l, "ply": f"results/meshes/{mesh}/{distortion}/{l}.ply",
                        **_pair(mesh, distortion, l, "t")} for l in levels]}


GALLERY_PARAMS = [{"mesh": m, "ply": f"results/meshes/{m}/reference.ply",
                   "runs": f"results/runs/{m}/reference/t.npy",
                   "colored": f"results/colored/gallery/{m}_t.ply"} for m in GALLERY]
FIG07_PANELS = [
    {"title": f"(a) unit sphere ({FIG['sphere']}, {MESHES[FIG['sphere']]['facets']:,} facets)",
     "truth": f"results/truth/{FIG['sphere']}.npy", "runs": _reference_runs(FIG["sphere"])},
    {"title": f"(b) torus ({FIG['torus']}, {MESHES[FIG['torus']]['facets']:,} facets)",
     "truth": f"results/truth/{FIG['torus']}.npy", "runs": _reference_runs(FIG["torus"])},
]
POSES = [{"mesh": m, "distortion": d, "level": l,
          "runs": {method: _pair(m, d, l, method) for method in METHODS}}
         for m, d, l in DISTORTED if d in ("pose", POSE_SET)]
DISTORTION_FIGURES = {
    "fig12_noise": ("noise", "Figure 12: robustness of t to uniform geometric noise along the normals"),
    "fig13_smoothing": ("smoothing", "Figure 13: robustness of t to Taubin smoothing"),
    "fig14_soup": ("soup", "Figure 14: robustness of t to triangle soup (disconnected, shrunk facets)"),
    "fig15_simplification": ("simplification", "Figure 15: robustness of t to quadric-edge-collapse simplification"),
}
DISTORTION_FIGURES = {k: v for k, v in DISTORTION_FIGURES.items() if _levels(_closeup(v[0])["mesh"], v[0])}
_REMESH = [d for d in ("remeshing", "quad_remeshing") if any(x == d for _, x, _ in DISTORTED)]
_REMESH_MESH = FIG["closeup"].get("remeshing", FIG["closeup_mesh"])
REMESH_CASES = [{"distortion": d, "level": l,
                 "runs": {method: _pair(_REMESH_MESH, d, l, method) for method in METHODS}}
                for d in _REMESH for l in _levels(_REMESH_MESH, d)]
_SHOWN = next((c for c in REMESH_CASES if c["distortion"] == FIG["remeshing"]),
              REMESH_CASES[0] if REMESH_CASES else None)

FIGURE_NAMES = (["fig06_gallery", "fig07_sphere_torus"]
                + (["fig08_ellipsoids"] if GRID else []) + ["fig09_instability"]
                + (["fig11_pose"] if POSES else []) + list(DISTORTION_FIGURES)
                + (["fig16_remeshing"] if _SHOWN else []) + ["fig_runtime"])
FIGURES = [p for name in FIGURE_NAMES for p in _figure(name).values()]
COLORED = ([g["colored"] for g in GALLERY_PARAMS]
           + [f"results/colored/{name}.ply" for name in DISTORTION_FIGURES]
           + (["results/colored/fig16_remeshing.ply"] if _SHOWN else []))


def _report(name, category):
    return report(f"results/figures/{name}.png", caption=f"captions/{name}.rst", category=category)


rule fig06_gallery:
    input:
        _files(GALLERY_PARAMS),
    output:
        png=_report("fig06_gallery", "Meshes"),
        pdf="results/figures/fig06_gallery.pdf",
        colored=[g["colored"] for g in GALLERY_PARAMS],
    params:
        meshes=GALLERY_PARAMS,
        code=CODE["reports"],
    log:
        "results/logs/figures/fig06_gallery.log",
    script:
        "fig06_gallery.py"


rule fig07_sphere_torus:
    input:
        _files(FIG07_PANELS),
    output:
        png=_report("fig07_sphere_torus", "Accuracy and instability"),
        pdf="results/figures/fig07_sphere_torus.pdf",
    params:
        panels=FIG07_PANELS,
        code=CODE["reports"],
    log:
        "results/logs/figures/fig07_sphere_torus.log",
    script:
        "fig07_sphere_torus.py"


rule fig08_ellipsoids:
    input:
        accuracy="results/tables/accuracy.csv",
        meshes="results/tables/meshes.csv",
    output:
        png=_report("fig08_ellipsoids", "Accuracy and instability"),
        pdf="results/figures/fig08_ellipsoids.pdf",
    params:
        methods=[m for m in ("t", "sdf") if m in METHODS],
        code=CODE["reports"],
    log:
        "results/logs/figures/fig08_ellipsoids.log",
    script:
        "fig08_ellipsoids.py"


rule fig09_instability:
    input:
        _files(_reference_runs(FIG["instability_mesh"])),
        table="results/tables/instability.csv",
    output:
        png=_report("fig09_instability", "Accuracy and instability"),
        pdf="results/figures/fig09_instability.pdf",
    params:
        mesh=FIG["instability_mesh"],
        runs=_reference_runs(FIG["instability_mesh"]),
        code=CODE["reports"],
    log:
        "results/logs/figures/fig09_instability.log",
    script:
        "fig09_instability.py"


rule fig11_pose:
    input:
        _files(POSES),
        table="results/tables/robustness.csv",
    output:
        png=_report("fig11_pose", "Robustness"),
        pdf="results/figures/fig11_pose.pdf",
    params:
        poses=POSES,
        code=CODE["reports"],
    log:
        "results/logs/figures/fig11_pose.log",
    script:
        "fig11_pose.py"


def distortion_figure_input(wildcards):
    return _files(_closeup(DISTORTION_FIGURES[wildcards.figure][0]))


def distortion_figure_closeup(wildcards):
    return _closeup(DISTORTION_FIGURES[wildcards.figure][0])


def distortion_figure_title(wildcards):
    return DISTORTION_FIGURES[wildcards.figure][1]


def distortion_figure_name(wildcards):
    return DISTORTION_FIGURES[wildcards.figure][0]


rule fig_distortion:
    input:
        distortion_figure_input,
        table="results/tables/robustness.csv",
    output:
        png=report("results/figures/{figure}.png", caption="captions/fig_distortion.rst",
                   category="Robustness", subcategory="{figure}"),
        pdf="results/figures/{figure}.pdf",
        colored="results/colored/{figure}.ply",
    wildcard_constraints:
        figure=_alternatives(list(DISTORTION_FIGURES)),
    params:
        title=distortion_figure_title,
        distortion=distortion_figure_name,
        closeup=distortion_figure_closeup,
        code=CODE["reports"],
    log:
        "results/logs/figures/{figure}.log",
    script:
        "fig_distortion.py"


rule fig16_remeshing:
    input:
        _files(REMESH_CASES),
        reference=f"results/meshes/{_REMESH_MESH}/reference.ply",
    output:
        png=_report("fig16_remeshing", "Robustness"),
        pdf="results/figures/fig16_remeshing.pdf",
        colored="results/colored/fig16_remeshing.ply",
    params:
        mesh=_REMESH_MESH,
        cases=REMESH_CASES,
        shown={"distortion": _SHOWN["distortion"], "level": _SHOWN["level"]} if _SHOWN else {},
        code=CODE["reports"],
    log:
        "results/logs/figures/fig16_remeshing.log",
    script:
        "fig16_remeshing.py"


rule fig_runtime:
    input:
        table="results/tables/runtime.csv",
    output:
        png=_report("fig_runtime", "Run time"),
        pdf="results/figures/fig_runtime.pdf",
    params:
        code=CODE["reports"],
    log:
        "results/logs/figures/fig_runtime.log",
    script:
        "fig_runtime.py"


rule report_html:
    input:
        figures=[f"results/figures/{name}.png" for name in FIGURE_NAMES],
        tables=TABLES,
    output:
        "results/report.html",
    params:
        figures=FIGURE_NAMES,
        config=config,
        configfiles=[str(p) for p in workflow.configfiles],
        names={"sphere": FIG["sphere"], "torus": FIG["torus"], "remeshing": FIG["remeshing"],
               "instability_mesh": FIG["instability_mesh"]},
        code=CODE["reports"],
    log:
        "results/logs/report.log",
    script:
        "report_html.py"
