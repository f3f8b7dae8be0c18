"""Batched ride indices for many designs at once (the fast path of :func:`randvib.sweep`).

For a sweep whose parameters enter the model matrices affinely (stiffnesses, dampings, masses
and inertias of the library models do; this is verified numerically, including a joint
check on the last design), the matrices of every design are ``X0 + sum_i (p_i - p_i0) X_i``
— no model is rebuilt. The designs of a chunk are then evaluated together:

* one batched eigen-decomposition of the state matrices ``A = [[0, I], [-M^-1 K, -M^-1 C]]``;
* the pole–residue FRF with the road factor ``G_in = L L^H`` folded in,
  ``q_r = (P_r + i w R_r) L / (i w - lam_r)``, and the outputs
  ``Y = C_eff q + (D0 + i w D1 + (i w)² D2) L`` (the identities ``i w q = lam q + u`` turn the
  velocity and acceleration maps into modal and feed-through terms);
* PSDs ``sum_t |Y_t|²``, trapezoidal variances, ISO 2631 weighting, statics by a batched solve.

Everything else (different wheel positions, non-affine parameters, ill-conditioned modes,
indices this path does not know) falls back to the per-design reference path, which the
tests compare with this one to rtol 1e-9.
"""

from __future__ import annotations

import numpy as np

from .ride import RideIndices, comfort_reaction, damage_factor, liftoff_probability, weighting
from .road.excitation import excitation
from .vehicle.assembly import G_ACCEL

__all__ = ["batched_ride_indices"]

_TWO_PI = 2.0 * np.pi


def _flat(model, out_idx):
    o = model.outputs
    return np.concatenate([model.M.ravel(), model.C.ravel(), model.K.ravel(),
                           model.Kf.ravel(), model.Cf.ravel()]
                          + [m[out_idx].ravel() for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev)])


def _needed_outputs(model, indices):
    labels = set(model.outputs.labels)
    if "body.accel" not in labels:
        return None
    # the weighted acceleration is always computed (RideIndices carries it)
    need = {"seat.accel" if "seat.accel" in labels else "body.accel"}
    for name in indices:
        field, _, _key = name.removeprefix("max.").partition(".")
        if field in ("body_accel_rms", "pitch_accel_rms", "roll_accel_rms", "seat_accel_rms"):
            lab = {"body_accel_rms": "body.accel", "pitch_accel_rms": "body.pitch_accel",
                   "roll_accel_rms": "body.roll_accel", "seat_accel_rms": "seat.accel"}[field]
            if lab not in labels:
                return None
            need.add(lab)
        elif field == "weighted_accel_rms":
            need.add("seat.accel" if "seat.accel" in labels else "body.accel")
        elif field == "stroke_rms":
            need.update(s for s in labels if s.startswith("stroke"))
        elif field in ("tire_force_rms", "dlc", "liftoff_probability", "damage_factor",
                       "static_load"):
            need.update(f"tire.{w}.force" for w in model.wheel_names)
        else:
            return None
    return sorted(need, key=model.outputs.labels.index)


def batched_ride_indices(factory, base, designs, road, speed, coherence, f, indices,
                         chunk: int | None = None, excitation_spectrum=None):
    """Ride indices for ``designs`` (list of parameter dicts); None when the fast path does
    not apply (then the caller evaluates design by design)."""
    if f is None or not designs:
        return None
    names = list(designs[0])
    d0 = designs[0]
    m0 = factory(**{**base, **d0})
    outs = _needed_outputs(m0, indices)
    if not outs:
        return None
    idx = m0.outputs.index(outs)
    X0 = _flat(m0, idx)
    pos0 = m0.wheel_positions
    slopes = []
    for p in names:
        v0 = d0[p]
        v1, v2 = (1.5 * v0, 2.0 * v0) if v0 != 0 else (1.0, 2.0)
        m1 = factory(**{**base, **d0, p: v1})
        m2 = factory(**{**base, **d0, p: v2})
        if m1.wheel_positions != pos0 or m2.wheel_positions != pos0 or m1.dofs != m0.dofs:
            return None
        X1, X2 = _flat(m1, idx), _flat(m2, idx)
        s = (X1 - X0) / (v1 - v0)
        scale = max(np.abs(X2).max(), np.abs(X0).max())
        if np.abs(X0 + s * (v2 - v0) - X2).max() > 1e-11 * scale:
            return None
        slopes.append(s)
    S = np.array(slopes)                                         # (P, len)
    last = designs[-1]
    m_last = factory(**{**base, **last})
    dp_last = np.array([last[p] - d0[p] for p in names])
    pred = X0 + dp_last @ S
    if m_last.wheel_positions != pos0 or \
            np.abs(pred - _flat(m_last, idx)).max() > 1e-10 * max(np.abs(pred).max(), 1.0):
        return None

    n, N = m0.n_dof, len(m0.wheels)
    p_out = len(outs)
    sizes = [n * n, n * n, n * n, n * N, n * N] + [p_out * n] * 3 + [p_out * N] * 2
    offs = np.cumsum([0, *sizes])
    f = np.asarray(f, dtype=float)
    w = _TWO_PI * f
    iw = 1j * w
    S_in = excitation_spectrum
    if S_in is None or S_in.labels != tuple(m0.wheel_names) or S_in.f.shape != f.shape \
            or np.any(S_in.f != f):
        S_in = excitation(road, f, speed, pos0, coherence=coherence)
    L = S_in._lowrank                                            # (N, nf, T)
    _, nf, T = L.shape
    Lmat = L.reshape(N, nf * T)                                  # (N, nf T)
    iw_rep = np.repeat(iw, T)                                    # matches (nf, T) flattening
    L2 = np.vstack([Lmat, iw_rep * Lmat])                        # [L; i w L]
    if chunk is None:  # keep the chunk's working set (~8 MB) in cache
        chunk = int(max(4, min(64, 8e6 // (16 * (2 * n + 2 * N) * nf * T))))
    seat = "seat.accel" if "seat.accel" in outs else "body.accel"
    wk2 = np.abs(weighting("Wk", f)) ** 2
    # trapezoid weights on f, repeated over (t, re/im) to match the float view of Y
    wf = np.zeros(nf)
    wf[1:] += np.diff(f) / 2
    wf[:-1] += np.diff(f) / 2
    wtrap = np.repeat(wf, 2 * T)
    wk2rep = np.repeat(wk2, 2 * T)
    Fg_template = None
    Z = None
    results = []
    for start in range(0, len(designs), chunk):
        block = designs[start:start + chunk]
        B = len(block)
        dP = np.array([[d[p] - d0[p] for p in names] for d in block])
        X = X0[None] + dP @ S                                    # (B, len)
        M, C, K = (X[:, offs[i]:offs[i + 1]].reshape(B, n, n) for i in range(3))
        Kf, Cf = (X[:, offs[i]:offs[i + 1]].reshape(B, n, N) for i in (3, 4))
        Dq, Dv, Da = (X[:, offs[i]:offs[i + 1]].reshape(B, p_out, n) for i in (5, 6, 7))
        Ex, Ev = (X[:, offs[i]:offs[i + 1]].reshape(B, p_out, N) for i in (8, 9))
        Minv = np.linalg.inv(M)
        A = np.zeros((B, 2 * n, 2 * n))
        A[:, :n, n:] = np.eye(n)
        A[:, n:, :n] = -Minv @ K
        A[:, n:, n:] = -Minv @ C
        lam, V = np.linalg.eig(A)
        Vinv = np.linalg.inv(V)
        # condition number of the eigenvectors (Frobenius norms: cheap, an upper bound / n)
        cond = np.linalg.norm(V, axis=(1, 2)) * np.linalg.norm(Vinv, axis=(1, 2))
        if np.any(cond > 1e8):
            return None
        W = Vinv[:, :, n:] @ Minv                                # (B, 2n, n)
        P, R = W @ Kf, W @ Cf                                    # (B, 2n, N)
        Vt = V[:, :n, :]
        Cq, Cv, Ca = Dq @ Vt, Dv @ Vt, Da @ Vt                  # (B, p, 2n)
        Lam = lam[:, None, :]
        Ceff = Cq + Cv * Lam + Ca * Lam ** 2
        CvL = Cv + Ca * Lam
        D0 = CvL @ P + Ex
        D1 = CvL @ R + Ca @ P + Ev    # (D2 = Ca R vanishes: top right block of V V^-1 = I)
        # u = (P + i w R) L as one matrix product with the stacked [L; i w L]
        u = (np.concatenate([P, R], axis=2).reshape(B * 2 * n, 2 * N) @ L2)
        u = u.reshape(B, 2 * n, nf, T)
        # q = u / (i w - lam), the reciprocal 1/(a + i b) formed in real arithmetic
        a = -lam.real[:, :, None]                                 # constant along f
        b = lam.imag[:, :, None] - w[None, None, :]               # -(w - Im lam)
        den = b * b
        den += a * a
        np.reciprocal(den, out=den)
        rec = np.empty((B, 2 * n, nf), complex)
        np.multiply(a, den, out=rec.real)
        np.multiply(b, den, out=rec.imag)
        # Y = [C_eff | D0 D1] @ [q ; L ; i w L] as one batched product
        if Z is None:  # one buffer for all chunks, the shared rows written once
            Z = np.empty((min(chunk, len(designs)), 2 * n + 2 * N, nf * T), complex)
            Z[:, 2 * n:] = L2
        Zb = Z[:B]
        # q = u / (i w - lam), written straight into the buffer
        np.multiply(u, rec[..., None], out=Zb[:, :2 * n].reshape(B, 2 * n, nf, T))
        Y = np.concatenate([Ceff, D0, D1], axis=2) @ Zb
        # variances = trapezoid weights . sum_t |Y_t|², as one contraction over (f, t, re/im)
        Yf = Y.view(np.float64).reshape(B, p_out, nf * 2 * T)
        var = np.einsum("bpk,bpk,k->bp", Yf, Yf, wtrap)          # (B, p)
        j_seat = outs.index(seat)
        Ys = Yf[:, j_seat]
        aw2 = np.einsum("bk,bk,k->b", Ys, Ys, wtrap * wk2rep)
        # statics: K q_s = -g m on the heave coordinates (mass on the z dofs)
        if Fg_template is None:
            Fg_template = np.array([1.0 if d.endswith(".z") else 0.0 for d in m0.dofs])
        Fg = -G_ACCEL * np.einsum("bii,i->bi", M, Fg_template)
        qs = np.linalg.solve(K, Fg[:, :, None])[:, :, 0]
        P0 = -np.einsum("bnj,bn->bj", Kf, qs)                   # (B, N)
        aw = np.sqrt(aw2)
        # every per-design index of the chunk at once, then plain-Python dicts
        rms_all = np.sqrt(np.maximum(var, 0.0))                         # (B, p)
        wheels = [wn for wn in m0.wheel_names if f"tire.{wn}.force" in outs]
        jw = [m0.wheel_names.index(wn) for wn in wheels]
        force_all = rms_all[:, [outs.index(f"tire.{wn}.force") for wn in wheels]]
        dlc_all = force_all / P0[:, jw]
        lift_all = liftoff_probability(dlc_all) if dlc_all.size else dlc_all
        dmg_all = damage_factor(dlc_all) if dlc_all.size else dlc_all
        stroke_idx = [(o.split(".", 1)[1] if "." in o else o, i) for i, o in enumerate(outs)
                      if o.startswith("stroke")]
        pick = {lab: (outs.index(lab) if lab in outs else None)
                for lab in ("body.accel", "body.pitch_accel", "body.roll_accel", "seat.accel")}
        rms_l, aw_l = rms_all.tolist(), aw.tolist()
        P0_l = P0.tolist()
        f_l, d_l, li_l, dm_l = (x.tolist() for x in (force_all, dlc_all, lift_all, dmg_all))
        for b in range(B):
            r = rms_l[b]
            results.append(RideIndices(
                vehicle=m0.name, road=repr(road), speed=float(speed),
                body_accel_rms=None if pick["body.accel"] is None else r[pick["body.accel"]],
                pitch_accel_rms=None if pick["body.pitch_accel"] is None
                else r[pick["body.pitch_accel"]],
                roll_accel_rms=None if pick["body.roll_accel"] is None
                else r[pick["body.roll_accel"]],
                seat_accel_rms=None if pick["seat.accel"] is None else r[pick["seat.accel"]],
                weighted_accel_rms=aw_l[b], weighted_at=seat.split(".")[0],
                comfort=comfort_reaction(aw_l[b]),
                stroke_rms={k: r[i] for k, i in stroke_idx},
                tire_force_rms=dict(zip(wheels, f_l[b], strict=True)),
                static_load=dict(zip(m0.wheel_names, P0_l[b], strict=True)),
                dlc=dict(zip(wheels, d_l[b], strict=True)),
                liftoff_probability=dict(zip(wheels, li_l[b], strict=True)),
                damage_factor=dict(zip(wheels, dm_l[b], strict=True))))
    return results
