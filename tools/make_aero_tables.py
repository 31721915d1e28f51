#!/usr/bin/env python3
"""Writes the capsule aerodynamic tables of chutesim into assets/aero/.

    python3 tools/make_aero_tables.py [output_dir]

Produces static_alpha.csv (alpha_deg, mach, CA, CN, Cm), static_beta.csv (beta_deg, mach, CY, Cn) and
damping.csv (alpha_total_deg, Cmq). The tables are *representative*, not Orion data: they are shaped to
reproduce the targets of sdr-paper.md section II.A and the shape constraints of vehicle.md. Every number
below is labelled paper / public / estimate; assets/aero/README.md explains each choice.

Model (fixed by src/aero/capsule_aero.h): an axisymmetric body, in-plane coefficients CA, CN, Cm about an
on-axis moment reference point (MRP) that depend on the total angle of attack aT (and Mach) only. The alpha
table is the pitch-plane cut (phi = 0 for alpha = aT, phi = 180 deg for alpha = 360 - aT), so CA is
symmetric and CN, Cm antisymmetric about alpha = 180 deg; the beta table is the yaw-plane cut (alpha = 180 deg,
beta = +-(180 - aT)) of the same in-plane curve, so CY(b) = -CN(180 - b), Cn(b) = -Cm(180 - b) for b >= 0,
both odd in b. Body +x from the heat shield to the apex; F = q S [-CA, CY, -CN] and M_mrp = q S c [0, Cm, Cn]
on the two cuts; the loader moves the moment to the CG with M_cg = M_mrp + (r_mrp - r_cg) x F.

The paper's trim and slopes hold about the CG, so the generator designs the pitch-plane Cm about the CG on
0..180 deg, C(alpha), stores Cm_mrp = C - transfer there (which must vanish at 0 and 180 deg: that fixes C at
the ends), mirrors it, and then checks the REALISED curve about the CG over 0..360 deg (the table as the
loader interpolates it, linear between nodes) against the targets; it refuses to write otherwise.
Python 3 standard library only.
"""

import math
import os
import sys

# ---- geometry (structural frame, origin at the heat-shield nose, +x toward the apex) ----
CG_X_M = 1.10  # estimate: nominal CG station
CG_Z_M = 0.15  # estimate: CG offset that, with the on-axis MRP, trims the capsule at 165 deg (see assets/aero/README.md)
MRP_M = (1.00, 0.0, 0.0)  # estimate: moment reference point on the symmetry axis
# CG_Y_M (the offset that gives the 0.295 deg trim sideslip) is solved below, see solve_cg_y().
REF_AREA_M2 = 19.87  # public: pi D^2 / 4 with D = 5.03 m (vehicle.md)
REF_LENGTH_M = 5.03  # public: diameter

# ---- grids ----
MACHS = (0.1, 0.3, 0.5, 0.7, 0.9)  # subsonic: deploy at 0.6, release at about 0.2 (paper I)
MACH_REF = 0.2  # paper I / II.A: release Mach; where Mach-dependent targets (beta trim) are met exactly
ALPHA_STEP_DEG = 2.5
BETA_STEP_DEG = 2.5  # must equal ALPHA_STEP_DEG: the yaw cut's nodes are then alpha nodes (180 - beta)
BETA_LIMIT_DEG = 90.0
DAMPING_STEP_DEG = 1.0

# ---- targets ----
CM_ALPHA_TRIM_DEG = 165.0  # paper II.A: trim angle of attack
CM_ALPHA_PER_RAD = -0.111  # paper II.A: slope at trim
CN_BETA_TRIM_DEG = 0.295  # paper II.A: trim sideslip
CN_BETA_PER_RAD = -0.107  # paper II.A: slope at trim; the slope of C at 180 deg (see assets/aero/README.md)
LIMIT_LOW_DEG, LIMIT_HIGH_DEG = 100.0, 260.0  # paper III.A: static stability limits
APEX_TRIM_DEG = 20.0  # vehicle.md: stable apex-forward trim near 20 deg

# ---- forces ----
CD_HEAT_SHIELD = 1.0  # vehicle.md estimate: blunt body, heat shield forward, subsonic
CD_APEX = 0.6  # estimate: apex forward (a 57.5 deg cone with a rounded apex)
LD_FRACTION = 0.5  # estimate: L/D is this fraction of a pure axial-force body's -tan(alpha) near trim
MACH_DRAG_GAIN = 0.25  # estimate: CD (1 + 0.25 M^2), mild subsonic compressibility rise

# ---- dynamic pitch damping Cmq per unit (q c / 2V) against total angle of attack ----
CMQ_BASE = -0.10  # estimate: mild damping away from the spike
CMQ_PEAK = +0.50  # estimate: peak value (paper figure 3 shape); sustained growth needs about +1 (vehicle.md)
CMQ_CENTRE_DEG = 155.0  # estimate: between the hang angle (147 deg, paper II.D) and trim (165 deg)
CMQ_HALF_WIDTH_DEG = 15.0  # estimate: half width at half height of the raised-cosine bump

# ---- Mach window: where the pitch curve about the CG is held Mach independent (paper II.A) ----
WINDOW_LOW_DEG = 15.0  # estimate: Cm_mrp must vanish at 0 deg, so the hold fades out below this
WINDOW_HIGH_DEG = 170.0  # estimate: and at 180 deg above this (keeps 162.5..167.5, the trim cells, held)


def mach_factor(mach):
    return 1.0 + MACH_DRAG_GAIN * mach * mach


F_REF = mach_factor(MACH_REF)


def cd0(a_deg):
    """Drag coefficient at Mach factor 1: 1.0 heat shield forward, 0.6 apex forward, 0.8 broadside."""
    mean = 0.5 * (CD_HEAT_SHIELD + CD_APEX)
    amp = 0.5 * (CD_HEAT_SHIELD - CD_APEX)
    return mean - amp * math.cos(math.radians(a_deg))


def ca_cn0(a_deg):
    """Body-axis force coefficients at Mach factor 1 from drag and lift, pitch plane, a in [0, 180].
    u = [cos a, 0, sin a] (velocity), l = [sin a, 0, -cos a] (lift): q S (-CD u + CL l) = q S [-CA, 0, -CN],
    CA = CD cos a - CL sin a, CN = CD sin a + CL cos a; L/D = -(LD_FRACTION / 2) sin 2a. At 0 and 180 deg
    CN is 0 by symmetry (set exactly, not left as sin(pi) round-off)."""
    if a_deg in (0.0, 180.0):
        return cd0(a_deg) * math.cos(math.radians(a_deg)), 0.0
    a = math.radians(a_deg)
    d = cd0(a_deg)
    lift = d * (-0.5 * LD_FRACTION * math.sin(2.0 * a))
    return d * math.cos(a) - lift * math.sin(a), d * math.sin(a) + lift * math.cos(a)


def transfer0(a_deg):
    """Pitch-plane (r_mrp - r_cg) x F / (q S c), y component, at Mach factor 1: (dz Fx - dx Fz) / c with
    F / (q S) = [-CA, 0, -CN]. The CG y offset does not enter the y component."""
    ca, cn = ca_cn0(a_deg)
    dx, dz = MRP_M[0] - CG_X_M, MRP_M[2] - CG_Z_M
    return (-dz * ca + dx * cn) / REF_LENGTH_M


def smoothstep(t):
    t = min(max(t, 0.0), 1.0)
    return t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)


def window(a_deg):
    """1 on [WINDOW_LOW, WINDOW_HIGH], quintic ramps to 0 at 0 and 180 deg (value and slope)."""
    if a_deg < WINDOW_LOW_DEG:
        return smoothstep(a_deg / WINDOW_LOW_DEG)
    if a_deg > WINDOW_HIGH_DEG:
        return smoothstep((180.0 - a_deg) / (180.0 - WINDOW_HIGH_DEG))
    return 1.0


def hermite(x0, y0, m0, x1, y1, m1, x):
    """Cubic Hermite interpolant on [x0, x1] with end values y and end slopes m (per unit x)."""
    h = x1 - x0
    t = (x - x0) / h
    t2 = t * t
    t3 = t2 * t
    return ((2 * t3 - 3 * t2 + 1) * y0 + (t3 - 2 * t2 + t) * h * m0
            + (-2 * t3 + 3 * t2) * y1 + (t3 - t2) * h * m1)


PER_RAD = math.pi / 180.0  # multiply a per-rad slope by this for per-deg
CM_MIN = -0.06  # estimate: minimum near 60 deg (apex-forward well)
CM_MAX = +0.05  # estimate: maximum near 135 deg
LIN_HALF_DEG = 7.5  # estimate: C exactly linear (slope CM_ALPHA_PER_RAD) over 150..172.5 deg
UNSTABLE_SLOPE_RATIO = 2.5  # estimate: slope at the low-side zero / the smaller neighbouring mean slope


def cm_knots(alpha_unstable_deg):
    """Knots (alpha_deg, C, dC/dalpha per deg) of the designed pitch curve about the CG on [0, 180] at
    MACH_REF. C(0) and C(180) are the transfer, so that Cm_mrp vanishes there."""
    y0 = F_REF * transfer0(0.0)
    y180 = F_REF * transfer0(180.0)
    lin_lo = CM_ALPHA_TRIM_DEG - 15.0
    lin_hi = CM_ALPHA_TRIM_DEG + LIN_HALF_DEG
    s_trim = CM_ALPHA_PER_RAD * PER_RAD
    s_beta = CN_BETA_PER_RAD * PER_RAD
    s20 = 1.5 * min(abs(y0 / APEX_TRIM_DEG), abs(CM_MIN / (60.0 - APEX_TRIM_DEG)))
    s_unst = UNSTABLE_SLOPE_RATIO * min(-CM_MIN / (alpha_unstable_deg - 60.0),
                                        CM_MAX / (135.0 - alpha_unstable_deg))
    return (
        (0.0, y0, 0.0),  # transfer at 0 deg (Cm_mrp(0) = 0); flat: the odd extension about 0 is C1 anyway
        (APEX_TRIM_DEG, 0.0, -s20),  # vehicle.md: stable apex-forward trim
        (60.0, CM_MIN, 0.0),  # estimate: minimum
        (alpha_unstable_deg, 0.0, s_unst),  # paper III.A low-side limit, placed by solve_unstable()
        (135.0, CM_MAX, 0.0),  # estimate: maximum
        (lin_lo, -s_trim * 15.0, s_trim),  # linear region 150..172.5 deg through the trim (paper II.A)
        (CM_ALPHA_TRIM_DEG, 0.0, s_trim),
        (lin_hi, s_trim * LIN_HALF_DEG, s_trim),
        # Linear over the last table cell with slope Cn_beta: the yaw cut's trim cell (assets/aero/README.md).
        (180.0 - ALPHA_STEP_DEG, y180 - s_beta * ALPHA_STEP_DEG, s_beta),
        (180.0, y180, s_beta),
    )


def design_cm(knots, a_deg):
    for (x0, y0, m0), (x1, y1, m1) in zip(knots[:-1], knots[1:]):
        if x0 <= a_deg <= x1:
            return hermite(x0, y0, m0, x1, y1, m1, a_deg)
    raise AssertionError("knots do not cover 0..180 deg")


def fmt(v):
    if abs(v) < 1e-14:
        v = 0.0
    return format(v, ".12g")


def grid(start, stop, step):
    n = int(round((stop - start) / step))
    return [start + i * step for i in range(n + 1)]


def rnd(v):
    """The value as the CSV stores it (and the loader reads it)."""
    return float(fmt(v))


def half_rows(knots):
    """{(a, mach): (CA, CN, Cm_mrp)} on the nodes a in [0, 180], already rounded as written."""
    out = {}
    for a in grid(0.0, 180.0, ALPHA_STEP_DEG):
        g = design_cm(knots, a) - F_REF * transfer0(a)  # Cm_mrp at MACH_REF
        ca0, cn0 = ca_cn0(a)
        for mach in MACHS:
            f = mach_factor(mach)
            # Mach: forces scale with f; Cm_mrp takes the opposite of the transfer's change inside the
            # window, so the pitch curve about the nominal CG does not move with Mach there.
            cm_mrp = g - (f - F_REF) * transfer0(a) * window(a)
            if a in (0.0, 180.0):
                cm_mrp = 0.0
            out[(a, mach)] = (rnd(f * ca0), rnd(f * cn0), rnd(cm_mrp))
    return out


def alpha_rows(half):
    rows = []
    for a in grid(0.0, 360.0, ALPHA_STEP_DEG):
        for mach in MACHS:
            if a <= 180.0:
                ca, cn, cm = half[(a, mach)]
            else:  # mirror: CA symmetric, CN and Cm antisymmetric about 180 deg, exactly
                ca, cn, cm = half[(360.0 - a, mach)]
                cn, cm = -cn, -cm
            rows.append((a, mach, ca, cn, cm))
    return rows


def beta_rows(half):
    """Yaw cut of the same in-plane curve: beta b >= 0 is phi = +90 deg (n_hat = +y, m_hat = -z), so
    CY = -CN(180 - b), Cn = -Cm(180 - b); b < 0 is phi = -90 deg: CY = CN(180 + b), Cn = Cm(180 + b)."""
    rows = []
    for b in grid(-BETA_LIMIT_DEG, BETA_LIMIT_DEG, BETA_STEP_DEG):
        for mach in MACHS:
            _, cn, cm = half[(180.0 - abs(b), mach)]
            sign = -1.0 if b > 0.0 else 1.0
            rows.append((b, mach, sign * cn if b != 0.0 else 0.0, sign * cm if b != 0.0 else 0.0))
    return rows


def interp(xs, ys, x):
    """Linear interpolation on sorted nodes, as GridTable does (clamped)."""
    if x <= xs[0]:
        return ys[0]
    if x >= xs[-1]:
        return ys[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    t = (x - xs[lo]) / (xs[hi] - xs[lo])
    return ys[lo] + t * (ys[hi] - ys[lo])


def realised_pitch(rows, mach, cg_y):
    """Nodes of the realised Cm about the CG at beta = 0 (the loader interpolates the transfer linearly
    too, so interpolating these node values is exact). Mach must be a table Mach or MACH_REF (midpoint)."""
    del cg_y  # the y offset gives no pitching moment
    dx, dz = MRP_M[0] - CG_X_M, MRP_M[2] - CG_Z_M
    by_mach = {}
    for a, m, ca, cn, cm in rows:
        by_mach.setdefault(m, []).append((a, cm + (-dz * ca + dx * cn) / REF_LENGTH_M))
    if mach in by_mach:
        pts = by_mach[mach]
    else:
        lo, hi = 0.1, 0.3
        assert mach == MACH_REF == 0.5 * (lo + hi)
        pts = [(a, 0.5 * (c0 + c1)) for (a, c0), (_, c1) in zip(by_mach[lo], by_mach[hi])]
    return [p[0] for p in pts], [p[1] for p in pts]


def realised_yaw(brows, arows, mach, cg_y):
    """Nodes of the realised Cn about the CG at alpha = 180 deg (yaw cut weight 1): Cn_mrp + (dx CY +
    dy CA) / c with CA the (symmetric) alpha-table CA at aT = 180 - |b|."""
    dx, dy = MRP_M[0] - CG_X_M, MRP_M[1] - cg_y
    ca_at = {(a, m): ca for a, m, ca, _, _ in arows}

    def nodes(m):
        return [(b, cn + (dx * cy + dy * ca_at[(180.0 - abs(b), m)]) / REF_LENGTH_M)
                for b, mm, cy, cn in brows if mm == m]

    if mach in MACHS:
        pts = nodes(mach)
    else:
        assert mach == MACH_REF
        pts = [(b, 0.5 * (c0 + c1)) for (b, c0), (_, c1) in zip(nodes(0.1), nodes(0.3))]
    return [p[0] for p in pts], [p[1] for p in pts]


def zeros_of(xs, ys, x_lo, x_hi):
    """Zeros of the piecewise-linear interpolant in [x_lo, x_hi): (x, slope sign > 0)."""
    out = []
    for i in range(len(xs) - 1):
        x0, x1, y0, y1 = xs[i], xs[i + 1], ys[i], ys[i + 1]
        if x1 <= x_lo or x0 >= x_hi:
            continue
        if y0 == 0.0 and x_lo <= x0:
            out.append((x0, (y1 - ys[i - 1]) > 0.0 if i > 0 else y1 > 0.0))
        elif (y0 < 0.0) != (y1 < 0.0) and y1 != 0.0:
            out.append((x0 + (x1 - x0) * y0 / (y0 - y1), y1 > y0))
    return out


def slope_per_rad(xs, ys, x):
    """+/- 1 deg central difference, as the tests take it."""
    return (interp(xs, ys, x + 1.0) - interp(xs, ys, x - 1.0)) / math.radians(2.0)


def build(alpha_unstable_deg, cg_y):
    half = half_rows(cm_knots(alpha_unstable_deg))
    arows = alpha_rows(half)
    return half, arows, beta_rows(half)


def solve_unstable():
    """Places the designed low-side zero so that the realised zeros near 100 and 260 deg are off their
    targets by the same amount at MACH_REF: the CG z offset shifts the high-side one (assets/aero/README.md)."""
    alpha_u = LIMIT_LOW_DEG
    for _ in range(30):
        _, arows, _ = build(alpha_u, 0.0)
        xs, ys = realised_pitch(arows, MACH_REF, 0.0)
        z = zeros_of(xs, ys, 0.0, 360.0)
        low = [x for x, up in z if up and x < 180.0][0]
        high = [x for x, up in z if up and x > 180.0][0]
        err = (low - LIMIT_LOW_DEG) - (high - LIMIT_HIGH_DEG)
        if abs(err) < 1e-6:
            break
        alpha_u -= 0.5 * err
    return alpha_u


def solve_cg_y(arows, brows):
    """CG y offset that puts the realised trim sideslip at CN_BETA_TRIM_DEG at MACH_REF: the realised
    Cn is affine in the offset, so two evaluations and one linear solve."""
    def cn_at_trim(cg_y):
        xs, ys = realised_yaw(brows, arows, MACH_REF, cg_y)
        return interp(xs, ys, CN_BETA_TRIM_DEG)
    c0, c1 = cn_at_trim(0.0), cn_at_trim(0.01)
    return round(-c0 * 0.01 / (c1 - c0), 6)  # to the micrometre, written exactly in assets/aero/README.md and the scene


def cmq(alpha_total_deg):
    """Raised-cosine bump of half width CMQ_HALF_WIDTH_DEG at half height on a constant base."""
    x = (alpha_total_deg - CMQ_CENTRE_DEG) / (2.0 * CMQ_HALF_WIDTH_DEG)
    bump = math.cos(0.5 * math.pi * x) ** 2 if abs(x) < 1.0 else 0.0
    return CMQ_BASE + (CMQ_PEAK - CMQ_BASE) * bump


def check_and_summarise(alpha_u, cg_y, half, arows, brows):
    """Asserts every target on the realised curves; returns the summary lines."""
    knots = cm_knots(alpha_u)
    # Hermite segments monotone (Fritsch-Carlson: slope ratios within [0, 3]) so extrema sit at knots.
    for (x0, y0, m0), (x1, y1, m1) in zip(knots[:-1], knots[1:]):
        delta = (y1 - y0) / (x1 - x0)
        assert delta != 0.0
        assert 0.0 <= m0 / delta <= 3.0 and 0.0 <= m1 / delta <= 3.0, (x0, x1, m0 / delta, m1 / delta)
    lines = ["CG = (%.2f, %.6f, %.2f) m, MRP = (%.2f, %.2f, %.2f) m (structural frame)"
             % ((CG_X_M, cg_y, CG_Z_M) + MRP_M),
             "designed low-side unstable zero at %.3f deg" % alpha_u]
    for mach in MACHS + (MACH_REF,):
        xs, ys = realised_pitch(arows, mach, cg_y)
        z = zeros_of(xs, ys, 0.0, 360.0)
        assert [up for _, up in z] == [False, True, False, True], (mach, z)
        apex, low, trim, high = (x for x, _ in z)
        slope = slope_per_rad(xs, ys, trim)
        assert abs(trim - CM_ALPHA_TRIM_DEG) < 0.1 and abs(slope / CM_ALPHA_PER_RAD - 1.0) < 0.005, \
            (mach, trim, slope)
        assert abs(low - LIMIT_LOW_DEG) < 3.0 and abs(high - LIMIT_HIGH_DEG) < 3.0, (mach, low, high)
        assert abs(apex - APEX_TRIM_DEG) < 5.0, (mach, apex)
        assert slope_per_rad(xs, ys, apex) < 0.0
        assert interp(xs, ys, 147.0) > 0.0  # the hang angle pitches toward trim
        bx, by = realised_yaw(brows, arows, mach, cg_y)
        bz = zeros_of(bx, by, -90.0, 90.0)
        b_trim = [x for x, up in bz if not up and abs(x) < 5.0]
        assert len(b_trim) == 1, (mach, bz)
        cn_slope = slope_per_rad(bx, by, b_trim[0])
        # Restoring inside the yaw-plane stability limits (+-(180 - the pitch limits), README).
        for b in grid(-75.0, 75.0, 0.5):
            assert (interp(bx, by, b) < 0.0) == (b > b_trim[0]), (mach, b)
        if mach == MACH_REF:
            assert abs(b_trim[0] - CN_BETA_TRIM_DEG) < 1e-4, b_trim  # cg_y rounded to 1 um
            assert abs(cn_slope / CN_BETA_PER_RAD - 1.0) < 0.005, cn_slope
        lim = [x for x, up in bz if up]
        lines.append("M %.1f: zeros apex %.2f, low %.2f, trim %.3f (slope %.4f/rad), high %.2f; Cm_cg(147) = "
                     "%.5f; beta trim %.4f deg (Cn slope %.4f/rad), yaw limits %s; CD(180) = %.4f" % (
                         mach, apex, low, trim, slope, high, interp(xs, ys, 147.0), b_trim[0], cn_slope,
                         ",".join("%.1f" % x for x in lim),
                         -mach_factor(mach) * ca_cn0(180.0)[0]))
    # Exact table symmetries the loader checks.
    rows = {(r[0], r[1]): r[2:] for r in arows}
    for (a, m), (ca, cn, cm) in rows.items():
        ca2, cn2, cm2 = rows[(360.0 - a, m)]
        assert ca == ca2 and cn == -cn2 and cm == -cm2
    lines.append("Cmq: base %.2f, peak %.2f at %.0f deg, Cmq(147) = %.4f, Cmq(165) = %.4f" % (
        CMQ_BASE, cmq(CMQ_CENTRE_DEG), CMQ_CENTRE_DEG, cmq(147.0), cmq(165.0)))
    lines.append("knots: " + "; ".join("(%.3f, %.5f, %.4f/rad)" % (x, y, m / PER_RAD) for x, y, m in knots))
    del half
    return lines


def write_csv(path, header, rows, comment):
    with open(path, "w", encoding="ascii", newline="\n") as f:
        f.write("# " + comment + "\n")
        f.write("# generated by tools/make_aero_tables.py; conventions and sources in README.md\n")
        f.write(",".join(header) + "\n")
        for row in rows:
            f.write(",".join(fmt(v) for v in row) + "\n")


def main(argv):
    assert BETA_STEP_DEG == ALPHA_STEP_DEG
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = argv[1] if len(argv) > 1 else os.path.join(here, os.pardir, "assets", "aero")
    alpha_u = solve_unstable()
    half, arows, brows = build(alpha_u, 0.0)
    cg_y = solve_cg_y(arows, brows)
    lines = check_and_summarise(alpha_u, cg_y, half, arows, brows)
    geometry = "CG (%.2f, %.6f, %.2f) m, MRP (%.2f, %.2f, %.2f) m" % ((CG_X_M, cg_y, CG_Z_M) + MRP_M)
    os.makedirs(out_dir, exist_ok=True)
    write_csv(os.path.join(out_dir, "static_alpha.csv"), ("alpha_deg", "mach", "CA", "CN", "Cm"), arows,
              "pitch-plane cut, beta = 0; axisymmetric in-plane model; Cm about the MRP; " + geometry)
    write_csv(os.path.join(out_dir, "static_beta.csv"), ("beta_deg", "mach", "CY", "Cn"), brows,
              "yaw-plane cut, alpha = 180 deg; same in-plane curve; Cn about the MRP; " + geometry)
    write_csv(os.path.join(out_dir, "damping.csv"), ("alpha_total_deg", "Cmq"),
              [(at, cmq(at)) for at in grid(0.0, 180.0, DAMPING_STEP_DEG)],
              "dynamic pitch and yaw damping per unit (q c / 2V), about the CG")
    print("\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
