# Config loading and validation, the case grid, and helpers shared by the rules.
import wetsim
from snakemake.exceptions import WorkflowError
from snakemake.utils import validate
from wetsim.scene import ParameterError
from wetsim.study import expand_config

validate(config, "../schemas/config.schema.yaml")

try:
    CASES = expand_config(config)
except ParameterError as error:
    raise WorkflowError(f"invalid config: {error}") from None

# One file per case, shared by every study that contains it.
ALL_CASES = {case_id: case for cases in CASES.values() for case_id, case in cases.items()}

for _kind, _entries in (("figures", config["figures"]), ("tables", config["tables"])):
    for _name, _entry in _entries.items():
        for _study in _entry["studies"]:
            if _study not in CASES:
                raise WorkflowError(
                    f"invalid config: {_kind}.{_name}.studies: {_study!r} is not one of "
                    f"the studies ({', '.join(CASES)})"
                )

# Figures drawn from the case files (interface profiles), not only from datasets.
PROFILE_OUTPUTS = {"fig1_profiles"}

# Results depend on the solver: a new wetsim version reruns every case.
SOLVER_VERSION = wetsim.__version__


wildcard_constraints:
    case=r"[A-Za-z0-9_.+-]+",
    study=r"[A-Za-z0-9_-]+",


def case_files(study):
    return [f"results/cases/{case_id}.nc" for case_id in CASES[study]]


def study_datasets(kind, name):
    """Dataset files of the studies that figure or table ``name`` is drawn from."""
    return [f"results/datasets/{study}.nc" for study in config[kind][name]["studies"]]


def study_cases(kind, name):
    """Case files of the studies of figure or table ``name`` (for profiles)."""
    return [path for study in config[kind][name]["studies"] for path in case_files(study)]


def all_outputs():
    outputs = [f"results/datasets/{study}.nc" for study in CASES]
    for name in config["figures"]:
        outputs += [f"results/figures/{name}.pdf", f"results/figures/{name}.png"]
    for name in config["tables"]:
        outputs += [f"results/tables/{name}.csv", f"results/tables/{name}.md"]
    return outputs
