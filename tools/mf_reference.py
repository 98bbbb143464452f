#!/usr/bin/env python3
"""Independent reference implementation of Pacejka's Magic Formula tire model.

Steady-state MF 5.2 / MF 6.1 form as written in H.B. Pacejka, "Tyre and Vehicle
Dynamics", 2nd ed. (2006), section 4.3.2, equations (4.E1)-(4.E78), extended with the
MF 6.1 / 6.2 inflation-pressure terms and PKY4 of I.J.M. Besselink, A.J.C. Schmeitz,
H.B. Pacejka, "An improved Magic Formula/Swift tyre model that can handle inflation
pressure changes", Vehicle System Dynamics 48 (S1), 2010, and Pacejka, "Tyre and
Vehicle Dynamics", 3rd ed. (2012), section 4.3.2 (equation numbers 4.E1-4.E78 as in
the 2nd ed., plus 4.E2b for dpi; UNSURE: the 2012 numbers are quoted from memory, the
2010 paper's own equation numbers are not given), restricted to

  * zero camber (gamma = 0, so gamma* = sin(gamma) = 0),
  * no turn slip (all zeta_i = 1, i = 0..8; zeta_0 = 1 only multiplies camber terms),
  * forward rolling, V_cx > 0 (sgn(V_cx) = 1, cos'(alpha) = cos(alpha)),
  * no speed dependence of friction: lambda*_mu = lambda_mu / (1 + LMUV*Vs/V0)
    is taken with Vs = 0, i.e. lambda*_mu = lambda_mu (LMUV does not act here).

Written from the books' and the paper's equations only (not from any other
implementation).

MF 6.1 / 6.2 (2010 paper, 2012 book) additions, all reducing to the MF 5.2 / 2006 form
for a file without them (absent pressure coefficients = 0, absent PKY4 = 2) and for
INFLPRES = NOMPRES:
  dpi = (INFLPRES - NOMPRES)/NOMPRES                       (4.E2b, 2012 book)
        (dpi = 0 when INFLPRES or NOMPRES is absent, or NOMPRES = 0)
  Pressure coefficients acting at gamma = 0 (implemented):
    PPX1, PPX2  K_xk  *= (1 + PPX1 dpi + PPX2 dpi^2)       (4.E15)
    PPX3, PPX4  mu_x  *= (1 + PPX3 dpi + PPX4 dpi^2)       (4.E13)
    PPY1        K_ya  *= (1 + PPY1 dpi)                    (4.E25)
    PPY2        K_ya: Fz/(PKY2 F'z0) -> Fz/(PKY2 (1 + PPY2 dpi) F'z0)   (4.E25)
    PPY3, PPY4  mu_y  *= (1 + PPY3 dpi + PPY4 dpi^2)       (4.E23)
    PPZ1        D_t0  *= (1 - PPZ1 dpi)                    (4.E42)
  (through mu_x, mu_y, K_xk, K_ya and D_t0 the pressure reaches every combined-slip
  quantity built on them: D_Vyk (4.E67), alpha_eq (4.E77, 4.E78), F_x0, F_y0, t.)
  Pressure coefficients that act only with camber (read but ignored here):
    PPY5   camber stiffness K_yg0 = Fz (pKy6 + pKy7 dfz)(1 + PPY5 dpi) lambda_Kyg (4.E30)
    PPZ2   residual torque camber term (qDz8 + qDz9 dfz)(1 + PPZ2 dpi) gamma* (4.E47)
    PPMX1  overturning moment: -qsx2 gamma (1 + PPMX1 dpi)  (M_x, not computed)
  Pressure terms in quantities not computed here (read but ignored):
    QSY8   rolling resistance M_y ~ (Fz/Fz0)^QSY7 (p/p0)^QSY8;
    PFZ1   vertical stiffness; PCFX1..3, PCFY1..3 (carcass stiffnesses), the
           effective rolling radius and contact-patch / relaxation-length entries.
  PKY4: K_ya = ... sin[PKY4 atan(...)] (4.E25, MF 6.1; a fixed 2 in MF 5.2 / 2006):
    default 2 when absent.
  Other MF 6.1 / 6.2 changes in pure / combined slip and M_z that act only with
  camber (not implemented, gamma* = 0 removes them):
    PKY5 (4.E25: PKY2 -> PKY2 + PKY5 gamma*^2), PKY6, PKY7 (camber stiffness K_yg0,
    4.E30, entering S_Hy 4.E27 and S_Vyg 4.E28 in place of the MF 5.2 PHY3 gamma),
    PEY5 (4.E24), PDX3 (4.E13), QBZ4..6 (4.E40), QDZ3/QDZ4 with |gamma*| (4.E43),
    QDZ10, QDZ11 (4.E47), RBX3 (4.E54), RBY4 (4.E62), and in M_z the MF 6.1 use
    of F'_y evaluated at gamma = 0 (equal to F_y - S_Vyk here).
  At zero camber, nominal pressure and no turn slip the MF 6.1 pure and combined slip
  and aligning-moment equations coincide with the 2006 ones used below, apart from
  PKY4. UNSURE: MF 6.2 (TNO MF-Tyre 6.2) changes that I know of concern M_x, M_y,
  the vertical force / contact model and low speed, not these equations; I know of no
  further MF 6.2 change to F_x, F_y, M_z at zero camber.

Scaling factors acting at gamma = 0 (default 1 when absent):
  LFZO, LCX, LMUX, LEX, LKX, LHX, LVX, LCY, LMUY, LEY, LKY, LHY, LVY,
  LTR, LRES, LXAL, LYKA, LVYKA, LS.
Scaling factors that do NOT act at gamma = 0 / in this restricted model
(read but ignored):
  LKYC (lambda_Ky_gamma), LKZC (lambda_Kz_gamma), LGAX, LGAY, LGAZ (MF 5.2 camber
  scalings): they only multiply gamma* terms;
  LMUV: speed dependence of friction (needs slip speed Vs, taken 0);
  LMX, LMY, LVMX: overturning / rolling resistance moments (not computed);
  LCZ: vertical stiffness; LSGKP, LSGAL: relaxation lengths; LMP: turn slip.

Usage:
  python3 tools/mf_reference.py FILE.tir --grid [--set KEY=VALUE ...]
  python3 tools/mf_reference.py FILE.tir --point FZ KAPPA ALPHA [--set KEY=VALUE ...]
  python3 tools/mf_reference.py FILE.tir --dump [--set KEY=VALUE ...]

  --pressure P             inflation pressure in Pa (SI), stored as INFLPRES after
                           reading (and after --set), for tests; NOMPRES is taken
                           from the file (converted to SI by [UNITS]).

Options changing the (documented) conventions, default = the book:
  --mu-prime=book|linear   lambda'_mu in SVx, SVy (4.E8): 'book' uses the degressive
                           A_mu*l/(1+(A_mu-1)*l) with A_mu = 10; 'linear' uses
                           lambda'_mu = lambda*_mu (the TNO MF 5.2 form).
  --alpha-star=tan|alpha   alpha* of (4.E3): 'tan' = tan(alpha) (book), 'alpha' uses
                           the slip angle itself.
"""

import math
import sys
from fractions import Fraction

# ---------------------------------------------------------------------------
# TIR reader
# ---------------------------------------------------------------------------

# Unit factors to SI as exact rationals (angle: the double nearest pi/180), so
# that a converted value is the correctly rounded double of value*factor
# (e.g. 205 mm -> 0.205 exactly as in a metre file).
_F = Fraction
_LENGTH = {
    'meter': _F(1), 'meters': _F(1), 'metre': _F(1), 'metres': _F(1), 'm': _F(1),
    'mm': _F(1, 1000), 'millimeter': _F(1, 1000), 'millimeters': _F(1, 1000),
    'millimetre': _F(1, 1000), 'millimetres': _F(1, 1000),
    'cm': _F(1, 100), 'centimeter': _F(1, 100), 'centimeters': _F(1, 100),
    'centimetre': _F(1, 100), 'centimetres': _F(1, 100),
    'km': _F(1000), 'kilometer': _F(1000), 'kilometers': _F(1000),
    'kilometre': _F(1000), 'kilometres': _F(1000),
    'inch': _F(254, 10000), 'inches': _F(254, 10000), 'in': _F(254, 10000),
    'foot': _F(3048, 10000), 'feet': _F(3048, 10000), 'ft': _F(3048, 10000),
}
_LBM = _F(45359237, 10 ** 8)                 # kg, exact by definition
_LBF = _LBM * _F(980665, 10 ** 5)            # N = lbm * g_n, exact: 4.4482216152605
_FORCE = {
    'newton': _F(1), 'newtons': _F(1), 'n': _F(1),
    'kn': _F(1000), 'kilonewton': _F(1000), 'kilonewtons': _F(1000),
    'lbf': _LBF, 'pound_force': _LBF, 'pounds_force': _LBF,
}
_MASS = {
    'kg': _F(1), 'kilogram': _F(1), 'kilograms': _F(1),
    'gram': _F(1, 1000), 'grams': _F(1, 1000), 'g': _F(1, 1000),
    'pound_mass': _LBM, 'pounds_mass': _LBM, 'lbm': _LBM,
}
_TIME = {
    'second': _F(1), 'seconds': _F(1), 's': _F(1), 'sec': _F(1),
    'millisecond': _F(1, 1000), 'milliseconds': _F(1, 1000), 'ms': _F(1, 1000),
    'minute': _F(60), 'minutes': _F(60), 'min': _F(60),
    'hour': _F(3600), 'hours': _F(3600), 'h': _F(3600), 'hr': _F(3600),
}
_DEG = _F(math.pi / 180.0)
_ANGLE = {
    'radian': _F(1), 'radians': _F(1), 'rad': _F(1),
    'degree': _DEG, 'degrees': _DEG, 'deg': _DEG,
}
_UNIT_TABLES = {'LENGTH': _LENGTH, 'FORCE': _FORCE, 'MASS': _MASS,
                'TIME': _TIME, 'ANGLE': _ANGLE}

# Entries converted to SI: key -> (exponent of length, force, mass, time, angle)
# The entries asked for:
_DIMENSIONAL = {
    'FNOMIN':             (0, 1, 0, 0, 0),
    'UNLOADED_RADIUS':    (1, 0, 0, 0, 0),
    'WIDTH':              (1, 0, 0, 0, 0),
    'RIM_RADIUS':         (1, 0, 0, 0, 0),
    'VERTICAL_STIFFNESS': (-1, 1, 0, 0, 0),
    'VERTICAL_DAMPING':   (-1, 1, 0, 1, 0),
    'LONGVL':             (1, 0, 0, -1, 0),
    'NOMPRES':            (-2, 1, 0, 0, 0),
    'INFLPRES':           (-2, 1, 0, 0, 0),
    'MASS':               (0, 0, 1, 0, 0),
}
# Further entries that are plainly dimensional (not used by mf(); converted so
# the returned dict is consistently SI):
_DIMENSIONAL_EXTRA = {
    'RIM_WIDTH':               (1, 0, 0, 0, 0),
    'VXLOW':                   (1, 0, 0, -1, 0),
    'FZMIN':                   (0, 1, 0, 0, 0),
    'FZMAX':                   (0, 1, 0, 0, 0),
    'PRESMIN':                 (-2, 1, 0, 0, 0),
    'PRESMAX':                 (-2, 1, 0, 0, 0),
    'ALPMIN':                  (0, 0, 0, 0, 1),
    'ALPMAX':                  (0, 0, 0, 0, 1),
    'CAMMIN':                  (0, 0, 0, 0, 1),
    'CAMMAX':                  (0, 0, 0, 0, 1),
    'BOTTOM_OFFST':            (1, 0, 0, 0, 0),
    'BOTTOM_STIFF':            (-1, 1, 0, 0, 0),
    'LONGITUDINAL_STIFFNESS':  (-1, 1, 0, 0, 0),
    'LATERAL_STIFFNESS':       (-1, 1, 0, 0, 0),
    'IXX':                     (2, 0, 1, 0, 0),
    'IYY':                     (2, 0, 1, 0, 0),
    'BELT_MASS':               (0, 0, 1, 0, 0),
    'BELT_IXX':                (2, 0, 1, 0, 0),
    'BELT_IYY':                (2, 0, 1, 0, 0),
}


def _strip_comment(line):
    """Remove a comment starting with '$' or '!' outside single/double quotes."""
    out = []
    quote = None
    for ch in line:
        if quote:
            out.append(ch)
            if ch == quote:
                quote = None
        elif ch in '\'"':
            quote = ch
            out.append(ch)
        elif ch in '$!':
            break
        else:
            out.append(ch)
    return ''.join(out)


def _parse_value(text):
    text = text.strip()
    if len(text) >= 2 and text[0] == text[-1] and text[0] in '\'"':
        return text[1:-1].strip()
    if text[:1] in '\'"':          # unterminated quote: take the rest
        return text[1:].strip()
    try:
        return float(text)
    except ValueError:
        pass
    try:                            # Fortran style exponent 1.0D+03
        return float(text.replace('D', 'E').replace('d', 'e'))
    except ValueError:
        return text


def _unit_factor(units, kind):
    name = units.get(kind)
    if name is None:
        return Fraction(1)
    key = str(name).strip().strip('\'"').strip().lower().replace(' ', '_')
    table = _UNIT_TABLES[kind]
    if key not in table:
        raise ValueError('unknown %s unit %r' % (kind, name))
    return table[key]


def read_tir(path):
    """Parse a TIR file into a flat dict KEY (upper case) -> value (SI).

    Numbers become floats, quoted strings become str (quotes stripped).
    The [UNITS] section goes to d['_UNITS'] (it would otherwise collide with
    [INERTIA] MASS); section membership of each key is in d['_SECTIONS'].
    Lines inside braces (the [SHAPE] table header such as {radial width}) and
    lines without '=' (the [SHAPE] table rows) are skipped.
    """
    d = {}
    units = {}
    sections = {}
    section = ''
    depth = 0
    with open(path, 'r', encoding='latin-1') as fh:
        for raw in fh:
            line = _strip_comment(raw).strip()
            # skip brace blocks, possibly multi-line
            buf = []
            for ch in line:
                if ch == '{':
                    depth += 1
                elif ch == '}':
                    depth = max(depth - 1, 0)
                elif depth == 0:
                    buf.append(ch)
            line = ''.join(buf).strip()
            if not line:
                continue
            if line.startswith('['):
                end = line.find(']')
                section = (line[1:end] if end > 0 else line[1:]).strip().upper()
                continue
            if '=' not in line:
                continue  # e.g. [SHAPE] table rows
            key, _, val = line.partition('=')
            key = key.strip().upper()
            if not key:
                continue
            value = _parse_value(val)
            if section == 'UNITS':
                units[key] = value
            else:
                d[key] = value
                sections[key] = section
    f = {k: _unit_factor(units, k) for k in _UNIT_TABLES}
    for table in (_DIMENSIONAL, _DIMENSIONAL_EXTRA):
        for key, (eL, eF, eM, eT, eA) in table.items():
            if key in d and isinstance(d[key], float):
                fac = (f['LENGTH'] ** eL * f['FORCE'] ** eF * f['MASS'] ** eM *
                       f['TIME'] ** eT * f['ANGLE'] ** eA)
                if fac != 1:
                    d[key] = float(Fraction(d[key]) * fac)
    d['_UNITS'] = units
    d['_SECTIONS'] = sections
    return d


# ---------------------------------------------------------------------------
# Magic Formula
# ---------------------------------------------------------------------------

EPS_K = 1e-9      # epsilon_K of K'_ya = K_ya + eps_K (with the sign of K_ya)
EPS_XY = 1e-9     # epsilon_x, epsilon_y in B_x, B_y denominators (4.E16, 4.E26)
A_MU = 10.0       # A_mu of (4.E8)

# Convention switches (defaults = the book); see module doc / command line.
MU_PRIME = 'book'      # 'book' (4.E8, A_mu = 10) or 'linear' (lambda'_mu = lambda*_mu)
ALPHA_STAR = 'tan'     # 'tan' (4.E3) or 'alpha'


def _sgn(x):
    """Mathematical sign function: -1, 0, +1 (sgn(0) = 0)."""
    return (x > 0) - (x < 0)


def _sgn1(x):
    """Sign with sgn(0) = +1, used only to give an epsilon the sign of x."""
    return -1.0 if x < 0 else 1.0


def _plus_eps(x, eps):
    """x + eps*sign(x): keeps a denominator away from zero without flipping it."""
    return x + _sgn1(x) * eps


def _mu_prime(lam_star):
    """(4.E8) lambda'_mu = A_mu*lambda*_mu / (1 + (A_mu - 1)*lambda*_mu)."""
    if MU_PRIME == 'linear':
        return lam_star
    return A_MU * lam_star / (1.0 + (A_MU - 1.0) * lam_star)


def _dpi(c):
    """(4.E2b, Pacejka 2012; Besselink et al. 2010) dpi = (p_i - p_i0)/p_i0,
    p_i = INFLPRES, p_i0 = NOMPRES; 0 when either is absent (or NOMPRES = 0)."""
    pi = c.get('INFLPRES')
    pi0 = c.get('NOMPRES')
    if pi is None or pi0 is None:
        return 0.0
    pi = float(pi)
    pi0 = float(pi0)
    if pi0 == 0.0:
        return 0.0
    return (pi - pi0) / pi0


def _pky4(c):
    """PKY4 of (4.E25), MF 6.1 / 2012: default 2 (the fixed factor of MF 5.2 / 2006)."""
    return float(c.get('PKY4', 2.0))


def mf(c, Fz, kappa, alpha):
    """Steady-state Magic Formula forces at gamma = 0, V_cx > 0.

    c: dict of TIR coefficients (SI); Fz [N] > 0; kappa [-]; alpha [rad].
    Returns (Fx, Fy, Mz) in N, N, N m in the axis system of the data set.
    """
    def p(name):      # coefficient, default 0
        v = c.get(name, 0.0)
        return float(v)

    def lam(name):    # scaling factor, default 1
        v = c.get(name, 1.0)
        return float(v)

    Fz = float(Fz)
    kappa = float(kappa)
    alpha = float(alpha)

    # --- scaling factors acting at gamma = 0 ---------------------------------
    LFZO = lam('LFZO')
    LCX, LMUX, LEX, LKX, LHX, LVX = (lam(k) for k in
                                     ('LCX', 'LMUX', 'LEX', 'LKX', 'LHX', 'LVX'))
    LCY, LMUY, LEY, LKY, LHY, LVY = (lam(k) for k in
                                     ('LCY', 'LMUY', 'LEY', 'LKY', 'LHY', 'LVY'))
    LTR, LRES = lam('LTR'), lam('LRES')
    LXAL, LYKA, LVYKA, LS = lam('LXAL'), lam('LYKA'), lam('LVYKA'), lam('LS')

    # (4.E7) lambda*_mu = lambda_mu / (1 + lambda_muV * Vs/V0), Vs = 0 here.
    LMUX_s = LMUX
    LMUY_s = LMUY
    # (4.E8) lambda'_mu (degressive, A_mu = 10); acts on SVx and SVy only.
    #   UNSURE: TNO MF 5.2 uses plain LMUX/LMUY in SVx/SVy (--mu-prime=linear);
    #   identical when LMUX = LMUY = 1.
    LMUX_p = _mu_prime(LMUX_s)
    LMUY_p = _mu_prime(LMUY_s)

    FNOMIN = p('FNOMIN')
    R0 = p('UNLOADED_RADIUS')

    # (4.E1) F'z0 = lambda_Fz0 * Fz0
    Fz0p = LFZO * FNOMIN
    # (4.E2a) dfz = (Fz - F'z0)/F'z0
    dfz = (Fz - Fz0p) / Fz0p
    # (4.E2b, 2012 book; 2010 paper) dpi = (p_i - p_i0)/p_i0 = (INFLPRES - NOMPRES)/NOMPRES
    dpi = _dpi(c)
    # (4.E3) alpha* = tan(alpha) sgn(V_cx);  (4.E4) gamma* = sin(gamma) = 0
    #   UNSURE whether a given implementation feeds alpha or tan(alpha) here;
    #   the book's alpha* = tan(alpha) is used (--alpha-star=alpha for the other).
    alpha_s = math.tan(alpha) if ALPHA_STAR == 'tan' else alpha
    # (4.E5, 4.E6) cos'(alpha) = V_cx / V'_c, V'_c = sqrt(V_c^2 + eps_V)
    #   -> cos(alpha) for V_cx > 0 (eps_V neglected); UNSURE of the exact numbers
    cos_a = math.cos(alpha)
    # zeta_0 .. zeta_8 = 1 (no turn slip); sgn(V_cx) = +1

    # ===================== pure longitudinal slip ===========================
    # (4.E17) S_Hx = (pHx1 + pHx2 dfz) lambda_Hx
    SHx = (p('PHX1') + p('PHX2') * dfz) * LHX
    # (4.E10) kappa_x = kappa + S_Hx
    kx = kappa + SHx
    # (4.E11) C_x = pCx1 lambda_Cx   (> 0)
    Cx = p('PCX1') * LCX
    # (4.E13) mu_x = (pDx1 + pDx2 dfz)(1 + ppx3 dpi + ppx4 dpi^2)(1 - pDx3 gamma*^2) lambda*_mux
    #         (MF 6.1: 2012 book 4.E13, 2010 paper; gamma* = 0 removes pDx3)
    mux = ((p('PDX1') + p('PDX2') * dfz)
           * (1.0 + p('PPX3') * dpi + p('PPX4') * dpi * dpi) * LMUX_s)
    # (4.E12) D_x = mu_x Fz zeta_1
    Dx = mux * Fz
    # (4.E14) E_x = (pEx1 + pEx2 dfz + pEx3 dfz^2)(1 - pEx4 sgn(kappa_x)) lambda_Ex  (<= 1)
    Ex = ((p('PEX1') + p('PEX2') * dfz + p('PEX3') * dfz * dfz)
          * (1.0 - p('PEX4') * _sgn(kx)) * LEX)
    Ex = min(Ex, 1.0)
    # (4.E15) K_xk = Fz (pKx1 + pKx2 dfz) exp(pKx3 dfz)(1 + ppx1 dpi + ppx2 dpi^2) lambda_Kx
    #         (MF 6.1: 2012 book 4.E15, 2010 paper)
    Kxk = (Fz * (p('PKX1') + p('PKX2') * dfz) * math.exp(p('PKX3') * dfz)
           * (1.0 + p('PPX1') * dpi + p('PPX2') * dpi * dpi) * LKX)
    # (4.E16) B_x = K_xk / (C_x D_x + eps_x)
    Bx = Kxk / _plus_eps(Cx * Dx, EPS_XY)
    # (4.E18) S_Vx = Fz (pVx1 + pVx2 dfz) lambda_Vx lambda'_mux zeta_1
    SVx = Fz * (p('PVX1') + p('PVX2') * dfz) * LVX * LMUX_p
    # (4.E9) F_x0 = D_x sin[C_x atan{B_x k_x - E_x(B_x k_x - atan(B_x k_x))}] + S_Vx
    bx = Bx * kx
    Fx0 = Dx * math.sin(Cx * math.atan(bx - Ex * (bx - math.atan(bx)))) + SVx

    # ===================== pure lateral slip ================================
    # (4.E21) C_y = pCy1 lambda_Cy  (> 0)
    Cy = p('PCY1') * LCY
    # (4.E23) mu_y = (pDy1 + pDy2 dfz)(1 + ppy3 dpi + ppy4 dpi^2)(1 - pDy3 gamma*^2) lambda*_muy
    #         (MF 6.1: 2012 book 4.E23, 2010 paper; gamma* = 0 removes pDy3)
    muy = ((p('PDY1') + p('PDY2') * dfz)
           * (1.0 + p('PPY3') * dpi + p('PPY4') * dpi * dpi) * LMUY_s)
    # (4.E22) D_y = mu_y Fz zeta_2
    Dy = muy * Fz
    # (4.E25) K_ya = pKy1 F'z0 (1 + ppy1 dpi)(1 - pKy3|gamma*|)
    #                sin[pKy4 atan{Fz / ((pKy2 + pKy5 gamma*^2)(1 + ppy2 dpi) F'z0)}] zeta_3 lambda_Ky
    #         (MF 6.1: 2012 book 4.E25, 2010 paper; MF 5.2 / 2006: pKy4 = 2, no pressure;
    #          gamma* = 0 removes pKy3 and pKy5; PKY4 defaults to 2)
    #   With pKy4 = 2 the |K_ya| peak is at Fz = pKy2 (1 + ppy2 dpi) F'z0 (ppy2 moves it);
    #   in general at Fz = pKy2 (1 + ppy2 dpi) F'z0 tan(pi/(2 pKy4)).
    #   (PKY2 = 0 absent from a file: Fz/0 taken as +-inf, atan -> +-pi/2, K_ya ~ 0)
    den = p('PKY2') * (1.0 + p('PPY2') * dpi) * Fz0p
    q = Fz / den if den != 0.0 else math.copysign(math.inf, Fz) * _sgn1(den)
    Kya = (p('PKY1') * Fz0p * (1.0 + p('PPY1') * dpi)
           * math.sin(_pky4(c) * math.atan(q)) * LKY)
    # (4.E39) K'_ya = K_ya + eps_K, eps_K = 1e-9 given the sign of K_ya (sgn(0) -> +):
    # used in S_Hf (4.E38) and alpha_eq (4.E77, 4.E78) and, in the book, in the
    # camber part of S_Hy (zero here).
    Kyap = _plus_eps(Kya, EPS_K)
    # (4.E27) S_Hy = (pHy1 + pHy2 dfz) lambda_Hy + [camber terms = 0] + zeta_4 - 1
    #   (MF 6.1 camber term (K_yg0 gamma* - S_Vyg)/K'_ya, with K_yg0 (4.E30) carrying
    #    (1 + ppy5 dpi): zero at gamma* = 0, so PPY5 does not act here)
    SHy = (p('PHY1') + p('PHY2') * dfz) * LHY
    # (4.E29) S_Vy = Fz{(pVy1 + pVy2 dfz) lambda_Vy + (pVy3 + pVy4 dfz) gamma*} lambda'_muy zeta_2
    SVy = Fz * (p('PVY1') + p('PVY2') * dfz) * LVY * LMUY_p
    # (4.E20) alpha_y = alpha* + S_Hy
    ay = alpha_s + SHy
    # (4.E24) E_y = (pEy1 + pEy2 dfz){1 + pEy5 gamma*^2 - (pEy3 + pEy4 gamma*) sgn(alpha_y)} lambda_Ey  (<= 1)
    Ey = ((p('PEY1') + p('PEY2') * dfz) * (1.0 - p('PEY3') * _sgn(ay)) * LEY)
    Ey = min(Ey, 1.0)
    # (4.E26) B_y = K_ya / (C_y D_y + eps_y)
    By = Kya / _plus_eps(Cy * Dy, EPS_XY)
    # (4.E19) F_y0 = D_y sin[C_y atan{B_y a_y - E_y(B_y a_y - atan(B_y a_y))}] + S_Vy
    by = By * ay
    Fy0 = Dy * math.sin(Cy * math.atan(by - Ey * (by - math.atan(by)))) + SVy

    # ===================== aligning moment, pure-slip parts ===================
    # (4.E35) S_Ht = qHz1 + qHz2 dfz + (qHz3 + qHz4 dfz) gamma*
    SHt = p('QHZ1') + p('QHZ2') * dfz
    # (4.E34) alpha_t = alpha* + S_Ht
    at = alpha_s + SHt
    # (4.E38) S_Hf = S_Hy + S_Vy / K'_ya   (UNSURE of the numbers 4.E36-4.E39)
    SHf = SHy + SVy / Kyap
    # (4.E37) alpha_r = alpha* + S_Hf
    ar = alpha_s + SHf
    # (4.E40) B_t = (qBz1 + qBz2 dfz + qBz3 dfz^2)(1 + qBz5|gamma*| + qBz6 gamma*^2) lambda_Ky/lambda*_muy  (> 0)
    #         (MF 5.2: (1 + qBz4 gamma + qBz5 |gamma|); identical at gamma = 0)
    Bt = ((p('QBZ1') + p('QBZ2') * dfz + p('QBZ3') * dfz * dfz) * LKY / LMUY_s)
    # (4.E41) C_t = qCz1  (> 0)
    Ct = p('QCZ1')
    # (4.E42) D_t0 = Fz (R0/F'z0)(qDz1 + qDz2 dfz)(1 - ppz1 dpi) lambda_t sgn(V_cx)
    #         (MF 6.1: 2012 book 4.E42, 2010 paper: a higher pressure shortens the trail)
    #         UNSURE: F'z0 (= LFZO*FNOMIN) vs FNOMIN in R0/Fz0; F'z0 chosen.
    Dt0 = (Fz * (R0 / Fz0p) * (p('QDZ1') + p('QDZ2') * dfz)
           * (1.0 - p('PPZ1') * dpi) * LTR)
    # (4.E43) D_t = D_t0 (1 + qDz3 gamma* + qDz4 gamma*^2) zeta_5
    #         (2012 book: qDz3 |gamma*|; no difference at gamma* = 0)
    Dt = Dt0
    # (4.E44) E_t = (qEz1 + qEz2 dfz + qEz3 dfz^2){1 + (qEz4 + qEz5 gamma*)(2/pi) atan(B_t C_t alpha_t)}  (<= 1)
    Et = ((p('QEZ1') + p('QEZ2') * dfz + p('QEZ3') * dfz * dfz)
          * (1.0 + p('QEZ4') * (2.0 / math.pi) * math.atan(Bt * Ct * at)))
    Et = min(Et, 1.0)
    # (4.E45) B_r = (qBz9 lambda_Ky/lambda*_muy + qBz10 B_y C_y) zeta_6
    Br = p('QBZ9') * LKY / LMUY_s + p('QBZ10') * By * Cy
    # (4.E46) C_r = zeta_7 = 1
    Cr = 1.0
    # (4.E47) D_r = Fz R0 [(qDz6 + qDz7 dfz) lambda_r zeta_2 + (camber terms = 0)]
    #               cos'(alpha) lambda*_muy sgn(V_cx) + zeta_8 - 1      (lambda_r = LRES)
    #   (MF 6.1 camber terms {(qDz8 + qDz9 dfz)(1 + ppz2 dpi) + (qDz10 + qDz11 dfz)|gamma*|}
    #    gamma* lambda_Kzg zeta_0: zero at gamma* = 0, so PPZ2 does not act here)
    #   UNSURE: cos'(alpha) placed once, in D_r (not again in M_zr, 4.E75).
    Dr = Fz * R0 * (p('QDZ6') + p('QDZ7') * dfz) * LRES * cos_a * LMUY_s

    # ===================== combined slip: longitudinal ======================
    # (4.E57) S_Hxa = rHx1
    SHxa = p('RHX1')
    # (4.E53) alpha_s = alpha* + S_Hxa
    a_s = alpha_s + SHxa
    # (4.E54) B_xa = (rBx1 + rBx3 gamma*^2) cos[atan(rBx2 kappa)] lambda_xa  (> 0)
    Bxa = p('RBX1') * math.cos(math.atan(p('RBX2') * kappa)) * LXAL
    # (4.E55) C_xa = rCx1
    Cxa = p('RCX1')
    # (4.E56) E_xa = rEx1 + rEx2 dfz  (<= 1)
    Exa = min(p('REX1') + p('REX2') * dfz, 1.0)
    # (4.E52) G_xa0 = cos[C_xa atan{B_xa S_Hxa - E_xa(B_xa S_Hxa - atan(B_xa S_Hxa))}]
    b0 = Bxa * SHxa
    Gxa0 = math.cos(Cxa * math.atan(b0 - Exa * (b0 - math.atan(b0))))
    # (4.E51) G_xa = cos[C_xa atan{B_xa a_s - E_xa(B_xa a_s - atan(B_xa a_s))}] / G_xa0  (> 0)
    b1 = Bxa * a_s
    Gxa = math.cos(Cxa * math.atan(b1 - Exa * (b1 - math.atan(b1)))) / Gxa0
    # (4.E50) F_x = G_xa F_x0
    Fx = Gxa * Fx0

    # ===================== combined slip: lateral ===========================
    # (4.E67) D_Vyk = mu_y Fz (rVy1 + rVy2 dfz + rVy3 gamma*) cos[atan(rVy4 alpha*)] zeta_2
    DVyk = (muy * Fz * (p('RVY1') + p('RVY2') * dfz)
            * math.cos(math.atan(p('RVY4') * alpha_s)))
    # (4.E66) S_Vyk = D_Vyk sin[rVy5 atan(rVy6 kappa)] lambda_Vyk
    SVyk = DVyk * math.sin(p('RVY5') * math.atan(p('RVY6') * kappa)) * LVYKA
    # (4.E65) S_Hyk = rHy1 + rHy2 dfz
    SHyk = p('RHY1') + p('RHY2') * dfz
    # (4.E61) kappa_s = kappa + S_Hyk
    ks = kappa + SHyk
    # (4.E62) B_yk = (rBy1 + rBy4 gamma*^2) cos[atan{rBy2 (alpha* - rBy3)}] lambda_yk  (> 0)
    Byk = (p('RBY1') * math.cos(math.atan(p('RBY2') * (alpha_s - p('RBY3'))))
           * LYKA)
    # (4.E63) C_yk = rCy1
    Cyk = p('RCY1')
    # (4.E64) E_yk = rEy1 + rEy2 dfz  (<= 1)
    Eyk = min(p('REY1') + p('REY2') * dfz, 1.0)
    # (4.E60) G_yk0 = cos[C_yk atan{B_yk S_Hyk - E_yk(B_yk S_Hyk - atan(B_yk S_Hyk))}]
    b0 = Byk * SHyk
    Gyk0 = math.cos(Cyk * math.atan(b0 - Eyk * (b0 - math.atan(b0))))
    # (4.E59) G_yk = cos[C_yk atan{B_yk k_s - E_yk(B_yk k_s - atan(B_yk k_s))}] / G_yk0  (> 0)
    b1 = Byk * ks
    Gyk = math.cos(Cyk * math.atan(b1 - Eyk * (b1 - math.atan(b1)))) / Gyk0
    # (4.E58) F_y = G_yk F_y0 + S_Vyk
    Fy = Gyk * Fy0 + SVyk

    # ===================== combined slip: aligning moment ====================
    # (4.E77) alpha_t,eq = sqrt(alpha_t^2 + (K_xk/K'_ya)^2 kappa^2) sgn(alpha_t)
    # (4.E78) alpha_r,eq = sqrt(alpha_r^2 + (K_xk/K'_ya)^2 kappa^2) sgn(alpha_r)
    #   UNSURE: the book (working in alpha* = tan alpha) writes the plain sqrt;
    #   MF 5.2 (TNO) writes atan(sqrt(tan^2 alpha_t + ...)). Plain sqrt used,
    #   with plain kappa (not kappa_x) and sgn(0) = 0.
    r2 = (Kxk / Kyap) ** 2 * kappa * kappa
    at_eq = math.sqrt(at * at + r2) * _sgn(at)
    ar_eq = math.sqrt(ar * ar + r2) * _sgn(ar)
    # (4.E73) t = D_t cos[C_t atan{B_t a_t,eq - E_t(B_t a_t,eq - atan(B_t a_t,eq))}] cos'(alpha)
    #   (E_t itself from the pure-slip alpha_t, 4.E44)
    bt = Bt * at_eq
    t = Dt * math.cos(Ct * math.atan(bt - Et * (bt - math.atan(bt)))) * cos_a
    # (4.E74) F'_y = F_y - S_Vyk  (at gamma = 0 this equals G_yk F_y0)
    Fyp = Fy - SVyk
    # (4.E75) M_zr = D_r cos[C_r atan(B_r alpha_r,eq)]   (cos'(alpha) is inside D_r)
    Mzr = Dr * math.cos(Cr * math.atan(Br * ar_eq))
    # (4.E76) s = R0 {sSz1 + sSz2 (F_y/F'z0) + (sSz3 + sSz4 dfz) gamma*} lambda_s
    #   UNSURE: F'z0 vs FNOMIN in F_y/Fz0; F'z0 chosen.
    s = R0 * (p('SSZ1') + p('SSZ2') * (Fy / Fz0p)) * LS
    # (4.E72) M'_z = -t F'_y
    Mzp = -t * Fyp
    # (4.E71) M_z = M'_z + M_zr + s F_x
    Mz = Mzp + Mzr + s * Fx

    return Fx, Fy, Mz


def mf_details(c, Fz, kappa, alpha):
    """Small helper for checks: K_xk, K_ya, D_x, D_y, S_Hy, S_Vy, dfz, dpi at (Fz)."""
    g = lambda k, dflt: float(c.get(k, dflt))
    Fz0p = g('LFZO', 1.0) * g('FNOMIN', 0.0)
    dfz = (Fz - Fz0p) / Fz0p
    dpi = _dpi(c)
    Kxk = (Fz * (g('PKX1', 0) + g('PKX2', 0) * dfz) * math.exp(g('PKX3', 0) * dfz)
           * (1.0 + g('PPX1', 0) * dpi + g('PPX2', 0) * dpi * dpi) * g('LKX', 1))
    Kya = (g('PKY1', 0) * Fz0p * (1.0 + g('PPY1', 0) * dpi)
           * math.sin(_pky4(c) * math.atan(
               Fz / (g('PKY2', 0) * (1.0 + g('PPY2', 0) * dpi) * Fz0p)))
           * g('LKY', 1))
    Dx = ((g('PDX1', 0) + g('PDX2', 0) * dfz)
          * (1.0 + g('PPX3', 0) * dpi + g('PPX4', 0) * dpi * dpi) * g('LMUX', 1) * Fz)
    Dy = ((g('PDY1', 0) + g('PDY2', 0) * dfz)
          * (1.0 + g('PPY3', 0) * dpi + g('PPY4', 0) * dpi * dpi) * g('LMUY', 1) * Fz)
    SHy = (g('PHY1', 0) + g('PHY2', 0) * dfz) * g('LHY', 1)
    SVy = (Fz * (g('PVY1', 0) + g('PVY2', 0) * dfz) * g('LVY', 1)
           * _mu_prime(g('LMUY', 1)))
    return dict(Kxk=Kxk, Kya=Kya, Dx=Dx, Dy=Dy, SHy=SHy, SVy=SVy, dfz=dfz, dpi=dpi)


# ---------------------------------------------------------------------------
# Command line
# ---------------------------------------------------------------------------

GRID_FZ = (0.3, 0.7, 1.0, 1.5, 2.0)
GRID_KAPPA = (-0.3, -0.1, -0.02, 0.0, 0.01, 0.05, 0.15, 0.5)
GRID_ALPHA = (-0.25, -0.08, -0.01, 0.0, 0.005, 0.04, 0.12, 0.3)


def _usage(msg=None):
    if msg:
        sys.stderr.write('mf_reference.py: %s\n' % msg)
    sys.stderr.write(
        'usage: python3 tools/mf_reference.py FILE.tir (--grid | --point FZ KAPPA ALPHA'
        ' | --dump)\n'
        '       [--set KEY=VALUE ...] [--pressure P] [--mu-prime=book|linear]'
        ' [--alpha-star=tan|alpha]\n')
    sys.exit(2)


def main(argv):
    global MU_PRIME, ALPHA_STAR
    path = None
    mode = None
    point = None
    sets = []
    pressure = None
    i = 0
    while i < len(argv):
        a = argv[i]
        if a == '--grid':
            mode = 'grid'
        elif a == '--dump':
            mode = 'dump'
        elif a == '--point':
            if i + 3 >= len(argv):
                _usage('--point needs FZ KAPPA ALPHA')
            point = tuple(float(x) for x in argv[i + 1:i + 4])
            mode = 'point'
            i += 3
        elif a == '--set' or a.startswith('--set='):
            if a == '--set':
                if i + 1 >= len(argv):
                    _usage('--set needs KEY=VALUE')
                kv = argv[i + 1]
                i += 1
            else:
                kv = a[len('--set='):]
            if '=' not in kv:
                _usage('bad --set %r' % kv)
            k, _, v = kv.partition('=')
            sets.append((k.strip().upper(), _parse_value(v)))
        elif a == '--pressure' or a.startswith('--pressure='):
            if a == '--pressure':
                if i + 1 >= len(argv):
                    _usage('--pressure needs P (Pa)')
                pv = argv[i + 1]
                i += 1
            else:
                pv = a[len('--pressure='):]
            try:
                pressure = float(pv)
            except ValueError:
                _usage('bad --pressure %r' % pv)
        elif a.startswith('--mu-prime='):
            MU_PRIME = a.split('=', 1)[1]
            if MU_PRIME not in ('book', 'linear'):
                _usage('bad --mu-prime')
        elif a.startswith('--alpha-star='):
            ALPHA_STAR = a.split('=', 1)[1]
            if ALPHA_STAR not in ('tan', 'alpha'):
                _usage('bad --alpha-star')
        elif a in ('-h', '--help'):
            _usage()
        elif a.startswith('--'):
            _usage('unknown option %s' % a)
        elif path is None:
            path = a
        else:
            _usage('extra argument %s' % a)
        i += 1
    if path is None or mode is None:
        _usage()
    c = read_tir(path)
    for k, v in sets:          # overrides are taken as SI values, after reading
        c[k] = v
    if pressure is not None:   # --pressure P: INFLPRES in Pa (SI), after reading and --set
        c['INFLPRES'] = pressure
        if not c.get('NOMPRES'):
            sys.stderr.write('mf_reference.py: warning: --pressure without NOMPRES in the'
                             ' file: dpi = 0, pressure terms inactive\n')
    out = sys.stdout
    if mode == 'dump':
        for k in sorted(c):
            if not k.startswith('_'):
                out.write('%s=%r\n' % (k, c[k]))
        out.write('_UNITS=%r\n' % (c['_UNITS'],))
        return 0
    out.write('Fz,kappa,alpha,Fx,Fy,Mz\n')
    if mode == 'point':
        rows = [point]
    else:
        fnom = float(c['FNOMIN'])
        rows = [(f * fnom, k, a) for f in GRID_FZ for k in GRID_KAPPA
                for a in GRID_ALPHA]
    for Fz, k, a in rows:
        Fx, Fy, Mz = mf(c, Fz, k, a)
        out.write(','.join(repr(float(x)) for x in (Fz, k, a, Fx, Fy, Mz)) + '\n')
    return 0


if __name__ == '__main__':
    try:
        sys.exit(main(sys.argv[1:]))
    except BrokenPipeError:
        sys.exit(1)
