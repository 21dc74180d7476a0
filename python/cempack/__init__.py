"""cempack from Python: how cement bonds stiffen a granular pack.

The engine of cempack (Theocharis, Roux & Langlois 2020) as a library: a scenario in, a
report out, with the same names as the command line (a flag ``--cement-g`` is the keyword
``cement_g``, a key of ``cempack solve --json`` is an attribute of the report).

    import cempack
    r = cempack.solve(cempack.Scenario(state=4, alpha=0.3))
    print(r.bulk_pa, r.shear_pa)

Functions: :func:`solve`, :func:`sweep`, :func:`sensitivity`, :func:`network`,
:func:`bond_forces`, :func:`bond`, :func:`dn`, :func:`states`, :func:`catalogue`,
:func:`to_pandas`.
Units are SI (Pa, m/s, kg/m³) unless a name says otherwise; network arrays are in the
engine's units (lengths in grain radii R, stiffnesses in Ẽ_g R). A long computation runs
without the interpreter's lock and stops on Ctrl-C (KeyboardInterrupt).
"""

from __future__ import annotations

import os
from typing import Any, Dict, Iterable, Iterator, List, Optional, Sequence, Union

import numpy as np

from . import _native

__version__ = _native.__version__

__all__ = [
    "Scenario",
    "Report",
    "Record",
    "Network",
    "BondForces",
    "solve",
    "sweep",
    "sensitivity",
    "network",
    "bond_forces",
    "bond",
    "dn",
    "states",
    "catalogue",
    "to_pandas",
    "FLAGS",
    "SWEEP_PARAMS",
    "LOADS",
]

#: The scenario keywords: (keyword, kind, help line), from the engine's flag table.
FLAGS = tuple(_native.flags())
#: The names ``sweep`` and ``sensitivity`` take.
SWEEP_PARAMS = tuple(_native.sweep_params())

_CATALOGUE = tuple(_native.catalogue())
_BY_ID = {e["id"]: e for e in _CATALOGUE}


def catalogue() -> List[Dict[str, Any]]:
    """Every parameter, choice and reported quantity of the engine's catalogue.

    Each entry is a dict: ``id`` (the flag name or the report key), ``kind``
    ("parameter", "choice" or "quantity"), ``symbol``, ``unit``, ``definition``,
    ``formula``, ``reference`` (the paper's equation or section), ``validity``, ``range``
    (``(min, max, min_inclusive, max_inclusive)`` for a parameter, else None) and
    ``allowed`` (the range in words).
    """
    return [dict(e) for e in _CATALOGUE]


def states() -> List[Dict[str, Any]]:
    """The paper's initial states 1–8 (Tables 1–2) beside the shipped samples.

    One dict per state, the keys of ``cempack states --json``: ``state``, ``protocol``,
    ``pressure_pa``, ``kappa``, ``phi``, ``z_star``, ``x0`` (percent), each with ``*_std``
    over the samples (None with one sample), the paper's ``paper_phi``,
    ``paper_z_star``, ``paper_x0``, ``n_grains`` and ``samples``.
    """
    return list(_native.states())


def _flag_doc() -> str:
    lines = []
    for name, kind, help_line in FLAGS:
        lines.append(f"    {name} ({kind}): {help_line}")
    return "\n".join(lines)


class Scenario:
    """A complete description of one computation, validated by the engine.

    ``Scenario(**flags)`` takes the scenario flags of ``cempack solve`` as keywords, ``-``
    written ``_``; what is not given keeps the default scenario's value (hydrate bridging,
    α = 0.2, h0 = 0.01 d, fit bonds, c0 = 1, the embedded pack). They combine as on the
    command line: ``delta`` makes the scenario coating, ``alpha`` or ``h0`` bridging; a
    value out of its range raises ValueError with the command line's message, e.g.
    ``invalid parameter h0 = 0.3: must lie in [0, 0.2] (d)``.

    Keywords:
{flags}

    A scenario is immutable: :meth:`replace` gives a changed copy. Its flags are
    attributes (``s.alpha``; None when the scenario has no such value, e.g. ``alpha`` of
    a coating scenario) and :meth:`to_flags` gives them all.
    """

    __slots__ = ("_native",)

    def __init__(self, **flags: Any) -> None:
        self._native = _native.Scenario(list(flags.items()))

    @classmethod
    def _wrap(cls, native: Any) -> "Scenario":
        s = cls.__new__(cls)
        s._native = native
        return s

    @classmethod
    def from_preset(cls, path: Union[str, "os.PathLike[str]"], **flags: Any) -> "Scenario":
        """The scenario of a preset file (RON), with ``flags`` overriding its fields."""
        return cls(preset=os.fspath(path), **flags)

    def to_preset(self, path: Union[str, "os.PathLike[str]"], description: str = "") -> None:
        """Write this scenario as a preset file, atomically (the previous file survives
        any failure); ``description`` is its one-line description."""
        self._native.to_preset(os.fspath(path), description)

    def replace(self, **flags: Any) -> "Scenario":
        """A copy with ``flags`` applied, as the command line applies them to a preset."""
        return Scenario._wrap(self._native.replace(list(flags.items())))

    def to_flags(self) -> Dict[str, Any]:
        """The keywords that rebuild this scenario: ``Scenario(**s.to_flags()) == s``."""
        return dict(self._native.flags())

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        if not any(f[0] == name for f in FLAGS):
            raise AttributeError(f"'Scenario' object has no attribute '{name}'")
        return self.to_flags().get(name)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Scenario) and self._native == other._native

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        f = self.to_flags()
        default = Scenario().to_flags()
        shown = [f"{k}={v!r}" for k, v in f.items() if default.get(k, object()) != v]
        return f"Scenario({', '.join(shown)})"

    def __reduce__(self) -> Any:
        return (_rebuild, (self.to_flags(),))


def _rebuild(flags: Dict[str, Any]) -> Scenario:
    return Scenario(**flags)


Scenario.__doc__ = (Scenario.__doc__ or "").replace("{flags}", _flag_doc())


class Record:
    """Named values with attribute and item access (a network's statistics, a solver
    report, the values of one sample); :meth:`to_dict` gives a plain dict."""

    __slots__ = ("_data",)

    def __init__(self, data: Dict[str, Any]) -> None:
        object.__setattr__(self, "_data", data)

    def __getattr__(self, name: str) -> Any:
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return _value(name, self._data[name])
        except KeyError:
            raise AttributeError(
                f"'{type(self).__name__}' object has no attribute '{name}'"
            ) from None

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError(f"'{type(self).__name__}' object is read-only")

    def __getitem__(self, key: str) -> Any:
        return _value(key, self._data[key])

    def __contains__(self, key: object) -> bool:
        return key in self._data

    def __iter__(self) -> Iterator[str]:
        return iter(self._data)

    def __len__(self) -> int:
        return len(self._data)

    def keys(self) -> Iterable[str]:
        return self._data.keys()

    def __dir__(self) -> List[str]:
        return sorted(set(super().__dir__()) | set(self._data))

    def to_dict(self) -> Dict[str, Any]:
        """The values as a plain dict (nested dicts and lists as in JSON)."""
        return _plain(self._data)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Record) and self._data == other._data

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        items = ", ".join(f"{k}={_short(v)}" for k, v in self._data.items())
        return f"{type(self).__name__}({items})"


def _plain(v: Any) -> Any:
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [_plain(x) for x in v]
    if isinstance(v, np.ndarray):
        return v.tolist()
    return v


def _value(key: str, v: Any) -> Any:
    """A stored value as an attribute gives it: the elastic tensor as a 6×6 array,
    nested objects as records, per-sample values as a list of records."""
    if key == "elastic_tensor_pa" and v is not None:
        return np.array(v, dtype=float)
    if key in ("per_sample", "warnings"):
        return [Record(x) for x in v]
    if isinstance(v, dict):
        return Record(v)
    return v


def _short(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (dict, list)) and len(v) > 4:
        return "{…}" if isinstance(v, dict) else "[…]"
    if isinstance(v, np.ndarray) and v.size > 4:
        return f"array(shape={v.shape})"
    return repr(v)


def _g(x: Optional[float]) -> str:
    return "—" if x is None else f"{x:.4g}"


def _gpa(x: Optional[float]) -> str:
    return "—" if x is None else f"{x * 1e-9:.4f} GPa"


class Report(Record):
    """The result of evaluating a scenario: the keys of ``cempack solve --json`` as
    attributes, units in their names (``bulk_pa`` in Pa, ``vp_m_s`` in m/s). A value
    that was not computed at the fidelity asked for is None.

    ``elastic_tensor_pa`` is a 6×6 numpy array (Voigt order xx yy zz yz xz xy,
    engineering shear strains); ``solver`` is a :class:`Record` (None at the instant
    fidelity); ``per_sample`` a list of records when several samples were averaged;
    ``warnings`` the values outside the range their model holds in, one record each
    (``rule``, ``quantities``: the keys concerned, ``reason``);
    :meth:`std` the standard deviation of a value over them. :meth:`to_dict` gives the
    JSON object, :meth:`to_row` the flat row of ``cempack sweep`` (a sweep's report has
    its ``sweep_param``, ``sweep_value`` and ``in_*`` columns).

    Quantities:
{quantities}
    """

    __slots__ = ("_row",)

    def __init__(self, data: Dict[str, Any], row: Optional[Dict[str, Any]] = None) -> None:
        super().__init__(data)
        object.__setattr__(self, "_row", row if row is not None else {})

    def __getattr__(self, name: str) -> Any:
        if name == "solver" and "solver" not in self._data:
            return None
        if name == "per_sample" and "per_sample" not in self._data:
            return []
        return super().__getattr__(name)

    def std(self, key: str) -> Optional[float]:
        """The standard deviation of ``key`` over the samples averaged (None for one
        sample, or a value not averaged)."""
        return self._data.get(f"{key}_std")

    def to_row(self) -> Dict[str, Any]:
        """The flat row of ``cempack sweep`` (nested keys joined with ``.``)."""
        return dict(self._row)

    def __repr__(self) -> str:
        d = self._data
        head = f"Report(fidelity={d.get('fidelity')!r}, samples={d.get('samples')!r})"
        lines = [
            head,
            f"  K = {_gpa(d.get('bulk_pa'))}, G = {_gpa(d.get('shear_pa'))}"
            f", Vp = {_g(d.get('vp_m_s'))} m/s, Vs = {_g(d.get('vs_m_s'))} m/s",
            f"  z = {_g(d.get('z'))}, z* = {_g(d.get('z_star'))}, x1 = {_g(d.get('x1'))}"
            f", S = {_g(d.get('saturation'))}",
            f"  Voigt K = {_gpa(d.get('bulk_voigt_pa'))}"
            f", Dvorkin-Nur K = {_gpa(d.get('bulk_dn_pa'))}"
            f", uncemented K_u = {_gpa(d.get('bulk_uncemented_pa'))}",
        ]
        lines += [f"  note: {n}" for n in d.get("notes", [])]
        lines += [f"  warning: {w['reason']}" for w in d.get("warnings", [])]
        return "\n".join(lines)


def _quantity_doc() -> str:
    rows = []
    for e in _CATALOGUE:
        if e["kind"] == "quantity":
            rows.append(f"    {e['id']} [{e['unit']}]: {e['symbol']}, {e['definition']}")
    return "\n".join(rows)


Report.__doc__ = (Report.__doc__ or "").replace("{quantities}", _quantity_doc())


def solve(
    scenario: Optional[Scenario] = None,
    fidelity: Optional[str] = None,
    tol: Optional[float] = None,
    bond_forces: Optional[str] = None,
) -> Report:
    """Evaluate ``scenario`` (default: ``Scenario()``): ``cempack solve --json``.

    ``fidelity``: "instant" (network statistics and estimates, no solve), "one-sample"
    or "all-samples" (means and standard deviations over the shipped samples); default:
    every sample when the scenario asks for them (``samples="all"``), else its sample.
    ``tol``: the relative residual of the solve (default: the scenario's).
    ``bond_forces``: a load of :data:`LOADS`; the report's ``bond_forces`` then has the
    statistics of the bond forces under it (``cempack solve --bond-forces LOAD``), from
    the solve's own grain motions (one sample; :func:`bond_forces` gives every bond's).
    """
    s = Scenario() if scenario is None else scenario
    data, row = _native.solve(s._native, fidelity, tol, bond_forces)
    return Report(data, row)


def _values(values: Union[float, Iterable[float]]) -> List[float]:
    return [float(v) for v in np.atleast_1d(np.asarray(values, dtype=float)).ravel()]


def sweep(
    scenario: Optional[Scenario],
    param: str,
    values: Union[float, Iterable[float]],
    workers: Optional[int] = None,
) -> List[Report]:
    """Evaluate ``scenario`` with ``param`` set to each of ``values``, in parallel
    (``workers`` threads, default one per core): ``cempack sweep --param P --values …``.

    ``param`` is one of :data:`SWEEP_PARAMS`; each value is validated before anything
    runs. The scenario is taken as it is (``samples="all"`` averages every sample at each
    point). Returns one report per value, in order; :func:`to_pandas` makes a table.
    """
    s = Scenario() if scenario is None else scenario
    pairs = _native.sweep(s._native, param, _values(values), workers)
    return [Report(d, r) for d, r in pairs]


def sensitivity(
    scenario: Optional[Scenario] = None,
    params: Union[str, Sequence[str]] = "all",
    step: float = 0.05,
    workers: Optional[int] = None,
) -> List[Dict[str, Any]]:
    """Local sensitivities d ln K/d ln x and d ln G/d ln x by central differences at
    x₀(1 ± step) and x₀(1 ± step/2): ``cempack sweep --param all --sensitivity PCT
    --jsonl`` with PCT = 100 step.

    ``params``: "all" (every continuous parameter of the scenario) or one name or a list
    of :data:`SWEEP_PARAMS`. Returns one dict per slope (``param``, ``x0``,
    ``step_pct``, ``x_lo``, ``x_hi``, ``dlnk_dlnx``, ``dlng_dlnx``), two per parameter,
    or ``{param, error}`` for a parameter without one.
    """
    s = Scenario() if scenario is None else scenario
    names = [params] if isinstance(params, str) else list(params)
    return list(_native.sensitivity(s._native, names, float(step) * 100.0, workers))


class Network(Record):
    """A cemented network as arrays (``cempack network``): ``positions`` (N×3) and
    ``radii`` (N) of the grains and the cubic cell side ``cell``, in grain radii R
    (``radius_m`` is R in metres); ``kept`` (N, bool: on the main cluster after
    pruning); ``bonds`` (M×2 grain indices), ``branch`` (M×3, R), ``contact`` (M, bool:
    a precompressed contact, else a gap), ``gaps`` (surface gap h_m, R; 0 at contacts),
    ``contact_radius`` (Hertz radius b, R; 0 across gaps), ``a`` (bond radius, R),
    ``k_n``, ``k_t`` (Ẽ_g R), ``k_r``, ``k_p`` (Ẽ_g R³), ``f_n`` (pre-cementation normal
    force, Ẽ_g R²), ``extrapolated`` (M, bool); ``stats``: the statistics of
    ``cempack network --json`` as a :class:`Record`; ``sample``: the sample used.
    """

    __slots__ = ()

    def __repr__(self) -> str:
        d = self._data
        st = d["stats"]
        return (
            f"Network(sample={d['sample']}, grains={len(d['positions'])}, "
            f"bonds={len(d['bonds'])}, z={st['z']:.4g}, z_star={st['z_star']:.4g})"
        )


def network(scenario: Optional[Scenario] = None, sample: Optional[int] = None) -> Network:
    """The bond network of ``scenario`` on ``sample`` (default: the scenario's sample,
    or the first one when it asks for all)."""
    s = Scenario() if scenario is None else scenario
    return Network(_native.network(s._native, sample))


#: The loads of :func:`bond_forces` (``cempack solve --bond-forces LOAD``).
LOADS = tuple(_native.loads())


class BondForces(Record):
    """Which bonds carry the load: the force and moment of every bond under one
    macroscopic strain, **per unit strain** of the load, in SI (``cempack solve
    --bond-forces LOAD --bond-forces-out FILE``).

    ``load``, ``strain`` (the load in words, with its normalisation), ``force_unit``,
    ``sample``, ``of`` ("cemented": the bond network; "uncemented": the pack's
    force-carrying contacts); per bond (M rows, the network's order): ``bonds`` (M×2
    grain indices i < j), ``branch_m`` (M×3, from i to j, m), ``f_n_n`` (normal force on
    grain j, N, positive in compression), ``f_t_n`` (M×3 tangential force, N),
    ``m_twist_nm`` (twisting moment, N·m), ``m_roll_nm`` (M×3 rolling moment, N·m),
    ``tension`` (bool, f_n < 0), ``kn_n_m``, ``kt_n_m`` (N/m), ``kr_nm_rad``,
    ``kp_nm_rad`` (N·m/rad); ``stress_pa``: the stress the forces carry,
    −(1/V) Σ sym(F ⊗ r) in Voigt order (Pa per unit strain: C·ε of the solve's tensor),
    ``stress_skew`` its antisymmetric part relative to it, ``volume_m3`` the cell volume V,
    ``radius_m`` the grain radius; ``stats``: the statistics of ``cempack solve
    --bond-forces`` (P(f/⟨f⟩) as ``f_n_histogram``, ``tension_fraction``,
    ``top10_share``, ``load_stress_pa``, ``max_imbalance``, …) as a :class:`Record`.
    The response is linear: the forces at a strain of 1e-5 are 1e-5 times these.
    """

    __slots__ = ()

    def __repr__(self) -> str:
        d = self._data
        st = d["stats"]
        return (
            f"BondForces(load={d['load']!r}, of={d['of']!r}, sample={d['sample']}, "
            f"bonds={len(d['f_n_n'])}, mean |f_n| = {st['mean_abs_f_n_n']:.4g} N, "
            f"in tension {100 * st['tension_fraction']:.1f} %)"
        )


def bond_forces(
    scenario: Optional[Scenario] = None,
    load: str = "shear",
    sample: Optional[int] = None,
    of: str = "cemented",
    tol: Optional[float] = None,
) -> BondForces:
    """The force and moment of every bond of ``scenario`` (default: ``Scenario()``) on
    ``sample`` (default: the scenario's, or the first when it asks for all) under ``load``,
    one of :data:`LOADS`: "isotropic" (ε = −I/3, conjugate stress p = K), "shear" (ε_xx
    = ½, ε_yy = −½, conjugate stress (σ_xx − σ_yy)/2), or a unit Voigt strain "xx" … "xy".
    ``of``: "cemented" or "uncemented" (``--bond-forces-of``); ``tol``: the solve's
    relative residual (default: the scenario's). The forces come from the solve's own
    grain motions; their statistics are also in ``solve(s, bond_forces=load)``.
    """
    s = Scenario() if scenario is None else scenario
    return BondForces(_native.bond_forces(s._native, load, sample, of, tol))


_MATERIALS = dict(_native.materials())


def _broadcast(inputs: Dict[str, Any]) -> "tuple[tuple[int, ...], Dict[str, np.ndarray]]":
    names = list(inputs)
    arrays = np.broadcast_arrays(*[np.asarray(inputs[n], dtype=float) for n in names])
    shape = arrays[0].shape if arrays else ()
    return shape, {n: np.ascontiguousarray(a, dtype=float).ravel() for n, a in zip(names, arrays)}


def _shaped(out: Dict[str, Any], shape: "tuple[int, ...]") -> Record:
    res = {}
    for k, v in out.items():
        if isinstance(v, list):
            v = np.array(v, dtype=object)
        if isinstance(v, np.ndarray):
            v = v.reshape(shape)
            if shape == ():
                v = v[()]
        res[k] = v
    return Record(res)


def _material_inputs(*given: Any) -> Dict[str, Any]:
    """The six material inputs by keyword, in the order of ``_MATERIALS`` (grain E, ν,
    density, cement G, ν, density), the engine's default where None."""
    return {k: (d if v is None else v) for (k, d), v in zip(_MATERIALS.items(), given)}


def bond(
    alpha: Any,
    gamma: Any = None,
    b_over_a: Any = None,
    model: str = "fit",
    c0: Any = None,
    grain_e: Any = None,
    grain_nu: Any = None,
    grain_density: Any = None,
    cement_g: Any = None,
    cement_nu: Any = None,
    cement_density: Any = None,
) -> Record:
    """The stiffness of cement bonds (``cempack bond``), over arrays with numpy
    broadcasting.

    ``alpha``: bond radius a/R (> 0); one of ``gamma`` (gap bond, h_m R/a² ≥ 0) and
    ``b_over_a`` (precompressed contact, δ = b/a in [0, 1], reported as ``delta``);
    ``model``: "fit", "slab" or "table"; ``c0``: angular coefficient of eq. (13)
    (default 1, as in a scenario; the rigid-punch value (4 − 2ν_g)/3 is reported as
    ``c0_rigid``); materials in SI (default: glass grains, hydrate cement). Returns a
    :class:`Record` of arrays of the broadcast shape (floats for scalar inputs), one per
    key of ``cempack bond --json`` (``kn_over_knr``, ``kt_over_ktr``, ``beta_n``, …;
    ``model`` as one string). A bad element raises ValueError naming its flat index,
    e.g. ``invalid parameter alpha[3] = -1: …``.
    """
    inputs: Dict[str, Any] = {"alpha": alpha}
    for name, v in (("gamma", gamma), ("b_over_a", b_over_a), ("c0", c0)):
        if v is not None:
            inputs[name] = v
    inputs.update(_material_inputs(grain_e, grain_nu, grain_density,
                                   cement_g, cement_nu, cement_density))
    shape, flat = _broadcast(inputs)
    out = _native.bond(
        model,
        flat["alpha"],
        flat.get("gamma"),
        flat.get("b_over_a"),
        flat.get("c0"),
        [flat[k] for k in _MATERIALS],
    )
    return _shaped(out, shape)


def dn(
    porosity: Any,
    coordination: Any,
    saturation: Any,
    scheme: int = 2,
    eq15: bool = False,
    grain_e: Any = None,
    grain_nu: Any = None,
    grain_density: Any = None,
    cement_g: Any = None,
    cement_nu: Any = None,
    cement_density: Any = None,
) -> Record:
    """The Dvorkin-Nur cemented-sand moduli (``cempack dn``), over arrays with numpy
    broadcasting, like the rock-physics libraries' contact-cement model.

    ``porosity``: φ₀ before cementation, in (0, 1); ``coordination``: C > 0;
    ``saturation``: S = cement volume / pore volume, in [0, 1]; ``scheme``: 1 (cement
    at the contacts) or 2 (coating the grains); ``eq15``: scheme 2 as the paper applies
    it (S read as S₀ of eq. B.6, α = a₀ of eq. 15); materials in SI (default: glass
    grains, hydrate cement). Returns a :class:`Record` of arrays of the broadcast shape
    (floats for scalar inputs): ``bulk_pa``, ``shear_pa``, ``alpha``, ``lambda_n``,
    ``lambda_tau``, ``s_n``, ``s_tau``, ``density_kg_m3``, ``vp_m_s``, ``vs_m_s``,
    ``delta`` (``eq15`` only, else None), ``porosity``, ``coordination``, ``saturation``
    (the inputs used), ``valid`` (bools: the inputs within the scheme's validity) and
    ``invalid_reason`` (why not; None where valid), and ``scheme``, ``dn_saturation``,
    ``inputs`` (``"given"``) as single values. A bad element raises ValueError naming its
    flat index.
    """
    inputs: Dict[str, Any] = {
        "porosity": porosity,
        "coordination": coordination,
        "saturation": saturation,
    }
    inputs.update(_material_inputs(grain_e, grain_nu, grain_density,
                                   cement_g, cement_nu, cement_density))
    shape, flat = _broadcast(inputs)
    out = _native.dn(
        scheme,
        bool(eq15),
        flat["porosity"],
        flat["coordination"],
        flat["saturation"],
        [flat[k] for k in _MATERIALS],
    )
    return _shaped(out, shape)


def to_pandas(rows: Iterable[Union[Report, Dict[str, Any]]]) -> Any:
    """A pandas DataFrame with one row per report (its :meth:`Report.to_row`, the
    columns of ``cempack sweep``) or per dict (e.g. the rows of :func:`sensitivity`).
    Needs pandas (``pip install pandas``)."""
    try:
        import pandas as pd
    except ImportError as e:
        raise ImportError("cempack.to_pandas needs pandas: pip install pandas") from e
    flat = [r.to_row() if isinstance(r, Report) else dict(r) for r in rows]
    return pd.DataFrame(flat)
