#!/usr/bin/env python3
"""Independent check of the free-field underwater explosion: a 1D spherical Lagrangian
finite-difference hydrocode (no SPH) with the same material models as undex.

Problem. A TNT sphere of mass W (default 0.5 kg, radius r0 = (3W/(4 pi rho0))^(1/3) =
41.8374 mm) at the centre of still water (to 45 r0, an outer free surface held at the ambient
pressure p_a = 101 325 Pa), detonated by programmed burn from the centre (or instantaneously).
Eulerian pressure gauges at R = 10, 15, 20, 25 r0 give Cole's shock-wave figures, compared with
Cole's law P_m = 52.4 (W^(1/3)/R)^1.13 MPa, theta = 0.084 W^(1/3) (W^(1/3)/R)^(-0.23) ms.

Equations (Lagrangian, mass coordinate; spherical k = 2, planar k = 0 for the tests):
    dr/dt = u,   rho = dm / d(r^(k+1) c_k),   du/dt = -A(r) d(p + q)/dm,
    de/dt = -(p + q) d(A u)/dm,               A = 4 pi r^2 (spherical) or 1 (planar).

Materials (as src/materials/jwl.cpp, water_polynomial.cpp, cavitation.hpp, tait.cpp):
  * TNT products, JWL: V = rho0/rho, p = A(1 - w/(R1 V)) e^(-R1 V) + B(1 - w/(R2 V)) e^(-R2 V)
    + w rho e; rho0 = 1630, A = 3.712e11, B = 3.231e9, R1 = 4.15, R2 = 0.95, w = 0.30,
    e0 = 4.29e6 J/kg, D = 6930 m/s, p_CJ = 21 GPa; c^2 = dp/drho|_e + p/rho^2 dp/de, floored
    at (1e-4 D)^2.
  * Programmed burn (src/sph/detonation.cpp, fluid_solver.cpp): p = F p_JWL(rho, e); lighting
    time t_L = |x_cell centre| / D; F_burn = clamp((t - t_L) D / L_ramp, 0, 1) (0 before t_L),
    L_ramp = 1.95 dx_charge by default (undex: 1.5 h with h = 1.3 dx); compression ("beta")
    burn F_c = clamp((1 - V - 0.01)/(p_CJ/(rho0 D^2) - 0.01), 0, 1); F = max(F_burn, F_c,
    F_previous) (irreversible), as undex's default -charge_compression_burn. The sound speed
    stays the JWL one. Instantaneous: F = 1 for all cells at t = 0, products at rest at rho0,
    e0.
  * Water, polynomial: mu = rho/rho0 - 1, rho0 = 1000, a1 = 2.19e9, a2 = 9.224e9,
    a3 = 8.767e9, b0 = 0.4934, b1 = 1.3937; mu >= 0: p = a1 mu + a2 mu^2 + a3 mu^3
    + (b0 + b1 mu) rho0 e; mu < 0: p = a1 mu + b0 rho0 e; cavitation p = max(p, p_cav),
    p_cav = 2339 Pa (c = sqrt(a1/rho0) there). Initial water: rho = rho0, e = p_a/(b0 rho0)
    (undex's free_field scene: SpecificEnergy(rho0, p_a)).
  * Optional Tait water: p = B((rho/rho0)^gamma - 1) + p_a, B = 3.31e8 Pa, gamma 7.15
    (undex's tait.hpp; --tait-gamma 7 for the classic form), same cavitation cut-off.

Scheme. Staggered grid: node radii r_j and velocities u_j; cell mass m_i, density, specific
internal energy e_i, pressure p_i. Uniform initial radial spacing in each material (charge
dx = r0/N for N cells per r0; water dx_w = f dx, f = --water-dx-factor, default 1). Node mass
= half of each neighbouring cell. Artificial viscosity (von Neumann-Richtmyer quadratic plus
Landshoff linear term), in cells that compress (u_{i+1} < u_i and dV_i/dt < 0):
    q_i = rho_i (C_q (du)^2 + C_l c_i |du|),   du = u_{i+1} - u_i,   defaults C_q = 2, C_l = 0.3.
Why C_l = 0.3: the far-field water shocks are weak (du/c ~ 0.01-0.05), where the quadratic term
is negligible; with C_l = 0.1 a planar piston shock rings behind the front (+4% of the jump at
30 m/s, +10% at 100 m/s: the gauge "peak" would be that overshoot); C_l = 0.3 gives a monotone
front (overshoot < 0.05% up to 300 m/s) about 13 cells wide at 30 m/s, 30 at 10 m/s (--checks).
The cost is a smeared front, so P_m converges from below (about first order in dx).
Time integration: second-order predictor-corrector (midpoint) in the compatible
(energy-conserving) form: the nodal forces F_j = A_j (P_{j-1} - P_j), P = p + q, evaluated at
the predicted half step, advance u; the cell energy takes exactly the work of the same forces
with the time-centred velocity (u^n + u^{n+1})/2, so that kinetic + internal energy minus the
work of the outer pressure is conserved to round-off (printed: |dE| / (W e0)). Time step
dt = CFL min dx_i / (c_i + 2 (C_l c_i + C_q |du_i|)), CFL = 0.5, growth <= 5% per step.
Only the disturbed region (plus a margin of 12 cells) is computed: ahead of the shock the water
is exactly at rest and in equilibrium. Zone consolidation: as the bubble grows, the water shell
next to it is stretched tangentially and its cells get radially thin (x (r0/R_bubble)^2, a factor
30 by 1.1 ms), which would set the time step; a water cell inside 8 r0, not in a shock (q = 0) and
thinner than 0.5 of the initial water spacing is merged with its outer neighbour (mass and total
energy conserved exactly; the removed node's kinetic energy goes into the merged cell's internal
energy). This changes the gauge figures by < 0.03% (50 cells per r0, --merge-threshold 0 for
the pure Lagrangian run) and makes the run 7x faster.

Gauges: Eulerian points at fixed R; each step the pressure is interpolated linearly between the
two cell centres around R (thermodynamic p, not p + q). Figures exactly as
src/sph/shock_figures.cpp: P_m = max(p) - p_a; arrival = first upward crossing of 0.1 P_m;
theta = time from the peak sample to the first fall to P_m/e (linear interpolation); impulse =
trapezoidal integral of p - p_a from arrival to arrival + 5 theta.

Checks of the scheme (--checks): (1) planar shock driven by a piston into polynomial water vs
the exact Rankine-Hugoniot state; (2) a small-amplitude spherical acoustic pulse (initial
Gaussian pressure at rest at the centre) against the exact linear solution
r p'(r, t) = [(r - ct) g(r - ct) + (r + ct) g(r + ct)] / 2.

Reproduce (/usr/bin/python3, numpy only; one core; wall times on the 2-core development
machine):
    python3 bench/verification/lagrange_sphere.py                       # 50..400: ~3 min
    python3 bench/verification/lagrange_sphere.py --cells-per-r0 50 100 200 400 800   # ~11 min
    python3 bench/verification/lagrange_sphere.py --checks              # scheme checks, ~30 s
    python3 bench/verification/lagrange_sphere.py --sensitivity 200     # 10 runs, ~6 min
    python3 bench/verification/lagrange_sphere.py --mass 1 --cells-per-r0 160 \
        --gauges 1.5 2 3 4 5 6 8 10 12 --water-radius 14 --end-time 5e-4 --out w1.csv
        # the setting of out/free_field_load/w1_spherical_r160 (undex), to compare histories
    python3 bench/verification/lagrange_sphere.py --cells-per-r0 200 --detonation instantaneous \
        --viscosity 1.0 0.05 --water tait --out /tmp/gauges.csv
"""
import argparse
import csv
import math
import sys
import time

import numpy as np

P_AMBIENT = 101325.0
P_CAV = 2339.0
FOUR_PI = 4.0 * math.pi


# ----------------------------------------------------------------------------- materials
class Jwl:
    rho0, A, B, R1, R2, w, e0, D, p_cj = 1630.0, 3.712e11, 3.231e9, 4.15, 0.95, 0.30, 4.29e6, \
        6930.0, 21.0e9

    def evaluate(self, rho, e):
        V = self.rho0 / rho
        w = self.w
        x1 = np.exp(-self.R1 * V)
        x2 = np.exp(-self.R2 * V)
        p = (self.A * (1.0 - w / (self.R1 * V)) * x1 + self.B * (1.0 - w / (self.R2 * V)) * x2
             + w * rho * e)
        dcold_dV = (self.A * x1 * (w / (self.R1 * V * V) + w / V - self.R1)
                    + self.B * x2 * (w / (self.R2 * V * V) + w / V - self.R2))
        c2 = -dcold_dV * V / rho + w * e + p / (rho * rho) * (w * rho)
        floor = 1e-4 * self.D
        return p, np.sqrt(np.maximum(c2, floor * floor))


class WaterPolynomial:
    rho0, a1, a2, a3, b0, b1 = 1000.0, 2.19e9, 9.224e9, 8.767e9, 0.4934, 1.3937

    def __init__(self, p_cav=P_CAV):
        self.p_cav = p_cav

    def energy_at(self, rho, p):  # SpecificEnergy (compression branch used at rho0)
        mu = rho / self.rho0 - 1.0
        if mu >= 0.0:
            cold = mu * (self.a1 + mu * (self.a2 + mu * self.a3))
            return (p - cold) / ((self.b0 + self.b1 * mu) * self.rho0)
        return (p - self.a1 * mu) / (self.b0 * self.rho0)

    def evaluate(self, rho, e):
        mu = rho / self.rho0 - 1.0
        E = self.rho0 * e
        comp = mu >= 0.0
        cold = mu * (self.a1 + mu * (self.a2 + mu * self.a3))
        p = np.where(comp, cold + (self.b0 + self.b1 * mu) * E, self.a1 * mu + self.b0 * E)
        dp_dmu = np.where(comp, self.a1 + mu * (2.0 * self.a2 + 3.0 * mu * self.a3) + self.b1 * E,
                          self.a1)
        dp_de = np.where(comp, (self.b0 + self.b1 * mu) * self.rho0, self.b0 * self.rho0)
        c2 = dp_dmu / self.rho0 + p / (rho * rho) * dp_de
        c_cav = math.sqrt(self.a1 / self.rho0)
        c = np.sqrt(np.where(c2 > 0.0, c2, c_cav * c_cav))
        cav = p < self.p_cav
        return np.where(cav, self.p_cav, p), np.where(cav, c_cav, c)


class WaterTait:
    rho0, B = 1000.0, 3.31e8

    def __init__(self, gamma=7.15, p0=P_AMBIENT, p_cav=P_CAV):
        self.gamma, self.p0, self.p_cav = gamma, p0, p_cav

    def energy_at(self, rho, p):
        return 0.0  # barotropic: e is carried (for the energy budget) but does not enter p

    def evaluate(self, rho, e):
        ratio = rho / self.rho0
        rg1 = ratio ** (self.gamma - 1.0)
        p = self.B * (rg1 * ratio - 1.0) + self.p0
        c_cav = math.sqrt(self.gamma * self.B / self.rho0)
        c = np.sqrt(self.gamma * self.B / self.rho0 * rg1)
        cav = p < self.p_cav
        return np.where(cav, self.p_cav, p), np.where(cav, c_cav, c)


def cole_peak(W, R):
    return 52.4e6 * (W ** (1.0 / 3.0) / R) ** 1.13


def cole_theta(W, R):
    s = W ** (1.0 / 3.0)
    return 0.084e-3 * s * (s / R) ** (-0.23)


def shock_figures(t, p, ambient, arrival_fraction=0.1):
    """Cole's figures as src/sph/shock_figures.cpp."""
    t = np.asarray(t, float)
    over = np.asarray(p, float) - ambient
    k = int(np.argmax(over))
    pm = over[k]
    out = dict(pm=pm, t_peak=t[k], arrival=math.nan, theta=math.nan, impulse=math.nan,
               complete=False)
    if not pm > 0.0:
        return out

    def cross(k0, k1, level):
        y0, y1 = over[k0], over[k1]
        if y1 == y0:
            return t[k1]
        return t[k0] + (level - y0) * (t[k1] - t[k0]) / (y1 - y0)

    level = arrival_fraction * pm
    i = int(np.argmax(over >= level))
    arrival = t[0] if i == 0 else cross(i - 1, i, level)
    out["arrival"] = arrival
    below = np.nonzero(over[k + 1:] <= pm / math.e)[0]
    if below.size == 0:
        return out
    j = k + 1 + int(below[0])
    theta = cross(j - 1, j, pm / math.e) - t[k]
    out["theta"] = theta
    end = arrival + 5.0 * theta
    out["complete"] = end <= t[-1]
    end = min(end, t[-1])
    # trapezoid of the piecewise-linear series over [arrival, end]
    tt = np.concatenate(([arrival], t[(t > arrival) & (t < end)], [end]))
    yy = np.interp(tt, t, over)
    out["impulse"] = float(np.sum(0.5 * (yy[1:] + yy[:-1]) * np.diff(tt)))
    return out


# ----------------------------------------------------------------------------- the solver
class Lagrange1D:
    """Staggered Lagrangian hydro on nodes r[0..N], cells 0..N-1 (material 0: JWL charge cells
    0..nc-1, material 1: water), compatible predictor-corrector."""

    def __init__(self, r_nodes, nc, water, *, geometry="spherical", rho_init=None, e_init=None,
                 detonation="point", burn_ramp_cells=1.95, compression_burn=True,
                 viscosity=(2.0, 0.3), cfl=0.5, p_outer=None, piston=None, margin=12,
                 track_active=True):
        self.geometry = geometry
        self.jwl = Jwl()
        self.water = water
        self.N = len(r_nodes) - 1
        self.nc = nc
        self.r = np.array(r_nodes, float)
        self.u = np.zeros(self.N + 1)
        N = self.N
        self.rho = np.empty(N)
        self.e = np.empty(N)
        if rho_init is None:
            self.rho[:nc] = self.jwl.rho0
            self.rho[nc:] = water.rho0
        else:
            self.rho[:] = rho_init
        if e_init is None:
            self.e[:nc] = self.jwl.e0
            self.e[nc:] = water.energy_at(water.rho0, P_AMBIENT)
        else:
            self.e[:] = e_init
        vol = self.volume(self.r)
        self.m = self.rho * (vol[1:] - vol[:-1])
        self.mn = np.zeros(N + 1)
        self.mn[1:N] = 0.5 * (self.m[1:] + self.m[:-1])
        self.mn[N] = 0.5 * self.m[N - 1]
        self.mn[0] = 0.5 * self.m[0]
        self.e_init = self.e.copy()
        self.cq, self.cl = viscosity
        self.cfl = cfl
        self.t = 0.0
        # burn
        rc = 0.5 * (self.r[1:nc + 1] + self.r[:nc]) if nc > 0 else np.zeros(0)
        self.t_light = rc / self.jwl.D
        dx_charge = (self.r[nc] - self.r[0]) / nc if nc > 0 else 1.0
        self.ramp = burn_ramp_cells * dx_charge
        self.compression_burn = compression_burn
        self.F = np.ones(nc) if detonation == "instantaneous" else np.zeros(nc)
        self.detonation = detonation
        self.piston = piston  # callable t -> velocity of node 0 (planar test), else None
        self.margin = margin
        self.track_active = track_active
        # pressures: cells + one ghost (outer pressure)
        p, c = self.eos(self.rho, self.e, 0.0, store=False, K=N)
        self.p = np.empty(N + 1)
        self.p[:N] = p
        self.p[N] = p[-1] if p_outer is None else p_outer
        self.c = c
        self.q = np.zeros(N)
        self.P = self.p.copy()
        self.W_ext = 0.0
        self.K = N if not track_active else min(N, max(nc, 1) + margin)
        self.dt_prev = None
        self.merges = 0

    # geometry
    def area(self, r):
        if self.geometry == "spherical":
            return FOUR_PI * r * r
        return np.ones_like(r)

    def volume(self, r):
        if self.geometry == "spherical":
            return FOUR_PI / 3.0 * r * r * r
        return r.copy()

    # equation of state over cells 0..K-1; burn fraction F at time t
    def eos(self, rho, e, t, store, K):
        nc = min(self.nc, K)
        p = np.empty(K)
        c = np.empty(K)
        if nc > 0:
            pj, cj = self.jwl.evaluate(rho[:nc], e[:nc])
            if self.detonation == "instantaneous":
                F = np.ones(nc)
            else:
                F = np.clip((t - self.t_light[:nc]) * self.jwl.D / self.ramp, 0.0, 1.0)
                F[t < self.t_light[:nc]] = 0.0
                if self.compression_burn:
                    jw = self.jwl
                    vcj = jw.p_cj / (jw.rho0 * jw.D * jw.D)
                    Fc = np.clip((1.0 - jw.rho0 / rho[:nc] - 0.01) / (vcj - 0.01), 0.0, 1.0)
                    F = np.maximum(np.maximum(F, Fc), self.F[:nc])
            if store:
                self.F[:nc] = F
            p[:nc] = F * pj
            c[:nc] = cj
        if K > nc:
            pw, cw = self.water.evaluate(rho[nc:K], e[nc:K])
            p[nc:] = pw
            c[nc:] = cw
        return p, c

    def viscosity(self, u, rho, c, A):
        du = u[1:] - u[:-1]
        dvol = A[1:] * u[1:] - A[:-1] * u[:-1]
        comp = (du < 0.0) & (dvol < 0.0)
        adu = np.abs(du)
        q = np.where(comp, rho * (self.cq * du * du + self.cl * c * adu), 0.0)
        return q, np.where(comp, adu, 0.0)

    def stable_dt(self):
        K = self.K
        dr = self.r[1:K + 1] - self.r[:K]
        du = self._du_comp
        c = self.c[:K]
        return self.cfl * float(np.min(dr / (c + 2.0 * (self.cl * c * (du > 0) + self.cq * du))))

    def step(self, dt):
        K = self.K
        N = self.N
        r = self.r[:K + 1]
        u = self.u[:K + 1]
        m = self.m[:K]
        e = self.e[:K]
        mn = self.mn[1:K + 1]
        P = self.P[:K + 1]  # P[K]: the undisturbed cell K, or the outer pressure when K == N
        # predictor to t + dt/2
        A = self.area(r)
        f = A[1:] * (P[:-1] - P[1:])
        uh = u.copy()
        uh[1:] += 0.5 * dt * f / mn
        if self.piston is not None:
            uh[0] = self.piston(self.t + 0.5 * dt)
        ub = 0.5 * (u + uh)
        rh = r + 0.5 * dt * ub
        Aub = A * ub
        eh = e - 0.5 * dt * P[:K] * (Aub[1:] - Aub[:-1]) / m
        vh = self.volume(rh)
        rhoh = m / (vh[1:] - vh[:-1])
        ph, ch = self.eos(rhoh, eh, self.t + 0.5 * dt, False, K)
        Ah = self.area(rh)
        qh, _ = self.viscosity(uh, rhoh, ch, Ah)
        Ph = np.empty(K + 1)
        Ph[:K] = ph + qh
        Ph[K] = P[K]
        # corrector
        fh = Ah[1:] * (Ph[:-1] - Ph[1:])
        un = u.copy()
        un[1:] += dt * fh / mn
        if self.piston is not None:
            un[0] = self.piston(self.t + dt)
        ub = 0.5 * (u + un)
        Aub = Ah * ub
        self.W_ext += dt * (Aub[0] * Ph[0] - (Aub[K] * Ph[K] if K == N else 0.0))
        en = e - dt * Ph[:K] * (Aub[1:] - Aub[:-1]) / m
        rn = r + dt * ub
        vn = self.volume(rn)
        rhon = m / (vn[1:] - vn[:-1])
        self.r[:K + 1] = rn
        self.u[:K + 1] = un
        self.e[:K] = en
        self.rho[:K] = rhon
        self.t += dt
        pn, cn = self.eos(rhon, en, self.t, True, K)
        An = self.area(rn)
        qn, self._du_comp = self.viscosity(un, rhon, cn, An)
        self.p[:K] = pn
        self.c[:K] = cn
        self.q[:K] = qn
        self.P[:K] = pn + qn
        # grow the active region: everything beyond the last moving node is exactly at rest
        if self.track_active and K < N:
            moving = np.flatnonzero(un)
            last = int(moving[-1]) if moving.size else 0
            newK = min(N, max(self.K, last + self.margin, self.nc + self.margin))
            if newK > K:  # cells K..newK-1 are undisturbed: p, c, q as initialised
                self._du_comp = np.concatenate((self._du_comp, np.zeros(newK - K)))
            self.K = newK

    def merge_thin_water_cells(self, threshold, r_limit):
        """Zone consolidation near the bubble: the water shell next to the products is
        stretched tangentially as the bubble grows, so its Lagrangian cells get radially thin
        (x (r0/R_b)^2) and would set the time step. A water cell (not in a shock: q = 0) inside
        r_limit thinner than `threshold` is merged with its outer neighbour: mass, internal
        energy and the kinetic energy of the removed node (into the merged cell's internal
        energy) are conserved exactly; the node velocities either side are kept."""
        nc, K = self.nc, self.K
        hi = int(np.searchsorted(self.r[:K + 1], r_limit)) - 1
        hi = min(hi, K - 2)
        if hi <= nc:
            return 0
        dr = self.r[nc + 1:hi + 1] - self.r[nc:hi]
        ok = (dr < threshold) & (self.q[nc:hi] == 0.0) & (self.q[nc + 1:hi + 1] == 0.0)
        if not ok.any():
            return 0
        i = nc + int(np.argmax(ok))  # merge cells i and i+1: remove node i+1
        m, u, mn = self.m, self.u, self.mn
        ke_before = 0.5 * (mn[i] * u[i] ** 2 + mn[i + 1] * u[i + 1] ** 2
                           + mn[i + 2] * u[i + 2] ** 2)
        mn_i = mn[i] + 0.5 * m[i + 1]
        mn_i2 = mn[i + 2] + 0.5 * m[i]
        ke_after = 0.5 * (mn_i * u[i] ** 2 + mn_i2 * u[i + 2] ** 2)
        M = m[i] + m[i + 1]
        e_new = (m[i] * self.e[i] + m[i + 1] * self.e[i + 1] + (ke_before - ke_after)) / M
        e0_new = (m[i] * self.e_init[i] + m[i + 1] * self.e_init[i + 1]) / M
        mn[i], mn[i + 2] = mn_i, mn_i2
        m[i], self.e[i], self.e_init[i] = M, e_new, e0_new
        for name in ("r", "u", "mn"):
            setattr(self, name, np.delete(getattr(self, name), i + 1))
        for name in ("m", "e", "e_init", "rho", "p", "c", "q", "P", "_du_comp"):
            setattr(self, name, np.delete(getattr(self, name), i + 1))
        self.N -= 1
        self.K -= 1
        vol = self.volume(self.r[i:i + 2])
        self.rho[i] = self.m[i] / (vol[1] - vol[0])
        pw, cw = self.water.evaluate(self.rho[i:i + 1], self.e[i:i + 1])
        self.p[i], self.c[i], self.q[i] = pw[0], cw[0], 0.0
        self.P[i] = pw[0]
        self.merges += 1
        return i

    def energy_error(self):
        """(kinetic + internal energy change) - work of the boundaries [J (per unit area when
        planar)]."""
        ke = 0.5 * float(np.dot(self.mn[1:], self.u[1:] ** 2))
        ie = float(np.dot(self.m, self.e - self.e_init))
        return ke + ie - self.W_ext

    def initialise_step(self):
        K = self.K
        A = self.area(self.r[:K + 1])
        self.q[:K], self._du_comp = self.viscosity(self.u[:K + 1], self.rho[:K], self.c[:K], A)


class Gauges:
    def __init__(self, solver, radii):
        self.s = solver
        self.R = list(radii)
        self.idx = [0 for _ in self.R]
        self.t = []
        self.p = []
        self.pq = []

    def sample(self):
        s = self.s
        r, p, q = s.r, s.p, s.q
        N = s.N
        row, rowq = [], []
        for g, R in enumerate(self.R):
            i = self.idx[g]
            while i > 0 and 0.5 * (r[i] + r[i + 1]) > R:
                i -= 1
            while i + 2 <= N and 0.5 * (r[i + 1] + r[i + 2]) <= R:
                i += 1
            self.idx[g] = i
            x0 = 0.5 * (r[i] + r[i + 1])
            x1 = 0.5 * (r[i + 1] + r[i + 2])
            wgt = (R - x0) / (x1 - x0)
            row.append(p[i] + wgt * (p[i + 1] - p[i]))
            rowq.append(p[i] + q[i] + wgt * (p[i + 1] + q[i + 1] - p[i] - q[i]))
        self.t.append(s.t)
        self.p.append(row)
        self.pq.append(rowq)

    def arrays(self):
        return np.array(self.t), np.array(self.p), np.array(self.pq)


def run_free_field(cells_per_r0=100, mass=0.5, detonation="point", end_time=1.1e-3,
                   viscosity=(2.0, 0.3), water_radius=45.0, water_dx_factor=1.0,
                   gauges_r0=(10, 15, 20, 25), water="polynomial", tait_gamma=7.15, cfl=0.5,
                   burn_ramp_cells=1.95, compression_burn=True, out=None, verbose=True,
                   merge_threshold=0.5, merge_limit=8.0):
    jwl = Jwl()
    r0 = (3.0 * mass / (4.0 * math.pi * jwl.rho0)) ** (1.0 / 3.0)
    nc = int(cells_per_r0)
    dxw = water_dx_factor * r0 / nc
    nw = int(round((water_radius - 1.0) * r0 / dxw))
    r_nodes = np.concatenate((np.linspace(0.0, r0, nc + 1), r0 + dxw * np.arange(1, nw + 1)))
    wmat = WaterPolynomial() if water == "polynomial" else WaterTait(gamma=tait_gamma)
    s = Lagrange1D(r_nodes, nc, wmat, detonation=detonation, viscosity=viscosity, cfl=cfl,
                   burn_ramp_cells=burn_ramp_cells, compression_burn=compression_burn)
    p_amb = s.p[nc]  # the undisturbed water pressure (= p_a to round-off)
    s.initialise_step()
    g = Gauges(s, [k * r0 for k in gauges_r0])
    g.sample()
    E_charge = mass * jwl.e0
    start = time.time()
    steps = 0
    worst = 0.0
    dt_prev = None
    while s.t < end_time * (1.0 - 1e-12):
        dt = s.stable_dt()
        if dt_prev is not None:
            dt = min(dt, 1.05 * dt_prev)
        dt = min(dt, end_time - s.t)
        s.step(dt)
        dt_prev = dt
        steps += 1
        if merge_threshold > 0.0:
            i = s.merge_thin_water_cells(merge_threshold * dxw, merge_limit * r0)
            if i:
                g.idx = [k - 1 if k > i else k for k in g.idx]
        g.sample()
        if steps % 200 == 0:
            worst = max(worst, abs(s.energy_error()))
            if not np.all(np.isfinite(s.p[:s.K])):
                raise RuntimeError("non-finite state at t = %g" % s.t)
    worst = max(worst, abs(s.energy_error()))
    wall = time.time() - start
    t, p, pq = g.arrays()
    res = dict(cells_per_r0=nc, steps=steps, wall=wall, energy_error=worst / E_charge,
               r0=r0, mass=mass, gauges=[], n_cells=s.N, K_final=s.K,
               outer_moved=bool(s.u[-1] != 0.0), merges=s.merges)
    # bubble radius and where the energy sits at the end
    ke_w = 0.5 * float(np.dot(s.mn[nc + 1:], s.u[nc + 1:] ** 2))
    ie_w = float(np.dot(s.m[nc:], s.e[nc:] - s.e_init[nc:]))
    res["bubble_radius_r0"] = s.r[nc] / r0
    res["water_energy_fraction"] = (ke_w + ie_w) / E_charge
    for k, R0 in enumerate(gauges_r0):
        R = R0 * r0
        fig = shock_figures(t, p[:, k], P_AMBIENT)
        figq = shock_figures(t, pq[:, k], P_AMBIENT)
        fig.update(R_r0=R0, cole_pm=cole_peak(mass, R), cole_theta=cole_theta(mass, R),
                   pm_pq=figq["pm"])
        fig["pm_err"] = fig["pm"] / fig["cole_pm"] - 1.0
        fig["theta_err"] = fig["theta"] / fig["cole_theta"] - 1.0
        res["gauges"].append(fig)
    res["p_amb_err"] = p_amb - P_AMBIENT
    if out:
        with open(out, "w", newline="") as handle:
            w = csv.writer(handle)
            w.writerow(["time_s"] + ["p_%gr0_Pa" % R0 for R0 in gauges_r0])
            for i in range(len(t)):
                w.writerow(["%.9e" % t[i]] + ["%.9e" % v for v in p[i]])
    if verbose:
        print_run(res, detonation, viscosity, water)
    return res


def print_run(res, detonation, viscosity, water):
    print("  %d cells/r0 (%d cells, %d merged, %s, Cq=%g Cl=%g, %s water): %d steps, %.1f s, "
          "|dE|/(W e0) = %.1e, bubble R = %.2f r0, energy in water %.3f" % (
              res["cells_per_r0"], res["n_cells"], res["merges"], detonation, viscosity[0],
              viscosity[1], water,
              res["steps"], res["wall"], res["energy_error"], res["bubble_radius_r0"],
              res["water_energy_fraction"]), flush=True)
    for g in res["gauges"]:
        print("    R = %2g r0: P_m %.3f MPa (%+.1f%%), p+q peak %.3f MPa, theta %.2f us (%+.1f%%), "
              "arrival %.2f us, impulse %.0f Pa s%s" % (
                  g["R_r0"], g["pm"] / 1e6, 100 * g["pm_err"], g["pm_pq"] / 1e6, g["theta"] * 1e6,
                  100 * g["theta_err"], g["arrival"] * 1e6, g["impulse"],
                  "" if g["complete"] else " (incomplete)"), flush=True)


def decay_exponent(res):
    g = {x["R_r0"]: x["pm"] for x in res["gauges"]}
    out = {}
    if 10 in g and 25 in g:
        out["10-25"] = math.log(g[10] / g[25]) / math.log(2.5)
    R = np.array(sorted(g))
    P = np.array([g[k] for k in R])
    out["fit"] = -np.polyfit(np.log(R), np.log(P), 1)[0]
    return out


def print_table(results, label=""):
    print("\n## Resolution study %s" % label)
    print("| cells/r0 | " + " | ".join("%g r0 P_m / θ" % g["R_r0"] for g in results[0]["gauges"])
          + " | P_m exponent (10–25 r0, or fitted over the gauges) | energy |dE|/(W e0) | steps"
          + " | wall |")
    print("|---|" + "---|" * (len(results[0]["gauges"]) + 4))
    for res in results:
        cells = " | ".join("%.2f MPa %+.1f%% / %.1f µs %+.1f%%" % (
            g["pm"] / 1e6, 100 * g["pm_err"], g["theta"] * 1e6, 100 * g["theta_err"])
            for g in res["gauges"])
        exponents = decay_exponent(res)
        exponent = exponents.get("10-25", exponents["fit"])  # the fit over all gauges otherwise
        print("| %d | %s | %.3f | %.1e | %d | %.0f s |" % (
            res["cells_per_r0"], cells, exponent, res["energy_error"], res["steps"], res["wall"]))
    print("\nImpulse to 5θ (Pa·s):")
    print("| cells/r0 | " + " | ".join("%g r0" % g["R_r0"] for g in results[0]["gauges"]) + " |")
    print("|---|" + "---|" * len(results[0]["gauges"]))
    for res in results:
        print("| %d | %s |" % (res["cells_per_r0"], " | ".join(
            "%.0f%s" % (g["impulse"], "" if g["complete"] else "*") for g in res["gauges"])))
    if len(results) >= 3:
        # Richardson estimate of the limit from the three finest (assumes a constant ratio)
        a, b, c = results[-3:]
        print("\nExtrapolated P_m (three finest, geometric-series limit):")
        for k, g in enumerate(c["gauges"]):
            f1, f2, f3 = a["gauges"][k]["pm"], b["gauges"][k]["pm"], g["pm"]
            d1, d2 = f2 - f1, f3 - f2
            if d1 != 0 and 0 < d2 / d1 < 1:
                ratio = d2 / d1
                lim = f3 + d2 * ratio / (1 - ratio)
                order = -math.log(ratio) / math.log(2)
                print("  %g r0: %.3f MPa (%+.1f%% of Cole), observed order %.2f" % (
                    g["R_r0"], lim / 1e6, 100 * (lim / g["cole_pm"] - 1), order))
            else:
                print("  %g r0: not monotone (%.3f, %.3f, %.3f MPa)" % (
                    g["R_r0"], f1 / 1e6, f2 / 1e6, f3 / 1e6))
    sys.stdout.flush()


# ----------------------------------------------------------------------------- scheme checks
def rankine_hugoniot_polynomial(up, water, rho_a, e_a, p_a):
    """Post-shock state of polynomial water at rest (rho_a, e_a, p_a) hit by a piston at up."""
    def p_hugoniot(rho1):
        mu = rho1 / water.rho0 - 1.0
        dV = 1.0 / rho_a - 1.0 / rho1
        k = (water.b0 + water.b1 * mu) * water.rho0
        cold = mu * (water.a1 + mu * (water.a2 + mu * water.a3))
        return (cold + k * (e_a + 0.5 * p_a * dV)) / (1.0 - 0.5 * k * dV)

    def g(rho1):
        return p_hugoniot(rho1) - p_a - rho_a * rho1 * up * up / (rho1 - rho_a)

    lo, hi = rho_a * (1 + 1e-9), rho_a * 3.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    rho1 = 0.5 * (lo + hi)
    p1 = p_hugoniot(rho1)
    U = up * rho1 / (rho1 - rho_a)
    return rho1, p1, U


def check_planar_shock(up, cells=2000, length=0.1, viscosity=(2.0, 0.3)):
    water = WaterPolynomial()
    r_nodes = np.linspace(0.0, length, cells + 1)
    s = Lagrange1D(r_nodes, 0, water, geometry="planar", viscosity=viscosity,
                   piston=lambda t: up, track_active=False)
    rho_a = water.rho0
    e_a = water.energy_at(rho_a, P_AMBIENT)
    rho1, p1, U = rankine_hugoniot_polynomial(up, water, rho_a, e_a, P_AMBIENT)
    t_end = 0.6 * length / U
    s.initialise_step()
    steps = 0
    start = time.time()
    while s.t < t_end:
        s.step(min(s.stable_dt(), t_end - s.t))
        steps += 1
    xs = U * s.t  # exact shock position (piston and shock started at x = 0)
    rc = 0.5 * (s.r[1:] + s.r[:-1])
    behind = (rc > s.r[0] + 0.2 * (xs - s.r[0])) & (rc < xs - 0.2 * (xs - s.r[0]))
    p_plateau = float(np.mean(s.p[:-1][behind]))
    osc = float(np.max(np.abs(s.p[:-1][behind] - p1))) / (p1 - P_AMBIENT)
    # numerical shock position: where p crosses (p1 + p_a)/2
    half = 0.5 * (p1 + P_AMBIENT)
    i = int(np.nonzero(s.p[:-1] < half)[0][0])
    x_num = rc[i - 1] + (half - s.p[i - 1]) * (rc[i] - rc[i - 1]) / (s.p[i] - s.p[i - 1])
    dx = length / cells
    # width (10%..90% of the jump) in cells
    lo_l = P_AMBIENT + 0.1 * (p1 - P_AMBIENT)
    hi_l = P_AMBIENT + 0.9 * (p1 - P_AMBIENT)
    xw = rc[(s.p[:-1] > lo_l) & (s.p[:-1] < hi_l) & (rc > 0.5 * xs)]
    width = (xw.max() - xw.min()) / dx + 1 if xw.size else 0.0
    e_err = abs(s.energy_error()) / (0.5 * rho_a * U * s.t * up * up * 2)
    peak = float(np.max(s.p[:-1]))
    print("  piston %6.1f m/s: exact p1 = %9.3f MPa, U = %7.2f m/s | plateau %9.3f MPa (%+.4f%%), "
          "max dev behind %.2f%%, overshoot %+.2f%%, shock position error %+.2f cells, "
          "width %.1f cells, |dE|/E_in = %.1e, %d steps, %.1f s" % (
              up, p1 / 1e6, U, p_plateau / 1e6, 100 * (p_plateau / p1 - 1), 100 * osc,
              100 * (peak - p1) / (p1 - P_AMBIENT), (x_num - xs) / dx, width, e_err, steps,
              time.time() - start), flush=True)
    return p_plateau / p1 - 1


def check_spherical_acoustic(cells_per_w=20, viscosity=(2.0, 0.3), amplitude=1e4):
    """Gaussian pressure blob g(r) = amp exp(-(r/w)^2) at rest at the centre, isentropic."""
    water = WaterPolynomial()
    w = 0.01
    Rmax = 50 * w
    cells = int(50 * cells_per_w)
    r_nodes = np.linspace(0.0, Rmax, cells + 1)
    rc = 0.5 * (r_nodes[1:] + r_nodes[:-1])
    e_a = water.energy_at(water.rho0, P_AMBIENT)
    # linear isentropic sound speed at the ambient state
    rho_a = water.rho0
    c2 = water.a1 / rho_a + P_AMBIENT / rho_a ** 2 * water.b0 * rho_a
    c0 = math.sqrt(c2)
    dp = amplitude * np.exp(-(rc / w) ** 2)
    # cell-average-consistent initial state: density from dp/c^2, energy isentropic
    drho = dp / c2
    rho = rho_a + drho
    e = e_a + P_AMBIENT / rho_a ** 2 * drho
    s = Lagrange1D(r_nodes, 0, water, rho_init=rho, e_init=e, viscosity=viscosity,
                   track_active=False)
    gauges_w = (5.0, 10.0, 20.0, 40.0)
    g = Gauges(s, [k * w for k in gauges_w])
    s.initialise_step()
    g.sample()
    t_end = 45 * w / c0
    start = time.time()
    while s.t < t_end:
        s.step(min(s.stable_dt(), t_end - s.t))
        g.sample()
    t, p, _ = g.arrays()
    out = []
    for k, Rw in enumerate(gauges_w):
        R = Rw * w
        a = R - c0 * t
        b = R + c0 * t
        gfun = lambda x: amplitude * np.exp(-(x / w) ** 2)
        exact = 0.5 * (a * gfun(a) + b * gfun(b)) / R
        num = p[:, k] - P_AMBIENT
        err = np.max(np.abs(num - exact)) / np.max(np.abs(exact))
        out.append((Rw, np.max(num) * R, np.max(exact) * R, np.min(num) * R, err))
    print("  spherical pulse, %d cells per w, Cq=%g Cl=%g (%.1f s): " % (
        cells_per_w, viscosity[0], viscosity[1], time.time() - start) + "; ".join(
        "R=%gw: R*p+ %.4g (exact %.4g, %+.2f%%), max|err|/max|p| %.2f%%" % (
            Rw, pn, pe, 100 * (pn / pe - 1), 100 * err) for Rw, pn, pe, pm, err in out),
        flush=True)
    return out


def run_checks():
    print("## Scheme checks")
    print("(1) planar piston-driven shock into polynomial water (0.1 m, 2000 cells) vs "
          "Rankine-Hugoniot, Cq=2 Cl=0.3:")
    for up in (10.0, 30.0, 100.0, 300.0, 1000.0):
        check_planar_shock(up)
    for visc in ((2.0, 0.1), (2.0, 0.2), (2.0, 0.5)):
        print("    viscosity Cq=%g Cl=%g:" % visc)
        for up in (30.0, 100.0):
            check_planar_shock(up, viscosity=visc)
    print("(2) small-amplitude spherical pulse vs the exact linear solution (p*R conserved):")
    for n in (10, 20, 40):
        check_spherical_acoustic(n, viscosity=(0.0, 0.0))
    check_spherical_acoustic(20)


def run_sensitivity(cells, end_time):
    print("\n## Sensitivity at %d cells per r0" % cells)
    cases = [
        ("programmed burn, Cq=2 Cl=0.3 (reference)", dict()),
        ("Cq=1 Cl=0.3", dict(viscosity=(1.0, 0.3))),
        ("Cq=4 Cl=0.3", dict(viscosity=(4.0, 0.3))),
        ("Cq=2 Cl=0.2", dict(viscosity=(2.0, 0.2))),
        ("Cq=2 Cl=0.5", dict(viscosity=(2.0, 0.5))),
        ("Cq=2 Cl=0.1 (rings behind weak shocks)", dict(viscosity=(2.0, 0.1))),
        ("instantaneous detonation", dict(detonation="instantaneous")),
        ("programmed burn, no compression burn", dict(compression_burn=False)),
        ("Tait water (B=3.31e8, gamma=7.15)", dict(water="tait", tait_gamma=7.15)),
        ("Tait water (B=3.31e8, gamma=7)", dict(water="tait", tait_gamma=7.0)),
    ]
    rows = []
    print("| case | 10 r0 P_m | 15 r0 P_m | 20 r0 P_m | 25 r0 P_m | exponent 10–25 | wall |")
    print("|---|---|---|---|---|---|---|")
    for name, kw in cases:
        res = run_free_field(cells_per_r0=cells, end_time=end_time, verbose=False, **kw)
        rows.append((name, res))
        print("| %s | %s | %.3f | %.0f s |" % (name, " | ".join(
            "%.2f MPa %+.1f%%" % (g["pm"] / 1e6, 100 * g["pm_err"]) for g in res["gauges"]),
            decay_exponent(res)["10-25"], res["wall"]), flush=True)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--cells-per-r0", type=int, nargs="+", default=[50, 100, 200, 400])
    ap.add_argument("--detonation", choices=["point", "instantaneous"], default="point")
    ap.add_argument("--mass", type=float, default=0.5, help="charge mass [kg]")
    ap.add_argument("--end-time", type=float, default=1.1e-3, help="[s]")
    ap.add_argument("--viscosity", type=float, nargs=2, default=[2.0, 0.3],
                    metavar=("CQ", "CL"), help="quadratic and linear viscosity coefficients")
    ap.add_argument("--water", choices=["polynomial", "tait"], default="polynomial")
    ap.add_argument("--tait-gamma", type=float, default=7.15)
    ap.add_argument("--gauges", type=float, nargs="+", default=[10, 15, 20, 25],
                    help="gauge radii [r0]")
    ap.add_argument("--water-radius", type=float, default=45.0, help="outer radius [r0]")
    ap.add_argument("--water-dx-factor", type=float, default=1.0,
                    help="water cell size / charge cell size")
    ap.add_argument("--burn-ramp", type=float, default=1.95, help="burn ramp [charge cells]")
    ap.add_argument("--no-compression-burn", action="store_true")
    ap.add_argument("--cfl", type=float, default=0.5)
    ap.add_argument("--merge-threshold", type=float, default=0.5,
                    help="merge water cells thinner than this x the initial water spacing "
                         "(inside --merge-limit r0); 0: pure Lagrangian, no merging")
    ap.add_argument("--merge-limit", type=float, default=8.0, help="[r0]")
    ap.add_argument("--out", help="CSV of the gauge histories (of the last resolution)")
    ap.add_argument("--checks", action="store_true", help="run the scheme checks only")
    ap.add_argument("--with-checks", action="store_true", help="scheme checks, then the study")
    ap.add_argument("--sensitivity", type=int, nargs="?", const=200, default=None,
                    metavar="CELLS", help="sensitivity study at CELLS per r0 (default 200)")
    a = ap.parse_args()
    if a.checks or a.with_checks:
        run_checks()
        if a.checks:
            return
    if a.sensitivity:
        run_sensitivity(a.sensitivity, a.end_time)
        return
    results = []
    print("## Free field, %g kg TNT, %s, %s water, Cq=%g Cl=%g" % (
        a.mass, a.detonation, a.water, a.viscosity[0], a.viscosity[1]), flush=True)
    for n in a.cells_per_r0:
        results.append(run_free_field(
            cells_per_r0=n, mass=a.mass, detonation=a.detonation, end_time=a.end_time,
            viscosity=tuple(a.viscosity), water=a.water, tait_gamma=a.tait_gamma,
            gauges_r0=tuple(a.gauges), water_radius=a.water_radius,
            water_dx_factor=a.water_dx_factor, cfl=a.cfl,
            burn_ramp_cells=a.burn_ramp, compression_burn=not a.no_compression_burn,
            merge_threshold=a.merge_threshold, merge_limit=a.merge_limit,
            out=a.out if n == a.cells_per_r0[-1] else None))
    print_table(results)
    last = decay_exponent(results[-1])
    between = " %.3f (10 vs 25 r0)," % last["10-25"] if "10-25" in last else ""
    print("\nP_m decay exponent at %d cells/r0:%s %.3f (fit over the gauges); Cole: 1.13" % (
        results[-1]["cells_per_r0"], between, last["fit"]))


if __name__ == "__main__":
    main()
