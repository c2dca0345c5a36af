import numpy as np
import pytest


@pytest.fixture(autouse=True)
def raise_on_floating_point_errors():
    """Every test runs with numpy errors raised: no silent NaN or overflow."""
    with np.errstate(all="raise"):
        yield


#: Test files that run pipelines or long solves, slowest first: the two workers of
#: pytest-xdist (one file at a time each, --dist=loadfile) start them first, so that the
#: many quick files fill in around them and both workers finish together.
SLOW_FILES = ("test_slurm.py", "test_workflow.py", "test_report.py", "test_drop.py",
              "test_lens.py", "test_benchmarks.py", "test_provenance.py", "test_coupled.py", "test_tip.py",
              "test_corner.py", "test_cf.py", "test_accuracy.py", "test_docs.py")


def pytest_collection_modifyitems(items):
    """The slow files first, in the order of :data:`SLOW_FILES`; the others as collected."""
    def rank(item):
        name = item.path.name
        return SLOW_FILES.index(name) if name in SLOW_FILES else len(SLOW_FILES)

    items.sort(key=rank)
