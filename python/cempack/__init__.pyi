"""Type stubs of the cempack package (see cempack/__init__.py for the documentation)."""

import os
from typing import Any, Dict, Iterable, Iterator, List, Literal, Optional, Sequence, Tuple, Union

import numpy as np

__version__: str
#: (keyword, kind, help line) of every scenario keyword.
FLAGS: Tuple[Tuple[str, str, str], ...]
SWEEP_PARAMS: Tuple[str, ...]

_Path = Union[str, "os.PathLike[str]"]
_Fidelity = Literal["instant", "one-sample", "all-samples"]
_Load = Literal["isotropic", "shear", "xx", "yy", "zz", "yz", "xz", "xy"]
_Array = Any  # a number or an array-like of numbers

class Scenario:
    def __init__(
        self,
        *,
        preset: Optional[_Path] = ...,
        state: Optional[int] = ...,
        sample: Optional[int] = ...,
        samples: Optional[str] = ...,
        pack: Optional[Union[_Path, Sequence[_Path]]] = ...,
        bridging: Optional[bool] = ...,
        coating: Optional[bool] = ...,
        model: Optional[str] = ...,
        alpha: Optional[float] = ...,
        h0: Optional[float] = ...,
        delta: Optional[float] = ...,
        cement_g: Optional[float] = ...,
        cement_nu: Optional[float] = ...,
        c0: Optional[float] = ...,
        grain_e: Optional[float] = ...,
        grain_nu: Optional[float] = ...,
        grain_density: Optional[float] = ...,
        cement_density: Optional[float] = ...,
        tol: Optional[float] = ...,
        rigid: Optional[bool] = ...,
        rigid_punch: Optional[bool] = ...,
        saturation_union: Optional[bool] = ...,
        c0_sensitivity: Optional[bool] = ...,
        no_uncemented: Optional[bool] = ...,
    ) -> None: ...
    @classmethod
    def from_preset(cls, path: _Path, **flags: Any) -> Scenario: ...
    def to_preset(self, path: _Path, description: str = ...) -> None: ...
    def replace(self, **flags: Any) -> Scenario: ...
    def to_flags(self) -> Dict[str, Any]: ...
    state: Optional[int]
    sample: Optional[int]
    samples: Optional[str]
    pack: Optional[Union[_Path, List[str]]]
    bridging: Optional[bool]
    coating: Optional[bool]
    model: Optional[str]
    alpha: Optional[float]
    h0: Optional[float]
    delta: Optional[float]
    cement_g: Optional[float]
    cement_nu: Optional[float]
    c0: Optional[float]
    grain_e: Optional[float]
    grain_nu: Optional[float]
    grain_density: Optional[float]
    cement_density: Optional[float]
    tol: Optional[float]
    rigid: Optional[bool]
    rigid_punch: Optional[bool]
    saturation_union: Optional[bool]
    c0_sensitivity: Optional[bool]
    no_uncemented: Optional[bool]
    def __eq__(self, other: object) -> bool: ...

class Record:
    def __init__(self, data: Dict[str, Any]) -> None: ...
    def __getattr__(self, name: str) -> Any: ...
    def __getitem__(self, key: str) -> Any: ...
    def __contains__(self, key: object) -> bool: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def keys(self) -> Iterable[str]: ...
    def to_dict(self) -> Dict[str, Any]: ...

class Report(Record):
    n_grains: float
    n_kept: float
    x0: float
    x1: float
    z: float
    z_star: float
    z_c: float
    z_unpruned: float
    n_bonds: float
    n_contact_bonds: float
    n_gap_bonds: float
    n_b_exceeds_a: float
    n_extrapolated: float
    saturation: float
    saturation_appendix_b: float
    saturation_appendix_b_direct: Optional[float]
    power_law_m: Optional[float]
    kn_mean_egr: float
    kt_mean_egr: float
    kt_over_kn: float
    kn_r2_ratio: float
    kt_r2_ratio: float
    kn: Record
    kt: Record
    a_mean: float
    phi: float
    time_ms: float
    bulk_pa: Optional[float]
    shear_pa: Optional[float]
    bulk_voigt_pa: Optional[float]
    shear_voigt_pa: Optional[float]
    bulk_reuss_pa: Optional[float]
    bulk_dn_pa: Optional[float]
    shear_dn_pa: Optional[float]
    bulk_dn_zc_pa: Optional[float]
    shear_dn_zc_pa: Optional[float]
    dn_saturation: Optional[str]
    dn_alpha: Optional[float]
    bulk_dn_exact_s_pa: Optional[float]
    shear_dn_exact_s_pa: Optional[float]
    bulk_dn_zc_exact_s_pa: Optional[float]
    shear_dn_zc_exact_s_pa: Optional[float]
    dn_alpha_exact_s: Optional[float]
    saturation_union: Optional[float]
    saturation_union_error: Optional[float]
    bulk_uncemented_pa: Optional[float]
    shear_uncemented_pa: Optional[float]
    bulk_stiff_cement_pa: Optional[float]
    shear_stiff_cement_pa: Optional[float]
    bulk_rigid_punch_pa: Optional[float]
    shear_rigid_punch_pa: Optional[float]
    bulk_rigid_pa: Optional[float]
    shear_rigid_pa: Optional[float]
    k1_over_k0c: Optional[float]
    g1_over_g0c: Optional[float]
    poisson: Optional[float]
    g_over_k: Optional[float]
    anisotropy: Optional[float]
    elastic_tensor_pa: Optional[np.ndarray]
    k_over_k0: Optional[float]
    g_over_g0: Optional[float]
    k_over_kv: Optional[float]
    g_over_gv: Optional[float]
    kr_over_k: Optional[float]
    vp_m_s: Optional[float]
    vs_m_s: Optional[float]
    fidelity: str
    n_samples: int
    samples: List[int]
    solver: Optional[Record]
    notes: List[str]
    warnings: List[Record]
    bond_forces: Optional[Record]
    per_sample: List[Record]
    def __init__(self, data: Dict[str, Any], row: Optional[Dict[str, Any]] = ...) -> None: ...
    def std(self, key: str) -> Optional[float]: ...
    def to_row(self) -> Dict[str, Any]: ...

class Network(Record):
    sample: int
    cell: float
    radius_m: float
    positions: np.ndarray
    radii: np.ndarray
    kept: np.ndarray
    bonds: np.ndarray
    branch: np.ndarray
    contact: np.ndarray
    gaps: np.ndarray
    contact_radius: np.ndarray
    a: np.ndarray
    k_n: np.ndarray
    k_t: np.ndarray
    k_r: np.ndarray
    k_p: np.ndarray
    f_n: np.ndarray
    extrapolated: np.ndarray
    stats: Record

def catalogue() -> List[Dict[str, Any]]: ...
def states() -> List[Dict[str, Any]]: ...
def solve(
    scenario: Optional[Scenario] = ...,
    fidelity: Optional[_Fidelity] = ...,
    tol: Optional[float] = ...,
    bond_forces: Optional[_Load] = ...,
) -> Report: ...
def sweep(
    scenario: Optional[Scenario],
    param: str,
    values: Union[float, Iterable[float]],
    workers: Optional[int] = ...,
) -> List[Report]: ...
def sensitivity(
    scenario: Optional[Scenario] = ...,
    params: Union[str, Sequence[str]] = ...,
    step: float = ...,
    workers: Optional[int] = ...,
) -> List[Dict[str, Any]]: ...
def network(scenario: Optional[Scenario] = ..., sample: Optional[int] = ...) -> Network: ...

class BondForces(Record):
    load: str
    strain: str
    force_unit: str
    sample: int
    of: str
    radius_m: float
    volume_m3: float
    bonds: np.ndarray
    branch_m: np.ndarray
    kn_n_m: np.ndarray
    kt_n_m: np.ndarray
    kr_nm_rad: np.ndarray
    kp_nm_rad: np.ndarray
    f_n_n: np.ndarray
    f_t_n: np.ndarray
    m_twist_nm: np.ndarray
    m_roll_nm: np.ndarray
    tension: np.ndarray
    stress_pa: np.ndarray
    stress_skew: float
    stats: Record

LOADS: Tuple[str, ...]

def bond_forces(
    scenario: Optional[Scenario] = ...,
    load: _Load = ...,
    sample: Optional[int] = ...,
    of: Literal["cemented", "uncemented"] = ...,
    tol: Optional[float] = ...,
) -> BondForces: ...
def bond(
    alpha: _Array,
    gamma: Optional[_Array] = ...,
    b_over_a: Optional[_Array] = ...,
    model: Literal["fit", "slab", "table"] = ...,
    c0: Optional[_Array] = ...,
    grain_e: Optional[_Array] = ...,
    grain_nu: Optional[_Array] = ...,
    grain_density: Optional[_Array] = ...,
    cement_g: Optional[_Array] = ...,
    cement_nu: Optional[_Array] = ...,
    cement_density: Optional[_Array] = ...,
) -> Record: ...
def dn(
    porosity: _Array,
    coordination: _Array,
    saturation: _Array,
    scheme: Literal[1, 2] = ...,
    eq15: bool = ...,
    grain_e: Optional[_Array] = ...,
    grain_nu: Optional[_Array] = ...,
    grain_density: Optional[_Array] = ...,
    cement_g: Optional[_Array] = ...,
    cement_nu: Optional[_Array] = ...,
    cement_density: Optional[_Array] = ...,
) -> Record: ...
def to_pandas(rows: Iterable[Union[Report, Dict[str, Any]]]) -> Any: ...
