# The paper's figures, drawn from the study datasets.


rule figure:
    input:
        datasets=lambda wildcards: study_datasets(FIGURES[wildcards.figure]),
        cases=lambda wildcards: (
            study_cases(FIGURES[wildcards.figure])
            if wildcards.figure in PROFILE_OUTPUTS
            else []
        ),
    output:
        pdf="results/figures/{figure}.pdf",
        png=report("results/figures/{figure}.png", caption="../report/caption.rst",
                   category="Figures", subcategory="Paper figures"),
        caption="results/figures/{figure}.caption.rst",
    params:
        figure=lambda wildcards: wildcards.figure,
        # redrawn when the drawing code changes (wetsim.provenance.source_hash)
        code=DRAWING_CODE["figure"],
    wildcard_constraints:
        figure="|".join(FIGURES) or "(?!)",
    log:
        "results/logs/figures/{figure}.log",
    script:
        "../scripts/figure.py"


rule scene_figure:
    """A figure of the scene of --config scene=PATH, drawn as the paper's figure of its kind."""
    input:
        datasets=lambda wildcards: study_datasets(SCENE_FIGURES[wildcards.figure]),
        cases=lambda wildcards: (
            study_cases(SCENE_FIGURES[wildcards.figure])
            if SCENE_FIGURE_FUNCTIONS[wildcards.figure] in PROFILE_OUTPUTS
            else []
        ),
    output:
        pdf="results/scenes/{scene}/{figure}.pdf",
        png=report("results/scenes/{scene}/{figure}.png", caption="../report/caption.rst",
                   category="Scene {scene}", subcategory="Figures"),
        caption="results/scenes/{scene}/{figure}.caption.rst",
    params:
        figure=lambda wildcards: SCENE_FIGURE_FUNCTIONS[wildcards.figure],
        code=DRAWING_CODE["figure"],
    wildcard_constraints:
        scene=SCENE.name if SCENE else "(?!)",
        figure="|".join(SCENE_FIGURES) or "(?!)",
    log:
        "results/logs/scenes/{scene}/{figure}.log",
    script:
        "../scripts/figure.py"
