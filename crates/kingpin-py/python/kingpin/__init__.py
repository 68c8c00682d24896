"""Kingpin from Python: the whole chain, from Magic Formula tyres, test data, fitting and tyre
characteristics to the DOE set-up, steering geometry and loads, the EPS torque, the virtual rig
and the study.

Everything is SI and ISO-W (angles in radians), as inside Kingpin and MFeval. The heavy work runs
in Rust (the same library code as the ``kingpin`` command), with the GIL released.

>>> import numpy as np, kingpin
>>> t = kingpin.Tire.from_tir("tests/fixtures/tir/simscape__MagicFormula61_Paramerters.tir")
>>> out = t.eval(Fz=4000.0, kappa=0.0, alpha=np.linspace(-0.2, 0.2, 41))
>>> out["Fy"].shape
(41,)
"""

from __future__ import annotations

import json
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _kingpin
from ._kingpin import KingpinError

__all__ = [
    "Tire", "Data", "KingpinError", "OUTPUTS", "read", "fit", "characteristics",
    "steer", "eps", "doe", "rig", "study", "columns",
]

#: The 30 output names of :meth:`Tire.eval`, in MFeval's order (the CLI's columns).
OUTPUTS: Tuple[str, ...] = tuple(_kingpin.output_names())

PathLike = Union[str, "os.PathLike[str]"]


def _f64(name: str, x: Any) -> np.ndarray:
    try:
        a = np.asarray(x, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise KingpinError(f"input {name} is not numeric: {e}") from None
    return a


class Tire:
    """A Magic Formula tyre (MF 5.2, 6.1 or 6.2) from a ``.tir`` property file."""

    def __init__(self, native: "_kingpin.Tire") -> None:
        self._t = native

    @classmethod
    def from_tir(cls, path: PathLike) -> "Tire":
        """Read a property file (any of Kingpin's ``.tir`` dialects; units converted to SI)."""
        return cls(_kingpin.Tire.from_tir(os.fspath(path)))

    @classmethod
    def from_tir_str(cls, text: str) -> "Tire":
        """Parse a property file's text."""
        return cls(_kingpin.Tire.from_tir_str(text))

    @property
    def version(self) -> str:
        """"MF 5.2", "MF 6.1" or "MF 6.2"."""
        return self._t.version

    @property
    def name(self) -> str:
        return self._t.name

    def param(self, key: str) -> float:
        """A coefficient by key (SI), e.g. ``"FNOMIN"``."""
        return self._t.param(key)

    def eval(
        self,
        Fz: Any,
        kappa: Any,
        alpha: Any,
        gamma: Any = 0.0,
        phit: Any = 0.0,
        Vx: Any = None,
        P: Any = None,
        mode: Optional[int] = None,
        pure: bool = False,
    ) -> Dict[str, np.ndarray]:
        """Evaluate at operating points given as numbers or arrays of any shape.

        The inputs broadcast against each other (numpy rules); any real dtype and any strides
        are accepted. ``Vx=None`` takes the file's LONGVL, ``P=None`` its nominal pressure.
        ``mode`` is MFeval's useMode (e.g. 111, 121, 211; None: limits on, no alpha*, combined
        slip, no turn slip, as the CLI); ``pure=True`` leaves out the combined-slip weighting.
        Returns a dict of the 30 outputs (:data:`OUTPUTS`), each of the broadcast shape.
        """
        ins = [
            _f64("Fz", Fz),
            _f64("kappa", kappa),
            _f64("alpha", alpha),
            _f64("gamma", gamma),
            _f64("phit", phit),
            _f64("Vx", self._t.param("LONGVL") if Vx is None else Vx),
            _f64("P", 0.0 if P is None else P),
        ]
        try:
            b = np.broadcast_arrays(*ins)
        except ValueError as e:
            raise KingpinError(f"inputs do not broadcast: {e}") from None
        shape = b[0].shape
        flat = [np.ascontiguousarray(x).reshape(-1) for x in b]
        out = self._t.eval_flat(*flat, use_mode=mode, pure=pure)
        return {k: out[k].reshape(shape) for k in OUTPUTS}

    def to_tir(self, path: Optional[PathLike] = None) -> Optional[str]:
        """The property file (MF 6.1/6.2 layout, SI units): its text, or written to ``path``
        (atomically) when given."""
        return self._t.to_tir(None if path is None else os.fspath(path))

    def check(self) -> Tuple[bool, List[Tuple[str, str]]]:
        """``kingpin tir check``: (usable, [(severity, message), ...])."""
        return self._t.check()

    def characteristics(self, **kwargs: Any) -> Dict[str, Any]:
        """See :func:`characteristics`."""
        return characteristics(self, **kwargs)

    def __repr__(self) -> str:
        return repr(self._t)


@dataclass
class Data:
    """A test run: channels in SI and ISO-W as numpy arrays, their units and signals, the
    file's metadata and the segments (sweeps, warm-ups) Kingpin finds."""

    path: str
    channels: Dict[str, np.ndarray]
    units: Dict[str, str]
    signals: Dict[str, str]
    meta: Dict[str, Any]
    segments: List[Dict[str, Any]] = field(default_factory=list)
    levels: Dict[str, Any] = field(default_factory=dict)
    convention: Optional[str] = None
    only: List[str] = field(default_factory=list)
    exclude: List[str] = field(default_factory=list)
    notes: List[str] = field(default_factory=list)

    def select(
        self,
        loads_n: Optional[Sequence[float]] = None,
        pressures_kpa: Optional[Sequence[float]] = None,
        inclinations_deg: Optional[Sequence[float]] = None,
        speeds_kph: Optional[Sequence[float]] = None,
        sweeps: Optional[Sequence[Union[int, str]]] = None,
        exclude: Optional[Dict[str, Sequence[Union[float, int, str]]]] = None,
    ) -> "Data":
        """The same run with only the sweeps at these conditions (each value matches its level
        within 5 % or 50 N, 3 kPa, 0.3 deg, 2 km/h; ``sweeps`` are numbers as ``kingpin inspect``
        gives them, from 1, or ranges "3-7"), less those ``exclude`` names (a dict with the same
        keys). A sweep must match every key given; selections chain. :func:`fit` of the result
        fits the selection, as ``kingpin fit --only ... --exclude ...``; its ``segments`` mark
        the sweeps left out ``"excluded"``. A value no sweep is at raises, naming the levels."""
        def specs(d: Dict[str, Any]) -> List[str]:
            keys = {"loads_n": "load-n", "pressures_kpa": "pressure-kpa", "inclinations_deg": "ia-deg", "speeds_kph": "speed-kph", "sweeps": "sweep"}
            out = []
            for k, v in d.items():
                if v is None:
                    continue
                if k not in keys:
                    raise KingpinError(f"select: unknown key {k!r} ({', '.join(keys)})")
                vals = [v] if isinstance(v, (int, float, str)) else list(v)
                out.append(f"{keys[k]}={','.join(str(x) for x in vals)}")
            return out

        only = self.only + specs(
            dict(loads_n=loads_n, pressures_kpa=pressures_kpa, inclinations_deg=inclinations_deg, speeds_kph=speeds_kph, sweeps=sweeps)
        )
        excl = self.exclude + specs(dict(exclude or {}))
        seg, notes = _kingpin.select_run(self.path, self.convention, json.dumps({"only": only, "exclude": excl}))
        s = json.loads(seg)
        return Data(
            path=self.path,
            channels=self.channels,
            units=self.units,
            signals=self.signals,
            meta=self.meta,
            segments=s.get("segments", []),
            levels=s.get("levels", {}),
            convention=self.convention,
            only=only,
            exclude=excl,
            notes=list(notes),
        )

    def signal(self, name: str) -> np.ndarray:
        """A channel by its signal (``"Fy"``, ``"SlipAngle"``, ... as in :attr:`signals`)."""
        for ch, s in self.signals.items():
            if s.lower() == name.lower():
                return self.channels[ch]
        raise KingpinError(f"{self.path}: no {name} channel (signals: {', '.join(sorted(set(self.signals.values())))})")

    def __len__(self) -> int:
        return int(self.meta.get("samples", 0))


def read(path: PathLike, convention: Optional[str] = None) -> Data:
    """Read TTC ``.dat``/``.mat`` (v5, v7, v7.3), TYDEX ``.tdx`` or CSV test data.

    ``convention`` overrides the file's sign convention ("sae", "iso-w", "adapted-iso"; default:
    SAE for TTC files, ISO-W otherwise). Channels come back converted to SI and ISO-W.
    """
    p = os.fspath(path)
    channels, units, signals, meta, seg = _kingpin.read_run(p, convention)
    s = json.loads(seg)
    return Data(
        path=p,
        channels=dict(channels),
        units=dict(units),
        signals=dict(signals),
        meta=json.loads(meta),
        segments=s.get("segments", []),
        levels=s.get("levels", {}),
        convention=convention,
    )


def fit(
    data: Union[PathLike, Data, Sequence[Union[PathLike, Data]]],
    model: str = "mf61",
    stages: Optional[Sequence[str]] = None,
    template: Optional[Tire] = None,
    unloaded_radius: Optional[float] = None,
    nominal_load: Optional[float] = None,
    nominal_pressure: Optional[float] = None,
    holdout: Optional[int] = None,
    seed: int = 0,
    starts: Optional[int] = None,
    include_warmup: bool = False,
) -> Tuple[Tire, Dict[str, Any]]:
    """The staged Magic Formula fit of ``kingpin fit``: returns the tyre and the fit report
    (stages with their quality, standard errors and correlations, per-condition quality).

    ``data`` is a file, a :class:`Data` from :func:`read` (its file is fitted in the convention
    it was read in, and only the sweeps :meth:`Data.select` kept), or a list of them (one
    convention, and a selection on one of them at most). ``model`` is "mf61", "mf62" or
    "mf52"; ``stages`` a subset of fy0, mz0, mx, fx0, my, fx, fy, mz (default: all the data
    supports). The same inputs and seed give the same tyre.
    """
    items = data if isinstance(data, (list, tuple)) else [data]
    paths = [d.path if isinstance(d, Data) else os.fspath(d) for d in items]
    datas = [d for d in items if isinstance(d, Data)]
    conventions = {d.convention for d in datas}
    if len(conventions) > 1:
        raise KingpinError(f"fit: the data were read in different conventions ({', '.join(sorted(map(str, conventions)))}); read them alike")
    convention = conventions.pop() if conventions else None
    only: List[str] = []
    exclude: List[str] = []
    selected = [(i, d) for i, d in enumerate(items) if isinstance(d, Data) and (d.only or d.exclude)]
    if len(selected) > 1:
        raise KingpinError("fit: a selection on one Data of several at most (or one file with its selection)")
    for i, d in selected:
        def pin(spec: str) -> str:
            # sweep numbers name their file when there are several
            k, v = spec.split("=", 1)
            if k == "sweep" and len(items) > 1:
                return "sweep=" + ",".join(f"{i + 1}:{x}" for x in v.split(","))
            return spec
        if len(items) > 1 and any(not s.startswith("sweep=") for s in d.only + d.exclude):
            raise KingpinError("fit: with several files a selection by condition applies to all: select sweeps by number, or fit the files apart")
        only = [pin(s) for s in d.only]
        exclude = [pin(s) for s in d.exclude]
    job = _options(
        model=model,
        stages=list(stages or []),
        unloaded_radius=unloaded_radius,
        nominal_load=nominal_load,
        nominal_pressure=nominal_pressure,
        holdout=holdout,
        seed=seed,
        starts=starts,
        include_warmup=include_warmup,
        only=only or None,
        exclude=exclude or None,
    )
    tire, report = _kingpin.fit_files(paths, job, None if template is None else template._t, convention)
    return Tire(tire), json.loads(report)


def characteristics(
    tire: Tire,
    loads: Optional[Sequence[float]] = None,
    pressure: float = 0.0,
    inclination: float = 0.0,
    speed: Optional[float] = None,
    alpha_max: Optional[float] = None,
    kappa_max: Optional[float] = None,
    points: Optional[int] = None,
) -> Dict[str, Any]:
    """Tyre characteristics as ``kingpin analyze`` computes them: per load, peak Fy and its slip
    angle, cornering stiffness (zero-slip and instantaneous) and its coefficient, friction,
    aligning moment and pneumatic trail, camber stiffness, energy under the curve.

    ``loads`` [N] default to 0.25-1.5 x FNOMIN; ``pressure`` [Pa] 0 for the nominal one;
    ``inclination`` [rad]; ``speed`` [m/s] default LONGVL; ``alpha_max`` [rad], ``kappa_max``.
    """
    text = tire._t.characteristics_json(
        loads=None if loads is None else [float(x) for x in loads],
        pressure=float(pressure),
        inclination=float(inclination),
        speed=speed,
        alpha_max=alpha_max,
        kappa_max=kappa_max,
        points=points,
    )
    return json.loads(text)


def _options(**kwargs: Any) -> str:
    """The options as the JSON object the library reads (None: the default)."""
    return json.dumps({k: v for k, v in kwargs.items() if v is not None})


def _arrays(x: Any) -> Any:
    """JSON values with every list of numbers (or of such lists) as a float64 array, and every
    list of objects with numeric fields also as columns under the same key + "_columns"."""
    if isinstance(x, dict):
        return {k: _arrays(v) for k, v in x.items()}
    if isinstance(x, list):
        if x and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in x):
            return np.asarray(x, dtype=np.float64)
        # a column with gaps (NaN is null in JSON): NaN again
        if x and all(v is None or (isinstance(v, (int, float)) and not isinstance(v, bool)) for v in x) and any(v is not None for v in x):
            return np.asarray([np.nan if v is None else v for v in x], dtype=np.float64)
        if x and all(isinstance(v, list) and v and all(isinstance(e, (int, float)) and not isinstance(e, bool) for e in v) for v in x):
            try:
                return np.asarray(x, dtype=np.float64)
            except ValueError:
                pass
        return [_arrays(v) for v in x]
    return x


def columns(rows: Sequence[Dict[str, Any]]) -> Dict[str, np.ndarray]:
    """A list of records (e.g. ``eps(...)["map"]``) as one float64 array per numeric field; a
    field holding a pair or triple (left/right, by source) gives one array per element, named
    ``field_0``, ``field_1``, ..."""
    out: Dict[str, List[float]] = {}
    for r in rows:
        for k, v in r.items():
            if isinstance(v, (int, float)) and not isinstance(v, bool):
                out.setdefault(k, []).append(float(v))
            elif isinstance(v, (list, tuple, np.ndarray)) and len(v) and all(isinstance(e, (int, float, np.floating)) for e in v):
                for i, e in enumerate(v):
                    out.setdefault(f"{k}_{i}", []).append(float(e))
    return {k: np.asarray(v, dtype=np.float64) for k, v in out.items() if len(v) == len(rows)}


def steer(vehicle: PathLike, **options: Any) -> Dict[str, Any]:
    """The analyses of ``kingpin steer VEHICLE --json``: static kingpin geometry, bump and roll
    steer, Ackermann, load transfer, peak lateral acceleration, the toe the tyres ask for; with
    ``loads=True`` the torque chain and parking. ``options`` are the CLI's flags with
    underscores (``transfer="milliken"``, ``ay_g=1.2``, ``optimise="steering-arm"``,
    ``speed_kph=40``, ...). Lists of numbers come back as float64 arrays; ``["tables"]`` holds
    the sweeps as named columns in the text's units (``tables["bump"]["toe_in_deg"]``,
    ``tables["ackermann"]["inner_deg"]``, ``tables["toe"]["need_deg"]``, ...), the rest is SI."""
    return _arrays(json.loads(_kingpin.steer(os.fspath(vehicle), _options(**options))))


def eps(vehicle: PathLike, **options: Any) -> Dict[str, Any]:
    """The EPS resistant torque of ``kingpin eps VEHICLE --json`` by source, with the boost
    curve, the motor and parking. ``options`` as the CLI's flags (``speeds_kph=[10, 50]``,
    ``steer_max_deg=90``, ``model="tyre"``, ...). ``["tables"]["map"]`` holds the map as named
    columns in the text's units (``steering_wheel_deg``, ``rack_n``, ``wheel_nm``, ...);
    :func:`columns` turns ``["map"]`` (SI) into arrays too."""
    return _arrays(json.loads(_kingpin.eps(os.fspath(vehicle), _options(**options))))


def lap(car: PathLike, track: Union[PathLike, str], **options: Any) -> Dict[str, Any]:
    """``kingpin lap CAR TRACK --json``: a quasi-steady-state lap of a point-mass car; ``track``
    is ``"skidpad"``, ``"acceleration"``, a segments ``.toml`` or a distance/curvature file.
    ``options``: ``step_m``, ``start_kph``, ``open``. The traces (``distance_m``, ``speed_m_s``,
    ``ax_m_s2``, ``ay_m_s2``, ``elapsed_s``) come back as float64 arrays."""
    return _arrays(json.loads(_kingpin.lap(os.fspath(car), os.fspath(track), _options(**options))))


def gg(car: PathLike, **options: Any) -> Dict[str, Any]:
    """``kingpin gg CAR --json``: the g-g-V envelope, a slice per speed (``speeds_kph``,
    ``points``) with ``ay``, ``ax_drive`` and ``ax_brake`` as float64 arrays [m/s^2]."""
    return _arrays(json.loads(_kingpin.gg(os.fspath(car), _options(**options))))


def ymd(vehicle: PathLike, **options: Any) -> Dict[str, Any]:
    """``kingpin ymd VEHICLE --json``: the yaw-moment diagram (``speed_kph``, ``steer_max_deg``,
    ``beta_max_deg``, ``grid``). ``["diagram"]["points"]`` is the grid of points (a row a
    constant steer); ``ymd_arrays`` turns it into float64 arrays."""
    return _arrays(json.loads(_kingpin.ymd(os.fspath(vehicle), _options(**options))))


def ymd_arrays(diagram: Dict[str, Any]) -> Dict[str, np.ndarray]:
    """The diagram's grid as 2-D float64 arrays ``steer``, ``beta``, ``ay``, ``yaw_moment``,
    ``cn`` (row i: ``steers[i]``; column j: ``betas[j]``), SI."""
    rows = diagram["points"]
    return {k: np.asarray([[p[k] for p in row] for row in rows], dtype=np.float64) for k in ("steer", "beta", "ay", "yaw_moment", "cn")}


def doe(study: PathLike, allow_defaults: bool = False) -> Dict[str, Any]:
    """``kingpin doe STUDY --json``: the runs, a quadratic response surface per response and the
    objective's optimum."""
    return _arrays(json.loads(_kingpin.doe(os.fspath(study), allow_defaults)))


def rig(tyre: PathLike, test: str, output: Optional[PathLike] = None, **options: Any) -> Dict[str, Any]:
    """``kingpin rig TYRE --test TEST --json`` on a physical tyre: footprint, stiffness,
    cornering, modal, or protocol (a virtual run written to ``output``). ``options``:
    ``loads_kn``, ``pressures_kpa``, ``speeds_kph``."""
    out = None if output is None else os.fspath(output)
    return _arrays(json.loads(_kingpin.rig(os.fspath(tyre), _options(test=test, **options), out)))


def study(path: PathLike, report: Optional[PathLike] = None, allow_defaults: bool = False) -> Dict[str, Any]:
    """``kingpin study STUDY --json``: fit, compare and choose, DOE, steering, loads, EPS; the
    report is written into ``report`` (default: a ``report`` folder beside the study)."""
    rep = None if report is None else os.fspath(report)
    return _arrays(json.loads(_kingpin.study(os.fspath(path), rep, allow_defaults)))
