# Type stub of the compiled extension sotp._sotp (python/src/*.cc). Arrays are float64 numpy
# arrays; "(N, ...)" forms are returned when the input is a batch of N rows.
from typing import Callable, List, Optional, Sequence, Tuple

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
Array = npt.NDArray[np.float64]


class InputError(ValueError):
    """Bad input; the message names the key, field or argument and the value."""


class NumericalError(RuntimeError):
    """A numerical failure, e.g. a mass matrix that is not positive definite."""


class IkResult:
    ok: bool
    q: Array
    position_error_m: float
    rotation_error_rad: float
    min_singular_value: float
    iterations: int
    message: str


class Model:
    @staticmethod
    def load(name_or_path: str) -> "Model": ...
    @staticmethod
    def registered() -> List[str]: ...
    @property
    def name(self) -> str: ...
    @property
    def description(self) -> str: ...
    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> List[str]: ...
    @property
    def limits(self) -> dict: ...
    @property
    def gravity(self) -> Array: ...
    def fk(self, q: ArrayLike) -> Tuple[Array, Array]: ...
    def jacobian(self, q: ArrayLike) -> Array: ...
    def tool_acceleration(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Array: ...
    def inverse_dynamics(self, q: ArrayLike, qd: ArrayLike, qdd: ArrayLike) -> Array: ...
    def mass_matrix(self, q: ArrayLike) -> Array: ...
    def forward_dynamics(self, q: ArrayLike, qd: ArrayLike, tau: ArrayLike) -> Array: ...
    def ik(self, position_mm: ArrayLike, rotation: Optional[ArrayLike] = None,
           q_seed: Optional[ArrayLike] = None) -> IkResult: ...
    def to_urdf(self, path: Optional[str] = None) -> Optional[str]: ...


class PlanOutcome:
    status: str
    message: str
    summary_json: str
    key_s: Array
    key_q: Array
    trajectory: Optional[dict]
    servo: Optional[dict]
    simulation: Optional[dict]
    model: Model
    def save(self, dir: str) -> List[str]: ...


class SolveOutcome:
    status: str
    success: bool
    message: str
    objective: float
    summary_json: str
    x: Array
    phases: List[dict]
    def save(self, dir: str) -> List[str]: ...


def problems() -> List[str]: ...
def _plan(source: str, is_path: bool, sets: Sequence[str],
          log: Callable[[str], object]) -> PlanOutcome: ...
def _solve(source: str, is_path: bool, sets: Sequence[str],
           log: Callable[[str], object]) -> SolveOutcome: ...
def _solve_problem(problem: object, source: str, is_path: bool, sets: Sequence[str],
                   log: Callable[[str], object]) -> SolveOutcome: ...
