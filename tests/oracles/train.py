"""An independent numpy assembly of a two-stage train, for tests/train_oracle.rs.

Reads on stdin the parameters of a train (a parallel pair driven by a rotor, its wheel driving the carrier
of a planetary stage whose sun drives a generator) and prints its M, C, K, G, K_d and K_Omega at unit input
speed, assembled here from Lin & Parker (1999), J. Sound Vib. 226(1), eqs. (1)-(5) and the rotating-frame
terms of their eq. (6), each stage at its own carrier speed, without gearlab's code.

With four teeth [Z_s, Z_p1, Z_r, Z_p2] the planets are stepped: the sun meshes with the step of Z_p1 teeth
and the ring with the step of Z_p2, on one shaft. The planet's roll coordinate is u = r_bp1*theta on its
sun-side step, so the ring mesh sees r_bp2*theta = (r_bp2/r_bp1)*u; each mesh's base radii are in proportion
to its teeth, with r_bs + r_bp1 = a*cos(alpha_s) and r_br - r_bp2 = a*cos(alpha_r) on one centre distance a.
"""
import json
import sys

import numpy as np

p = json.load(sys.stdin)
pl, pa = p["planetary"], p["parallel"]
npl = len(pl["psi_deg"])
# Coordinates: pair (wheel x, y, u; pinion x, y, u), then the stage (carrier, ring, sun, planets; x, y, u
# each), then rotor θ and generator θ.
n = 6 + 3 * (3 + npl) + 2
M, C, K, G, KD, KO = (np.zeros((n, n)) for _ in range(6))
st = 6
body = {"carrier": st, "ring": st + 3, "sun": st + 6}
planet = lambda i: st + 9 + 3 * i
rotor, gen = n - 2, n - 1


def spring(mat, k, b):
    v = np.zeros(n)
    for i, c in b:
        v[i] += c
    mat += k * np.outer(v, v)


# The carrier turns with the wheel: -Z_pinion/Z_wheel times the rotor (the pinion's speed).
rho = -pa["teeth"][1] / pa["teeth"][0]

for name, b in [("carrier", pl["carrier"]), ("ring", pl["ring"]), ("sun", pl["sun"])]:
    i = body[name]
    M[i, i] = M[i + 1, i + 1] = b["m"]
    M[i + 2, i + 2] = b["j"]
    K[i, i] += b["k"]
    K[i + 1, i + 1] += b["k"]
    K[i + 2, i + 2] += b["ku"]
    C[i, i] += b["c"]
    C[i + 1, i + 1] += b["c"]
for q in range(npl):
    i = planet(q)
    b = pl["planet"]
    M[i, i] = M[i + 1, i + 1] = b["m"]
    M[i + 2, i + 2] = b["j"]
    C[i, i] += b["c"]
    C[i + 1, i + 1] += b["c"]
# Gyroscopic 2m[[0, -1], [1, 0]] and centripetal m·I on every translational pair of the stage, the damping
# cross term [[0, -c], [c, 0]] on every damped pair (planets damped to the ground), all at the carrier speed.
for i in [body["carrier"], body["ring"], body["sun"]] + [planet(q) for q in range(npl)]:
    m, c = M[i, i], C[i, i]
    G[i, i + 1], G[i + 1, i] = -2 * m * rho, 2 * m * rho
    KO[i, i] = KO[i + 1, i + 1] = m * rho**2
    KD[i, i + 1], KD[i + 1, i] = -c * rho, c * rho

a_s, a_r = np.radians(pl["alpha_deg"]), np.radians(pl["alpha_ring_deg"])
teeth = pl["teeth"]
zs, zp, zr = teeth[:3]
zp2 = teeth[3] if len(teeth) == 4 else zp
a = pl["module_mm"] * 1e-3 * (zs + zp) / 2
beta = a * np.cos(a_s) / (zs + zp)
beta_r = a * np.cos(a_r) / (zr - zp2) if len(teeth) == 4 else beta
step = beta_r * zp2 / (beta * zp)
cx, cy, cu = body["carrier"], body["carrier"] + 1, body["carrier"] + 2
for q, psi in enumerate(np.radians(pl["psi_deg"])):
    z, h, u = planet(q), planet(q) + 1, planet(q) + 2
    s = body["sun"]
    # Lin & Parker eq. (2): sun-planet and ring-planet mesh deflections.
    spring(K, pl["k_sp"], [(s, -np.sin(psi - a_s)), (s + 1, np.cos(psi - a_s)), (s + 2, 1), (z, -np.sin(a_s)), (h, -np.cos(a_s)), (u, 1)])
    r = body["ring"]
    spring(K, pl["k_rp"], [(r, -np.sin(psi + a_r)), (r + 1, np.cos(psi + a_r)), (r + 2, 1), (z, np.sin(a_r)), (h, -np.cos(a_r)), (u, -step)])
    # Eq. (3): the pin's radial and tangential deflections relative to the carrier.
    spring(K, pl["planet"]["k"], [(cx, np.cos(psi)), (cy, np.sin(psi)), (z, -1)])
    spring(K, pl["planet"]["k"], [(cx, -np.sin(psi)), (cy, np.cos(psi)), (h, -1), (cu, 1)])

# The pair: the line of action is the centre line (angle psi from the wheel to the pinion) turned by
# 90° − α; the mesh deflection is its component of the wheel's displacement relative to the pinion's,
# plus both rolls r_b·θ (external mesh, both counter-clockwise positive).
psi, al = np.radians(pa["centre_line_deg"]), np.radians(pa["alpha_deg"])
nx, ny = np.cos(psi + np.pi / 2 - al), np.sin(psi + np.pi / 2 - al)
for g in range(2):
    i = 3 * g
    gear = pa["gears"][g]
    M[i, i] = M[i + 1, i + 1] = gear["m"]
    M[i + 2, i + 2] = gear["j"]
    K[i, i] += gear["k"]
    K[i + 1, i + 1] += gear["k"]
spring(K, pa["k_mesh"], [(0, nx), (1, ny), (2, 1), (3, -nx), (4, -ny), (5, 1)])

M[rotor, rotor], M[gen, gen] = p["rotor_inertia"], p["generator_inertia"]
# Shafts: k·(θ_a − θ_b)², θ = u/r.
r_sun, r_carrier = beta * zs, a
za, zb = pa["teeth"]
ap = pa["module_mm"] * 1e-3 * (za + zb) / 2
betap = ap * np.cos(al) / (za + zb)
r_wheel, r_pinion = betap * za, betap * zb
sh = p["shafts"]
spring(K, sh[0], [(rotor, 1), (5, -1 / r_pinion)])
spring(K, sh[1], [(2, 1 / r_wheel), (cu, -1 / r_carrier)])
spring(K, sh[2], [(body["sun"] + 2, 1 / r_sun), (gen, -1)])

json.dump({k: v.tolist() for k, v in dict(m=M, c=C, k=K, g=G, kd=KD, k_omega=KO).items()}, sys.stdout)
