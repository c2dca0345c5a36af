# The figures, drawn from the study datasets by their output modules (wetsim.outputs), in
# Snakemake's process (common.smk, in_process).


rule figure:
    input:
        datasets=lambda wildcards: study_datasets(FIGURES[wildcards.figure]),
        cases=lambda wildcards: (
            study_cases(FIGURES[wildcards.figure]) if reads_case_files(wildcards.figure) else []
        ),
    output:
        pdf="results/figures/{figure}.pdf",
        png=report(
            "results/figures/{figure}.png",
            caption="../report/caption.rst",
            category="Figures",
            subcategory="Paper figures",
        ),
        caption="results/figures/{figure}.caption.rst",
    log:
        "results/logs/figures/{figure}.log",
    wildcard_constraints:
        figure="|".join(FIGURES) or "(?!)",
    localrule: True
    params:
        figure=lambda wildcards: wildcards.figure,
        # redrawn when its output module changes (wetsim.io.provenance.source_hash)
        code=lambda wildcards: drawing_code(wildcards.figure),
    run:
        in_process(
            log[0],
            "write_figure",
            params.figure,
            input.datasets,
            input.cases,
            output.pdf,
            output.png,
            output.caption,
        )


rule scene_figure:
    """A figure of the scene of --config scene=PATH, drawn as the paper's figure of its kind."""
    input:
        datasets=lambda wildcards: study_datasets(SCENE_FIGURES[wildcards.figure]),
        cases=lambda wildcards: (
            study_cases(SCENE_FIGURES[wildcards.figure])
            if reads_case_files(SCENE_FIGURE_OUTPUTS[wildcards.figure])
            else []
        ),
    output:
        pdf="results/scenes/{scene}/{figure}.pdf",
        png=report(
            "results/scenes/{scene}/{figure}.png",
            caption="../report/caption.rst",
            category="Scene {scene}",
            subcategory="Figures",
        ),
        caption="results/scenes/{scene}/{figure}.caption.rst",
    log:
        "results/logs/scenes/{scene}/{figure}.log",
    wildcard_constraints:
        scene=SCENE.name if SCENE else "(?!)",
        figure="|".join(SCENE_FIGURES) or "(?!)",
    localrule: True
    params:
        figure=lambda wildcards: SCENE_FIGURE_OUTPUTS[wildcards.figure],
        options=lambda wildcards: scene_figure_options(wildcards.figure),
        code=lambda wildcards: drawing_code(SCENE_FIGURE_OUTPUTS[wildcards.figure]),
    run:
        in_process(
            log[0],
            "write_figure",
            params.figure,
            input.datasets,
            input.cases,
            output.pdf,
            output.png,
            output.caption,
            params.options,
        )
