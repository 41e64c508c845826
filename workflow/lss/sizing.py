"""Antenna-stick sizing for displacement accuracy (Freeman 1986, Chapter 2 and Section 4.2).

A stick segment of length 2L is a beam between two hinged joints, loaded by the centrifugal
acceleration Omega^2 R acting on the stick and its antenna elements. A step imperfection delta in
EI makes the computed displacement wrong by (Eq 2.4, simply supported ends)

    eps = k * g(delta) * Q0 L^4 / (E0 I0),      k = 5/24,  g = delta / (1 + delta),

and the stick must keep eps, times a load margin, below a quarter wavelength. This fixes the
ratio I0/A_s (Eq 2.6), hence the tube diameter (Eq 2.8) or the truss width (Eq 2.12); the truss
then gets an integer bay count (Eq 2.14) and longerons and diagonals sized against Euler buckling
(Eqs 2.16-2.26). The coefficient k and the law g are parameters, so that clamped ends (Appendix
A, Eqs A.15 and A.22) use the same functions.

SI units throughout; spin rates in rad/s.

API for other stages:
- ``basis_from_config(cfg)`` -> :class:`StickBasis` from a ``sizing`` config block; change
  ``error_coefficient`` / ``imperfection_law`` with ``dataclasses.replace`` for clamped ends;
- ``design_tube(basis, spin, 2L, mode)`` -> :class:`TubeDesign`,
  ``design_truss(basis, spin, 2L, phi_deg, mode)`` -> :class:`TrussDesign`, with the mass
  ratio m_r by ``mode`` in :data:`MASS_RATIO_MODES`;
- ``required_gyration_ratio``, ``displacement_error``, ``achieved_margin`` for checks.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from lss.errors import DesignError, SolverError

MASS_RATIO_MODES = ("none", "single_update", "fixed_point")
IMPERFECTION_LAWS = ("step", "linear")


@dataclass(frozen=True)
class StickBasis:
    """The inputs of the Chapter-2 sizing other than spin rate and segment length."""

    specific_stiffness_m2_per_s2: float  # E0 / rho_s as used in Eqs 2.6-2.26
    density_kg_per_m3: float  # rho_s, for the mass (Eqs 2.9, 2.27)
    wall_thickness_m: float  # t, every tube and truss rod
    stick_length_m: float  # 2s
    element_mass_per_length_kg_per_m: float  # antenna elements, smeared along the stick
    radius_m: float  # R, spin axis to stick
    allowed_error_m: float  # c / (4 f)
    load_margin: float  # 1.5 of Eq 2.6
    buckling_safety_factor: float  # 1.5 of Eqs 2.19 and 2.25
    error_coefficient: float  # k: 5/24 simply supported (Eq 2.4)
    imperfection: float  # delta
    imperfection_law: str = "step"  # g(delta): "step" delta/(1+delta), "linear" delta

    def __post_init__(self):
        if self.imperfection_law not in IMPERFECTION_LAWS:
            raise ValueError(f"imperfection_law must be one of {IMPERFECTION_LAWS}")

    @property
    def error_factor(self) -> float:
        """k g(delta): the displacement error per unit Q0 L^4 / (E0 I0)."""
        return self.error_coefficient * imperfection_sensitivity(
            self.imperfection, self.imperfection_law
        )

    @property
    def element_mass_kg(self) -> float:
        return self.element_mass_per_length_kg_per_m * self.stick_length_m


def imperfection_sensitivity(delta: float, law: str = "step") -> float:
    """g(delta): delta/(1+delta) for a step in EI (Eqs 2.4, A.9, A.15), delta for A.22."""
    if law == "step":
        return delta / (1.0 + delta)
    if law == "linear":
        return delta
    raise ValueError(f"unknown imperfection law {law!r}")


def allowed_displacement_error(
    speed_of_light_m_per_s: float, frequency_hz: float, wavelength_fraction: float
) -> float:
    """The displacement accuracy: a fraction of the radiated wavelength c/f (Section 1.1)."""
    return wavelength_fraction * speed_of_light_m_per_s / frequency_hz


def specific_stiffness(
    youngs_modulus_pa: float, density_kg_per_m3: float, significant_digits: int = 0
) -> float:
    """E/rho, rounded to ``significant_digits`` when positive (the thesis used 7.240e7)."""
    value = youngs_modulus_pa / density_kg_per_m3
    if significant_digits > 0:
        exponent = math.floor(math.log10(abs(value)))
        value = round(value, significant_digits - 1 - exponent)
    return value


def required_gyration_ratio(
    basis: StickBasis, spin_rad_s: float, segment_length_m: float, mass_ratio: float
) -> float:
    """Least I0/A_s [m^2] that keeps margin * eps below the allowed error (Eq 2.6)."""
    half = segment_length_m / 2.0
    load_per_unit_density = (1.0 + mass_ratio) * spin_rad_s**2 * basis.radius_m
    return (
        basis.load_margin
        / basis.allowed_error_m
        * basis.error_factor
        * load_per_unit_density
        * half**4
        / basis.specific_stiffness_m2_per_s2
    )


def displacement_error(
    basis: StickBasis,
    spin_rad_s: float,
    segment_length_m: float,
    mass_per_length_kg_per_m: float,
    bending_stiffness_n_m2: float,
) -> float:
    """eps of Eq 2.4 for a given load Q0 = m' Omega^2 R and stiffness E0 I0."""
    half = segment_length_m / 2.0
    load = mass_per_length_kg_per_m * spin_rad_s**2 * basis.radius_m
    return basis.error_factor * load * half**4 / bending_stiffness_n_m2


def nominal_deflection_basis(basis: StickBasis) -> StickBasis:
    """The basis that sizes on the *whole* centre deflection w0(L) = k Q0 L^4/(E0 I0) (Eq 2.2)
    instead of its error: g(delta) replaced by 1 (the Chapter 2 introduction's first attempt)."""
    return replace(basis, imperfection=1.0, imperfection_law="linear")


def basis_from_config(cfg: dict) -> StickBasis:
    """The :class:`StickBasis` of a ``sizing`` config block (plain dict, units in the key names)."""
    return StickBasis(
        specific_stiffness_m2_per_s2=specific_stiffness(
            cfg["youngs_modulus_pa"],
            cfg["density_kg_per_m3"],
            cfg["specific_stiffness_significant_digits"],
        ),
        density_kg_per_m3=cfg["density_kg_per_m3"],
        wall_thickness_m=cfg["wall_thickness_m"],
        stick_length_m=cfg["stick_length_m"],
        element_mass_per_length_kg_per_m=cfg["element_mass_per_length_kg_per_m"],
        radius_m=cfg["radius_m"],
        allowed_error_m=allowed_displacement_error(
            cfg["speed_of_light_m_per_s"],
            cfg["wave_frequency_hz"],
            cfg["accuracy_wavelength_fraction_1"],
        ),
        load_margin=cfg["load_margin_1"],
        buckling_safety_factor=cfg["buckling_safety_factor_1"],
        error_coefficient=cfg["error_coefficient_1"],
        imperfection=cfg["imperfection_1"],
        imperfection_law=cfg["imperfection_law"],
    )


@dataclass(frozen=True)
class TubeDesign:
    """Thin-walled round tube stick (Eqs 2.7b-2.9)."""

    spin_rad_s: float
    segment_length_m: float
    mass_ratio: float  # m_r used in the sizing
    H_m: float  # outer diameter
    t_m: float
    A_m2: float
    I_m4: float
    mass_kg: float  # one stick, without joints or antenna elements


def tube_design(
    basis: StickBasis,
    spin_rad_s: float,
    segment_length_m: float,
    mass_ratio: float = 0.0,
) -> TubeDesign:
    """Round tube of the least diameter meeting Eq 2.6 with I0/A_s = H^2/8 (Eqs 2.7b, 2.8)."""
    diameter = math.sqrt(
        8.0 * required_gyration_ratio(basis, spin_rad_s, segment_length_m, mass_ratio)
    )
    t = basis.wall_thickness_m
    area = math.pi * diameter * t
    return TubeDesign(
        spin_rad_s=spin_rad_s,
        segment_length_m=segment_length_m,
        mass_ratio=mass_ratio,
        H_m=diameter,
        t_m=t,
        A_m2=area,
        I_m4=area * diameter**2 / 8.0,
        mass_kg=basis.density_kg_per_m3 * area * basis.stick_length_m,
    )


@dataclass(frozen=True)
class TrussDesign:
    """Three-longeron double-laced truss stick (Eqs 2.10-2.27), thin-walled tubular rods."""

    spin_rad_s: float
    segment_length_m: float
    mass_ratio: float
    phi_deg: float  # diagonal angle from the normal to the longerons
    H_required_m: float  # Eq 2.12, before the bay count is made an integer
    bays: int  # per segment, Eq 2.14
    H_m: float  # H_s, longeron spacing from the integer bay count
    D_longeron_m: float  # Eq 2.22
    D_diagonal_m: float  # Eq 2.26
    t_m: float
    A_longeron_m2: float
    A_diagonal_m2: float
    A_m2: float  # rod area per unit stick length, diagonals counted along their length
    I_m4: float  # Eq 2.11 with the integer-bay spacing: A_l H_s^2 / 2
    mass_kg: float  # Eq 2.27, one stick without joints or antenna elements

    @property
    def bay_length_m(self) -> float:
        return self.segment_length_m / self.bays


BAY_ROUNDINGS = {"floor": math.floor, "nearest": round, "ceil": math.ceil}


def integer_bay_count(
    segment_length_m: float, width_m: float, phi_rad: float, rounding: str = "floor"
) -> int:
    """b = INT(2L / (H tan phi)) (Eq 2.14): truncation widens the truss, never narrows it.

    ``rounding`` other than ``floor`` exists only to show which rule the tables used."""
    bays = int(BAY_ROUNDINGS[rounding](segment_length_m / (width_m * math.tan(phi_rad))))
    if bays < 1:
        raise DesignError(
            f"truss of width {width_m:.4g} m at diagonal angle {math.degrees(phi_rad):.4g} deg "
            f"does not fit one bay into a {segment_length_m:.4g} m segment"
        )
    return bays


def truss_width_eq_2_15_as_printed(
    segment_length_m: float, width_m: float, phi_rad: float
) -> float:
    """Eq 2.15 exactly as printed, H_s = (2L/tan phi) INT[(tan phi / 2L) H]: kept only to show
    that it does not compute the text's integer-bay spacing (the INT argument is 1/b)."""
    tan_phi = math.tan(phi_rad)
    return segment_length_m / tan_phi * math.floor(tan_phi / segment_length_m * width_m)


LOAD_MODELS = ("thesis", "consistent")
# A_s ~ 9 A_l: the stick's area as the thesis writes it for the truss (Eqs 2.10, 2.11)
THESIS_AREA_RATIO = 9.0


def rod_diameter_coefficient(buckling_safety_factor: float, area_ratio: float) -> float:
    """8 n (2 kappa / sqrt 3): the factor of D_l^2 and D_d^2 in Eqs 2.22 and 2.26, for the
    buckling safety factor n and the ratio kappa of the stick's area to one longeron's."""
    return 8.0 * buckling_safety_factor * 2.0 * area_ratio / math.sqrt(3.0)


def consistent_area_ratio(bays: int, phi_rad: float) -> float:
    """kappa = A_s / A_l when both rod types carry the whole stick's load: D_d/D_l =
    (b sin^3 phi)^(-1/3) from Eqs 2.22 and the corrected 2.25, so A_s = A_l (3 + 6 D_d/(D_l sin
    phi)), which depends on the bay count only."""
    return 3.0 + 6.0 / (math.sin(phi_rad) ** 2 * bays ** (1.0 / 3.0))


def _consistent_bay_count(segment_length_m: float, gyration: float, phi_rad: float) -> int:
    """The largest b whose width 2L/(b tan phi) meets I0/A_s = H^2/(2 kappa(b)) >= gyration.
    The width-to-requirement ratio falls with b, so the feasible b form 1..b*; bisection."""
    tan_phi = math.tan(phi_rad)

    def fits(bays: int) -> bool:
        width = segment_length_m / (bays * tan_phi)
        return width**2 >= 2.0 * consistent_area_ratio(bays, phi_rad) * gyration

    if not fits(1):
        raise DesignError(
            f"no consistent truss fits one bay into a {segment_length_m:.4g} m segment at "
            f"{math.degrees(phi_rad):.4g} deg (required I/A = {gyration:.4g} m^2)"
        )
    low = 1
    high = max(2, math.floor(segment_length_m / (math.sqrt(6.0 * gyration) * tan_phi)) + 1)
    while high - low > 1:  # fits(low) holds, fits(high) does not (kappa > 3 bounds b above)
        mid = (low + high) // 2
        low, high = (mid, high) if fits(mid) else (low, mid)
    return low


def truss_design(
    basis: StickBasis,
    spin_rad_s: float,
    segment_length_m: float,
    phi_deg: float,
    mass_ratio: float = 0.0,
    bay_rounding: str = "floor",
    load_model: str = "thesis",
) -> TrussDesign:
    """Truss of Eqs 2.10-2.27: width from Eq 2.6 with I0/A_s = H^2/18 (A_s ~ 9 A_l, Eqs 2.10,
    2.11), integer bays (Eq 2.14), rods buckling-sized with the safety factor (Eqs 2.19, 2.25).

    ``load_model="consistent"`` drops the two shortcuts of the thesis: A_s is the designed rod
    area kappa(b) A_l instead of 9 A_l, and the diagonals carry the load of the whole stick
    (Eq 2.25 writes it as rho_s 9 A_d, which ties the diagonal load to the diagonal's own area).
    """
    if load_model not in LOAD_MODELS:
        raise ValueError(f"load_model must be one of {LOAD_MODELS}")
    phi = math.radians(phi_deg)
    half = segment_length_m / 2.0
    gyration = required_gyration_ratio(basis, spin_rad_s, segment_length_m, mass_ratio)
    if gyration <= 0.0:
        raise DesignError(
            f"no truss width follows from a zero stiffness requirement (spin rate "
            f"{spin_rad_s:.6g} rad/s, imperfection {basis.imperfection:.6g})"
        )
    if load_model == "thesis":
        kappa = THESIS_AREA_RATIO
        width = math.sqrt(2.0 * kappa * gyration)
        bays = integer_bay_count(segment_length_m, width, phi, bay_rounding)
    else:
        bays = _consistent_bay_count(segment_length_m, gyration, phi)
        kappa = consistent_area_ratio(bays, phi)
        width = math.sqrt(2.0 * kappa * gyration)
    spacing = segment_length_m / (bays * math.tan(phi))
    # Q0 = rho_s (kappa A) (1 + m_r) Omega^2 R; the longeron's Euler load over one bay is n times
    # Q0 L^2 / (sqrt(3) H_s), and with I/A = D^2/8 for a thin-walled rod this gives
    # D_l^2 = 8 n (2 kappa / sqrt 3) ... ; kappa = 9 is the 72 sqrt(3) of Eqs 2.22 and 2.26.
    common = (
        rod_diameter_coefficient(basis.buckling_safety_factor, kappa)
        * (1.0 + mass_ratio)
        * spin_rad_s**2
        * basis.radius_m
        * half**3
        / (basis.specific_stiffness_m2_per_s2 * math.pi**2)
    )
    d_longeron = math.sqrt(common * math.tan(phi) / bays)
    diagonal_core = common / (bays**2 * math.sin(phi) ** 2 * math.cos(phi))
    if load_model == "thesis":
        d_diagonal = math.sqrt(diagonal_core)  # load rho_s 9 A_d: I_d / A_d fixed (Eq 2.26)
    else:
        d_diagonal = (d_longeron * diagonal_core) ** (1.0 / 3.0)  # load from kappa A_l
    t = basis.wall_thickness_m
    a_longeron = math.pi * d_longeron * t
    a_diagonal = math.pi * d_diagonal * t
    area = 3.0 * a_longeron + 6.0 * a_diagonal / math.sin(phi)
    return TrussDesign(
        spin_rad_s=spin_rad_s,
        segment_length_m=segment_length_m,
        mass_ratio=mass_ratio,
        phi_deg=phi_deg,
        H_required_m=width,
        bays=bays,
        H_m=spacing,
        D_longeron_m=d_longeron,
        D_diagonal_m=d_diagonal,
        t_m=t,
        A_longeron_m2=a_longeron,
        A_diagonal_m2=a_diagonal,
        A_m2=area,
        I_m4=a_longeron * spacing**2 / 2.0,
        mass_kg=basis.density_kg_per_m3 * area * basis.stick_length_m,
    )


def achieved_buckling_factors(basis: StickBasis, truss: TrussDesign) -> tuple[float, float]:
    """Euler load over actual load for a longeron bay and a diagonal, with the load from the
    design's actual mass per length (stick plus elements): (longeron, diagonal)."""
    phi = math.radians(truss.phi_deg)
    half = truss.segment_length_m / 2.0
    mass_per_length = truss.mass_kg / basis.stick_length_m + basis.element_mass_per_length_kg_per_m
    load = mass_per_length * truss.spin_rad_s**2 * basis.radius_m
    modulus = basis.specific_stiffness_m2_per_s2 * basis.density_kg_per_m3
    t = truss.t_m
    bay = truss.segment_length_m / truss.bays
    longeron_force = load * half**2 / (math.sqrt(3.0) * truss.H_m)  # Eqs 2.16, 2.17
    longeron_euler = math.pi**2 * modulus * math.pi * truss.D_longeron_m**3 * t / 8.0 / bay**2
    diagonal_force = load * half / (2.0 * math.sqrt(3.0) * math.cos(phi))  # Eqs 2.23, 2.24
    diagonal_length = bay / math.sin(phi)
    diagonal_euler = (
        math.pi**2 * modulus * math.pi * truss.D_diagonal_m**3 * t / 8.0 / diagonal_length**2
    )
    return longeron_euler / longeron_force, diagonal_euler / diagonal_force


Design = TubeDesign | TrussDesign


def _mass_ratio_of(basis: StickBasis, design: Design) -> float:
    """m_r = (antenna element mass) / (stick mass), both per unit length."""
    return basis.element_mass_kg / design.mass_kg


def size_with_mass_ratio(
    sizer: Callable[[float], Design],
    basis: StickBasis,
    mode: str,
    *,
    tolerance: float = 1e-12,
    max_iterations: int = 200,
) -> Design:
    """Size a stick with m_r found as ``mode`` says.

    ``sizer(m_r)`` returns a design for a given m_r. Modes:
    - ``none``: m_r = 0 (stick mass only);
    - ``single_update``: size with m_r = 0, take m_r from that mass, size again (Section 2.4);
    - ``fixed_point``: m_r consistent with the mass it produces. F(m_r) = m_r - M_e/m_s(m_r) is
      increasing (m_s grows with m_r), so bisection brackets it; a truss's integer bay count
      makes m_s jump, and when F jumps over zero the design on the conservative side (assumed
      m_r just above the actual ratio) is returned.
    """
    if mode not in MASS_RATIO_MODES:
        raise ValueError(f"mass ratio mode must be one of {MASS_RATIO_MODES}, not {mode!r}")
    first = sizer(0.0)
    if mode == "none":
        return first
    if first.mass_kg <= 0.0:
        raise DesignError(
            f"the stick needs no material without elements (spin rate {first.spin_rad_s:.6g} "
            f"rad/s, imperfection {basis.imperfection:.6g}), so m_r = M_e / m_s is undefined"
        )
    upper = _mass_ratio_of(basis, first)
    if mode == "single_update":
        return sizer(upper)
    if basis.element_mass_kg == 0.0:
        return first

    def residual(ratio: float) -> float:
        return ratio - _mass_ratio_of(basis, sizer(ratio))

    low, high = (
        0.0,
        upper,
    )  # residual(0) < 0 and residual(upper) >= 0 since m_s(upper) >= m_s(0)
    if residual(high) < 0.0:
        raise SolverError(
            f"mass-ratio fixed point not bracketed on [0, {upper:.6g}] for the design {first!r}"
        )
    for _ in range(max_iterations):
        mid = 0.5 * (low + high)
        if residual(mid) < 0.0:
            low = mid
        else:
            high = mid
        if high - low <= tolerance * max(1.0, high):
            return sizer(high)
    raise SolverError(
        f"mass-ratio bisection did not converge in {max_iterations} steps "
        f"(bracket [{low:.12g}, {high:.12g}]) for the design {first!r}"
    )


def design_tube(
    basis: StickBasis,
    spin_rad_s: float,
    segment_length_m: float,
    mode: str = "single_update",
) -> TubeDesign:
    """The tube stick at one spin rate and segment length, with m_r found as ``mode`` says."""
    return size_with_mass_ratio(
        lambda ratio: tube_design(basis, spin_rad_s, segment_length_m, ratio),
        basis,
        mode,
    )


def design_truss(
    basis: StickBasis,
    spin_rad_s: float,
    segment_length_m: float,
    phi_deg: float,
    mode: str = "single_update",
    bay_rounding: str = "floor",
    load_model: str = "thesis",
) -> TrussDesign:
    """The truss stick at one spin rate and segment length, with m_r found as ``mode`` says."""
    return size_with_mass_ratio(
        lambda ratio: truss_design(
            basis, spin_rad_s, segment_length_m, phi_deg, ratio, bay_rounding, load_model
        ),
        basis,
        mode,
    )


def nominal_deflection_widths(
    basis: StickBasis,
    spins_rad_s: Sequence[float],
    segment_lengths_m: Sequence[float],
    load_margins: Sequence[float],
    modes: Sequence[str],
) -> list[dict]:
    """Tube diameters sized on the whole deflection w0(L) (:func:`nominal_deflection_basis`)
    over every combination of spin rate, segment length 2L, load margin and m_r mode.

    A search over the readings of an example that states no spin rate or margin: one dict per
    combination with the inputs and ``H_m``, in the order of the arguments."""
    nominal = nominal_deflection_basis(basis)
    return [
        {
            "spin_rad_s": float(spin),
            "segment_length_m": float(length),
            "load_margin": float(margin),
            "mode": mode,
            "H_m": design_tube(replace(nominal, load_margin=margin), spin, length, mode).H_m,
        }
        for length in segment_lengths_m
        for margin in load_margins
        for mode in modes
        for spin in spins_rad_s
    ]


def achieved_margin(basis: StickBasis, design: Design) -> float:
    """Allowed error over the error the design actually commits, with its actual mass per length
    (stick plus elements) and actual EI: equals the load margin only if m_r is self-consistent
    (and, for the truss, if A_s = 9 A_l held)."""
    mass_per_length = design.mass_kg / basis.stick_length_m + basis.element_mass_per_length_kg_per_m
    stiffness = basis.specific_stiffness_m2_per_s2 * basis.density_kg_per_m3 * design.I_m4
    error = displacement_error(
        basis, design.spin_rad_s, design.segment_length_m, mass_per_length, stiffness
    )
    return basis.allowed_error_m / error


def segment_length_for_count(basis: StickBasis, segment_count: int) -> float:
    """2L when the stick is cut into ``segment_count`` equal segments."""
    return basis.stick_length_m / segment_count


def mass_with_joints(design_mass_kg: float, segment_count: int, joint_mass_kg: float) -> float:
    """Stick mass plus one joint at each of the segment_count + 1 hinge points."""
    return design_mass_kg + (segment_count + 1) * joint_mass_kg


def tube_spin_rate_for_diameter(
    basis: StickBasis,
    diameter_m: float,
    segment_length_m: float,
    mode: str = "single_update",
    bracket_rad_s: tuple[float, float] = (1e-7, 1.0),
) -> float:
    """The spin rate [rad/s] at which the tube of ``segment_length_m`` needs ``diameter_m``
    (the diameter grows monotonically with the spin rate; bisection in log Omega)."""
    low, high = bracket_rad_s

    def width(spin: float) -> float:
        return design_tube(basis, spin, segment_length_m, mode).H_m

    if not width(low) <= diameter_m <= width(high):
        raise SolverError(
            f"no spin rate in {bracket_rad_s} rad/s gives a {diameter_m:.6g} m tube for "
            f"2L = {segment_length_m:.6g} m (widths {width(low):.6g}..{width(high):.6g} m)"
        )
    for _ in range(200):
        mid = math.sqrt(low * high)
        if width(mid) < diameter_m:
            low = mid
        else:
            high = mid
        if high / low - 1.0 < 1e-12:
            return math.sqrt(low * high)
    raise SolverError(f"spin-rate bisection for a {diameter_m:.6g} m tube did not converge")
