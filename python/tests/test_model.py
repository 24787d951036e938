"""The model from Python (`Spec.model`) against an independent numpy assembly and the CLI's results.

The numpy assembly here follows Lin & Parker (1999), J. Sound Vib. 226(1), eqs. (1)-(6), written from the
paper with the deflection conventions of shared/notes/conventions.md, without gearlab's code: bodies
carrier, ring, sun, planets (x, y, u each), the mesh deflections of eq. (2), the planet-pin deflections of
eq. (3), the gyroscopic and centripetal terms of eq. (6). Tolerances: matrices 1e-12 relative to their
largest entry (rounding of the sums), eigenvalues 1e-9 relative (the CLI's solvers against LAPACK's).
"""

import pathlib

import numpy as np
import pytest

import gearlab
from _oracles import need

yaml = need("yaml")

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    monkeypatch.chdir(ROOT)


def support(b, key="bearing"):
    s = b.get(key, {})
    return float(s.get("k", 0.0)) if isinstance(s, dict) else 0.0


def lin_parker(gear):
    """M, K, G, K_Ω, K_bearing, K_mesh of an undamped gear with isotropic bearings, from the spec's YAML."""
    n_p = gear["planets"] if isinstance(gear["planets"], int) else len(gear["planets"])
    psi = 2 * np.pi * np.arange(n_p) / n_p
    a_s = a_r = np.radians(float(gear.get("pressure_angle_deg", 20.0)))
    bodies = ["carrier", "ring", "sun"] + [f"planet{i + 1}" for i in range(n_p)]
    n = 3 * len(bodies)
    at = {b: 3 * i for i, b in enumerate(bodies)}
    M, KB, KM, G, KO = (np.zeros((n, n)) for _ in range(5))

    def spring(mat, k, b):
        v = np.zeros(n)
        for i, c in b:
            v[i] += c
        mat += k * np.outer(v, v)

    for b in bodies:
        par = gear["planet"] if b.startswith("planet") else gear[b]
        i = at[b]
        m, j = float(par["mass"]), float(par["inertia_r2"])
        M[i, i] = M[i + 1, i + 1] = m
        M[i + 2, i + 2] = j
        G[i, i + 1], G[i + 1, i] = -2 * m, 2 * m
        KO[i, i] = KO[i + 1, i + 1] = m
        if not b.startswith("planet"):
            KB[i, i] += support(par)
            KB[i + 1, i + 1] += support(par)
            KB[i + 2, i + 2] += support(par, "torsion")
    c, r, s = at["carrier"], at["ring"], at["sun"]
    k_sp, k_rp = float(gear["mesh"]["sun_planet"]["k"]), float(gear["mesh"]["ring_planet"]["k"])
    k_pin = support(gear["planet"])
    for q, p in enumerate(psi):
        z = at[f"planet{q + 1}"]
        h, u = z + 1, z + 2
        spring(KM, k_sp, [(s, -np.sin(p - a_s)), (s + 1, np.cos(p - a_s)), (s + 2, 1), (z, -np.sin(a_s)), (h, -np.cos(a_s)), (u, 1)])
        spring(KM, k_rp, [(r, -np.sin(p + a_r)), (r + 1, np.cos(p + a_r)), (r + 2, 1), (z, np.sin(a_r)), (h, -np.cos(a_r)), (u, -1)])
        spring(KB, k_pin, [(c, np.cos(p)), (c + 1, np.sin(p)), (z, -1)])
        spring(KB, k_pin, [(c, -np.sin(p)), (c + 1, np.cos(p)), (h, -1), (c + 2, 1)])
    return dict(M=M, K_bearing=KB, K_mesh=KM, K=KB + KM, G=G, K_omega=KO)


def close(a, b, rel=1e-12):
    scale = max(np.abs(b).max(), 1e-300)
    return np.abs(np.asarray(a) - b).max() <= rel * scale


@pytest.mark.parametrize("spec", ["test-rig", "campbell-four-planet"])
def test_the_matrices_equal_an_independent_numpy_assembly(spec):
    # PyYAML reads `1.0e8` as a number but `0.965e6` (YAML 1.1) as text: every number through float().
    gear = yaml.safe_load((ROOT / "specs" / f"{spec}.yaml").read_text())["gear"]
    model = gearlab.load(f"specs/{spec}.yaml").model()
    ref = lin_parker(gear)
    assert model.kind == "gear" and model.labels[:4] == ["carrier.x", "carrier.y", "carrier.u", "ring.x"]
    assert model.labels[9:12] == ["planet1.radial", "planet1.tangential", "planet1.u"]
    for name, want in ref.items():
        got = model.M if name == "M" else model.parts[name]
        assert got.shape == want.shape, name
        assert close(got, want), f"{spec} {name}: {np.abs(got - want).max():.3e}"
    # The equations at speed, as documented: K = K_0 + Ω K_d − Ω² K_Ω + Ω² K_pre, C = C_0 + Ω G.
    om = 1500 * 2 * np.pi / 60
    fast = gearlab.load(f"specs/{spec}.yaml").model(speed_rpm=1500, frame="rotating")
    assert close(fast.K, ref["K"] + om * fast.K_d - om**2 * ref["K_omega"] + om**2 * fast.K_preload)
    assert close(fast.C, fast.parts["C"] + om * ref["G"])
    fixed = gearlab.load(f"specs/{spec}.yaml").model(speed_rpm=1500, frame="fixed")
    assert close(fixed.K, ref["K"]) and close(fixed.C, fixed.parts["C"])


def test_the_eigenvalues_are_the_clis_modal_results():
    scipy_linalg = need("scipy.linalg")

    spec = gearlab.load("specs/test-rig.yaml")
    cli = spec.run(analyses=["modes"])["modes"].modes.frequency_hz
    model = spec.model()
    w2 = scipy_linalg.eigh(model.K, model.M, eigvals_only=True)
    f = np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi)
    f[f < 1e-6 * f.max()] = 0.0
    assert np.allclose(f, cli, rtol=1e-9, atol=1e-9)
    modes = model.modes()
    assert np.allclose(modes.frequency_hz, cli, rtol=1e-9, atol=1e-9)
    assert modes.type == list(spec.run(analyses=["modes"])["modes"].modes.type)
    assert modes.shapes.shape == (model.n, len(cli))
    # The shapes are eigenvectors: (K − ω² M) φ = 0.
    for j in range(1, len(cli)):
        w2j = (2 * np.pi * modes.frequency_hz[j]) ** 2
        r = (model.K - w2j * model.M) @ modes.shapes[:, j]
        assert np.abs(r).max() <= 1e-7 * np.abs(model.K).max()
    df = modes.to_pandas()
    assert df["type"].dtype == "category" and len(df) == len(cli)


def test_modes_at_speed_are_the_campbell_branches_at_that_speed():
    spec = gearlab.load("specs/campbell-four-planet.yaml")
    report = spec.run()
    camp = report["campbell"].to_dict()
    k = 20  # a speed of the sweep
    speed = camp["speeds_rpm"][k]
    coriolis = camp["coriolis"]
    modes = spec.model(speed_rpm=speed, frame=camp["frame"], coriolis=coriolis).modes()
    want = sorted(b["frequencies_hz"][k] for b in camp["branches"])
    assert np.allclose(np.sort(modes.frequency_hz)[: len(want)], want, rtol=1e-9, atol=1e-9)


def test_frf_solves_the_dynamic_stiffness():
    model = gearlab.load("specs/test-rig-identification.yaml").model(frame="fixed")
    f = np.array([25.0, 100.0, 400.0])
    h = model.frf(f, inputs="planet1.tangential")
    assert h.shape == (3, model.n, 1)
    j = model.index("planet1.tangential")
    for i, fi in enumerate(f):
        w = 2 * np.pi * fi
        d = model.K - w**2 * model.M + 1j * w * model.C + 1j * model.K_h
        e = np.zeros(model.n)
        e[j] = 1
        x = np.linalg.solve(d, e)
        assert np.allclose(h[i, :, 0], x, rtol=1e-10, atol=1e-12 * np.abs(x).max())
    one = model.frf(100.0, inputs=["planet1.tangential"], outputs="sun.x")
    assert one.shape == (1, 1, 1) and one[0, 0, 0] == h[1, model.index("sun.x"), 0]


def test_a_train_model_gives_the_train_modal_results():
    spec = gearlab.load("specs/stepped-planet.yaml")
    report = spec.run()
    tid = next((i for i in report.ids if report[i].kind == "train_modal"), None)
    if tid is None:
        pytest.skip("stepped-planet has no train_modal analysis")
    res = report[tid].to_dict()
    model = spec.model(speed_rpm=res["speed_rpm"], coriolis=res["coriolis"])
    assert model.kind == "train" and model.labels == res["coordinates"]
    modes = model.modes()
    assert np.allclose(modes.frequency_hz, [m["frequency_hz"] for m in res["modes"]], rtol=1e-9, atol=1e-9)
    assert modes.type == [m["type"] for m in res["modes"]]
    # Its stiffness parts: K_mesh is what the meshes add (a train with both mesh stiffnesses doubled has K_0
    # larger by exactly K_mesh), K_bearing the rest (bearings, supports, shafts).
    line = "mesh:    {sun_planet: {k: 5.0e8, damping_ratio: 0.02}, ring_planet: {k: 4.0e8, damping_ratio: 0.02}}"
    assert line in spec.text
    doubled = gearlab.loads(spec.text.replace(line, line.replace("5.0e8", "1.0e9").replace("4.0e8", "8.0e8")), spec.name)
    stiffer = doubled.model(speed_rpm=res["speed_rpm"], coriolis=res["coriolis"])
    scale = np.abs(model.parts["K"]).max()
    assert np.allclose(stiffer.parts["K"] - model.parts["K"], model.K_mesh, rtol=0, atol=1e-12 * scale)
    assert np.allclose(stiffer.K_bearing, model.K_bearing, rtol=0, atol=1e-12 * scale)
    assert np.abs(model.K_mesh).max() > 0 and np.abs(model.K_bearing).max() > 0
    with pytest.raises(gearlab.UnsupportedError, match="carrier"):
        spec.model(frame="fixed")


def test_bad_model_arguments_raise_the_packages_errors():
    spec = gearlab.load("specs/test-rig.yaml")
    with pytest.raises(gearlab.SpecError, match="frame"):
        spec.model(frame="sideways")
    with pytest.raises(gearlab.SpecError, match="speed_rpm"):
        spec.model(speed_rpm="fast")
    with pytest.raises(gearlab.SpecError, match="speed_rpm"):
        spec.model(speed_rpm=float("nan"))
    model = spec.model()
    with pytest.raises(gearlab.SpecError, match="coordinates"):
        model.frf(10.0, inputs="planet9.x")
    with pytest.raises(gearlab.SpecError, match="frequencies_hz"):
        model.frf([10.0, float("nan")], inputs="sun.x")
    with pytest.raises(AttributeError, match="K_mesh"):
        model.K_nope
    with pytest.raises(gearlab.SpecError, match="gear.carrier.mass"):
        spec.with_value("gear.carrier.mass", -1.0).model()
    # A signals-only spec has no model.
    with pytest.raises(gearlab.UnsupportedError, match="no model"):
        gearlab.load("specs/frf-identification.yaml").model()
