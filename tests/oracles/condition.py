"""Independent numpy implementation of gearlab's condition indicators and spectral kurtosis
(tests/condition.rs). Reads JSON on stdin: {"revolutions": [[...], ...], "mesh": Z, "shaft": S,
"baseline": [residual_variance, envelope_variance], "sk_signal": [...], "sk_frames": [...]}; writes
{"indicators": [[RMS, peak, crest, kurtosis, FM0, FM4, M6A, M8A, NA4, NB4, ER, SLF], ...], "sk": [[...], ...]}.
Definitions: Lebold et al. 2000; Zakrajsek et al. 1993; Antoni 2006 (the STFT estimator)."""
import json
import sys

import numpy as np


def moment(x, k):
    d = x - x.mean()
    return np.mean(d ** k)


def filtered(x, keep):
    n = len(x)
    X = np.fft.rfft(x)
    k = np.arange(len(X))
    X[~keep(k)] = 0.0
    return np.fft.irfft(X, n)


def indicators(x, z, s, base):
    n = len(x)
    k = None
    is_mesh = lambda k: (k > 0) & (k % z == 0)
    is_side = lambda k: (k > 0) & (((k + 1) % z == 0) | ((k > 1) & ((k - 1) % z == 0)))
    is_shaft = lambda k: (k >= 1) & (k <= s)
    d = filtered(x, lambda k: (k > 0) & ~is_mesh(k) & ~is_shaft(k) & ~is_side(k))
    r = filtered(x, lambda k: (k > 0) & ~is_mesh(k) & ~is_shaft(k))
    reg = filtered(x, lambda k: is_mesh(k) | is_shaft(k) | is_side(k))
    A = np.abs(np.fft.rfft(x)) * 2.0 / n
    kk = np.arange(len(A))
    rms = np.sqrt(np.mean(x ** 2))
    peak = np.max(np.abs(x))
    # NB4's envelope: the band z ± z//2 of the revolution, its analytic signal.
    half = max(z // 2, 1)
    lo, hi = max(z - half, 1), z + half
    X = np.fft.fft(x)
    f = np.fft.fftfreq(n, 1.0 / n)
    band = (np.abs(f) >= lo) & (np.abs(f) <= hi) & (np.abs(f) < n / 2)
    H = np.zeros(n, complex)
    H[band & (f > 0)] = 2.0 * X[band & (f > 0)]
    env = np.abs(np.fft.ifft(H))
    m2 = lambda v: moment(v, 2)
    return [
        rms,
        peak,
        peak / rms,
        moment(x, 4) / m2(x) ** 2,
        (x.max() - x.min()) / A[is_mesh(kk)].sum(),
        moment(d, 4) / m2(d) ** 2,
        moment(d, 6) / m2(d) ** 3,
        moment(d, 8) / m2(d) ** 4,
        moment(r, 4) / base[0] ** 2,
        moment(env, 4) / base[1] ** 2,
        np.sqrt(np.mean(d ** 2)) / np.sqrt(np.mean(reg ** 2)),
        (A[z - 1] + A[z + 1]) / np.sqrt(m2(x)),
    ]


def spectral_kurtosis(x, nw):
    w = 0.5 - 0.5 * np.cos(2 * np.pi * np.arange(nw) / nw)
    hop = max(nw // 4, 1)
    frames = [np.fft.rfft(x[i:i + nw] * w) for i in range(0, len(x) - nw + 1, hop)]
    P = np.abs(np.array(frames)) ** 2
    sk = np.mean(P ** 2, axis=0) / np.mean(P, axis=0) ** 2 - 2.0
    sk[0] = 0.0
    sk[-1] = 0.0
    return list(sk)


q = json.load(sys.stdin)
out = {
    "indicators": [indicators(np.array(x), q["mesh"], q["shaft"], q["baseline"]) for x in q["revolutions"]],
    "sk": [spectral_kurtosis(np.array(q["sk_signal"]), n) for n in q["sk_frames"]],
}
json.dump(out, sys.stdout)
