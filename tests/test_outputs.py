"""The outputs' registry (wetsim.outputs): every module of the package that draws or
tabulates is an output with the whole interface of its kind, and the helpers are none."""

import pkgutil

from wetsim import outputs

#: The parts of an output module of each kind, beside the one that makes it of that kind.
PARTS = {"figure": ("figure_caption", "READS_CASE_FILES"), "table": ("table_caption",)}


def test_every_output_module_has_the_whole_interface_of_its_kind():
    for kind, parts in PARTS.items():
        for name in outputs.names(kind):
            module = outputs.output(name)
            assert all(hasattr(module, part) for part in parts), (kind, name)


def test_the_outputs_are_the_modules_that_draw_or_tabulate():
    modules = {module.name for module in pkgutil.iter_modules(outputs.__path__)}
    figures, tables = set(outputs.names("figure")), set(outputs.names("table"))
    assert figures & tables == {"double_transition"}
    assert modules - figures - tables == {"common", "style", "accuracy_cost"}
    assert {name for name in figures if outputs.output(name).READS_CASE_FILES} == {
        "fig1_profiles", "lens_profiles"}
