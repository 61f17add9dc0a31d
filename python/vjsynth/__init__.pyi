# Type stubs for vjsynth (the C++ module vjsynth._vjsynth). Kept in step with the module by
# python/tests/test_stubs.py: every public name, parameter, keyword and default.
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str

class InputError(ValueError):
    """Bad input: every problem, each naming the field (a JSON path or a keyword), the value and
    what was expected, as the CLI prints them before it exits with status 2."""
    problems: List[str]

class Geometry:
    """A joint: walls of the stationary link (world frame) and contacts of the moving link
    (moving frame at q = 0), as in a geometry file. Lengths in `length_unit`; immutable."""
    @staticmethod
    def from_file(path: str) -> Geometry:
        """Read and validate a geometry file."""
    @staticmethod
    def from_json(text: str, source: str = "geometry JSON") -> Geometry:
        """Parse geometry-file JSON; `source` names it in errors."""
    @staticmethod
    def from_dict(data: Mapping[str, Any], source: str = "geometry dict") -> Geometry:
        """Validate a dict of the geometry file's form (to_dict() gives one)."""
    @staticmethod
    def from_family(type: str, variation: int = 1, *, theta_deg: float = 76.0, ch1: float = 1.0, ch2: float = 1.0,
                    radius: float = 0.1, radii: Optional[Sequence[float]] = None, offset: Optional[float] = None,
                    start_offset: Optional[float] = None, clearance: float = 0.0,
                    clearance2: Optional[float] = None, shapes: Sequence[str] = []) -> Geometry:
        """A joint family's generator (`vjsynth geometry TYPE`); defaults are Appendix A.2's joint."""
    @property
    def theta_deg(self) -> float:
        """Translation angle of the second direction [deg]."""
    @property
    def theta_rad(self) -> float:
        """Translation angle of the second direction [rad]."""
    @property
    def length_unit(self) -> Optional[str]:
        """'mm', 'cm', 'm', 'in', or None (the thesis's joint units)."""
    @property
    def contacts(self) -> List[Dict[str, Any]]:
        """Dicts of name, center (x, y) [moving frame], radius, shape."""
    @property
    def walls(self) -> List[Dict[str, Any]]:
        """Dicts of points (read-only (n, 2) array, world frame), closed, and bulges (one per edge: tan(sweep / 4) of its arc, counter-clockwise positive; 0 a straight edge)."""
    @property
    def window(self) -> Optional[Tuple[float, float]]:
        """The file's x-range to analyse [length], or None."""
    @property
    def generator(self) -> Optional[Dict[str, Any]]:
        """How the joint was made ({type, variation, parameters, source}), or None."""
    def with_walls_from_dxf(self, path: str, *, layer: str = "STATIONARY_LINK", chord_tol: Optional[float] = None,
                            join_tol: Optional[float] = None, strict: bool = False) -> Tuple[Geometry, Dict[str, Any]]:
        """This joint with its stationary link read from a CAD drawing: (geometry, report), units converted."""
    def to_dict(self) -> Dict[str, Any]:
        """The geometry file's JSON as a dict."""
    def to_json(self) -> str:
        """The geometry file's text."""
    def save(self, path: str, *, force: bool = False) -> None:
        """Write the geometry file atomically."""
    def draw(self, *, show_peak: bool = True) -> str:
        """The joint drawn as SVG text (`vjsynth draw --show-peak`)."""
    def animate(self, *, frames: int = 48) -> str:
        """The link moving along its path, SVG text with SMIL (`vjsynth animate`)."""
    def filmstrip(self, *, panels: int = 8, frames: int = 48) -> str:
        """The same motion as a filmstrip (`vjsynth animate --filmstrip`)."""
    def to_dxf(self, path: str, *, units: Optional[str] = None, force: bool = False) -> None:
        """The joint's CAD profiles as DXF (`vjsynth export --dxf`)."""

class Reach:
    """The reachable undesired rotation's certified bracket (eval --json's reachable_* fields)."""
    @property
    def rotation_rad(self) -> float:
        """Proved reachable rotation (a lower bound) [rad]."""
    @property
    def rotation_deg(self) -> float:
        """Proved reachable rotation (a lower bound) [deg]."""
    @property
    def rotation_upper_rad(self) -> Optional[float]:
        """Certified upper bound [rad]; None with point contacts."""
    @property
    def rotation_upper_deg(self) -> Optional[float]:
        """Certified upper bound on the reachable rotation [deg]; None with point contacts."""
    @property
    def argmax(self) -> Dict[str, float]:
        """A reachable pose where rotation_rad is attained: x, y [length], psi_rad."""
    @property
    def escapes(self) -> bool:
        """Proved: a certified path turns the link to the limit."""
    @property
    def may_escape(self) -> bool:
        """Undecided: a work limit was hit with the upper bound at the limit."""
    @property
    def tight(self) -> bool:
        """The bracket is within tol_deg."""
    @property
    def stopped_by(self) -> Optional[str]:
        """None, or the work limit that ended the search."""
    @property
    def translation(self) -> float:
        """Proved reachable undesired translation [length]."""
    @property
    def translation_upper(self) -> Optional[float]:
        """Its certified upper bound [length], or None when unbounded."""
    @property
    def escape_witness(self) -> npt.NDArray[np.float64]:
        """When escapes: (n, 3) poses [x, y, psi_rad] joined by certified moves."""
    @property
    def tol_deg(self) -> float:
        """The bracket width aimed at [deg]."""
    @property
    def psi_limit_deg(self) -> float:
        """Rotation at which the link counts as escaped [deg]."""
    @property
    def seconds(self) -> float:
        """The search's own wall time [s]."""
    @property
    def work(self) -> Dict[str, int]:
        """cells, nodes, trials, rounds, levels, max_work."""
    def to_dict(self) -> Dict[str, Any]:
        """The reachable_* fields of `vjsynth eval --json`."""

class Evaluation:
    """The exact evaluation of a Geometry (`vjsynth eval`); attribute names are eval --json's fields."""
    @property
    def geometry(self) -> Geometry:
        """The Geometry evaluated."""
    @property
    def method(self) -> str:
        """'exact'."""
    @property
    def blocked(self) -> bool:
        """The desired path is blocked."""
    @property
    def block(self) -> Optional[Dict[str, Any]]:
        """Where the path is first blocked, or None."""
    @property
    def max_undesired_rotation_rad(self) -> float:
        """Slice measure [rad]."""
    @property
    def max_undesired_rotation_deg(self) -> float:
        """Slice measure: max over the window of the largest |psi| at fixed x [deg]."""
    @property
    def argmax_x(self) -> float:
        """Reference-point x where the slice measure is reached [length]."""
    @property
    def argmax_psi_rad(self) -> float:
        """The signed rotation at argmax_x [rad]."""
    @property
    def argmax_psi_deg(self) -> float:
        """The signed rotation at argmax_x [deg]."""
    @property
    def rotation_unbounded(self) -> bool:
        """The slice reaches psi_limit_deg somewhere."""
    @property
    def psi_limit_deg(self) -> float:
        """Rotation at which the link counts as free [deg]."""
    @property
    def max_undesired_translation(self) -> Optional[float]:
        """Largest |y - y_d(x)| at fixed x [length]; None when unbounded."""
    @property
    def argmax_translation_x(self) -> float:
        """Where it is reached [length]."""
    @property
    def translation_unbounded(self) -> bool:
        """The component's y is unbounded somewhere."""
    @property
    def window(self) -> Tuple[float, float]:
        """The x-range analysed [length]."""
    @property
    def window_source(self) -> str:
        """'option', 'file' or 'default'."""
    @property
    def converged(self) -> bool:
        """False if some psi search hit its trial cap."""
    @property
    def seconds(self) -> float:
        """The slice evaluation's own wall time [s]."""
    @property
    def work(self) -> int:
        """Slice computations."""
    @property
    def length_unit(self) -> Optional[str]:
        """The unit of every length here, or None."""
    @property
    def theta_deg(self) -> float:
        """The joint's translation angle [deg]."""
    @property
    def profile(self) -> Dict[str, npt.NDArray[Any]]:
        """Read-only arrays sorted by x: x, psi_plus_rad, psi_minus_rad, translation, desired_feasible."""
    @property
    def play_probe(self) -> Optional[Dict[str, Any]]:
        """The degeneracy check (eval --json's play_probe), or None with play_probe=0."""
    @property
    def reachable(self) -> Optional[Reach]:
        """The reachable bracket, or None with reachable=False."""
    def to_dict(self) -> Dict[str, Any]:
        """`vjsynth eval --json`'s object, key for key."""

class Spec:
    """A synthesis spec (specs/README.md), validated on construction; immutable."""
    @staticmethod
    def from_file(path: str) -> Spec:
        """Read and validate a spec file."""
    @staticmethod
    def from_json(text: str, source: str = "spec JSON") -> Spec:
        """Parse spec JSON."""
    @staticmethod
    def from_dict(data: Mapping[str, Any], source: str = "spec dict") -> Spec:
        """Validate a dict of the spec file's form."""
    @property
    def name(self) -> str:
        """Output folder name."""
    @property
    def theta_deg(self) -> float:
        """Target translation angle [deg]."""
    @property
    def types(self) -> List[str]:
        """Joint types to synthesize."""
    @property
    def max_size_mm(self) -> float:
        """Largest extent of the contacts, radii included [mm]."""
    @property
    def defaults_used(self) -> List[str]:
        """The defaults this spec took."""
    @property
    def optimizer(self) -> Dict[str, Any]:
        """algorithm, max_evaluations, tolerance, seed."""
    def to_dict(self) -> Dict[str, Any]:
        """The spec as given."""

class Result:
    """One type synthesized for a spec; to_dict() is the CLI's summary.json."""
    @property
    def type(self) -> str: ...
    @property
    def variation(self) -> int: ...
    @property
    def ok(self) -> bool:
        """Every constraint holds on the result."""
    @property
    def status(self) -> str:
        """The optimizer's termination, as summary.json has it."""
    @property
    def status_words(self) -> str:
        """'ok', 'budget used', 'no valid design found: <finding>', 'no valid design exists: <why>', 'cannot be built'."""
    @property
    def message(self) -> str: ...
    @property
    def evaluations(self) -> int: ...
    @property
    def seconds(self) -> float: ...
    @property
    def objective_rad(self) -> Optional[float]:
        """The certified upper bound on the reachable rotation that synthesis minimized [rad]; None when infeasible."""
    @property
    def objective_deg(self) -> Optional[float]: ...
    @property
    def max_undesired_rotation_rad(self) -> float:
        """The result's slice measure [rad]."""
    @property
    def max_undesired_rotation_deg(self) -> float:
        """The result's slice measure [deg]."""
    @property
    def design(self) -> Dict[str, float]:
        """The design vector found: name -> value [mm]."""
    @property
    def constraints(self) -> List[Dict[str, Any]]:
        """name, value, sense, bound, satisfied, yes_no."""
    @property
    def geometry(self) -> Geometry: ...
    @property
    def evaluation(self) -> Evaluation: ...
    def to_dict(self) -> Dict[str, Any]:
        """The CLI's summary.json."""

class Comparison:
    """Every type of a spec synthesized and compared (`vjsynth compare`)."""
    @property
    def results(self) -> List[Result]: ...
    @property
    def rows(self) -> List[Dict[str, Any]]:
        """comparison.json's rows."""
    @property
    def recommended(self) -> Optional[str]: ...
    def markdown(self) -> str:
        """comparison.md's text."""

class Sweep:
    """A sweep's points in point order; columns are read-only arrays."""
    @property
    def factors(self) -> Dict[str, npt.NDArray[np.float64]]: ...
    @property
    def types(self) -> List[str]: ...
    @property
    def sweep_id(self) -> str: ...
    @property
    def index(self) -> npt.NDArray[np.int64]: ...
    @property
    def type(self) -> List[str]: ...
    def values(self, factor: str) -> npt.NDArray[np.float64]:
        """Each point's value of one factor."""
    @property
    def built(self) -> npt.NDArray[np.bool_]: ...
    @property
    def blocked(self) -> npt.NDArray[np.bool_]: ...
    @property
    def escapes(self) -> npt.NDArray[np.bool_]: ...
    @property
    def rotation_deg(self) -> npt.NDArray[np.float64]:
        """Slice measure [deg]."""
    @property
    def reachable_upper_deg(self) -> npt.NDArray[np.float64]:
        """The reachable rotation's certified upper bound [deg]."""
    def to_csv(self) -> str:
        """The CLI's sweep.csv text."""
    def chart_svg(self, type: str) -> str:
        """The CLI's heat map or main-effect plot of one type."""
    def __len__(self) -> int: ...

def joint_types() -> List[str]:
    """The joint families vjsynth knows."""
def synthesizable_types() -> List[str]:
    """The families synthesize, compare and sweep build."""
def evaluate(geometry: Geometry, *, window: Optional[Tuple[float, float]] = None, samples: int = 60,
             psi_limit_deg: float = 45.0, reachable: bool = True, reach_tol_deg: float = 0.001,
             reach_max_work: int = 200000, play_probe: float = 1e-09) -> Evaluation:
    """Evaluate a Geometry exactly, as `vjsynth eval`; releases the GIL."""
def reachable(geometry: Geometry, slice: Optional[Evaluation] = None, *, window: Optional[Tuple[float, float]] = None,
              samples: int = 60, psi_limit_deg: float = 45.0, reach_tol_deg: float = 0.001,
              reach_max_work: int = 200000) -> Reach:
    """The reachable rotation's certified bracket; releases the GIL."""
def synthesize(spec: Spec, type: str, *, progress: Optional[Callable[[str], None]] = None) -> Result:
    """Synthesize one joint type, as `vjsynth synth`; releases the GIL."""
def compare(spec: Spec, *, progress: Optional[Callable[[str], None]] = None) -> Comparison:
    """Synthesize and compare every type of the spec, as `vjsynth compare`."""
def sweep(spec: Spec, vary: Union[Mapping[str, Sequence[float]], str, Sequence[str]], *, types: Optional[Sequence[str]] = None,
          optimize: bool = False, shard: Tuple[int, int] = (0, 1), threads: Optional[int] = None,
          progress: Optional[Callable[[int, int], None]] = None) -> Sweep:
    """Sweep design factors, as `vjsynth sweep`."""
def analyses() -> List[str]:
    """The analyses vjsynth has: ["tolerance", ...]."""
def analyse(geometry: Geometry, analysis: str, request: Mapping[str, Any], *, threads: int = 0) -> Dict[str, Any]:
    """Run an analysis (docs/tolerance.md); returns its document, as `vjsynth <analysis>` writes it; releases the GIL."""
def tolerance_samples(geometry: Geometry, request: Mapping[str, Any], first: int, count: int, *,
                      threads: int = 0) -> List[Dict[str, Any]]:
    """Monte-Carlo parts first .. first + count - 1 of a tolerance request; releases the GIL."""
def drive(geometry: Geometry, *, friction: float, force: Tuple[float, float], moment: float = 0.0,
          at: Tuple[float, float] = (0.0, 0.0), actuator_at: Tuple[float, float] = (0.0, 0.0), poses: int = 200,
          contact_friction: Mapping[str, float] = {}) -> Dict[str, Any]:
    """Drive the link along its path against friction, as `vjsynth drive --json` (docs/drive.md)."""
def classify(*, theta_deg: float = 75.0, ch1: float = 1.0, ch2: float = 1.0, radius: float = 0.1,
             sweeps: bool = False) -> List[Dict[str, Any]]:
    """The thesis's validity tables computed, as `vjsynth classify --json`."""
def doe(type: str = "P2P2") -> Dict[str, Any]:
    """The thesis's design of experiments, as `vjsynth doe --json`."""
