"""lss.booms_stability: the rigid-link chain against a second, loop-by-loop derivation.

The chain's generalized forces, mass and Coriolis matrices are rebuilt here from their
definitions: the link midpoints by an explicit walk along the chain, their derivatives with
respect to the link angles by central differences, the loads of Eq 16 and of the solar
pressure evaluated at the midpoints, and the rotational springs EI/h from their energy. Small
chains (a few links), so that every check is exact to rounding and fast.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
from scipy import optimize

from lss import booms_stability as bs
from lss.errors import SolverError
from tests.designs import RAE_BOOM, RAE_ORBIT

BOOM, ORBIT = RAE_BOOM, RAE_ORBIT
# the Earth's centre three boom lengths away, sun and heating on: every load term counts
NEAR = replace(ORBIT, orbit_radius_m=3.0 * 228.6, sun_angle_rad=1.1, field="exact")
THETA0 = math.radians(22.5)
PHI = THETA0 + np.array([0.05, 0.12, 0.1, -0.02, -0.15, -0.3])  # a bent six-link chain


def _midpoints(phi, h):
    points, joint = [], np.zeros(2)
    for angle in phi:
        tangent = np.array([math.cos(angle), math.sin(angle)])
        points.append(joint + 0.5 * h * tangent)
        joint = joint + h * tangent
    return np.array(points), joint


def _midpoint_jacobian(phi, h, step=1.0e-6):
    """d r_i / d phi_k by central differences: shape (link i, coordinate, angle k)."""
    jac = np.empty((phi.size, 2, phi.size))
    for k in range(phi.size):
        up, down = phi.copy(), phi.copy()
        up[k] += step
        down[k] -= step
        jac[:, :, k] = (_midpoints(up, h)[0] - _midpoints(down, h)[0]) / (2 * step)
    return jac


def _loads(boom, env, phi, h):
    """Force on each link, lumped at its midpoint: the field of Eq 16 (or 20) and the sun."""
    mid, _ = _midpoints(phi, h)
    rho_w2 = boom.mass_per_length_kg_per_m * env.orbit_rate_rad_s**2
    if env.field == "exact":
        rx, ry = env.orbit_radius_m + mid[:, 0], mid[:, 1]
        factor = 1.0 - (env.orbit_radius_m / np.hypot(rx, ry)) ** 3
        field = np.stack([rho_w2 * factor * rx, rho_w2 * factor * ry], axis=1)
    else:
        field = np.stack([3.0 * rho_w2 * mid[:, 0], 0.0 * mid[:, 0]], axis=1)
    sun = np.sin(env.sun_angle_rad - phi)
    pressure = 4.0 / 3.0 * env.solar_pressure_pa * boom.diameter_m * sun * np.abs(sun)
    normal = np.stack([np.sin(phi), -np.cos(phi)], axis=1)
    return h * (field + pressure[:, None] * normal)


def _spring_energy(boom, env, theta0, phi, natural):
    previous = np.concatenate([[theta0], phi[:-1]])
    h = boom.length_m / phi.size
    return np.sum(boom.bending_stiffness_n_m2 / (2 * h) * (phi - previous + h * natural) ** 2)


def _expected_forces(boom, env, theta0, phi):
    h = boom.length_m / phi.size
    jac = _midpoint_jacobian(phi, h)
    external = np.einsum("ic,ick->k", _loads(boom, env, phi, h), jac)
    # thermal natural curvature at each joint, frozen at this configuration
    previous = np.concatenate([[theta0], phi[:-1]])
    kappa = boom.thermal_expansion_per_k * env.delta_t_max_k / boom.diameter_m
    natural = kappa * np.sin(env.sun_angle_rad - 0.5 * (phi + previous))
    internal = np.empty(phi.size)
    for k in range(phi.size):
        up, down = phi.copy(), phi.copy()
        up[k] += 1.0e-6
        down[k] -= 1.0e-6
        internal[k] = (
            -(
                _spring_energy(boom, env, theta0, up, natural)
                - _spring_energy(boom, env, theta0, down, natural)
            )
            / 2.0e-6
        )
    return external + internal


def _stiffness(env, phi, step=1.0e-6):
    """K = -dQ/dphi of the (separately checked) generalized forces, by central differences."""
    stiffness = np.empty((phi.size, phi.size))
    for k in range(phi.size):
        up, down = phi.copy(), phi.copy()
        up[k] += step
        down[k] -= step
        forces_up = bs.generalized_forces(BOOM, env, THETA0, up)
        stiffness[:, k] = -(forces_up - bs.generalized_forces(BOOM, env, THETA0, down)) / (2 * step)
    return stiffness


@pytest.mark.parametrize("env", [ORBIT, NEAR], ids=["eq20-field", "eq16-field"])
def test_generalized_forces_are_the_virtual_work_of_loads_and_springs(env):
    got = bs.generalized_forces(BOOM, env, THETA0, PHI)
    expected = _expected_forces(BOOM, env, THETA0, PHI)
    scale = np.max(np.abs(expected))
    assert got == pytest.approx(expected, abs=1.0e-7 * scale)


def test_generalized_forces_of_the_exact_field_differ_from_eq_20():
    exact = bs.generalized_forces(BOOM, NEAR, THETA0, PHI)
    linear = bs.generalized_forces(BOOM, replace(NEAR, field="linear"), THETA0, PHI)
    assert np.max(np.abs(exact - linear)) > 0.1 * np.max(np.abs(linear))


def test_mass_and_coriolis_matrices_of_the_lumped_masses():
    h = BOOM.length_m / PHI.size
    m = BOOM.mass_per_length_kg_per_m * h
    jac = _midpoint_jacobian(PHI, h)
    mass = m * np.einsum("ick,icl->kl", jac, jac)
    # Coriolis force -2 m w z x v on each mass; G q' is minus its generalized force
    z_cross = np.stack([-jac[:, 1, :], jac[:, 0, :]], axis=1)
    coriolis = 2.0 * ORBIT.orbit_rate_rad_s * m * np.einsum("ick,icl->kl", jac, z_cross)
    assert bs._mass_matrix(BOOM, PHI) == pytest.approx(mass, abs=1e-7 * np.max(mass))
    got = bs._coriolis_matrix(BOOM, PHI, ORBIT.orbit_rate_rad_s)
    assert got == pytest.approx(coriolis, abs=1e-7 * np.max(np.abs(coriolis)))
    assert got == pytest.approx(-got.T, abs=0)


def test_equilibrium_stiffness_and_oscillation_frequencies():
    chain = bs.chain_equilibrium(BOOM, NEAR, THETA0, 6)
    phi = chain.link_angles_rad
    # the equilibrium: zero generalized force; the reported residual is its size in EI/h
    h = BOOM.length_m / 6
    forces = _expected_forces(BOOM, NEAR, THETA0, phi)
    assert np.max(np.abs(forces)) < 1.0e-6 * BOOM.bending_stiffness_n_m2 / h
    recomputed = np.max(np.abs(bs.generalized_forces(BOOM, NEAR, THETA0, phi))) * h
    assert chain.residual == pytest.approx(
        recomputed / BOOM.bending_stiffness_n_m2, rel=1e-9, abs=0
    )
    assert isinstance(chain.residual, float) and chain.residual < 1.0e-10
    # joints: the explicit walk along the links
    _, tip = _midpoints(phi, h)
    assert chain.tip == pytest.approx(tuple(tip), abs=1e-9)
    assert chain.x_m[0] == 0.0 and chain.y_m[0] == 0.0 and chain.x_m.size == 7
    # frequencies: eigenvalues of M^-1 K with K = -dQ/dphi (central differences here)
    stiffness = _stiffness(NEAR, phi)
    jac = _midpoint_jacobian(phi, h)
    mass = BOOM.mass_per_length_kg_per_m * h * np.einsum("ick,icl->kl", jac, jac)
    expected = np.sort(np.linalg.eigvals(np.linalg.solve(mass, stiffness)).real)
    expected /= NEAR.orbit_rate_rad_s**2
    assert np.sort(chain.omega_sq_ratio.real) == pytest.approx(expected, rel=1e-4, abs=0)
    assert list(chain.omega_sq_ratio.real) == sorted(chain.omega_sq_ratio.real)
    assert chain.lowest_frequency_ratio == pytest.approx(math.sqrt(expected[0]), rel=1e-4, abs=0)


# thirty times the sun's pressure and ten times its heating: the non-conservative loads then
# make the spectrum visibly lopsided (growth rates up to a tenth of the orbit rate)
SUNNY = replace(ORBIT, solar_pressure_pa=30 * ORBIT.solar_pressure_pa, delta_t_max_k=11.1111)


def test_gyroscopic_exponents_and_their_summary():
    chain = bs.chain_equilibrium(BOOM, SUNNY, THETA0, 6)
    phi = chain.link_angles_rad
    h = BOOM.length_m / 6
    stiffness = _stiffness(SUNNY, phi)
    jac = _midpoint_jacobian(phi, h)
    m = BOOM.mass_per_length_kg_per_m * h
    mass = m * np.einsum("ick,icl->kl", jac, jac)
    z_cross = np.stack([-jac[:, 1, :], jac[:, 0, :]], axis=1)
    coriolis = 2.0 * SUNNY.orbit_rate_rad_s * m * np.einsum("ick,icl->kl", jac, z_cross)
    # M q'' + G q' + K q = 0 with q = e^{s t}: det(s^2 M + s G + K) = 0 at each exponent
    got = bs.gyroscopic_exponents(BOOM, SUNNY, THETA0, chain)
    assert got.size == 12
    for s_over_w in got:
        s = s_over_w * SUNNY.orbit_rate_rad_s
        matrix = np.linalg.solve(mass, s * s * mass + s * coriolis + stiffness)
        singular = np.linalg.svd(matrix, compute_uv=False)
        assert singular[-1] < 1e-5 * singular[0]
    assert np.max(got.real) > 0.09 > 0.06 > -np.min(got.real)  # not symmetric about Re s = 0
    summary = bs.gyroscopic_stability(BOOM, SUNNY, THETA0, chain)
    worst = got[np.argmax(got.real)]
    assert summary.max_growth_ratio == worst.real
    assert summary.growing_frequency_ratio == abs(worst.imag)
    upper = got[got.imag > 0]
    assert summary.lowest_frequency_ratio == np.min(upper.imag)
    growing = upper[upper.real > 0]
    needed = np.max(growing.real / growing.imag) if growing.size else 0.0
    assert summary.damping_ratio_needed == needed


def test_chain_that_cannot_reach_equilibrium_names_its_inputs():
    strong = replace(ORBIT, solar_pressure_pa=100 * ORBIT.solar_pressure_pa, delta_t_max_k=33.3)
    with pytest.raises(SolverError) as caught:
        bs.chain_equilibrium(BOOM, strong, THETA0, 6)
    text = str(caught.value)
    assert "rigid-link chain equilibrium (6 links) did not converge" in text
    assert "theta0=22.5 deg, alpha=90 deg, residual=" in text


def test_stability_flags_of_hand_made_spectra():
    def chain(values):
        return bs.ChainEquilibrium(np.zeros(2), np.zeros(3), np.zeros(3), np.array(values), 0.0)

    assert chain([1.0 + 0j, 4.0 + 0j]).stable
    assert chain([1.0, 4.0]).lowest_frequency_ratio == 1.0
    assert not chain([-1.0 + 0j, 4.0 + 0j]).stable
    assert math.isnan(chain([-1.0, 4.0]).lowest_frequency_ratio)
    assert not chain([0.0, 4.0]).stable
    assert not chain([1.0 + 1e-3j, 4.0 + 0j]).stable  # flutter: complex squared frequency
    assert chain([1.0 + 1e-12j, 4.0 + 0j]).stable


def test_search_finds_the_distinct_equilibria_of_a_soft_boom():
    soft = replace(BOOM, bending_stiffness_n_m2=4.13253e-2)
    curls, bends = (-6.0, -3.0, 0.0, 3.0, 6.0), (-3.0, 0.0, 3.0)
    found = bs.search_equilibria(soft, ORBIT, THETA0, 10, curls, bends, 1.0)
    assert found.starts == 15
    assert 0 < found.converged <= found.starts
    tips = [eq.tip for eq in found.equilibria]
    assert len(tips) >= 2
    assert all(math.dist(a, b) >= 1.0 for i, a in enumerate(tips) for b in tips[i + 1 :])
    # each is an equilibrium (zero generalized force) and exactly one of them is stable
    h = soft.length_m / 10
    for eq in found.equilibria:
        forces = bs.generalized_forces(soft, ORBIT, THETA0, eq.link_angles_rad)
        assert np.max(np.abs(forces)) < 1e-9 * soft.bending_stiffness_n_m2 / h
        assert eq.x_m.size == 11 and eq.link_angles_rad.size == 10
        # the reported residual is the size of that force in EI/h, as chain_equilibrium's
        size = np.max(np.abs(forces)) * h / soft.bending_stiffness_n_m2
        assert eq.residual == pytest.approx(size, rel=1e-9, abs=0.0) and eq.residual < 1e-9
    stable = [eq for eq in found.equilibria if eq.stable]
    assert len(stable) == 1
    near_straight = bs.chain_equilibrium(soft, ORBIT, THETA0, 10)
    assert stable[0].tip == pytest.approx(near_straight.tip, abs=1e-6)
    # with no distance below which tips count as the same, every converged start is kept
    every = bs.search_equilibria(soft, ORBIT, THETA0, 10, curls, bends, 0.0)
    assert len(every.equilibria) == every.converged == found.converged
    one = bs.search_equilibria(soft, ORBIT, THETA0, 10, (0.0,), (0.0,), 1.0)
    assert (one.starts, one.converged, len(one.equilibria)) == (1, 1, 1)
    assert one.equilibria[0].tip == pytest.approx(near_straight.tip, abs=1e-6)
    # each start is theta0 + c s/l + b (s/l)^2 at the link midpoints, followed by Newton
    mid = (np.arange(10) + 0.5) / 10
    for curl, bend in ((-6.0, 0.0), (3.0, -3.0), (6.0, 3.0), (-3.0, 3.0)):
        single = bs.search_equilibria(soft, ORBIT, THETA0, 10, (curl,), (bend,), 1.0)
        newton = optimize.root(
            lambda p: (
                bs.generalized_forces(soft, ORBIT, THETA0, p) / (soft.bending_stiffness_n_m2 / h)
            ),
            THETA0 + curl * mid + bend * mid**2,
            method="hybr",
        )
        if single.converged:
            assert single.equilibria[0].link_angles_rad == pytest.approx(newton.x, abs=1e-9)
        else:
            assert not newton.success or np.max(np.abs(newton.fun)) > 1e-9
