"""The 2×2 linear algebra of the delivery solver: tilt vectors, the disk-constrained
Newton step and Broyden's secant update.

The rail setting is written as the *tilt vector* u = δ·(sin β, cos β) in degrees, with δ
the declination from the vertical and β the bearing clockwise from north, so u points
(east, north) in the direction the rail leans and |u| = δ. Unlike (δ, β), u is a smooth
coordinate through δ = 0, and the range limit δ ≤ δmax is the disk |u| ≤ δmax.
"""

from __future__ import annotations

import math

import numpy as np

#: Bisection steps for the Lagrange multiplier of the disk constraint (each halves its bracket).
_BISECTION_STEPS = 100


def tilt_vector(declination_deg: float, bearing_deg: float) -> np.ndarray:
    """Tilt vector (east, north) in degrees of a rail setting (declination, bearing in degrees)."""
    b = math.radians(bearing_deg)
    return np.array([declination_deg * math.sin(b), declination_deg * math.cos(b)])


def rail_setting(tilt: np.ndarray, max_declination_deg: float | None = None) -> tuple[float, float]:
    """(declination, bearing) in degrees of a tilt vector; bearing in [0, 360), 0 when vertical.

    With ``max_declination_deg`` the declination is clipped to it, so rounding in a vector
    scaled onto the disk's edge can never propose a setting above the limit.
    """
    east, north = float(tilt[0]), float(tilt[1])
    declination = math.hypot(east, north)
    if max_declination_deg is not None:
        declination = min(declination, max_declination_deg)
    bearing = math.degrees(math.atan2(east, north)) % 360.0 if declination > 0.0 else 0.0
    return declination, bearing


def clip_to_disk(u: np.ndarray, radius: float) -> np.ndarray:
    """``u`` scaled back onto the disk |u| ≤ radius if it lies outside."""
    n = float(np.linalg.norm(u))
    return u * (radius / n) if n > radius else u.copy()


def constrained_solve(jacobian: np.ndarray, rhs: np.ndarray, radius: float) -> tuple[np.ndarray, bool]:
    """Minimise |J u − rhs| over the disk |u| ≤ radius.

    Returns (u, pinned): the unconstrained solution when it lies inside the disk
    (pinned False), else the constrained minimiser on the edge (pinned True). On the edge
    the optimality condition is (JᵀJ + λI) u = Jᵀ rhs with λ > 0 chosen so that
    |u| = radius; |u(λ)| falls monotonically with λ, so λ is found by bisection.
    """
    J = np.asarray(jacobian, dtype=float)
    d = np.asarray(rhs, dtype=float)
    try:
        u = np.linalg.solve(J, d)
        if np.all(np.isfinite(u)) and float(np.linalg.norm(u)) <= radius:
            return u, False
    except np.linalg.LinAlgError:
        pass
    jtj = J.T @ J
    jtd = J.T @ d
    if float(np.linalg.norm(jtd)) == 0.0:
        return np.zeros(2), False
    eye = np.eye(2)

    def norm_at(lam: float) -> float:
        return float(np.linalg.norm(np.linalg.solve(jtj + lam * eye, jtd)))

    # |u(λ)| ≤ |Jᵀd| / λ, so at λ_hi = |Jᵀd| / radius the solution is inside the disk.
    lo, hi = 0.0, float(np.linalg.norm(jtd)) / radius
    for _ in range(_BISECTION_STEPS):
        mid = 0.5 * (lo + hi)
        if norm_at(mid) > radius:
            lo = mid
        else:
            hi = mid
    u = np.linalg.solve(jtj + hi * eye, jtd)
    n = float(np.linalg.norm(u))
    return (u * (radius / n) if n > 0.0 else u), True


def broyden_update(jacobian: np.ndarray, du: np.ndarray, dl: np.ndarray) -> np.ndarray:
    """Broyden's ("good") rank-one update: the nearest matrix to J that maps ``du`` to ``dl``.

    J⁺ = J + (dl − J du) duᵀ / (duᵀ du); J unchanged when du is zero.
    """
    denom = float(du @ du)
    if denom == 0.0:
        return jacobian.copy()
    return jacobian + np.outer(dl - jacobian @ du, du) / denom
