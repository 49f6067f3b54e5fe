#!/usr/bin/env python3
"""Independent reference implementation of aerostab's force laws.

Written only from /work/shared/spec/MODEL.md (sections 1, 2, 4, 5), without looking at the
Rust sources, to generate test vectors the Rust implementation is checked against.

Run:   python3 tests/reference/force_laws.py        (needs numpy)
Output: tests/data/force_law_vectors.json

Every force is a 3-vector and every moment is r x F with both vectors in body components
(MODEL.md section 1, "Implement forces and moments as vectors"). No scalar equations of
motion are transcribed.

Units SI; all angles in the JSON are radians (the "euler", "alpha_local" entries).
"""

import json
import math
import os
import sys

import numpy as np

# --------------------------------------------------------------------------------------
# Switches for the places where MODEL.md's literal text and the physics may differ.
# The vectors are generated with the LITERAL MODEL.md formulas (all False); see the notes
# in the report / provenance string.
# --------------------------------------------------------------------------------------
# MODEL.md 5.3 writes F_h = (-D, 0, 0) - N c_hat with D containing (Cd_h)0 S_h cos^2(alpha).
# For reverse axial flow (u < 0, alpha = pi) this axial force points along the motion
# (negative drag). If True, the (Cd_h)0 term is given the sign of cos(alpha) instead
# (cos|cos|), which keeps it opposing u. Off by default: the spec is followed literally.
HULL_AXIAL_DRAG_OPPOSES_U = False

# --------------------------------------------------------------------------------------
# MODEL.md section 2: baseline parameters
# --------------------------------------------------------------------------------------
RHO = 1.229          # air density, kg/m^3
G = 9.81             # gravity, m/s^2

# Aerostat mass and buoyancy (section 2)
M_AEROSTAT = 357.9   # kg, total mass m
VOLUME = 519.3       # m^3 (recorded only; F_b is given directly)
F_B = 6260.7         # N, buoyancy (given)
R_CB = np.array([0.710, 0.0, 0.524])     # centre of buoyancy from c.m., body, m

# Hull (section 2 / 5.3)
K1 = 0.16
K3 = 0.76
ETA_K = 1.1823
CDC_H = 0.8          # hull cross-flow drag coefficient (Cd_c)_h
CDH0 = 0.0394        # hull zero-angle axial drag coefficient (Cd_h)_0
S_H = 59.35          # m^2
I1 = 20.43           # m^2
I3 = -108.4          # m^3
J1 = 75.84           # m^2
J2 = 650.49          # m^3
R_NOSE = np.array([8.476, 0.0, 0.491])   # hull reference point (nose) from c.m., body, m

# Fins (section 2 / 5.4)
A_F = 30.0           # m^2, planform area of each fin
ASPECT = 2.18        # aspect ratio
C_LA = 2.0           # 1/rad, 3-D lift slope
C_D0 = 0.012
ALPHA_STALL = math.radians(11.0)
OSWALD_E = 0.9
FINS = [
    # name, centre of pressure from c.m. (body), local roll angle gamma
    ("vertical", np.array([-4.92, 0.0, 3.74]), math.radians(90.0)),
    ("port", np.array([-4.92, 2.98, -0.706]), math.radians(-22.5)),
    ("starboard", np.array([-4.92, -2.98, -0.706]), math.radians(202.5)),
]

# Tether (section 2 / 4)
D_T = 0.006          # m, diameter
RHO_T = 840.0        # kg/m^3
E_T = 37.4e9         # Pa
ZETA_T = 0.017       # damping ratio (used only to pick a realistic b for the vectors)
C_DN = 1.2
C_DT_SETS = [0.0, 0.01]
A_T = math.pi * D_T ** 2 / 4.0           # tether cross-section area (section 2)
MU_T = RHO_T * A_T                       # mass per unit length (section 4)
L_TETHER = 300.0                         # baseline unstretched length (section 2)
N_ELEM = 10                              # baseline number of elements
L0_BASE = L_TETHER / N_ELEM              # 30 m

# Aerostat mass with the upper half of the top element lumped on it (section 4)
M_A = M_AEROSTAT + MU_T * L0_BASE / 2.0


# --------------------------------------------------------------------------------------
# MODEL.md section 1: rotations
# --------------------------------------------------------------------------------------
def rot_x_active(a):
    """Right-handed active rotation about x (section 1, used inside R)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y_active(a):
    """Right-handed active rotation about y: [[c,0,s],[0,1,0],[-s,0,c]] (section 1)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z_active(a):
    """Right-handed active rotation about z (section 1)."""
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def body_to_inertial(phi, theta, psi):
    """MODEL.md 1: R = Rz(psi) Ry(theta) Rx(phi) maps body components to inertial ones."""
    return rot_z_active(psi) @ rot_y_active(theta) @ rot_x_active(phi)


def fin_rx(gamma):
    """MODEL.md 5.4: Rx(gamma) = [[1,0,0],[0,cos g, sin g],[0,-sin g, cos g]] (body -> fin local)."""
    c, s = math.cos(gamma), math.sin(gamma)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, s], [0.0, -s, c]])


def fin_ry(alpha):
    """MODEL.md 5.4: Ry(alpha) = [[cos a,0,-sin a],[0,1,0],[sin a,0,cos a]], exactly as written."""
    c, s = math.cos(alpha), math.sin(alpha)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])


# --------------------------------------------------------------------------------------
# MODEL.md 5.2: gravity and buoyancy
# --------------------------------------------------------------------------------------
def gravity_buoyancy(euler, m_a=M_A, f_b=F_B, r_b=R_CB, g=G):
    """Weight m_a g down at the c.m. and buoyancy F_b up (inertial z) at the c.b.

    Returns (force_body, moment_body about the c.m.). The inertial vectors are taken to
    body components with R^T; the weight acts at the c.m., so only buoyancy has a moment.
    """
    phi, theta, psi = euler
    rt = body_to_inertial(phi, theta, psi).T             # inertial -> body
    weight_b = rt @ np.array([0.0, 0.0, -m_a * g])
    buoy_b = rt @ np.array([0.0, 0.0, f_b])
    force = weight_b + buoy_b
    moment = np.cross(np.zeros(3), weight_b) + np.cross(r_b, buoy_b)
    return force, moment


# --------------------------------------------------------------------------------------
# MODEL.md 5.3: hull (Jones & DeLaurier)
# --------------------------------------------------------------------------------------
def hull(v_air, rho=RHO, k1=K1, k3=K3, eta_k=ETA_K, cdc=CDC_H, cdh0=CDH0, s_h=S_H,
         i1=I1, i3=I3, j1=J1, j2=J2, r_nose=R_NOSE):
    """Hull force and moment about the c.m. (body components) for the air-relative velocity
    V_a = (u, v, w) of the c.m. in body components.

    alpha = acos(u/V) in [0, pi]; evaluated as atan2(sqrt(v^2+w^2), u), which is the same
    angle but without acos's loss of precision near alpha = 0 and pi.
    c_hat = (0, v, w)/sqrt(v^2+w^2): unit cross-flow direction.
    F_h = (-D, 0, 0) - N c_hat ;  M_h = r_nose x F_h - M_nose (x_hat x c_hat).
    With V = 0 or zero cross-flow the normal force and nose moment vanish (no NaN).
    """
    v_air = np.asarray(v_air, dtype=float)
    u, v, w = v_air
    speed = float(np.linalg.norm(v_air))
    if speed == 0.0:
        return np.zeros(3), np.zeros(3)
    q0 = 0.5 * rho * speed ** 2
    vc = math.hypot(v, w)                      # cross-flow speed
    alpha = math.atan2(vc, u)                  # == acos(u/V), in [0, pi]
    dk = k3 - k1
    s2a = math.sin(2.0 * alpha)
    sa = math.sin(alpha)
    ca = math.cos(alpha)
    if vc == 0.0:
        # Pure axial flow: alpha is exactly 0 or pi; every sin term is zero in exact
        # arithmetic (sin(2 pi) would leave 1e-16 crumbs), and c_hat is undefined.
        s2a = 0.0
        sa = 0.0
        c_hat = np.zeros(3)
    else:
        c_hat = np.array([0.0, v / vc, w / vc])

    axial_cd = cdh0 * s_h * ca * ca
    if HULL_AXIAL_DRAG_OPPOSES_U:
        axial_cd = cdh0 * s_h * ca * abs(ca)

    n_force = q0 * (dk * eta_k * i1 * s2a * math.cos(alpha / 2.0) + cdc * j1 * sa * abs(sa))
    drag = q0 * (axial_cd - dk * eta_k * i1 * s2a * math.sin(alpha / 2.0))
    m_nose = -q0 * (dk * eta_k * i3 * s2a * math.cos(alpha / 2.0) + cdc * j2 * sa * abs(sa))

    x_hat = np.array([1.0, 0.0, 0.0])
    force = np.array([-drag, 0.0, 0.0]) - n_force * c_hat
    moment = np.cross(r_nose, force) - m_nose * np.cross(x_hat, c_hat)
    return force, moment


# --------------------------------------------------------------------------------------
# MODEL.md 5.4: fins
# --------------------------------------------------------------------------------------
def fin_coefficients(alpha):
    """C_L linear to stall, then flat at C_La*alpha_stall*sign(alpha); C_D with actual alpha."""
    if abs(alpha) <= ALPHA_STALL:
        cl = C_LA * alpha
    else:
        cl = C_LA * ALPHA_STALL * math.copysign(1.0, alpha)
    cd = C_D0 + (C_LA * alpha) ** 2 / (math.pi * ASPECT * OSWALD_E)
    return cl, cd


def one_fin(v_air, omega, r_i, gamma, rho=RHO):
    """Force and moment (about c.m., body components) of one fin, MODEL.md 5.4.

    V_L = V_a + omega x r_i ; V_i = Rx(gamma) V_L ; alpha_i = atan2(w_i, u_i)
    L = 1/2 rho A_f |V_i|^2 C_L ; D = 1/2 rho A_f |V_i|^2 C_D   (|V_i| with all three components)
    F_i = Rx(gamma)^T Ry(alpha_i) (-D, 0, -L) ;  M_i = r_i x F_i
    """
    v_l = np.asarray(v_air, dtype=float) + np.cross(np.asarray(omega, dtype=float), r_i)
    rx = fin_rx(gamma)
    v_i = rx @ v_l
    u_i, _v_i, w_i = v_i
    alpha_i = math.atan2(w_i, u_i)
    cl, cd = fin_coefficients(alpha_i)
    qa = 0.5 * rho * A_F * float(v_i @ v_i)
    lift = qa * cl
    drag = qa * cd
    force = rx.T @ fin_ry(alpha_i) @ np.array([-drag, 0.0, -lift])
    moment = np.cross(r_i, force)
    return alpha_i, force, moment


def fins(v_air, omega):
    """All three fins: per-fin results and totals."""
    per_fin = []
    f_tot = np.zeros(3)
    m_tot = np.zeros(3)
    for name, r_i, gamma in FINS:
        a, f, m = one_fin(v_air, omega, r_i, gamma)
        per_fin.append((name, a, f, m))
        f_tot = f_tot + f
        m_tot = m_tot + m
    return per_fin, f_tot, m_tot


# --------------------------------------------------------------------------------------
# MODEL.md 4: one tether element
# --------------------------------------------------------------------------------------
def tether_element(r_bottom, r_top, v_bottom, v_top, wind_speed, l0, b, cdn, cdt,
                   rho=RHO, d=D_T, e_mod=E_T):
    """Tension and end forces of one lumped-mass tether element.

    l = |r_top - r_bottom|, t_hat = (r_top - r_bottom)/l, ldot = t_hat . (v_top - v_bottom)
    T = k (l - l0) + b ldot if l > l0 else 0,   k = E A_t / l0
    v_rel = (v_top + v_bottom)/2 - w(z_mid),  w = (-U, 0, 0)  (uniform wind)
    v_t = (v_rel . t_hat) t_hat, v_n = v_rel - v_t
    F_n = -1/2 rho C_dn d l |v_n| v_n ;  F_t = -1/2 rho C_dt pi d l |v_t| v_t   (l = stretched length)
    force on top    = -T t_hat + (F_n + F_t)/2
    force on bottom = +T t_hat + (F_n + F_t)/2
    """
    r_bottom = np.asarray(r_bottom, dtype=float)
    r_top = np.asarray(r_top, dtype=float)
    v_bottom = np.asarray(v_bottom, dtype=float)
    v_top = np.asarray(v_top, dtype=float)
    a_t = math.pi * d ** 2 / 4.0
    k = e_mod * a_t / l0
    dr = r_top - r_bottom
    l = float(np.linalg.norm(dr))
    t_hat = dr / l
    ldot = float(t_hat @ (v_top - v_bottom))
    tension = k * (l - l0) + b * ldot if l > l0 else 0.0

    wind = np.array([-wind_speed, 0.0, 0.0])          # w(z_mid), uniform
    v_rel = 0.5 * (v_top + v_bottom) - wind
    v_t = float(v_rel @ t_hat) * t_hat
    v_n = v_rel - v_t
    f_n = -0.5 * rho * cdn * d * l * float(np.linalg.norm(v_n)) * v_n
    f_t = -0.5 * rho * cdt * math.pi * d * l * float(np.linalg.norm(v_t)) * v_t
    drag = f_n + f_t
    f_top = -tension * t_hat + 0.5 * drag
    f_bottom = tension * t_hat + 0.5 * drag
    return dict(tension=tension, force_on_top=f_top, force_on_bottom=f_bottom,
                l=l, t_hat=t_hat, ldot=ldot, k=k, drag=drag, v_rel=v_rel)


# --------------------------------------------------------------------------------------
# Case definitions
# --------------------------------------------------------------------------------------
def vec(x):
    return [float(c) for c in x]


def from_alpha(speed, alpha_deg, cross_dir_deg):
    """Velocity of magnitude `speed` at angle of attack alpha (deg) from +x, with the
    cross-flow direction at angle cross_dir_deg in the y-z plane measured from +z toward +y."""
    a = math.radians(alpha_deg)
    c = math.radians(cross_dir_deg)
    u = 0.0 if alpha_deg == 90.0 else speed * math.cos(a)
    vc = speed * math.sin(a)
    return [u, vc * math.sin(c), vc * math.cos(c)]


HULL_CASES = [
    [0.0, 0.0, 0.0],                      # V = 0: all zeros
    [10.0, 0.0, 0.0],                     # pure axial, forward
    [-10.0, 0.0, 0.0],                    # pure axial, reverse (see HULL_AXIAL_DRAG_OPPOSES_U)
    [10.0, 0.0, 0.5],                     # small alpha, +w
    [10.0, 0.0, -0.5],                    # small alpha, -w
    [10.0, 0.5, 0.0],                     # small alpha, +v
    [10.0, -0.5, 0.0],                    # small alpha, -v
    [8.0, 0.6, -0.8],                     # mixed (v, w) direction
    from_alpha(10.0, 30.0, 0.0),          # alpha = 30 deg in the x-z plane (+w)
    from_alpha(7.0, 60.0, -50.0),         # alpha = 60 deg, oblique cross-flow
    from_alpha(5.0, 90.0, 135.0),         # alpha = 90 deg exactly (u = 0)
    from_alpha(6.0, 120.0, 30.0),         # alpha = 120 deg (flow from behind)
    [10.0, 0.0, 0.7],                     # trim-like
    [1.0, 0.0, 0.07],                     # trim-like, light wind
    [20.0, -0.3, 1.4],                    # strong wind, small generic alpha
    [10.0, 0.0, 1.0e-3],                  # nearly axial (alpha = 1e-4 rad)
]

FIN_CASES = [
    # (v_air_body, omega_body)
    ([0.0, 0.0, 0.0], [0.0, 0.0, 0.0]),                 # V = 0, omega = 0: zeros
    ([10.0, 0.0, 0.0], [0.0, 0.0, 0.0]),                # pure axial
    ([10.0, 0.5, 0.0], [0.0, 0.0, 0.0]),                # small sideslip (+v)
    ([10.0, -0.5, 0.0], [0.0, 0.0, 0.0]),               # small sideslip (-v)
    ([10.0, 0.0, 0.7], [0.0, 0.0, 0.0]),                # small alpha (+w), trim-like
    ([10.0, 0.0, -0.7], [0.0, 0.0, 0.0]),               # small alpha (-w)
    ([10.0 * math.cos(math.radians(20.0)), 0.0,
      10.0 * math.sin(math.radians(20.0))], [0.0, 0.0, 0.0]),   # 20 deg in w: past stall
    ([10.0 * math.cos(math.radians(20.0)),
      10.0 * math.sin(math.radians(20.0)), 0.0], [0.0, 0.0, 0.0]),  # 20 deg sideslip: past stall
    ([10.0, 0.0, 0.0], [0.3, 0.0, 0.0]),                # roll rate p only
    ([10.0, 0.0, 0.0], [0.0, 0.1, 0.0]),                # pitch rate q only
    ([10.0, 0.0, 0.0], [0.0, 0.0, 0.1]),                # yaw rate r only
    ([10.0, 0.2, 0.7], [0.05, -0.08, 0.12]),            # p, q, r together with mixed V_a
    ([1.0, 0.03, 0.07], [0.02, 0.01, -0.015]),          # light wind, generic
    ([15.0, -1.0, 2.0], [-0.2, 0.15, 0.1]),             # strong generic; some fins past stall
]

GB_CASES_DEG = [
    (0.0, 0.0, 0.0),
    (0.0, -4.0, 0.0),          # thesis baseline trim pitch (pitched up)
    (10.0, 0.0, 0.0),          # pure roll
    (0.0, 0.0, 30.0),          # pure yaw
    (0.0, 25.0, 0.0),          # large nose-down pitch
    (5.0, -7.0, 40.0),         # generic
    (-20.0, 12.0, -135.0),     # generic 2
]


def tether_geometries():
    """Element geometries; each is run with both C_dt values."""
    k30 = E_T * A_T / L0_BASE
    # realistic b from MODEL.md 4 with m_ref = T_trim/g, T_trim ~ zero-wind net lift
    t_trim = F_B - M_A * G
    b30 = 2.0 * ZETA_T * math.sqrt(k30 * t_trim / G)
    s30 = t_trim / k30                                  # static stretch at that tension
    th = math.radians(30.0)                             # inclined element (30 deg from vertical)
    inc = np.array([math.sin(th), 0.0, math.cos(th)])   # leaning toward +x (downwind is -x;
                                                        # element leaning toward the nose side)
    inc_dw = np.array([-math.sin(th), 0.0, math.cos(th)])  # leaning downwind (-x)
    base = np.array([-40.0, 0.0, 150.0])
    g3 = np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0])
    cases = [
        # name, r_bottom, r_top, v_bottom, v_top, U, l0, b
        ("slack, wind", [0, 0, 0], [0.0, 0.0, 29.5], [0, 0, 0], [0, 0, 0], 10.0, L0_BASE, b30),
        ("slack, moving ends, wind", base, base + 29.9 * inc_dw, [0.1, -0.2, 0.05],
         [0.4, 0.3, 1.5], 5.0, L0_BASE, b30),
        ("taut static, no wind", [0, 0, 0], [0.0, 0.0, L0_BASE + s30], [0, 0, 0], [0, 0, 0],
         0.0, L0_BASE, b30),
        ("taut static, wind 10, vertical", [0, 0, 0], [0.0, 0.0, L0_BASE + s30], [0, 0, 0],
         [0, 0, 0], 10.0, L0_BASE, b30),
        ("taut static, wind 10, inclined downwind", base, base + (L0_BASE + s30) * inc_dw,
         [0, 0, 0], [0, 0, 0], 10.0, L0_BASE, b30),
        ("taut, moving ends, ldot > 0, wind 8", base, base + (L0_BASE + s30) * inc_dw,
         [0.0, 0.0, 0.01], [0.05, 0.0, 0.2], 8.0, L0_BASE, b30),
        ("taut, moving ends, ldot < 0 (T still > 0)", base, base + (L0_BASE + 2 * s30) * inc,
         [0.02, 0.03, 0.0], [-0.1, 0.2, -0.3], 3.0, L0_BASE, b30),
        ("taut 3-D, lateral motion, wind 5", [1.0, 2.0, 3.0], np.array([1.0, 2.0, 3.0])
         + (L0_BASE + 1.3 * s30) * g3, [0.3, -0.4, 0.1], [0.6, 0.9, -0.05], 5.0, L0_BASE, b30),
        ("taut, no wind, moving top only", [0, 0, 270.0], [0.5, -0.2, 270.0 + L0_BASE + s30],
         [0, 0, 0], [1.0, 0.5, 0.02], 0.0, L0_BASE, b30),
        ("taut, 100 m tether element (l0 = 10), wind 12", [0, 0, 0],
         (10.0 + t_trim / (E_T * A_T / 10.0)) * inc_dw, [0.0, 0.0, 0.0], [0.02, 0.01, 0.03],
         12.0, 10.0, 2.0 * ZETA_T * math.sqrt((E_T * A_T / 10.0) * t_trim / G)),
        ("taut, b = 0, wind 20", base, base + (L0_BASE + s30) * inc_dw, [0.2, 0, 0],
         [0.1, 0, 0.3], 20.0, L0_BASE, 0.0),
    ]
    return cases


# --------------------------------------------------------------------------------------
# Build the JSON
# --------------------------------------------------------------------------------------
def build():
    out = {}
    out["provenance"] = (
        "Independent Python/numpy reference (tests/reference/force_laws.py) written only from "
        "/work/shared/spec/MODEL.md sections 1, 2, 4, 5, without reading the Rust sources. "
        "Force laws: gravity/buoyancy 5.2, hull (Jones & DeLaurier) 5.3, fins 5.4, tether "
        "element 4. Vectors and r x F moments in body components about the c.m.; angles in "
        "radians (euler = [phi, theta, psi], R = Rz(psi) Ry(theta) Rx(phi) body->inertial). "
        "Hull alpha computed as atan2(sqrt(v^2+w^2), u) (identical to acos(u/V), better "
        "conditioned). Hull axial drag follows MODEL.md literally: F_x = -D with "
        "(Cd_h)0 S_h cos^2(alpha), so for reverse axial flow (u<0) F_x is negative "
        "(along the motion). Tether drag uses the stretched length l; tether wind is uniform "
        "w = (-U,0,0). numpy " + np.__version__ + ", Python " + sys.version.split()[0] + "."
    )
    out["params"] = {
        "rho": RHO, "g": G,
        "mass": M_AEROSTAT, "volume": VOLUME, "buoyancy": F_B, "r_cb": vec(R_CB),
        "mass_with_tether_lump": M_A,
        "hull": {"k1": K1, "k3": K3, "eta_k": ETA_K, "cdc_h": CDC_H, "cdh0": CDH0, "s_h": S_H,
                 "i1": I1, "i3": I3, "j1": J1, "j2": J2, "r_nose": vec(R_NOSE),
                 "axial_drag_opposes_u": HULL_AXIAL_DRAG_OPPOSES_U},
        "fins": {"area": A_F, "aspect_ratio": ASPECT, "cl_alpha": C_LA, "cd0": C_D0,
                 "alpha_stall": ALPHA_STALL, "alpha_stall_deg": 11.0, "oswald_e": OSWALD_E,
                 "fins": [{"name": n, "r": vec(r), "gamma": g, "gamma_deg": math.degrees(g)}
                          for n, r, g in FINS]},
        "tether": {"diameter": D_T, "density": RHO_T, "elastic_modulus": E_T,
                   "damping_ratio": ZETA_T, "area": A_T, "mass_per_length": MU_T,
                   "normal_drag": C_DN, "tangential_drag_sets": C_DT_SETS,
                   "length": L_TETHER, "n_elements": N_ELEM, "unstretched_element_length": L0_BASE,
                   "wind_profile": "uniform"},
    }

    out["hull"] = []
    for va in HULL_CASES:
        f, m = hull(va)
        out["hull"].append({"v_air_body": vec(va), "force_body": vec(f), "moment_body": vec(m)})

    out["fins"] = []
    for va, om in FIN_CASES:
        per, f, m = fins(va, om)
        for name, a, _, _ in per:
            # keep the vectors clear of the stall kink so that round-off cannot flip the branch
            assert abs(abs(a) - ALPHA_STALL) > 1e-6, (name, a)
            assert abs(a) < math.pi / 2, "fin cases must stay in forward flow (5.4)"
        out["fins"].append({
            "v_air_body": vec(va), "omega_body": vec(om),
            "per_fin": [{"name": n, "alpha_local": float(a), "force_body": vec(fi),
                         "moment_body": vec(mi)} for n, a, fi, mi in per],
            "force_body": vec(f), "moment_body": vec(m)})

    out["gravity_buoyancy"] = []
    for e_deg in GB_CASES_DEG:
        e = [math.radians(x) for x in e_deg]
        f, m = gravity_buoyancy(e)
        out["gravity_buoyancy"].append({"euler": vec(e), "mass": M_A, "force_body": vec(f),
                                        "moment_body": vec(m)})

    out["tether_element"] = []
    for cdt in C_DT_SETS:
        for name, rb, rt, vb, vt, u, l0, b in tether_geometries():
            res = tether_element(rb, rt, vb, vt, u, l0, b, C_DN, cdt)
            # keep the vectors clear of the ambiguous "taut but T < 0" regime and of l == l0
            assert abs(res["l"] - l0) > 1e-6
            assert res["tension"] >= 0.0
            out["tether_element"].append({
                "r_bottom": vec(rb), "r_top": vec(rt), "v_bottom": vec(vb), "v_top": vec(vt),
                "wind_speed": float(u), "unstretched_length": float(l0),
                "damping_coefficient": float(b), "normal_drag": C_DN, "tangential_drag": cdt,
                "tension": float(res["tension"]), "force_on_top": vec(res["force_on_top"]),
                "force_on_bottom": vec(res["force_on_bottom"])})
    return out


# --------------------------------------------------------------------------------------
# Self-checks: independent facts, not re-derivations of the same formulas
# --------------------------------------------------------------------------------------
def close(a, b, rtol=1e-12, atol=1e-12):
    return bool(np.all(np.abs(np.asarray(a) - np.asarray(b)) <= atol + rtol * np.abs(np.asarray(b))))


def self_checks(out):
    x_hat = np.array([1.0, 0.0, 0.0])

    # --- rotation conventions (section 1): positive theta is nose-down; y is port
    r = body_to_inertial(0.0, math.radians(10.0), 0.0)
    assert (r @ x_hat)[2] < 0.0, "positive theta must put the nose down"
    r = body_to_inertial(0.0, 0.0, math.radians(10.0))
    assert (r @ x_hat)[1] > 0.0, "positive psi must turn the nose to port (+y)"
    r = body_to_inertial(math.radians(10.0), 0.0, 0.0)
    assert (r @ np.array([0.0, 0.0, 1.0]))[1] < 0.0, "positive phi tilts body z toward -y (starboard)"

    # --- zero cases really are zero, and nothing is NaN
    assert close(out["hull"][0]["force_body"], [0, 0, 0]) and close(out["hull"][0]["moment_body"], [0, 0, 0])
    for s in ("force_body", "moment_body"):
        assert close(out["fins"][0][s], [0, 0, 0])
    for va in ([10.0, 0, 0], [-10.0, 0, 0]):
        f, m = hull(va)
        assert f[1] == 0.0 and f[2] == 0.0, "no cross-flow force in pure axial flow"
        # the axial force at the nose (z_nose != 0) makes a pitching moment r_nose x F
        assert close(m, np.cross(R_NOSE, f))
    f, _ = hull([10.0, 0, 0])
    assert close(f[0], -0.5 * RHO * 100.0 * CDH0 * S_H), "axial hull drag at alpha = 0"

    # --- hull: small-alpha centre of pressure of the potential (Munk) part is -I3/I1 ahead
    # of the nose, of the cross-flow part J2/J1 behind it (section 5.3 sanity line).
    def x_cp_from_nose(f, m):
        m_nose_pt = m - np.cross(R_NOSE, f)          # moment about the nose point
        f_perp = f - f[0] * x_hat
        # m_nose_pt = x_n x_hat x f_perp  =>  x_n = (x_hat x f_perp).m / |x_hat x f_perp|^2
        xf = np.cross(x_hat, f_perp)
        return float(xf @ m_nose_pt / (xf @ xf))
    for va in ([10.0, 0.0, 0.01], [10.0, -0.006, 0.008], [10.0, 0.01, 0.0]):
        f, m = hull(va, cdc=0.0)                      # potential part only: exact ratio
        assert abs(x_cp_from_nose(f, m) - (-I3 / I1)) < 1e-9
        f, m = hull(va, eta_k=0.0)                    # cross-flow part only: exact ratio
        assert abs(x_cp_from_nose(f, m) - (-J2 / J1)) < 1e-9
        f, m = hull(va)                               # both, small alpha: potential dominates
        assert abs(x_cp_from_nose(f, m) - (-I3 / I1)) < 0.05
    assert abs(-I3 / I1 - 5.3) < 0.05 and abs(J2 / J1 - 8.6) < 0.05   # the spec's quoted numbers

    # --- hull: normal force opposes the cross-flow at small alpha
    for va in ([10, 0, 0.5], [10, 0, -0.5], [10, 0.5, 0], [10, -0.5, 0], [8, 0.6, -0.8]):
        f, _ = hull(va)
        assert np.dot(f[1:], np.asarray(va, float)[1:]) < 0.0

    # --- hull: the force is axisymmetric: rotating V_a about x rotates F_h with it, and so
    # does the moment about the nose point (the only off-axis item is r_nose).
    for va in ([10.0, 0.0, 0.7], [6.0, 2.0, -3.0], [-2.0, 1.0, 4.0]):
        f0, m0 = hull(va)
        for ang in (0.3, 2.0, -2.7):
            rx = rot_x_active(ang)
            f1, m1 = hull(rx @ np.asarray(va, float))
            assert close(f1, rx @ f0, rtol=1e-12, atol=1e-9)
            assert close(m1 - np.cross(R_NOSE, f1), rx @ (m0 - np.cross(R_NOSE, f0)),
                         rtol=1e-12, atol=1e-9)

    # --- fins: lift opposes the local cross-flow through the fin (normal component), and
    # the force component along the in-plane local flow is -D.
    for va, om in FIN_CASES[1:]:
        for name, r_i, gamma in FINS:
            a, f, _ = one_fin(va, om, r_i, gamma)
            rx = fin_rx(gamma)
            n_i = rx.T @ np.array([0.0, 0.0, 1.0])    # fin normal in body axes
            c_i = rx.T @ np.array([1.0, 0.0, 0.0])    # chord direction (= body x)
            v_l = np.asarray(va, float) + np.cross(np.asarray(om, float), r_i)
            v_perp = float(v_l @ n_i)                  # cross-flow through the fin
            v_in = (v_l @ c_i) * c_i + v_perp * n_i    # local flow in the fin's x-z plane
            if abs(v_perp) > 1e-12:
                assert float(f @ n_i) * v_perp < 0.0, (name, va, om)
            # drag: component of F along the in-plane flow equals -D (lift is normal to it)
            _, cd = fin_coefficients(a)
            d_expected = 0.5 * RHO * A_F * float(v_l @ v_l) * cd
            assert abs(float(f @ v_in) / np.linalg.norm(v_in) + d_expected) < 1e-9 * max(1.0, d_expected)
            # no force along the span (local y)
            assert abs(float(f @ (rx.T @ np.array([0.0, 1.0, 0.0])))) < 1e-9 * max(1.0, np.linalg.norm(f))

    # --- fins: small-angle linear theory. In +w flow the port/starboard fins (normals at
    # +-22.5 deg from z) give a normal force -(L cos a + D sin a) ~ -q A_f (C_La + C_D0) a with
    # a = alpha_w cos(22.5), so Fz ~ -q A_f (C_La + C_D0) alpha_w * 2 cos^2(22.5); the vertical
    # fin (alpha = 0, drag along its chord) gives none.
    w = 1e-4
    _, f, _ = fins([10.0, 0.0, w], [0, 0, 0])
    q = 0.5 * RHO * (100.0 + w * w) * A_F
    fz_lin = -q * (C_LA + C_D0) * (w / 10.0) * 2.0 * math.cos(math.radians(22.5)) ** 2
    assert abs(f[2] / fz_lin - 1.0) < 1e-6
    # in +v flow: vertical fin cos^2(0) plus two fins sin^2(22.5)
    _, f, _ = fins([10.0, w, 0.0], [0, 0, 0])
    fy_lin = -q * (C_LA + C_D0) * (w / 10.0) * (1.0 + 2.0 * math.sin(math.radians(22.5)) ** 2)
    assert abs(f[1] / fy_lin - 1.0) < 1e-6

    # --- fins: mirror symmetry in the x-z plane (tests gamma = -22.5 vs 202.5 consistency):
    # (u,v,w),(p,q,r) -> (u,-v,w),(-p,q,-r) must give F -> (Fx,-Fy,Fz), M -> (-Mx,My,-Mz)
    for va, om in FIN_CASES:
        _, f0, m0 = fins(va, om)
        _, f1, m1 = fins([va[0], -va[1], va[2]], [-om[0], om[1], -om[2]])
        assert close(f1, [f0[0], -f0[1], f0[2]], rtol=1e-12, atol=1e-9)
        assert close(m1, [-m0[0], m0[1], -m0[2]], rtol=1e-12, atol=1e-9)

    # --- fins: past stall the lift saturates, the drag keeps growing
    a20 = math.radians(20.0)
    cl, cd = fin_coefficients(a20)
    assert cl == C_LA * ALPHA_STALL and cd > fin_coefficients(ALPHA_STALL)[1]
    assert fin_coefficients(-a20)[0] == -cl

    # --- fins: a roll rate p gives a roll-damping moment (Mx opposes p), q pitch damping,
    # r yaw damping
    for i, om in enumerate(([0.3, 0, 0], [0, 0.1, 0], [0, 0, 0.1])):
        _, _, m = fins([10.0, 0.0, 0.0], om)
        assert m[i] * om[i] < 0.0

    # --- gravity/buoyancy: level attitude is pure net lift and the buoyancy moment of x_b
    f, m = gravity_buoyancy([0.0, 0.0, 0.0])
    assert close(f, [0, 0, F_B - M_A * G]) and close(m, [0.0, -R_CB[0] * F_B, 0.0])
    # the weight is at the c.m.; the buoyancy moment is independent of the weight
    _, m1 = gravity_buoyancy([0.3, -0.2, 1.0], m_a=0.0)
    _, m2 = gravity_buoyancy([0.3, -0.2, 1.0])
    assert close(m1, m2)
    # yaw does not change body-frame gravity/buoyancy
    f1, m1 = gravity_buoyancy([0.1, -0.07, 0.0])
    f2, m2 = gravity_buoyancy([0.1, -0.07, 2.3])
    assert close(f1, f2, atol=1e-9) and close(m1, m2, atol=1e-9)
    # pure pitch: the inertial z axis in body axes is (-sin th, 0, cos th)
    th = math.radians(-4.0)
    f, _ = gravity_buoyancy([0.0, th, 0.0])
    assert close(f, (F_B - M_A * G) * np.array([-math.sin(th), 0.0, math.cos(th)]))

    # --- eq. 2.9: x_l solved for theta0 = -4 deg against a vertical tether pull F_lz down,
    # then the total pitch moment (and force) about the c.m. vanishes at that theta.
    z_l = -11.0
    th0 = math.radians(-4.0)
    for f_lz, x_l_expected in ((F_B - M_A * G, 0.766), (2749.7, 0.764)):
        x_l = (F_B * R_CB[0] - math.tan(th0) * (f_lz * z_l - F_B * R_CB[2])) / f_lz
        assert abs(x_l - x_l_expected) < 5e-4, (x_l, x_l_expected)
        assert abs(math.tan(th0) - (F_B * R_CB[0] - f_lz * x_l) / (f_lz * z_l - F_B * R_CB[2])) < 1e-14
    f_lz = F_B - M_A * G
    x_l = (F_B * R_CB[0] - math.tan(th0) * (f_lz * z_l - F_B * R_CB[2])) / f_lz
    rt = body_to_inertial(0.0, th0, 0.0).T
    r_1 = np.array([x_l, 0.0, z_l])
    f_tether = rt @ np.array([0.0, 0.0, -f_lz])
    f_gb, m_gb = gravity_buoyancy([0.0, th0, 0.0])
    m_tot = m_gb + np.cross(r_1, f_tether)
    assert np.max(np.abs(f_gb + f_tether)) < 1e-9
    assert np.max(np.abs(m_tot)) < 1e-9, m_tot
    # ... and a pitch disturbance from it is restored (theta more negative -> nose-down moment,
    # i.e. M_y > 0 since +theta is nose-down)
    rt = body_to_inertial(0.0, th0 - 0.01, 0.0).T
    _, m_gb = gravity_buoyancy([0.0, th0 - 0.01, 0.0])
    assert (m_gb + np.cross(r_1, rt @ np.array([0.0, 0.0, -f_lz])))[1] > 0.0

    # --- tether: internal forces are equal and opposite; the drag dissipates; Hooke's law
    for e in out["tether_element"]:
        ft, fb = np.array(e["force_on_top"]), np.array(e["force_on_bottom"])
        dr = np.array(e["r_top"]) - np.array(e["r_bottom"])
        l = np.linalg.norm(dr)
        t_hat = dr / l
        drag = ft + fb
        # the tension part is along the element, pulling the ends together
        internal = 0.5 * (fb - ft)
        assert close(internal, e["tension"] * t_hat, atol=1e-9)
        v_rel = 0.5 * (np.array(e["v_top"]) + np.array(e["v_bottom"])) + np.array([e["wind_speed"], 0, 0])
        assert float(drag @ v_rel) <= 1e-12
        if e["tangential_drag"] == 0.0:
            assert abs(float(drag @ t_hat)) < 1e-9        # no axial drag without C_dt
        k = E_T * A_T / e["unstretched_length"]
        ldot = float(t_hat @ (np.array(e["v_top"]) - np.array(e["v_bottom"])))
        if l > e["unstretched_length"]:
            assert abs(e["tension"] - (k * (l - e["unstretched_length"])
                                       + e["damping_coefficient"] * ldot)) < 1e-9 * k
        else:
            assert e["tension"] == 0.0
    # a vertical element in a horizontal wind: pure normal drag = 1/2 rho Cdn d l U^2, along -x
    e = out["tether_element"][3]
    l = e["r_top"][2]
    assert close(np.array(e["force_on_top"]) + np.array(e["force_on_bottom"]),
                 [-0.5 * RHO * C_DN * D_T * l * 100.0, 0.0, 0.0], atol=1e-9)

    # --- mass lump (section 4): half an element of the baseline tether, about 0.1 % of m
    assert abs(MU_T * L0_BASE / 2.0 / M_AEROSTAT - 0.001) < 0.0005


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    data_dir = os.path.normpath(os.path.join(here, "..", "data"))
    os.makedirs(data_dir, exist_ok=True)
    out = build()
    self_checks(out)
    path = os.path.join(data_dir, "force_law_vectors.json")
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1, allow_nan=False)
        fh.write("\n")
    counts = {k: len(out[k]) for k in ("hull", "fins", "gravity_buoyancy", "tether_element")}
    print("self-checks passed; wrote", path, counts)


if __name__ == "__main__":
    main()
