# Stage 5: the figures (results/figures/NAME.png and .pdf, marked for snakemake --report),
# the coloured PLYs for MeshLab (results/colored/) and the HTML report.
#
# One step draws every figure (draw_figure.py): the function of the figure's module
# (reports/figures.py) on the figure's arguments (FIGURE_ARGS, reports/common.smk), whose
# results/ paths are the job's inputs. The rules differ only in the coloured PLYs they write.


include: "common.smk"


rule figure:
    input:
        figure_files,
    output:
        png=figure_report("results/figures/{figure}.png"),
        pdf="results/figures/{figure}.pdf",
    log:
        "results/logs/figures/{figure}.log",
    wildcard_constraints:
        figure=alternatives(PLAIN_FIGURES),
    localrule: True
    params:
        figure=figure_name,  # the caption's
        module=figure_module,
        args=figure_args,
        code=step_code("draw_figure.py", figure_modules),
        variants=VARIANTS,  # their colours and labels
    script:
        "draw_figure.py"


# The figures that colour one mesh by their local error, for MeshLab: Figures 12 to 16.
use rule figure as fig_distortion with:
    output:
        png=figure_report("results/figures/{figure}.png"),
        pdf="results/figures/{figure}.pdf",
        colored="results/colored/{figure}.ply",
    wildcard_constraints:
        figure=alternatives(ONE_PLY_FIGURES),


# The figures whose PLYs are named per mesh or case (Figure 6's gallery, Figure 17's
# segmentations): one rule each, named after the figure.
for _name in OWN_PLY_FIGURES:

    rule:
        name:
            _name
        input:
            figure_input(_name),
        output:
            png=figure_report(f"results/figures/{_name}.png", _name),
            pdf=f"results/figures/{_name}.pdf",
            colored=_PLYS[_name],
        log:
            f"results/logs/figures/{_name}.log",
        localrule: True
        params:
            figure=_name,  # the caption's
            module=figure_entry(_name).module,
            args=FIGURE_ARGS[_name],
            code=step_code("draw_figure.py", figure_code(_name)),
            variants=VARIANTS,  # their colours and labels
        script:
            "draw_figure.py"


rule viewer:
    input:
        viewer_files,
    output:
        "results/viewer/{mesh}.html",
    log:
        "results/logs/viewer/{mesh}.log",
    wildcard_constraints:
        mesh=alternatives(VIEWER_MESHES),
    localrule: True
    params:
        page=viewer_params,
        code=step_code("viewer_page.py"),
    script:
        "viewer_page.py"


rule viewer_index:
    input:
        list(VIEWER_PAGES.values()),
    output:
        VIEWER_INDEX,
    log:
        "results/logs/viewer/index.log",
    localrule: True
    params:
        meshes=[
            {"name": m, "page": f"{m}.html", "facets": MESHES[m]["facets"]} for m in VIEWER_MESHES
        ],
        code=step_code("viewer_index.py"),
    script:
        "viewer_index.py"


rule report_html:
    input:
        figures=[f"results/figures/{name}.png" for name in FIGURE_NAMES],
        tables=TABLES,
        viewer=VIEWER_INDEX,
    output:
        "results/report.html",
    log:
        "results/logs/report.log",
    localrule: True
    params:
        figures=FIGURE_NAMES,
        config=config,
        configfiles=CONFIG_FILES,
        invocation_started=INVOCATION_STARTED,
        lock_sha256=lock_sha256(ROOT / "uv.lock"),  # a new lock rewrites the page
        logs="results/logs",
        names={
            "sphere": FIG["sphere"],
            "torus": FIG["torus"],
            "remeshing": FIG["remeshing"],
            "instability_mesh": FIG["instability_mesh"],
            "poses": FIG["poses"],
            "k_sweep": FIG["k_sweep"] if K_SWEEP else None,
            "segmentation_figure": SEG["figure"],
        },
        viewers=FIGURE_VIEWERS,
        code=step_code("report_html.py"),
    script:
        "report_html.py"
