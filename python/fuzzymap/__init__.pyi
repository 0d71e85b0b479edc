"""Type stubs of fuzzymap (see the docstrings for the MATLAB equivalents)."""

from os import PathLike
from typing import Any, Callable, Dict, Iterator, Literal, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str

_Path = Union[str, PathLike[str]]
_NoFire = Literal["midpoint", "nan", "error"]
_MfType = Literal["gbellmf", "gaussmf", "trimf", "trapmf"]
_Output = Literal["linear", "constant"]
_F64 = npt.NDArray[np.float64]

_Experiment = Union[str, PathLike[str], None]
_Controller = Literal["pd", "mbt", "fmt_accurate", "fmt_lowcost", "fmt_structured", "full"]

LOG_COLUMNS: Tuple[str, ...]
CONTROLLERS: Tuple[str, ...]

class ExperimentError(ValueError):
    path: Optional[str]
    key: Optional[str]
    line: Optional[int]
    column: Optional[int]

class FisError(ValueError):
    line: Optional[int]
    column: Optional[int]
    path: Optional[str]

class Fis:
    @staticmethod
    def from_str(text: str) -> Fis: ...
    def to_fis(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def num_inputs(self) -> int: ...
    @property
    def num_outputs(self) -> int: ...
    @property
    def num_rules(self) -> int: ...
    @property
    def input_ranges(self) -> _F64: ...
    @property
    def output_ranges(self) -> _F64: ...
    @property
    def evaluator(self) -> Literal["batch", "compiled", "general"]: ...
    def eval(self, x: npt.ArrayLike, no_fire: _NoFire = "midpoint") -> _F64: ...
    def __call__(self, x: npt.ArrayLike, no_fire: _NoFire = "midpoint") -> _F64: ...

def readfis(path: _Path) -> Fis: ...
def writefis(fis: Fis, path: _Path) -> None: ...
def evalfis(fis: Fis, x: npt.ArrayLike, no_fire: _NoFire = "midpoint") -> _F64: ...
def genfis1(
    data: npt.ArrayLike,
    mfs: Union[int, Sequence[int]] = 2,
    mf_type: _MfType = "gbellmf",
    output: _Output = "linear",
) -> Fis: ...

class AnfisResult:
    fis: Fis
    check_fis: Optional[Fis]
    train_error: _F64
    check_error: _F64
    step_size: _F64
    termination: Literal["max_epochs", "error_goal", "stopped"]
    def __iter__(self) -> Iterator[object]: ...

def anfis(
    train: npt.ArrayLike,
    check: Optional[npt.ArrayLike] = None,
    init: Optional[Fis] = None,
    mfs: Union[int, Sequence[int]] = 2,
    mf_type: _MfType = "gbellmf",
    output: _Output = "linear",
    epochs: int = 10,
    error_goal: float = 0.0,
    step_size: float = 0.01,
    decrease: float = 0.9,
    increase: float = 1.1,
    method: Literal["hybrid", "backprop"] = "hybrid",
    editor: bool = False,
    lse: Literal["recursive", "ridge"] = "recursive",
    callback: Optional[Callable[[int, float, Optional[float]], Optional[bool]]] = None,
) -> AnfisResult: ...

class Arm:
    def __init__(self, experiment: _Experiment = None, **params: Union[float, str]) -> None: ...
    @property
    def params(self) -> Dict[str, Union[float, str]]: ...
    def fk(self, q: npt.ArrayLike) -> _F64: ...
    def ik(self, p: npt.ArrayLike, elbow: Literal["positive", "negative"] = "positive") -> _F64: ...
    def jacobian(self, q: npt.ArrayLike) -> _F64: ...
    def jacobian_dot(self, q: npt.ArrayLike, qd: npt.ArrayLike) -> _F64: ...
    def mass_matrix(self, q: npt.ArrayLike) -> _F64: ...
    def coriolis(self, q: npt.ArrayLike, qd: npt.ArrayLike) -> _F64: ...
    def friction(self, qd: Optional[npt.ArrayLike] = None) -> _F64: ...
    def forward_dynamics(self, q: npt.ArrayLike, qd: npt.ArrayLike, tau: npt.ArrayLike) -> _F64: ...

class SimulateResult(TypedDict):
    metrics: Dict[str, Any]
    log: Dict[str, _F64]

class TrainResult(TypedDict):
    maps: Dict[str, Dict[str, Fis]]
    mapping: Dict[str, Any]
    details: Dict[str, Any]
    holds: bool
    tables: str

def simulate(
    controller: _Controller, experiment: _Experiment = None, maps: Optional[_Path] = None
) -> SimulateResult: ...
def train_maps(experiment: _Experiment = None, out: Optional[_Path] = None) -> TrainResult: ...
def reproduce(
    out: _Path = "out", experiment: _Experiment = None, embedded: Optional[_Path] = None
) -> Dict[str, Any]: ...
