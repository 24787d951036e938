#!/usr/bin/env python3
"""The numpy/scipy peer of benches/compare.rs: the same workloads on the same matrices, timed the same way
(best of a few runs), one BLAS thread (the caller sets OPENBLAS_NUM_THREADS=1). Prints JSON to stdout.
Usage: peer.py INPUTS.json GEARLAB_BINARY"""
import json, os, resource, shutil, subprocess, sys, tempfile, time
import numpy as np
import scipy
import scipy.linalg
import scipy.optimize
import scipy.signal

inp = json.load(open(sys.argv[1]))
gearlab = sys.argv[2]
out = {"versions": f"numpy {np.__version__}, scipy {scipy.__version__}, Python {sys.version.split()[0]}"}


def best(f, reps=2):
    t = float("inf")
    r = None
    for _ in range(reps):
        t0 = time.perf_counter()
        r = f()
        t = min(t, time.perf_counter() - t0)
    return t, r


# 5. gearlab publish of every shipped spec in a scratch copy: wall time and peak memory (getrusage). First,
# while this process is small: the child's peak RSS counts its pre-exec fork of this interpreter.
tmp = tempfile.mkdtemp()
shutil.copytree("specs", os.path.join(tmp, "specs"))
t0 = time.perf_counter()
r = subprocess.run([gearlab, "publish", os.path.join(tmp, "specs"), "-q", "--no-fail"], capture_output=True, text=True)
dt = time.perf_counter() - t0
rss = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0
out["publish"] = {"seconds": dt, "max_rss_mb": rss, "ok": r.returncode == 0, "specs": len([f for f in os.listdir("specs") if f.endswith(".yaml")])}
shutil.rmtree(tmp)

# 1c. A whole gearlab run of the Campbell spec (report included), in a fresh child interpreter so that its
# RUSAGE_CHILDREN peak is this run's alone.
if "campbell_run" in inp:
    cr = inp["campbell_run"]
    code = ("import json, resource, subprocess, sys, time; t = time.perf_counter(); "
            "r = subprocess.run(sys.argv[1:], capture_output=True); dt = time.perf_counter() - t; "
            "print(json.dumps({'seconds': dt, 'ok': r.returncode == 0, "
            "'max_rss_mb': resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss / 1024.0}))")
    r = subprocess.run([sys.executable, "-c", code, gearlab, "run", cr["spec"], "--out", cr["out"], "-q"],
                       capture_output=True, text=True)
    out["campbell_run"] = json.loads(r.stdout) if r.returncode == 0 else {"seconds": 0.0, "ok": False, "max_rss_mb": 0.0}

# 1. Campbell: the balanced state matrix of the rotating-frame system at each speed, as gearlab forms it.
def make_state(c):
    M, C, G, K, Kd, Ko, Kp = (np.array(c[k]) for k in ("M", "C", "G", "K", "Kd", "Komega", "Kpre"))
    n = M.shape[0]
    Minv = np.linalg.inv(M)

    def state(om):
        k = K + om * Kd - om * om * Ko + om * om * Kp
        cc = C + om * G
        mk, mc = Minv @ k, Minv @ cc
        w0 = max(1.0, np.sqrt(np.abs(np.diag(mk)).max()))
        a = np.zeros((2 * n, 2 * n))
        a[:n, n:] = w0 * np.eye(n)
        a[n:, :n] = -mk / w0
        a[n:, n:] = -mc
        return a

    return state, n, np.array(c["rpm"]) * 2 * np.pi / 60


def gear_kinds(v):
    # The mode-type test on the central members of a stage (coordinates 0–8).
    central_u = np.abs(v[[2, 5, 8], :]).max(axis=0)
    central_xy = np.abs(v[[0, 1, 3, 4, 6, 7], :]).max(axis=0)
    return np.where(central_xy < 1e-6, 0, np.where(central_u < 1e-6, 1, 2))


def eig_track_loop(state, n, oms, kinds_of):
    # eig with vectors, shapes normalised, mode types, MAC tracking.
    prev = None
    tracked = []
    for o in oms:
        s, v = np.linalg.eig(state(o))
        keep = s.imag > 0
        s, v = s[keep], v[:n, keep]
        order = np.argsort(s.imag)
        s, v = s[order], v[:, order]
        v = v / v[np.abs(v).argmax(axis=0), np.arange(v.shape[1])]
        kinds = kinds_of(v)
        if prev is not None:
            mac = np.abs(prev.conj().T @ v) ** 2 / np.outer((np.abs(prev) ** 2).sum(0), (np.abs(v) ** 2).sum(0))
            perm = np.full(mac.shape[0], -1)
            used = set()
            for i in np.argsort(-mac.max(axis=1)):
                for j in np.argsort(-mac[i]):
                    if j not in used:
                        perm[i] = j
                        used.add(j)
                        break
            s, v, kinds = s[perm], v[:, perm], kinds[perm]
        prev = v
        tracked.append((s, kinds))
    return tracked


def eigvals_loop(state, oms):
    return [np.sort(ev[ev.imag > 0].imag) / (2 * np.pi) for ev in (np.linalg.eigvals(state(o)) for o in oms)]


def agreement(ev, c):
    # The elastic frequencies at the middle speed (above 1 Hz: the rigid-body pair splits by rounding, and
    # either method may put one of its two poles in the upper half-plane).
    mid = np.asarray(ev[len(ev) // 2])
    want = np.array(c["first_frequencies_hz"])
    a, b = mid[mid > 1.0], want[want > 1.0]
    if len(a) != len(b):
        return float("nan")
    return float(np.max(np.abs(a - b) / b))


c = inp["campbell"]
state, n, oms = make_state(c)
out["campbell_eigvals_loop"], ev = best(lambda: eigvals_loop(state, oms))
out["campbell_eig_loop"], _ = best(lambda: [np.linalg.eig(state(o)) for o in oms], 1)
out["campbell_eigvals_batched"], _ = best(lambda: np.linalg.eigvals(np.stack([state(o) for o in oms])))
out["campbell_eig_track_loop"], _ = best(lambda: eig_track_loop(state, n, oms, gear_kinds), 1)
out["campbell_max_rel_diff_to_gearlab"] = agreement(ev, c)

# 9. The NREL 5 MW train: the same loops on its assembled matrices (the mode types by energy are gearlab's
# extra work, not timed in the peer: its tracking loop is eig + normalising + MAC pairing only).
if "train" in inp:
    ct = inp["train"]
    tstate, tn, toms = make_state(ct)
    out["train_eigvals_loop"], tev = best(lambda: eigvals_loop(tstate, toms), 1)
    out["train_eig_track_loop"], _ = best(lambda: eig_track_loop(tstate, tn, toms, lambda v: np.zeros(v.shape[1], dtype=int)), 1)
    out["train_max_rel_diff_to_gearlab"] = agreement(tev, ct)

# 2. Modal: scipy.linalg.eigh(K, M) with vectors, as many times as gearlab.
m = inp["modal"]
Km, Mm = np.array(m["K"]), np.array(m["M"])
out["modal_eigh_loop"], _ = best(lambda: [scipy.linalg.eigh(Km, Mm)[0][1] for _ in range(m["reps"])])

# 3. PCA: the 4×4 cross-spectral matrix (16 CSDs, Hamming, 50 % overlap, constant detrend, density, as
# gearlab's Welch), a Hermitian eig per frequency, virtual coherence of every component with every channel.
p = json.load(open(inp["pca"]["file"]))
fs, x = p["fs"], np.array(p["channels"])
nper = int(round(fs / inp["pca"]["resolution_hz"]))


def pca():
    ch = x.shape[0]
    f, _ = scipy.signal.csd(x[0], x[0], fs=fs, window="hamming", nperseg=nper, noverlap=nper // 2)
    S = np.empty((len(f), ch, ch), dtype=complex)
    for i in range(ch):
        for j in range(ch):
            S[:, i, j] = scipy.signal.csd(x[i], x[j], fs=fs, window="hamming", nperseg=nper, noverlap=nper // 2)[1]
    w, v = np.linalg.eigh(S)
    w, v = w[:, ::-1], v[:, :, ::-1]
    diag = np.real(np.einsum("fii->fi", S))
    vc = np.abs(v) ** 2 * w[:, None, :] / diag[:, :, None]
    return w, vc


out["pca"], _ = best(pca, 3)

# 4. Pole placement: det(I + H_a(mu) K(mu)) = 0 at each assigned pole, solved by fsolve from the same start.
pp = inp["pole_placement"]
Mp, Cp, Kp_ = (np.array(pp[k]) for k in ("M", "C", "K"))
res = []
for case in pp["cases"]:
    idx = case["inputs"]
    poles = [complex(a, b) for a, b in case["poles"]]
    mm = len(idx)

    def ha(mu):
        d = mu * mu * Mp + mu * Cp + Kp_
        rhs = np.zeros((Mp.shape[0], mm), dtype=complex)
        rhs[idx, range(mm)] = 1
        return np.linalg.solve(d, rhs)[idx, :]

    def solve():
        H = [ha(mu) for mu in poles]  # as gearlab: the receptances once, then the iteration

        def eqs(z):
            g, f = z[:mm], z[mm:]
            r = []
            for h, mu in zip(H, poles):
                d = np.linalg.det(np.eye(mm) + h @ np.diag(g + mu * f))
                r += [d.real, d.imag]
            return r

        z0 = np.array(case["start"][0] + case["start"][1], dtype=float)
        return scipy.optimize.fsolve(eqs, z0, xtol=1e-13, full_output=True)

    t, (z, info, ier, msg) = best(solve, 20)
    got = case.get("gearlab_gains")
    diff = None
    if got is not None:
        g = np.array(got[0] + got[1])
        diff = float(np.max(np.abs(z - g) / np.maximum(np.abs(g), 1e-12)))
    res.append({"name": case["name"], "seconds": t, "converged": bool(ier == 1), "evaluations": int(info["nfev"]), "max_rel_diff_to_gearlab": diff})
out["pole_placement"] = res

# 7. FRF: numpy's solve of the dynamic stiffness per frequency for the 12 excitation columns, every speed.
fr = inp["frf"]
idx = np.array(fr["inputs"])
omega = np.array(fr["omega"])
systems = [(np.array(s["M"]), np.array(s["C"]), np.array(s["K"])) for s in fr["systems"]]


def frf_loop():
    res = []
    for Ms, Cs, Ks in systems:
        E = np.zeros((Ms.shape[0], len(idx)))
        E[idx, np.arange(len(idx))] = 1.0
        res.append([np.linalg.solve(Ks - w * w * Ms + 1j * w * Cs, E)[idx, np.arange(len(idx))] for w in omega])
    return res


out["frf_solve_loop"], fv = best(frf_loop, 3)
g = np.array(fr["gearlab"])
g = g[..., 0] + 1j * g[..., 1]
fv = np.array(fv)
out["frf_max_rel_diff_to_gearlab"] = float((np.abs(fv - g).max(axis=2) / np.abs(fv).max(axis=2)).max())

print(json.dumps(out))
