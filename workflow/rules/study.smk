# The accuracy-cost study (config 'study'): `snakemake --cores 2 accuracy_cost`.
# Its runs are scenes named study_<scene>_<knob>_<label>, run by the ordinary stage rules.


rule accuracy_cost:
    input:
        study_inputs,
    output:
        settings=report(
            f"{RESULTS}/study/settings.csv",
            caption="../report/study_settings.rst",
            category="Accuracy-cost study",
        ),
        presets=report(
            f"{RESULTS}/study/presets.csv",
            caption="../report/study_presets.rst",
            category="Accuracy-cost study",
        ),
        error_vs_time=report(
            f"{RESULTS}/study/error_vs_time.png",
            caption="../report/study_error_vs_time.rst",
            category="Accuracy-cost study",
        ),
        drag=report(
            f"{RESULTS}/study/drag.csv",
            caption="../report/study_drag.rst",
            category="Accuracy-cost study",
        ),
        drag_plot=report(
            f"{RESULTS}/study/drag.png",
            caption="../report/study_drag.rst",
            category="Accuracy-cost study",
        ),
        pareto=report(
            f"{RESULTS}/study/pareto.png",
            caption="../report/study_pareto.rst",
            category="Accuracy-cost study",
        ),
    log:
        "logs/study/accuracy_cost.log",
    conda:
        "../../envs/pamflow.yaml"
    threads: 1
    resources:
        mem_mb=2000,
    params:
        plan=STUDY.as_params() if STUDY else {},
    script:
        "../../scripts/accuracy_cost.py"
