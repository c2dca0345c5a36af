import numpy as np
import pytest


@pytest.fixture(autouse=True)
def raise_on_floating_point_errors():
    """Every test runs with numpy errors raised: no silent NaN or overflow."""
    with np.errstate(all="raise"):
        yield
