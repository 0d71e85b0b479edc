"""fuzzymap for Python: MATLAB's names, numpy arrays in and out, Rust underneath.

The Sugeno engine (``readfis``, ``writefis``, ``evalfis``, ``Fis``), the grid initialisation
(``genfis1``), ANFIS hybrid learning (``anfis``), the two-link SCARA model of the paper
(``Arm``) and the paper's experiment (``simulate``, ``train_maps``, ``reproduce``: the same
library code as ``fuzzymap simulate``, ``train`` and ``reproduce``) are the fuzzymap Rust
crates; this package is a thin, typed binding. Arrays are float64; ``evalfis``, ``anfis``,
``simulate``, ``train_maps`` and ``reproduce`` run with the GIL released.

An ``experiment`` argument is ``None`` (the paper's experiment, ``experiments/paper.toml``,
embedded), a path (``str`` or ``os.PathLike``) of an experiment TOML file, or a TOML text: a
``str`` that contains a newline or an ``=`` is read as TOML (no file name holds a newline, and a
TOML document that sets anything holds an ``=``); any other ``str`` is a path. Keys left out
take the paper's values.

Errors: ``FisError`` (a ``ValueError``) for a malformed or invalid system, with ``line``,
``column`` and ``path`` attributes; ``ValueError`` for bad arguments; ``OSError`` (and its
subclasses such as ``FileNotFoundError``) for files and output directories;
``ExperimentError`` (a ``ValueError``) for an experiment that cannot be loaded or run, with
``path``, ``key`` (``"arm.m1"``), ``line`` and ``column`` attributes (None where unknown).
"""

from __future__ import annotations

from typing import Callable, Optional, Sequence, Union

import numpy as np

from . import _fuzzymap
from ._fuzzymap import Arm, ExperimentError, Fis, FisError, evalfis, readfis, writefis

__all__ = [
    "Arm",
    "AnfisResult",
    "CONTROLLERS",
    "ExperimentError",
    "LOG_COLUMNS",
    "Fis",
    "FisError",
    "anfis",
    "evalfis",
    "genfis1",
    "readfis",
    "reproduce",
    "simulate",
    "train_maps",
    "writefis",
]

#: The ``log`` columns of ``simulate`` (those of ``log.csv``).
LOG_COLUMNS = _fuzzymap.LOG_COLUMNS

#: The controllers ``simulate`` runs (``fuzzymap simulate --controller``).
CONTROLLERS = _fuzzymap.CONTROLLERS

__version__ = "0.1.0"

def _mfs(mfs: Union[int, Sequence[int]]) -> list:
    if isinstance(mfs, (int, np.integer)):
        counts = [int(mfs)]
    else:
        counts = [int(c) for c in mfs]
    if not counts or any(c < 1 for c in counts):
        raise ValueError(f"mfs={mfs!r}: expected a count >= 1, or one count >= 1 per input")
    return counts


def _data(what: str, a) -> np.ndarray:
    arr = np.asarray(a, dtype=np.float64)
    if arr.ndim != 2:
        raise ValueError(
            f"{what} has shape {arr.shape}: expected (n, num_inputs + 1) with the target last"
        )
    return arr


def genfis1(
    data,
    mfs: Union[int, Sequence[int]] = 2,
    mf_type: str = "gbellmf",
    output: str = "linear",
) -> Fis:
    """Grid-partition Sugeno system for ``data`` (MATLAB: ``genfis1(data, mfs, mf_type, output)``).

    ``data`` is ``(n, num_inputs + 1)``, the target last; ``mfs`` is one count for every input
    or one per input; ``mf_type`` is ``"gbellmf"``, ``"gaussmf"``, ``"trimf"`` or ``"trapmf"``;
    ``output`` is ``"linear"`` or ``"constant"``. Every combination of input MFs is a rule.
    """
    return _fuzzymap.genfis1(_data("data", data), _mfs(mfs), mf_type, output)


class AnfisResult:
    """What ``anfis`` returns: MATLAB's five outputs, as attributes.

    ``fis`` (training-best system), ``train_error`` (RMSE per epoch), ``step_size`` (per
    epoch), ``check_fis`` (checking-best system, ``None`` without checking data),
    ``check_error`` (per epoch; empty without checking data); ``termination`` is
    ``"max_epochs"``, ``"error_goal"`` or ``"stopped"`` (by the callback). Unpacks in MATLAB's
    order: ``fis, train_error, step_size, check_fis, check_error = anfis(...)``.
    """

    __slots__ = ("fis", "check_fis", "train_error", "check_error", "step_size", "termination")

    def __init__(self, fis, check_fis, train_error, check_error, step_size, termination):
        self.fis = fis
        self.check_fis = check_fis
        self.train_error = train_error
        self.check_error = check_error
        self.step_size = step_size
        self.termination = termination

    def __iter__(self):
        return iter((self.fis, self.train_error, self.step_size, self.check_fis, self.check_error))

    def __repr__(self) -> str:
        best = float(np.min(self.train_error)) if len(self.train_error) else float("nan")
        return (
            f"<AnfisResult: {len(self.train_error)} epoch(s), best train RMSE {best:.6g}, "
            f"{self.termination}>"
        )


def anfis(
    train,
    check=None,
    init: Optional[Fis] = None,
    mfs: Union[int, Sequence[int]] = 2,
    mf_type: str = "gbellmf",
    output: str = "linear",
    epochs: int = 10,
    error_goal: float = 0.0,
    step_size: float = 0.01,
    decrease: float = 0.9,
    increase: float = 1.1,
    method: str = "hybrid",
    editor: bool = False,
    lse: str = "recursive",
    callback: Optional[Callable[[int, float, Optional[float]], Optional[bool]]] = None,
) -> AnfisResult:
    """ANFIS training of a Sugeno system (MATLAB: ``anfis(trainingData, options)``).

    ``train`` and ``check`` are ``(n, num_inputs + 1)`` arrays, the target last. The initial
    system is ``init`` or, without it, ``genfis1(train, mfs, mf_type, output)``. The options
    are MATLAB's ``anfisOptions``: ``epochs`` (EpochNumber), ``error_goal`` (ErrorGoal),
    ``step_size`` (InitialStepSize), ``decrease`` / ``increase`` (StepSizeDecreaseRate /
    IncreaseRate), ``method`` (``"hybrid"``: least squares for the consequents and gradient
    descent for the premises, or ``"backprop"``); ``editor=True`` reproduces the ANFIS Editor
    (each epoch a separate two-epoch run). ``lse`` is the consequent solver: ``"recursive"``
    (MATLAB's recursive least squares, the default: it gives MATLAB's numbers) or ``"ridge"``
    (exact ridge solve, faster). Same as ``fuzzymap anfis`` on the command line.

    ``callback(epoch, train_error, check_error)`` is called after every epoch (``check_error``
    is ``None`` without checking data); returning ``True`` stops training
    (``termination == "stopped"``); an exception it raises stops training and propagates.

    Training runs in Rust with the GIL released (taken back only for the callback).
    """
    trn = _data("train", train)
    chk = None if check is None else _data("check", check)
    if init is not None and not isinstance(init, Fis):
        raise ValueError(f"init={init!r}: expected a fuzzymap.Fis or None")
    if isinstance(epochs, bool) or not isinstance(epochs, (int, np.integer)) or epochs < 1:
        raise ValueError(f"epochs={epochs!r}: expected an integer >= 1")
    if callback is not None and not callable(callback):
        raise ValueError(f"callback={callback!r}: expected a callable or None")
    out = _fuzzymap.anfis(
        trn,
        chk,
        init,
        _mfs(mfs),
        mf_type,
        output,
        int(epochs),
        float(error_goal),
        float(step_size),
        float(decrease),
        float(increase),
        method,
        bool(editor),
        lse,
        callback,
    )
    return AnfisResult(*out)


def simulate(controller: str, experiment=None, maps=None) -> dict:
    """Simulates one controller on the experiment's trajectory (``fuzzymap simulate``).

    ``controller`` is one of ``CONTROLLERS``: ``"pd"`` (PD in the operational space),
    ``"mbt"`` (PD+MBT, the model-based transformation), ``"fmt_accurate"``, ``"fmt_lowcost"``
    (PD+FMT with the accurate or low-cost fuzzy maps of Jᵀ and B J⁻¹), ``"fmt_structured"``
    and ``"full"`` (the complete model-based law). ``experiment``: see the module help.
    ``maps`` is a directory of trained maps (as written by ``train_maps(out=...)`` or
    ``reproduce``: ``jt/``, ``bjinv_lowcost/``, ...); without it the FMT controllers train
    their maps first (a few seconds). The model-based controllers use no maps (a
    ``UserWarning`` says so when ``maps`` is given).

    Returns ``{"metrics": dict, "log": dict}``: ``metrics`` is the JSON of the command's
    ``summary.json`` (``rms_error_m`` m, ``variance_m2`` m², ``max_error_m`` m,
    ``rms_torque_nm`` N m, ... over the whole run; the same under ``"excl"`` without the
    0.5 s after the start and each jump; ``controller``, ``t_end_s``, ``experiment_source``,
    ``experiment``); ``log`` maps each column of ``log.csv`` (``LOG_COLUMNS``) to a float64
    array with one value per control sample: ``t`` s, the true joint state ``q1, q2`` rad and
    ``qd1, qd2`` rad/s, the applied torque ``tau1, tau2`` N m, the tip position ``x, y`` m and
    velocity ``xd, yd`` m/s, the tracking error ``e`` = ‖p_d − p‖ m.

    MATLAB: a Simulink run of the closed loop (``sim(model)``) logging to the workspace.
    Raises ``ValueError`` for an unknown controller, ``ExperimentError`` for a bad experiment
    or a failed run, ``OSError`` for an unreadable file, ``FisError`` for a bad map file.
    """
    return _fuzzymap.simulate(controller, experiment, maps)


def train_maps(experiment=None, out=None) -> dict:
    """Trains the paper's fuzzy maps of Jᵀ and B J⁻¹ (``fuzzymap train``; paper §5).

    Every setup of the experiment's ``[mapping]`` (``jt``, ``bjinv_accurate``,
    ``bjinv_lowcost``, ``structured``, ...) is trained with ANFIS on its grid. With ``out``
    (a directory), writes what ``fuzzymap train --out OUT`` writes: ``SETUP/ELEMENT.fis``,
    ``mapping.json`` and ``mapping_details.json``, all together at the end; an existing
    ``out`` must be empty or hold an earlier ``train``'s outputs.

    Returns ``{"maps": {setup: {element: Fis}}, "mapping": dict, "details": dict,
    "holds": bool, "tables": str}``: the trained systems (``"11"``, ``"12"``, ... name the
    matrix elements), ``mapping.json`` (mapping errors and the section-4 stability margins),
    ``mapping_details.json`` (with the ANFIS summaries under ``"training"``), whether every
    section-4 precondition holds, and the tables the command prints.

    MATLAB: one ``anfis`` per matrix element on a ``genfis1`` grid, then ``writefis``.
    Raises ``ExperimentError``, ``OSError`` (output directory), as ``simulate``.
    """
    return _fuzzymap.train_maps(experiment, out)


def reproduce(out="out", experiment=None, embedded=None) -> dict:
    """Reproduces the paper's section 6 into the directory ``out`` (``fuzzymap reproduce``).

    Trains the maps, checks the section-4 preconditions, simulates every controller, measures
    the computational load, and writes the logs, ``summary.json``, ``report.html`` and
    ``report.md`` (replaced together only when everything succeeded). Prints the result tables
    on stdout and the progress on stderr, as the command does. ``embedded`` is
    ``embedded.json`` of ``cargo run -p xtask -- embedded`` (the measured Cortex-M tables).

    Returns ``summary.json`` as a dict: ``experiment``, ``controllers`` (each controller's
    metrics, as ``simulate``'s), ``maps`` and ``stability``.

    MATLAB: none (the paper's whole experiment). Raises as ``train_maps``.
    """
    return _fuzzymap.reproduce(out, experiment, embedded)
