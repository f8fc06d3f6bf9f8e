"""The element contract: type codes, endpoint kinds and the flat parameter layout.

Every element of a machdyn model joins two *endpoints* ``a`` and ``b``. An endpoint is a
free degree of freedom (dof), the ground, a prescribed input coordinate or a *coupled*
(virtual) coordinate ``y = Y(x_master)`` (e.g. paper 1's ``y2 = \\int T dx2``).

Sign convention (the one of Eq. (3), Dalpiaz & Maggiore 1992): the relative
displacement is ``u = w_b - w_a`` and the relative velocity ``du = v_b - v_a``; an
element returns the force ``F`` it exerts **on endpoint b**; endpoint ``a`` receives
``-F``. A spring therefore gives ``F = -k u`` (``Fe2 = -k2 (x2 - x1)`` with ``a = x1``,
``b = x2``). A force acting on a coupled coordinate ``y = Y(x)`` is mapped to its master
dof by virtual work: generalised force ``T(x) F`` with ``T = dY/dx``.

A compiled model stores elements in a float block ``el_fp[n_el, N_FLOAT]`` and an int
block ``el_ip[n_el, N_INT]``; the column names below are the contract shared by the
compiled kernel and the reference (solve_ivp) path, both of which call
:func:`machdyn.elements.assembly.assemble_forces`.
"""
from __future__ import annotations

__all__ = [
    "SPRING_DAMPER", "GAP_CONTACT", "COULOMB_FRICTION", "EXTERNAL_FORCE", "IMPACT", "BELT",
    "NONLINEAR_SPRING", "ELEMENT_TYPES",
    "END_DOF", "END_GROUND", "END_INPUT", "END_COUPLED",
    "HERTZ_NONE", "HERTZ_POINT", "HERTZ_TABLE",
    "N_FLOAT", "N_INT", "MAX_COUPLING_TERMS", "CP_N_TERMS", "CP_WIDTH", "cp_kind_col",
    "cp_idx_col",
]

# --- element type codes ------------------------------------------------------------
SPRING_DAMPER = 1      #: linear or position-dependent spring + viscous damper
GAP_CONTACT = 2        #: backlash contact (total clearance g), Hertz option, squeeze film
COULOMB_FRICTION = 3   #: Coulomb friction with stick phase, Ff = -sign(v)(mu N + Fls)
EXTERNAL_FORCE = 4     #: prescribed force/torque on a dof (law or table of time)
IMPACT = 5             #: one-sided contact, ADAMS IMPACT law (k delta^e + ramped damping)
BELT = 6               #: belt drive: two pre-loaded spans that can go slack
NONLINEAR_SPRING = 7   #: polynomial (k1 d + k2 d^2 + k3 d^3) or tabulated spring + damper

#: model-file ``type:`` name -> code
ELEMENT_TYPES = {
    "spring_damper": SPRING_DAMPER,
    "gap_contact": GAP_CONTACT,
    "coulomb_friction": COULOMB_FRICTION,
    "external_force": EXTERNAL_FORCE,
    "impact": IMPACT,
    "belt": BELT,
    "nonlinear_spring": NONLINEAR_SPRING,
}

# --- endpoint kinds ------------------------------------------------------------------
END_DOF = 0
END_GROUND = 1
END_INPUT = 2
END_COUPLED = 3

# --- coupled coordinates ------------------------------------------------------------------
#: most terms of one coupling ``y = offset + sum_i Y_i(x_i)``
MAX_COUPLING_TERMS = 6
#: ``cp_master[j, CP_N_TERMS]`` = number of terms of coupling j; term i's master is
#: ``(cp_master[j, 1 + 2 i], cp_master[j, 2 + 2 i])`` = (END_DOF or END_INPUT, index) and its
#: ratio table ``cp_table[j, i]``
CP_N_TERMS = 0
CP_WIDTH = 1 + 2 * MAX_COUPLING_TERMS


def cp_kind_col(i):
    """Column of ``cp_master`` holding the endpoint kind of term ``i``."""
    return 1 + 2 * i


def cp_idx_col(i):
    """Column of ``cp_master`` holding the index of term ``i``'s master."""
    return 2 + 2 * i


# --- Hertz laws ------------------------------------------------------------------------
HERTZ_NONE = 0    #: linear contact spring k (possibly position dependent)
HERTZ_POINT = 1   #: power law F = K d_h^n (n = 3/2: Hertz point) in series with the rib k
HERTZ_TABLE = 2   #: tabulated force-deflection curve of the contact (series already folded in)

# --- float parameter columns (el_fp) -------------------------------------------------
FP_K = 0            #: stiffness k [N/m] (constant part; rib stiffness with Hertz)
FP_C = 1            #: damping coefficient given directly c [N s/m] (used if FP_Q == 0)
FP_Q = 2            #: proportionality constant q [s] in c = q k
FP_GAP = 3          #: total clearance g [m] (contact at |u| = g/2)
FP_U0 = 4           #: spring offset: force -k (u - u0) [m]
FP_HERTZ_K = 5      #: power-law contact coefficient K [N/m^n]
FP_ETA = 6          #: lubricant dynamic viscosity eta' [Pa s]
FP_LEN = 7          #: roller length b' [m]
FP_DIA = 8          #: roller diameter d' [m]
FP_HMIN = 9         #: minimum film thickness h_min' [m] (physical)
FP_FILM_SCALE = 10  #: model length per physical length (h' = h / scale), i for paper 1
FP_DAMP_SCALE = 11  #: model damping per physical damping (1/i^2 for paper 1)
FP_MU = 12          #: friction coefficient mu [-]
FP_N0 = 13          #: constant normal force N [N]
FP_FLS = 14         #: seal friction force Fls [N]
FP_PRELOAD = 15     #: constant preload force on b [N]
FP_HERTZ_N = 16     #: exponent n of the power-law contact F = K d^n
FP_EXPONENT = 17    #: impact: force exponent e of k delta^e
FP_DEPTH = 18       #: impact: penetration d_max [m] at which the damping reaches c_max (FP_C)
FP_SIDE = 19        #: impact / one-sided gap: +1 closes for u > clearance (FP_GAP), -1 for
                    #: u < -clearance; 0: a two-sided gap (total clearance FP_GAP)
FP_RA = 20          #: belt: pulley radius of a [m]
FP_RB = 21          #: belt: pulley radius of b [m]
FP_K2 = 22          #: nonlinear spring: k2 [N/m^2] (k1 in FP_K)
FP_K3 = 23          #: nonlinear spring: k3 [N/m^3]
FP_STATIC_RATIO = 22  #: friction (Stribeck): static over kinetic level r = Fs/Fc (0: Coulomb)
                      #: (column shared with the nonlinear spring's k2: one meaning per type)
FP_STRIBECK_V = 23    #: friction (Stribeck): Stribeck velocity v_s [m/s] (shared with k3)
                      #: friction's viscous coefficient c_v [N s/m] is FP_C
FP_STAB = 24        #: stability scale: impact penetration / spring deflection of the tangent [m]
FP_NO_PULL = 25     #: gap contact: 1 = the pull is limited (the contact force is clipped at the
                    #: tension FP_PULL_LIMIT on a fast separation), 0 = F = -k pen - c du
FP_PULL_LIMIT = 26  #: gap contact with FP_NO_PULL: the largest pull [N] (0: compressive only;
                    #: > 0: a lubricated joint's oil film holds tension up to cavitation)
N_FLOAT = 27

# --- int parameter columns (el_ip) ---------------------------------------------------
IP_K_TABLE = 0       #: table id of k(s) or -1
IP_K_COORD_KIND = 1  #: endpoint kind of the table coordinate s
IP_K_COORD_IDX = 2   #: index of s
IP_HERTZ = 3         #: HERTZ_* law
IP_HERTZ_TABLE = 4   #: table id of F(delta) for HERTZ_TABLE; for HERTZ_POINT the root-node
                     #: table (mode ROOT_NODES) the solve starts from, or -1 (from scratch)
IP_SQUEEZE = 5       #: 1 = squeeze-film damping while the gap is open
IP_N_TABLE = 6       #: friction: table id of N(s) or -1; external force: signal index
IP_RATIO_TABLE = 7   #: friction: table id of N/|F_ref|(s) or -1
IP_REF_ELEMENT = 8   #: friction: element whose |force| produces the normal force, or -1
IP_N_COORD_KIND = 9  #: friction: kind of the N/ratio table coordinate
IP_N_COORD_IDX = 10  #: friction: index of that coordinate
IP_FORCE_TABLE = 11  #: nonlinear spring: table id of the force-deflection curve f(d) or -1
N_INT = 12
