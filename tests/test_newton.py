"""Newton's method with Broyden-updated LU factors (wetsim.numerics.newton)."""

import numpy as np
from scipy.linalg import lu_factor

from wetsim.numerics.newton import BroydenInverse, newton


def explicit(inverse, n):
    return np.column_stack([inverse.apply(e) for e in np.eye(n)])


def test_broyden_update_meets_the_secant_condition_and_keeps_its_transpose():
    """After an update H maps the change of residual y to the step s (Broyden's secant
    condition), and apply_transposed is the transpose of apply."""
    rng = np.random.default_rng(4)
    n = 12
    jacobian = np.eye(n) * 3.0 + 0.3 * rng.standard_normal((n, n))
    inverse = BroydenInverse(lu_factor(jacobian))
    for _ in range(4):
        s, y = rng.standard_normal(n), rng.standard_normal(n)
        inverse.update(s, y)
        assert np.allclose(inverse.apply(y), s, rtol=0, atol=1e-12)
    matrix = explicit(inverse, n)
    transposed = np.column_stack([inverse.apply_transposed(e) for e in np.eye(n)])
    assert np.allclose(transposed, matrix.T, rtol=0, atol=1e-12)


def test_reused_factors_converge_to_the_root_of_newton():
    """A nonlinear system whose Jacobian changes along the way: the chord steps with
    Broyden's updates reach the same root as Newton with a fresh Jacobian every step,
    with fewer Jacobians."""
    rng = np.random.default_rng(7)
    n = 20
    A = np.eye(n) * 4.0 + rng.standard_normal((n, n)) / np.sqrt(n)
    b = rng.standard_normal(n)
    calls = {"jacobian": 0}

    def residual(z):
        return A @ z + 0.5 * np.sin(z) + 0.1 * z ** 3 - b

    def jacobian(z):
        calls["jacobian"] += 1
        return A + np.diag(0.5 * np.cos(z) + 0.3 * z ** 2)

    z_newton, norm, _, _, stop = newton(residual, jacobian, np.zeros(n), 1e-12, 50, (n, 10.0))
    assert stop == "converged" and norm <= 1e-12
    fresh_jacobians = calls["jacobian"]
    calls["jacobian"] = 0
    z_reuse, norm, _, _, stop = newton(residual, jacobian, np.zeros(n), 1e-12, 50, (n, 10.0),
                                       reuse=True)
    assert stop == "converged" and norm <= 1e-12
    assert np.allclose(z_reuse, z_newton, rtol=0, atol=1e-11)
    assert calls["jacobian"] < fresh_jacobians
