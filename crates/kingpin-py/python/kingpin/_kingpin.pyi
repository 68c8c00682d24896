# Type stubs of the native module (see src/lib.rs).
from typing import Dict, List, Optional, Tuple

import numpy as np

class KingpinError(Exception): ...

class Tire:
    @staticmethod
    def from_tir(path: str) -> "Tire": ...
    @staticmethod
    def from_tir_str(text: str) -> "Tire": ...
    @property
    def version(self) -> str: ...
    @property
    def name(self) -> str: ...
    def param(self, key: str) -> float: ...
    def to_tir(self, path: Optional[str] = None) -> Optional[str]: ...
    def check(self) -> Tuple[bool, List[Tuple[str, str]]]: ...
    def eval_flat(
        self,
        fz: np.ndarray,
        kappa: np.ndarray,
        alpha: np.ndarray,
        gamma: np.ndarray,
        phit: np.ndarray,
        vx: np.ndarray,
        p: np.ndarray,
        use_mode: Optional[int] = None,
        pure: bool = False,
    ) -> Dict[str, np.ndarray]: ...
    def characteristics_json(
        self,
        loads: Optional[List[float]] = None,
        pressure: float = 0.0,
        inclination: float = 0.0,
        speed: Optional[float] = None,
        alpha_max: Optional[float] = None,
        kappa_max: Optional[float] = None,
        points: Optional[int] = None,
    ) -> str: ...

def read_run(
    path: str, convention: Optional[str] = None
) -> Tuple[Dict[str, np.ndarray], Dict[str, str], Dict[str, str], str, str]: ...
def fit_files(
    paths: List[str],
    model: str = "mf61",
    stages: List[str] = ...,
    template: Optional[Tire] = None,
    unloaded_radius: Optional[float] = None,
    nominal_load: Optional[float] = None,
    nominal_pressure: Optional[float] = None,
    holdout: Optional[int] = None,
    seed: int = 0,
    starts: Optional[int] = None,
    include_warmup: bool = False,
) -> Tuple[Tire, str]: ...
def output_names() -> List[str]: ...
def bench_batch(tire: Tire, fz: np.ndarray, kappa: np.ndarray, alpha: np.ndarray) -> float: ...
