"""Object descriptions: the specs, the catalog of the paper's 55 objects, and their validation.

Paper: "The 55 Objects in Pick-Up Experiment" (SPEC section 9). The paper lists the objects and
their categories only; every physical number (size, mass, friction, stiffness, crush limit) lives
as data in ``data/objects.yaml`` with a short ``basis`` saying where it comes from.

An object is one primitive (box, cylinder or sphere) at the real object's size; irregular objects
take their nearest primitive. This module is pure Python (PyYAML reads the files; no pybullet),
so tools and tests can use it without the simulator.

Writing an object file by hand::

    name: mug
    shape: cylinder          # box | cylinder | sphere
    size_m: [0.04, 0.09]     # box [x, y, z]; cylinder [radius, height]; sphere [radius]
    mass_kg: 0.25
    friction: 0.4
    stiffness_n_per_m: 3000  # optional; omitted = rigid
    crush_force_n: 15        # optional; omitted = does not break
"""

from __future__ import annotations

import difflib
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import yaml

SHAPES = ("box", "cylinder", "sphere")
CATEGORIES = (
    "calibration",
    "unseen",
    "slippery",
    "rough",
    "hard",
    "soft",
    "irregular",
    "large",
    "small",
    "heavy",
    "fragile",
)

#: How many numbers ``size_m`` holds for each shape, and what they mean.
SIZE_LAYOUT = {"box": ("x", "y", "z"), "cylinder": ("radius", "height"), "sphere": ("radius",)}
#: Every full extent of the placed object (bounding box in the world frame) must lie in here.
EXTENT_RANGE_M = (0.005, 0.5)
MASS_MAX_KG = 5.0
#: contact stiffness of a compliant object per fingertip (N/m): from a toy foam ball to an egg shell
STIFFNESS_RANGE_N_PER_M = (10.0, 1.0e6)
FRICTION_MAX = 2.0
REQUIRED_FIELDS = ("name", "shape", "size_m", "mass_kg", "friction")
NAME_PATTERN = re.compile(r"^[a-z0-9_]+$")
YAML_SUFFIXES = (".yaml", ".yml")


class ObjectSpecError(ValueError):
    """Bad object description.

    Attributes: ``source`` (file path or ``'<dict>'``), ``field`` (the offending field, or None when
    the problem is with the whole description) and ``problem`` (what is wrong and what is allowed).
    """

    def __init__(self, source: str, field: str | None, problem: str) -> None:
        self.source = str(source)
        self.field = field
        self.problem = problem
        where = f"{self.source}: field '{field}'" if field is not None else self.source
        super().__init__(f"{where}: {problem}")

    def __reduce__(self):
        # rebuilt from its three parts, so a worker process can send it back whole
        return type(self), (self.source, self.field, self.problem)


class UnknownObjectError(KeyError):
    """An object name that is not in the catalog.

    Attributes: ``name`` (as asked for) and ``suggestions`` (closest catalog names, best first).
    """

    def __init__(self, name: str, suggestions: list[str] | None = None) -> None:
        self.name = name
        self.suggestions = list(suggestions or [])
        super().__init__(name)

    def __str__(self) -> str:
        msg = f"unknown object {self.name!r}"
        if self.suggestions:
            msg += "; closest catalog names: " + ", ".join(self.suggestions)
        else:
            msg += "; no catalog name is close (see data/objects.yaml for the list)"
        return msg


@dataclass(frozen=True)
class ObjectSpec:
    """One graspable object, approximated by a primitive at its real size.

    ``size_m``: box (x, y, z) full extents; cylinder (radius, height); sphere (radius,).
    ``friction`` is the Coulomb coefficient against the fingertip skin; ``stiffness_n_per_m`` a
    contact stiffness (None = rigid); ``crush_force_n`` the squeeze that breaks it: the force
    pressing its two sides together, i.e. half the summed fingertip normal forces of an opposed
    grasp (None = unbreakable). ``lying`` (cylinders only) lays the axis
    along world x instead of upright.
    """

    name: str
    shape: str
    size_m: tuple[float, ...]
    mass_kg: float
    friction: float
    stiffness_n_per_m: float | None = None
    crush_force_n: float | None = None
    categories: tuple[str, ...] = ()
    basis: str = ""
    lying: bool = False
    color_rgba: tuple[float, float, float, float] = field(default=(0.8, 0.5, 0.3, 1.0))

    def __post_init__(self) -> None:
        values = _validated({f.name: getattr(self, f.name) for f in fields(self)}, "<ObjectSpec>")
        for key, value in values.items():
            object.__setattr__(self, key, value)

    # -- derived helpers ----------------------------------------------------------------------
    @property
    def extents_m(self) -> tuple[float, float, float]:
        """Full bounding-box extents (x, y, z) in the world frame as placed on the table."""
        return _extents(self.shape, self.size_m, self.lying)

    @property
    def height_m(self) -> float:
        """Height of the placed object above the table."""
        return self.extents_m[2]

    @property
    def is_fragile(self) -> bool:
        """True if a large enough squeeze breaks it (it has a ``crush_force_n``)."""
        return self.crush_force_n is not None

    @property
    def is_rigid(self) -> bool:
        """True if it has no contact stiffness of its own."""
        return self.stiffness_n_per_m is None

    def min_grip_force_n(self, g: float = 9.81) -> float:
        """Least total normal force m*g/mu that holds it in a two-sided friction grasp."""
        return self.mass_kg * g / self.friction

    def to_dict(self) -> dict[str, Any]:
        """Plain dict (tuples as lists, None fields left out) that :func:`object_from_dict` reads
        back."""
        out: dict[str, Any] = {}
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None:
                continue
            out[f.name] = list(value) if isinstance(value, tuple) else value
        return out

    @classmethod
    def from_dict(cls, d: Mapping[str, Any], source: str = "<dict>") -> ObjectSpec:
        """Same as :func:`object_from_dict`."""
        return object_from_dict(d, source)


ALLOWED_FIELDS = tuple(f.name for f in fields(ObjectSpec))


# -- validation -------------------------------------------------------------------------------
def normalise_name(name: str) -> str:
    """Lowercase, trim, spaces/hyphens to underscores: 'Tennis Ball' -> 'tennis_ball'."""
    return re.sub(r"[\s\-]+", "_", name.strip().lower())


def _extents(shape: str, size: tuple[float, ...], lying: bool) -> tuple[float, float, float]:
    if shape == "box":
        return (size[0], size[1], size[2])
    if shape == "cylinder":
        r, h = size
        return (h, 2 * r, 2 * r) if lying else (2 * r, 2 * r, h)
    return (2 * size[0],) * 3


def _number(value: Any, source: str, name: str, what: str = "a number") -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        hint = ""
        if isinstance(value, str):
            try:
                float(value)
                hint = " (YAML reads a bare 5e-3 as text: write 0.005 or 5.0e-3)"
            except ValueError:
                pass
        raise ObjectSpecError(source, name, f"{value!r} is not {what}{hint}")
    number = float(value)
    if not math.isfinite(number):
        raise ObjectSpecError(source, name, f"{value!r} is not {what} (must be finite)")
    return number


def _in_range(value: Any, source: str, name: str, lo: float, hi: float | None, unit: str) -> float:
    """A number with lo < value (<= hi); message says the allowed range."""
    bound = f"{lo:g} < {name} <= {hi:g}" if hi is not None else f"> {lo:g}"
    allowed = f"allowed: {bound} {unit}".rstrip()
    number = _number(value, source, name, f"a number; {allowed}")
    if not (number > lo and (hi is None or number <= hi)):
        raise ObjectSpecError(source, name, f"{value!r} is out of range; {allowed}")
    return number


def _validated(d: Mapping[str, Any], source: str) -> dict[str, Any]:
    """Check every known field of ``d`` and return them normalised (tuples, floats, names)."""
    out: dict[str, Any] = {}

    name = d.get("name")
    if not isinstance(name, str) or not name.strip():
        raise ObjectSpecError(source, "name", f"{name!r} is not a non-empty string")
    name = normalise_name(name)
    if not NAME_PATTERN.match(name):
        raise ObjectSpecError(
            source,
            "name",
            f"{d['name']!r} is not allowed; allowed: lowercase letters, digits and underscores "
            "(spaces and hyphens become underscores)",
        )
    out["name"] = name

    shape = d.get("shape")
    if shape not in SHAPES:
        raise ObjectSpecError(
            source, "shape", f"{shape!r} is not allowed; allowed: {', '.join(SHAPES)}"
        )
    out["shape"] = shape

    layout = SIZE_LAYOUT[shape]
    expected = f"{shape} needs [{', '.join(layout)}] in metres"
    size = d.get("size_m")
    if isinstance(size, int | float) and not isinstance(size, bool) and shape == "sphere":
        size = [size]  # a sphere's radius alone is unambiguous
    if not isinstance(size, list | tuple):
        raise ObjectSpecError(source, "size_m", f"{size!r} is not a list; {expected}")
    if len(size) != len(layout):
        raise ObjectSpecError(
            source, "size_m", f"{list(size)!r} has {len(size)} value(s); {expected}"
        )
    numbers = []
    for part, value in zip(layout, size, strict=True):
        number = _number(value, source, "size_m", f"a number ({part}); {expected}")
        if number <= 0:
            raise ObjectSpecError(source, "size_m", f"{part} {value!r} must be positive")
        numbers.append(number)
    out["size_m"] = tuple(numbers)

    lying = d.get("lying", False)
    if not isinstance(lying, bool):
        raise ObjectSpecError(source, "lying", f"{lying!r} is not allowed; allowed: true, false")
    if lying and shape != "cylinder":
        raise ObjectSpecError(
            source, "lying", f"only cylinders can lie (axis along x); this is a {shape}"
        )
    out["lying"] = lying

    lo, hi = EXTENT_RANGE_M
    for axis, extent in zip("xyz", _extents(shape, out["size_m"], lying), strict=True):
        if not lo <= extent <= hi:
            raise ObjectSpecError(
                source,
                "size_m",
                f"{list(size)!r} makes the placed object {extent:g} m along {axis}; "
                f"allowed: every full extent within {lo:g}..{hi:g} m",
            )

    out["mass_kg"] = _in_range(d.get("mass_kg"), source, "mass_kg", 0.0, MASS_MAX_KG, "kg")
    out["friction"] = _in_range(d.get("friction"), source, "friction", 0.0, FRICTION_MAX, "")

    k = d.get("stiffness_n_per_m")
    if k is not None:
        lo, hi = STIFFNESS_RANGE_N_PER_M
        k = _number(k, source, "stiffness_n_per_m", f"a number; allowed: {lo:g}..{hi:g} N/m")
        if not lo <= k <= hi:
            raise ObjectSpecError(
                source,
                "stiffness_n_per_m",
                f"{d['stiffness_n_per_m']!r} is out of the physical range; allowed: {lo:g}..{hi:g} "
                "N/m (a balloon is ~500, a tennis ball ~24000, an egg shell ~3e5; omit it for a "
                "rigid object)",
            )
    out["stiffness_n_per_m"] = k
    crush = d.get("crush_force_n")
    out["crush_force_n"] = (
        None if crush is None else _in_range(crush, source, "crush_force_n", 0.0, None, "N")
    )
    if out["crush_force_n"] is not None and k is None:
        lo, hi = STIFFNESS_RANGE_N_PER_M
        raise ObjectSpecError(
            source,
            "stiffness_n_per_m",
            "missing; an object with a damage limit (crush_force_n) gives before it breaks: give "
            f"its wall or body stiffness, allowed: {lo:g}..{hi:g} N/m",
        )

    cats = d.get("categories", ())
    if isinstance(cats, str):
        cats = [cats]
    if not isinstance(cats, list | tuple):
        raise ObjectSpecError(
            source, "categories", f"{cats!r} is not a list; allowed: {', '.join(CATEGORIES)}"
        )
    clean: list[str] = []
    for cat in cats:
        key = normalise_name(cat) if isinstance(cat, str) else cat
        if key not in CATEGORIES:
            raise ObjectSpecError(
                source,
                "categories",
                f"{cat!r} is not allowed; allowed: {', '.join(CATEGORIES)}",
            )
        if key not in clean:
            clean.append(key)
    out["categories"] = tuple(clean)
    if "fragile" in clean and out["crush_force_n"] is None:
        raise ObjectSpecError(
            source, "crush_force_n", "missing; a 'fragile' object needs the squeeze that breaks it"
        )

    basis = d.get("basis", "")
    if basis is None:
        basis = ""
    if not isinstance(basis, str):
        raise ObjectSpecError(source, "basis", f"{basis!r} is not a string")
    out["basis"] = basis.strip()

    rgba = d.get("color_rgba", (0.8, 0.5, 0.3, 1.0))
    rule = "allowed: four numbers [r, g, b, a], each 0..1"
    if not isinstance(rgba, list | tuple) or len(rgba) != 4:
        raise ObjectSpecError(source, "color_rgba", f"{rgba!r} is not allowed; {rule}")
    colour = tuple(_number(c, source, "color_rgba", f"a number; {rule}") for c in rgba)
    if not all(0.0 <= c <= 1.0 for c in colour):
        raise ObjectSpecError(source, "color_rgba", f"{list(rgba)!r} is out of range; {rule}")
    out["color_rgba"] = colour
    return out


def object_from_dict(d: Mapping[str, Any], source: str = "<dict>") -> ObjectSpec:
    """Validate one object description and build its :class:`ObjectSpec`.

    Every problem raises :class:`ObjectSpecError` naming ``source``, the field and what is allowed.
    """
    source = str(source)
    if not isinstance(d, Mapping):
        raise ObjectSpecError(
            source,
            None,
            f"expected a mapping of fields ({', '.join(REQUIRED_FIELDS)}, ...), "
            f"got {type(d).__name__}",
        )
    unknown = [k for k in d if k not in ALLOWED_FIELDS]
    if unknown:
        close = difflib.get_close_matches(str(unknown[0]), ALLOWED_FIELDS, n=1)
        hint = f" (did you mean '{close[0]}'?)" if close else ""
        raise ObjectSpecError(
            source,
            str(unknown[0]),
            f"unknown field{hint}; allowed fields: {', '.join(ALLOWED_FIELDS)}",
        )
    for key in REQUIRED_FIELDS:
        if key not in d:
            raise ObjectSpecError(
                source, key, f"missing; required fields: {', '.join(REQUIRED_FIELDS)}"
            )
    values = _validated(d, source)
    return ObjectSpec(**values)


# -- files ------------------------------------------------------------------------------------
def _read_yaml(path: Path) -> Any:
    source = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ObjectSpecError(source, None, "file not found") from None
    except (OSError, UnicodeDecodeError) as e:
        raise ObjectSpecError(source, None, f"cannot read file: {e}") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" at line {mark.line + 1}, column {mark.column + 1}" if mark else ""
        problem = getattr(e, "problem", None) or str(e)
        raise ObjectSpecError(source, None, f"YAML does not parse{where}: {problem}") from None


def load_object_file(path: str | Path) -> ObjectSpec:
    """Read one YAML file holding one object mapping."""
    path = Path(path)
    data = _read_yaml(path)
    if isinstance(data, Mapping) and "objects" in data:
        raise ObjectSpecError(
            str(path),
            None,
            "this is a catalog (top-level 'objects'), not one object; "
            "use load_catalog or load_objects",
        )
    return object_from_dict(data, str(path))


def _catalog_entries(path: Path) -> list[Any]:
    data = _read_yaml(path)
    if not isinstance(data, Mapping) or not isinstance(data.get("objects"), list):
        raise ObjectSpecError(
            str(path), "objects", "a catalog file needs a top-level 'objects:' list of objects"
        )
    return data["objects"]


def _entry_source(path: Path, index: int, entry: Any) -> str:
    label = f"objects[{index}]"
    if isinstance(entry, Mapping) and isinstance(entry.get("name"), str):
        label += f" {entry['name']!r}"
    return f"{path} ({label})"


def _parse_catalog(path: Path) -> tuple[list[ObjectSpec], list[ObjectSpecError]]:
    specs: list[ObjectSpec] = []
    errors: list[ObjectSpecError] = []
    seen: dict[str, int] = {}
    for i, entry in enumerate(_catalog_entries(path)):
        source = _entry_source(path, i, entry)
        try:
            spec = object_from_dict(entry, source)
        except ObjectSpecError as e:
            errors.append(e)
            continue
        if spec.name in seen:
            errors.append(
                ObjectSpecError(
                    source,
                    "name",
                    f"duplicate name {spec.name!r} (first at objects[{seen[spec.name]}]); "
                    "names must be unique",
                )
            )
            continue
        seen[spec.name] = i
        specs.append(spec)
    return specs, errors


def load_catalog(path: str | Path | None = None) -> dict[str, ObjectSpec]:
    """Read a catalog file (``{"objects": [...]}``) into ``{name: spec}`` in file order.

    Defaults to ``hinst.paths.CATALOG``. Raises the first :class:`ObjectSpecError` (a broken entry
    or a duplicate name).
    """
    if path is None:
        from hinst.paths import CATALOG

        path = CATALOG
    specs, errors = _parse_catalog(Path(path))
    if errors:
        raise errors[0]
    return {spec.name: spec for spec in specs}


def practice_objects(path: str | Path | None = None) -> dict[str, ObjectSpec]:
    """The tongs teaching and practice objects (``data/practice_objects.yaml``)."""
    if path is None:
        from hinst.paths import PRACTICE_OBJECTS

        path = PRACTICE_OBJECTS
    return load_catalog(path)


def suggest_names(key: str, names: list[str], n: int = 5) -> list[str]:
    """Up to ``n`` of ``names`` close to ``key`` (a normalised name, :func:`normalise_name`):
    close spellings first, then names that contain it or that it contains, else looser
    spellings; for the "unknown object" messages."""
    out = difflib.get_close_matches(key, names, n=n, cutoff=0.6)
    for name in names:
        if len(out) >= n:
            break
        if name not in out and key and (key in name or name in key):
            out.append(name)
    if not out:
        out = difflib.get_close_matches(key, names, n=n, cutoff=0.3)
    return out[:n]


def resolve_object(
    name_or_path: str | Path, catalog: Mapping[str, ObjectSpec] | str | Path | None = None
) -> ObjectSpec:
    """An object from a YAML file path, or by catalog name.

    Names match case-insensitively, with spaces or hyphens for underscores ('Tennis Ball').
    An unknown name raises :class:`UnknownObjectError` with up to five close catalog names.
    """
    text = str(name_or_path)
    if text.lower().endswith(YAML_SUFFIXES) or Path(text).is_file():
        return load_object_file(text)
    if catalog is None or isinstance(catalog, str | Path):
        catalog = load_catalog(catalog)
    key = normalise_name(text)
    if key in catalog:
        return catalog[key]
    raise UnknownObjectError(text, suggest_names(key, list(catalog)))


def load_objects(path: str | Path) -> tuple[list[ObjectSpec], list[ObjectSpecError]]:
    """Every object under ``path``, with the problems found instead of raising on the first.

    ``path`` is a folder of ``*.yaml``/``*.yml`` files (one object each, read in file-name order;
    a broken file becomes an error and the rest still load), a catalog file (top-level
    ``objects``) or a single object file.
    """
    path = Path(path)
    if path.is_dir():
        specs: list[ObjectSpec] = []
        errors: list[ObjectSpecError] = []
        seen: dict[str, str] = {}
        files = sorted(
            (p for p in path.iterdir() if p.is_file() and p.suffix.lower() in YAML_SUFFIXES),
            key=lambda p: p.name,
        )
        for file in files:
            try:
                spec = load_object_file(file)
            except ObjectSpecError as e:
                errors.append(e)
                continue
            if spec.name in seen:
                errors.append(
                    ObjectSpecError(
                        str(file),
                        "name",
                        f"duplicate name {spec.name!r} (also in {seen[spec.name]})",
                    )
                )
                continue
            seen[spec.name] = str(file)
            specs.append(spec)
        return specs, errors
    try:
        data = _read_yaml(path)
    except ObjectSpecError as e:
        return [], [e]
    if isinstance(data, Mapping) and "objects" in data:
        try:
            return _parse_catalog(path)
        except ObjectSpecError as e:
            return [], [e]
    try:
        return [object_from_dict(data, str(path))], []
    except ObjectSpecError as e:
        return [], [e]
