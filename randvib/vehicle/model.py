"""VehicleModel: the assembled linear vehicle (M, C, K, Kf, Cf), its wheels and named outputs.

Every output ``y`` is a linear combination of the coordinates, their derivatives and the road
inputs: ``y = Dq q + Dv q' + Da q'' + Ex xi + Ev xi'``, so that its frequency response is
``H_y = (Dq + i w Dv - w² Da) H_q + (Ex + i w Ev)`` with ``H_q`` from Sun (2013) eq. 69 [sun2013].
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from .._validate import check_finite_array, check_positive_definite, check_square_symmetric
from .modes import Modes
from .outputs import OutputMap, Outputs, frozen_complex, frozen_copy

__all__ = ["Modes", "OutputMap", "Outputs", "UnstableVehicle", "VehicleModel", "Wheel",
           "unstable_reason"]


class UnstableVehicle(ValueError):
    """A vehicle model with an eigenvalue of positive real part: no stationary response to
    a stationary road exists (a sweep reports such a design as NaN, with the reason)."""


def unstable_reason(eigenvalue: complex) -> str:
    """Why a model with ``eigenvalue`` [1/s] (positive real part) has no stationary
    response, as the end of an error message.

    Examples
    --------
    >>> unstable_reason(1.0 + 19.97j)[:40]
    'unstable: the eigenvalue 1+19.97i 1/s ha'
    """
    value = f"{eigenvalue.real:.4g}{eigenvalue.imag:+.4g}i" if abs(eigenvalue.imag) > 0 \
        else f"{eigenvalue.real:.4g}"
    return (f"unstable: the eigenvalue {value} 1/s has a positive real part (negative "
            "damping in C, or K not positive semi-definite); no stationary response exists")


@dataclass(frozen=True)
class Wheel:
    """A tire contact: tag, position ``x`` (forward), ``y`` (left) [m], ``k`` [N/m],
    ``c`` [N s/m], the body it belongs to and its static load ``P0`` [N].

    Parameters
    ----------
    name : str
        Wheel tag (outputs ``tire.<name>.*``).
    x, y : float
        Contact position, forward and to the left [m].
    k : float
        Tire radial stiffness [N/m].
    c : float
        Tire damping [N s/m].
    body : str
        The body the tire acts on.
    static_load : float
        Static wheel load ``P0`` [N] (mean contact force under gravity).

    Examples
    --------
    The one wheel of a quarter car carries the whole weight ``(m_s + m_u) g``:

    >>> from randvib.vehicles import quarter_car
    >>> car = quarter_car()
    >>> w = car.wheels[0]
    >>> w.name, w.static_load, (car.parameters["ms"] + car.parameters["mu"]) * 9.80665
    ('W', 49033.25, 49033.25)
    """

    name: str
    x: float
    y: float
    k: float
    c: float
    body: str
    static_load: float


class VehicleModel:
    """A linear vehicle: ``M q'' + C q' + K q = Kf xi + Cf xi'`` with named outputs.

    Build one with :class:`~randvib.vehicle.assembly.Assembly` or a library function
    (:mod:`randvib.vehicles`), or from matrices with :meth:`from_matrices`.

    Attributes
    ----------
    dofs : tuple of str
        Coordinate names (heave [m], pitch/roll [rad]).
    M, C, K : ndarray (n, n)
        Mass [kg, kg m²], damping [N s/m ...], stiffness [N/m ...] matrices.
    Kf, Cf : ndarray (n, N)
        Road-input stiffness and damping matrices (N road inputs = tires).
    wheels : tuple of Wheel
        Tire contacts in input order.
    outputs : Outputs
        Named outputs (``vehicle.outputs.labels``).
    parameters : dict
        The parameters the model was built from (for library models).
    factory : callable or None
        The library function that built the model (``model.replace(...)`` rebuilds with it).

    Notes
    -----
    A model is immutable: its arrays are read-only and its attributes cannot be reassigned, so
    the modal forms and modes it caches can never go stale. Change a library model with
    :meth:`replace`.

    Parameters
    ----------
    name : str
        Model name.
    dofs : sequence of str
        Coordinate names.
    M, C, K : array_like (n, n)
        Symmetric mass (positive definite), damping and stiffness matrices (SI per
        coordinate: kg, N s/m, N/m; kg m², N m s/rad, N m/rad for rotations).
    Kf, Cf : array_like (n, N)
        Road-input stiffness [N/m ...] and damping [N s/m ...] matrices.
    wheels : sequence of Wheel
        Tire contacts in input order (``N`` of them).
    outputs : Outputs
        Named outputs.
    parameters : dict, optional
        The parameters the model was built from.
    description : str
        Description.
    static_displacement : array_like (n,), optional
        Static deflection under gravity [m, rad].
    factory : callable, optional
        Function rebuilding the model from ``parameters`` (see :meth:`replace`).

    Raises
    ------
    ValueError
        If a matrix is not finite, not symmetric, of the wrong shape, or ``M`` is not
        positive definite.

    Examples
    --------
    A mass on a tire at half its natural frequency ``f_n = sqrt(k/m) / 2 pi``: the undamped
    response to road height is ``1 / (1 - (f / f_n)²) = 4/3``.

    >>> import numpy as np
    >>> k, m = 160e3, 400.0
    >>> tire = Wheel("W", 0.0, 0.0, k, 0.0, "m", m * 9.80665)
    >>> car = VehicleModel.from_matrices([[m]], [[0.0]], [[k]], [[k]], [[0.0]],
    ...                                  wheels=[tire], dofs=["z"])
    >>> car.n_dof, car.wheel_names
    (1, ('W',))
    >>> fn = np.sqrt(k / m) / (2 * np.pi)
    >>> round(float(abs(car.frf([fn / 2], ["z.disp"]).H[0, 0, 0])), 12)
    1.333333333333
    """

    # set once in __init__ via object.__setattr__ (the class forbids reassignment)
    name: str
    dofs: tuple[str, ...]
    M: np.ndarray
    C: np.ndarray
    K: np.ndarray
    Kf: np.ndarray
    Cf: np.ndarray
    wheels: tuple[Wheel, ...]
    outputs: Outputs
    description: str
    static_displacement: np.ndarray | None
    factory: Callable[..., VehicleModel] | None
    _parameters: dict[str, Any]
    _cache: dict[tuple, Any]

    def __init__(self, *, name: str, dofs, M, C, K, Kf, Cf, wheels, outputs, parameters=None,
                 description: str = "", static_displacement=None, factory=None):
        set_ = object.__setattr__
        set_(self, "name", str(name))
        set_(self, "dofs", tuple(str(d) for d in dofs))
        n = len(self.dofs)
        for nm, mat in (("M", M), ("C", C), ("K", K)):
            arr = frozen_copy(check_square_symmetric(nm, mat))
            if arr.shape != (n, n):
                raise ValueError(f"{nm}: expected shape ({n}, {n}), got {arr.shape}")
            set_(self, nm, arr)
        check_positive_definite("M", self.M, "every coordinate needs inertia")
        set_(self, "wheels", tuple(wheels))
        N = len(self.wheels)
        for nm, mat in (("Kf", Kf), ("Cf", Cf)):
            arr = frozen_copy(check_finite_array(nm, mat, ndim=2))
            if arr.shape != (n, N):
                raise ValueError(f"{nm}: expected shape ({n}, {N}), got {arr.shape}")
            set_(self, nm, arr)
        set_(self, "outputs", outputs)
        set_(self, "_parameters", dict(parameters or {}))
        set_(self, "description", str(description))
        set_(self, "static_displacement", None if static_displacement is None
             else frozen_copy(np.asarray(static_displacement, dtype=float)))
        set_(self, "factory", factory)
        set_(self, "_cache", {})

    def __setattr__(self, name, value):
        raise AttributeError(f"{name}: a VehicleModel is immutable; build a changed copy with "
                             "model.replace(...) (library models) or a new Assembly")

    def __delattr__(self, name):
        raise AttributeError(f"{name}: a VehicleModel is immutable")

    @property
    def parameters(self) -> dict:
        """The parameters the model was built from (a copy; library models)."""
        return dict(self._parameters)

    def replace(self, **changes) -> VehicleModel:
        """A new model built by the same factory with some parameters changed.

        Only models that record their factory (the library models of
        :mod:`randvib.vehicles`) can be rebuilt this way; the original is left unchanged.

        Parameters
        ----------
        **changes
            Factory keyword arguments to change, in the factory's units (SI).

        Returns
        -------
        VehicleModel

        Raises
        ------
        TypeError
            If the model has no factory or a name is not one of its parameters.

        Examples
        --------
        >>> from randvib.vehicles import quarter_car
        >>> car = quarter_car()
        >>> stiffer = car.replace(ks=2.0 * car.parameters["ks"])
        >>> stiffer.parameters["ks"], car.parameters["ks"]
        (2000000.0, 1000000.0)
        """
        if self.factory is None:
            raise TypeError(f"replace: {self.name!r} was not built by a factory; change the "
                            "Assembly (or matrices) and build a new model")
        unknown = sorted(set(changes) - set(self._parameters))
        if unknown:
            raise TypeError(f"replace: {unknown} are not parameters of {self.name!r}; "
                            f"parameters are {sorted(self._parameters)}")
        return self.factory(**{**self._parameters, **changes})

    # ------------------------------------------------------------------ basics
    def __repr__(self) -> str:
        return (f"VehicleModel({self.name!r}: {len(self.dofs)} DOF, wheels "
                f"{[w.name for w in self.wheels]}, {len(self.outputs)} outputs)")

    @property
    def n_dof(self) -> int:
        """Number of coordinates."""
        return len(self.dofs)

    @property
    def wheel_names(self) -> tuple[str, ...]:
        """Wheel tags in input order."""
        return tuple(w.name for w in self.wheels)

    @property
    def static_loads(self) -> dict[str, float]:
        """Static wheel loads P0 [N] (mean contact forces, Sun 2013, eq. 80 [sun2013])."""
        return {w.name: w.static_load for w in self.wheels}

    @property
    def wheel_positions(self) -> list[tuple[str, float, float]]:
        """``(name, x, y)`` of every wheel [m], the layout the road excitation needs."""
        return [(w.name, w.x, w.y) for w in self.wheels]

    # ------------------------------------------------------------------ frequency response
    def frf(self, f, outputs: Sequence[str] | None = None, *, method: str = "auto"):
        """Frequency response from road heights to outputs, batched over frequency.

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].
        outputs : sequence of str, optional
            Output names (default: all).
        method : {"auto", "reference", "modal"}
            Solver (see :meth:`coordinate_frf`); they agree to round-off.

        Returns
        -------
        FRF
            ``H`` of shape (nf, p, N): output unit per metre of road height.

        Examples
        --------
        The quarter car's body follows a static lift of the road (``H = 1`` at 0 Hz):

        >>> from randvib.vehicles import quarter_car
        >>> H = quarter_car().frf([0.0, 2.0], ["body.disp"]).H
        >>> round(float(abs(H[0, 0, 0])), 12), H.shape
        (1.0, (2, 1, 1))
        """
        from .frf import frf  # local import keeps model.py free of the solver

        return frf(self, f, outputs=outputs, method=method)

    def coordinate_frf(self, f, *, method: str = "auto") -> np.ndarray:
        """``H_q = [K - w² M + i w C]^-1 [Kf + i w Cf]`` (Sun 2013, eq. 69 [sun2013]), shape
        (nf, n, N).

        Parameters
        ----------
        f : array_like
            Frequencies [Hz].
        method : {"auto", "reference", "modal"}
            ``"reference"`` (stacked LAPACK solves), ``"modal"`` (real modal form) or
            ``"auto"`` (modal unless ill-conditioned); they agree to round-off.

        Returns
        -------
        numpy.ndarray
            ``H_q``, complex, shape (nf, n, N): coordinate per metre of road height
            [m/m, rad/m].

        Examples
        --------
        Undamped mass on a tire: ``H_q = k / (k - omega² m)``, 4/3 at ``f_n / 2``.

        >>> import numpy as np
        >>> k, m = 160e3, 400.0                                  # [N/m], [kg]
        >>> tire = Wheel("W", 0.0, 0.0, k, 0.0, "m", m * 9.80665)
        >>> car = VehicleModel.from_matrices([[m]], [[0.0]], [[k]], [[k]], [[0.0]],
        ...                                  wheels=[tire], dofs=["z"])
        >>> fn = np.sqrt(k / m) / (2 * np.pi)
        >>> [round(float(abs(car.coordinate_frf([fn / 2], method=mth)[0, 0, 0])), 12)
        ...  for mth in ("reference", "modal")]
        [1.333333333333, 1.333333333333]
        """
        from .frf import coordinate_frf

        return coordinate_frf(self, f, method=method)

    # ------------------------------------------------------------------ modes
    def state_matrix(self) -> np.ndarray:
        """First-order system matrix ``A = [[0, I], [-M^-1 K, -M^-1 C]]`` (2n, 2n).

        Returns
        -------
        numpy.ndarray
            ``A`` [1/s, 1/s²], shape (2n, 2n), for the state ``[q, q']``.

        Examples
        --------
        Undamped: the eigenvalues are ``± i omega_n``.

        >>> import numpy as np
        >>> k, m = 160e3, 400.0                                  # [N/m], [kg]
        >>> tire = Wheel("W", 0.0, 0.0, k, 0.0, "m", m * 9.80665)
        >>> car = VehicleModel.from_matrices([[m]], [[0.0]], [[k]], [[k]], [[0.0]],
        ...                                  wheels=[tire], dofs=["z"])
        >>> lam = np.linalg.eigvals(car.state_matrix())
        >>> fn = float(np.sqrt(k / m) / (2 * np.pi))             # [Hz]
        >>> np.round(np.abs(lam) / (2 * np.pi), 4).tolist(), round(fn, 4)
        ([3.1831, 3.1831], 3.1831)
        """
        n = self.n_dof
        Minv = np.linalg.inv(self.M)
        return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ self.K, -Minv @ self.C]])

    def _cached(self, key, compute):
        """``compute()`` once per model (models are immutable, so caches cannot go stale)."""
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

    def real_modal_form(self, outputs: Sequence[str] | None = None, *,
                        coordinates: bool = False):
        """The real block-diagonal modal form (:mod:`randvib.vehicle.realmodal`) of the named
        outputs (default all; ``coordinates=True``: of the coordinates), cached; ``None``
        when the eigenvectors are ill-conditioned (near-defective damping).

        Parameters
        ----------
        outputs : sequence of str, optional
            Output names (default: all).
        coordinates : bool
            The form of the coordinates instead of the outputs.

        Returns
        -------
        RealModalMaps or None
            The modal form with a leading batch axis of length 1 (read-only arrays).

        Examples
        --------
        Its 2x2 blocks carry the damped modes:

        >>> import numpy as np
        >>> from randvib.vehicles import quarter_car
        >>> car = quarter_car()
        >>> fn, zeta = car.real_modal_form(coordinates=True).modal_parameters()
        >>> bool(np.allclose(np.sort(fn[0]), car.modes().frequency_hz))
        True
        """
        from .realmodal import real_modal_maps

        n, N = self.n_dof, len(self.wheels)
        key: tuple
        maps: tuple[np.ndarray, ...]
        if coordinates:
            key = ("coordinates",)
            maps = (np.eye(n), np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, N)),
                    np.zeros((n, N)))
        else:
            idx = list(self.outputs.index(outputs))
            key = ("outputs", tuple(idx))
            o = self.outputs
            maps = tuple(m[idx] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev))
        mats = (self.M, self.C, self.K, self.Kf, self.Cf, *maps)

        def compute():
            form = real_modal_maps(*(m[None] for m in mats))
            return None if form is None else type(form)(
                **{k: frozen_copy(v) for k, v in vars(form).items()})

        return self._cached(key, compute)

    def check_stable(self, outputs: Sequence[str] | None = None) -> None:
        """Raise unless the model is stable: a stationary response to a stationary road
        exists only when no eigenvalue of :meth:`state_matrix` has a positive real part.

        An undamped mode or a rigid-body mode (real part zero, to round-off: below ``1e-9``
        of the largest eigenvalue's magnitude) passes; its infinite variances are reported
        by the analysis. Uses the blocks ``det_k(s) = s² + c1 s + c0`` of the real modal
        form of ``outputs`` (the same for any outputs; cached, so an analysis of those
        outputs pays no eigen-decomposition of its own), else the eigenvalues.

        Parameters
        ----------
        outputs : sequence of str, optional
            The outputs whose real modal form to read the blocks from (default: all).

        Raises
        ------
        ValueError
            Naming the model and the eigenvalue with the largest real part [1/s] (negative
            damping in ``C``, or ``K`` not positive semi-definite).

        Examples
        --------
        >>> import numpy as np
        >>> k, m = 160e3, 400.0
        >>> tire = Wheel("W", 0.0, 0.0, k, 0.0, "m", m * 9.80665)
        >>> car = VehicleModel.from_matrices([[m]], [[-800.0]], [[k]], [[k]], [[0.0]],
        ...                                  wheels=[tire], dofs=["z"])
        >>> try:
        ...     car.check_stable()
        ... except ValueError as err:
        ...     print(str(err)[:64])
        vehicle: model 'custom' is unstable: the eigenvalue 1+19.97i 1/s
        """
        from .realmodal import instability

        maps = self.real_modal_form(outputs)
        lam = maps.eigenvalues()[0] if maps is not None else \
            np.linalg.eigvals(self.state_matrix())
        unstable, worst = instability(lam)
        if unstable[0]:
            raise UnstableVehicle(f"vehicle: model {self.name!r} is "
                                  f"{unstable_reason(worst[0])}")

    def modal_parameters(self) -> tuple[np.ndarray, np.ndarray]:
        """Natural frequency [Hz] and damping ratio of every 2x2 block of the real modal form
        (``inf`` for overdamped blocks), unsorted; from :meth:`modes` when that form is
        ill-conditioned. A cheap screen for grid checks.

        Returns
        -------
        frequency_hz : numpy.ndarray
            Natural frequency ``|lambda| / 2 pi`` of each block [Hz].
        damping_ratio : numpy.ndarray
            ``-Re(lambda) / |lambda|`` of each block [-].

        Examples
        --------
        A mass on a tire with ``c = 0.2 sqrt(k m)``: ``zeta = c / (2 sqrt(k m)) = 0.1``.

        >>> import numpy as np
        >>> k, m = 160e3, 400.0
        >>> c = 0.2 * np.sqrt(k * m)
        >>> tire = Wheel("W", 0.0, 0.0, k, c, "m", m * 9.80665)
        >>> car = VehicleModel.from_matrices([[m]], [[c]], [[k]], [[k]], [[c]], wheels=[tire])
        >>> fn, zeta = car.modal_parameters()
        >>> round(float(fn[0]), 4), round(float(zeta[0]), 12)     # sqrt(k/m) / 2 pi
        (3.1831, 0.1)
        """
        maps = self.real_modal_form(coordinates=True)
        if maps is not None:
            fn, zeta = maps.modal_parameters()
            return fn[0], zeta[0]
        m = self.modes()
        return m.frequency_hz, m.damping_ratio

    def modes(self) -> Modes:
        """Damped modes from the eigenvalues of :meth:`state_matrix` (cached).

        Returns natural frequencies ``|lambda| / 2 pi`` [Hz], damping ratios
        ``-Re(lambda)/|lambda|`` and displacement shapes, sorted by frequency; overdamped
        (real) eigenvalue pairs are reported once with damping ratio 1.

        Returns
        -------
        Modes
            Frequencies [Hz], damping ratios [-], shapes and dominant coordinates.

        Examples
        --------
        >>> from randvib.vehicles import quarter_car
        >>> m = quarter_car().modes()
        >>> m.dominant, [round(float(f), 2) for f in m.frequency_hz]
        (('body.z', 'wheel.W.z'), [1.89, 11.31])
        """
        return self._cached(("modes",), self._modes)

    def _modes(self) -> Modes:
        """Damped modes from the eigenvalues of :meth:`state_matrix`.

        Returns natural frequencies ``|lambda| / 2 pi`` [Hz], damping ratios
        ``-Re(lambda)/|lambda|`` and displacement shapes, sorted by frequency; overdamped
        (real) eigenvalue pairs are reported once with damping ratio 1.
        """
        import scipy.linalg as sla

        n = self.n_dof
        lam, vec = np.linalg.eig(self.state_matrix())
        tol = 1e-9 * np.maximum(np.abs(lam), 1e-300)
        freqs, zetas, shapes = [], [], []
        for k in np.flatnonzero(lam.imag > tol):          # one per complex-conjugate pair
            wn = abs(lam[k])
            freqs.append(wn / (2 * np.pi))
            zetas.append(-lam[k].real / wn)
            shapes.append(vec[:n, k])
        real = np.flatnonzero(np.abs(lam.imag) <= tol)    # overdamped: pair the real roots
        real = real[np.argsort(np.abs(lam[real]))]
        for a, b in zip(real[0::2], real[1::2], strict=False):
            wn = np.sqrt(abs(lam[a].real * lam[b].real))
            freqs.append(wn / (2 * np.pi))
            # (a free coordinate's pair at 0: no oscillation, as for over-damped blocks)
            zetas.append(-(lam[a].real + lam[b].real) / (2 * wn) if wn > 0 else np.inf)
            shapes.append(vec[:n, a])
        shapes = [v / v[np.argmax(np.abs(v))] for v in shapes]
        order = np.argsort(freqs)
        shapes_arr = np.array(shapes).T[:, order]
        undamped = np.sqrt(np.abs(sla.eigh(self.K, self.M, eigvals_only=True))) / (2 * np.pi)
        energy = np.abs(shapes_arr) ** 2 * np.diag(self.M)[:, None]
        dominant = tuple(self.dofs[i] for i in np.argmax(energy, axis=0))
        frequency, damping, shapes_frozen, undamped_frozen = (
            frozen_copy(a) if a.dtype.kind == "f" else frozen_complex(a)
            for a in (np.array(freqs)[order], np.array(zetas)[order], shapes_arr,
                      np.sort(undamped)))
        return Modes(frequency, damping, shapes_frozen, undamped_frozen, self.dofs, dominant)

    # ------------------------------------------------------------------ interop
    def to_statespace(self, outputs: Sequence[str] | None = None):
        """python-control ``StateSpace`` driven by the road *velocities* ``xi'`` [m/s].

        States ``[xi, q, q']``: the road heights are integrated inside the model, so that every
        output — including tire forces and accelerations, which feed the road velocity through
        the tire damping — is proper. The FRF from road heights therefore is
        ``H(w) = i w H_ss(i w)``; with the ``w = 2`` ISO road the input ``xi'`` is white noise.

        Parameters
        ----------
        outputs : sequence of str, optional
            Output names (default: all); signal names have ``.`` replaced by ``_``.

        Returns
        -------
        control.StateSpace
            ``N + 2n`` states, ``N`` inputs ``road_vel_<wheel>`` [m/s], the outputs in their
            units.

        Examples
        --------
        ``i omega H_ss(i omega)`` is the FRF from road height:

        >>> import numpy as np
        >>> from randvib.vehicles import quarter_car
        >>> car = quarter_car()
        >>> w = 2 * np.pi * 2.0
        >>> H_ss = car.to_statespace(["body.accel"])(1j * w)
        >>> bool(np.isclose(1j * w * H_ss, car.frf([2.0], ["body.accel"]).H[0, 0, 0]))
        True
        """
        import control

        n, N = self.n_dof, len(self.wheels)
        Minv = np.linalg.inv(self.M)
        idx = self.outputs.index(outputs)
        o = self.outputs
        A = np.zeros((N + 2 * n, N + 2 * n))
        B = np.zeros((N + 2 * n, N))
        B[:N] = np.eye(N)
        A[N:N + n, N + n:] = np.eye(n)
        A[N + n:, :N] = Minv @ self.Kf
        A[N + n:, N:N + n] = -Minv @ self.K
        A[N + n:, N + n:] = -Minv @ self.C
        B[N + n:] = Minv @ self.Cf
        Dq, Dv, Da, Ex, Ev = (m[idx] for m in (o.Dq, o.Dv, o.Da, o.Ex, o.Ev))
        Cmat = np.hstack([Ex, Dq, Dv]) + Da @ A[N + n:]
        Dmat = Ev + Da @ B[N + n:]
        # python-control signal names may not contain '.': use '_' (order = outputs asked)
        names = [o.labels[i].replace(".", "_") for i in idx]
        return control.ss(A, B, Cmat, Dmat, inputs=[f"road_vel_{w.name}" for w in self.wheels],
                          outputs=names, name=self.name.replace(" ", "_"))

    # ------------------------------------------------------------------ alternative constructor
    @classmethod
    def from_matrices(cls, M, C, K, Kf, Cf, *, wheels: Sequence[Wheel], dofs=None,
                      name: str = "custom", outputs=None) -> VehicleModel:
        """A model from user matrices; outputs default to each coordinate's disp/vel/accel
        and each tire's force (tire rows are taken as ``Kf[:, j] / k_j``).

        Parameters
        ----------
        M, C, K : array_like (n, n)
            Mass, damping and stiffness matrices (SI per coordinate).
        Kf, Cf : array_like (n, N)
            Road-input stiffness and damping matrices.
        wheels : sequence of Wheel
            Tire contacts in input order.
        dofs : sequence of str, optional
            Coordinate names (default ``q0, q1, ...``); outputs ``<dof>.disp/.vel/.accel``.
        name : str
            Model name.
        outputs : Outputs, optional
            Named outputs (default: as described above).

        Returns
        -------
        VehicleModel

        Raises
        ------
        ValueError
            If a matrix is not finite, not symmetric or of the wrong shape.

        Examples
        --------
        >>> import numpy as np
        >>> k, m = 160e3, 400.0                                  # [N/m], [kg]
        >>> tire = Wheel("W", 0.0, 0.0, k, 0.0, "m", m * 9.80665)
        >>> car = VehicleModel.from_matrices([[m]], [[0.0]], [[k]], [[k]], [[0.0]],
        ...                                  wheels=[tire], dofs=["z"])
        >>> car.outputs.labels
        ('z.disp', 'z.vel', 'z.accel', 'tire.W.force')
        """
        Mm = check_square_symmetric("M", M)
        n = Mm.shape[0]
        dofs = tuple(dofs) if dofs is not None else tuple(f"q{i}" for i in range(n))
        if outputs is None:
            om = OutputMap(n, len(wheels))
            for i, d in enumerate(dofs):
                e = np.zeros(n)
                e[i] = 1.0
                om.add_kinematic(d, e, "-")
            Kf_arr = np.asarray(Kf, dtype=float)
            for j, w in enumerate(wheels):
                J = Kf_arr[:, j] / w.k
                ex = np.zeros(len(wheels))
                ex[j] = 1.0
                om.add(f"tire.{w.name}.force", "N", f"tire {w.name} dynamic contact force",
                       Dq=-w.k * J, Dv=-w.c * J, Ex=w.k * ex, Ev=w.c * ex)
            outputs = om.freeze()
        return cls(name=name, dofs=dofs, M=Mm, C=C, K=K, Kf=Kf, Cf=Cf, wheels=wheels,
                   outputs=outputs)
