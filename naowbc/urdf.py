"""The one URDF reader: names, joint limits, shapes and frames of a robot description.

Read with ``xml.etree`` (no Pinocchio, no DART), so the scenario validator can check joint
and link names without loading a model (docs/design.md §2), the DART backend can drop
massless frames before DART sees the file, and the recording can draw the links' shapes.
Every URDF read by naowbc outside Pinocchio's and DART's own loaders goes through here.
"""

from __future__ import annotations

import dataclasses
import functools
import xml.etree.ElementTree as ET
from collections.abc import Collection, Mapping
from pathlib import Path
from types import MappingProxyType

from naowbc.errors import ModelError

__all__ = [
    "ModelNames",
    "Urdf",
    "UrdfJoint",
    "UrdfShape",
    "model_names",
    "parse_urdf",
    "read_urdf",
]


@dataclasses.dataclass(frozen=True)
class UrdfJoint:
    """A ``<joint>``: its name, type (``fixed`` when absent), parent and child links."""

    name: str
    type: str
    parent: str | None
    child: str | None


@dataclasses.dataclass(frozen=True)
class UrdfShape:
    """A primitive ``<visual>`` (or ``<collision>``) shape of a link, in the link frame.

    ``kind`` is ``box`` (``size`` = full extents x, y, z), ``cylinder`` (radius, length;
    axis along the shape's z) or ``sphere`` (radius,). ``rgba`` is None when the URDF
    gives no colour.
    """

    kind: str
    size: tuple[float, ...]
    xyz: tuple[float, float, float]
    rpy: tuple[float, float, float]
    rgba: tuple[float, ...] | None


def _floats(text: str | None, default: tuple[float, ...]) -> tuple[float, ...]:
    return tuple(float(x) for x in text.split()) if text else default


class Urdf:
    """A parsed URDF document (the ``<robot>`` element).

    Build it with :func:`read_urdf` (a file, cached) or :func:`parse_urdf` (text).
    """

    def __init__(self, root: ET.Element, source: str) -> None:
        if root.tag != "robot":
            raise ModelError(
                f"{source}: not a URDF file (top element <{root.tag}>, expected <robot>)"
            )
        self._root = root
        self.source = source
        #: Link names in file order.
        self.links: tuple[str, ...] = tuple(
            el.get("name", "") for el in root.findall("link") if el.get("name")
        )
        #: Links with an ``<inertial>`` element.
        self.massive_links: frozenset[str] = frozenset(
            el.get("name", "") for el in root.findall("link") if el.find("inertial") is not None
        )
        self.joints: tuple[UrdfJoint, ...] = tuple(
            UrdfJoint(
                el.get("name", ""),
                el.get("type", "fixed"),
                _attr(el.find("parent"), "link"),
                _attr(el.find("child"), "link"),
            )
            for el in root.findall("joint")
        )
        self.limits: Mapping[str, tuple[float, float]] = MappingProxyType(self._limits())

    def _limits(self) -> dict[str, tuple[float, float]]:
        """Position limits ``(lower, upper)`` of the movable joints.

        Position limits ``(lower, upper)`` of the movable revolute and prismatic joints
        with a ``<limit>`` element; a missing bound is 0, as Pinocchio's URDF parser reads
        it.
        """
        limits: dict[str, tuple[float, float]] = {}
        for el in self._root.findall("joint"):
            limit = el.find("limit")
            if not el.get("name") or el.get("type") not in ("revolute", "prismatic"):
                continue
            if limit is None:
                continue
            try:
                limits[el.get("name", "")] = (
                    float(limit.get("lower", "0")),
                    float(limit.get("upper", "0")),
                )
            except ValueError:
                raise ModelError(
                    f"{self.source}: joint {el.get('name')!r} has a non-numeric limit "
                    f"(lower={limit.get('lower')!r}, upper={limit.get('upper')!r})"
                ) from None
        return limits

    @property
    def movable_joints(self) -> tuple[str, ...]:
        """Names of the named non-fixed joints, in file order."""
        return tuple(j.name for j in self.joints if j.name and j.type != "fixed")

    def link_shapes(self) -> dict[str, list[UrdfShape]]:
        """The primitive shapes of each link.

        The primitive ``<visual>`` shapes of each link (``<collision>`` ones for links
        without visuals). Meshes are skipped; links without shapes are left out.
        """
        materials: dict[str, tuple[float, ...]] = {}
        for mat in self._root.iter("material"):
            color = mat.find("color")
            if mat.get("name") and color is not None and color.get("rgba"):
                materials[mat.get("name", "")] = _floats(color.get("rgba"), ())
        shapes: dict[str, list[UrdfShape]] = {}
        for link in self._root.findall("link"):
            found: list[UrdfShape] = []
            for element in link.findall("visual") or link.findall("collision"):
                geometry = element.find("geometry")
                if geometry is None:
                    continue
                origin = element.find("origin")
                xyz = _floats(_attr(origin, "xyz"), (0.0, 0.0, 0.0))
                rpy = _floats(_attr(origin, "rpy"), (0.0, 0.0, 0.0))
                rgba = None
                material = element.find("material")
                if material is not None:
                    color = material.find("color")
                    if color is not None and color.get("rgba"):
                        rgba = _floats(color.get("rgba"), ())
                    else:
                        rgba = materials.get(material.get("name", ""))
                for prim in geometry:
                    if prim.tag == "box":
                        size: tuple[float, ...] = _floats(prim.get("size"), (0.0, 0.0, 0.0))
                    elif prim.tag == "cylinder":
                        size = (float(prim.get("radius", 0)), float(prim.get("length", 0)))
                    elif prim.tag == "sphere":
                        size = (float(prim.get("radius", 0)),)
                    else:  # mesh or unknown: not a primitive
                        continue
                    found.append(UrdfShape(prim.tag, size, xyz, rpy, rgba))  # type: ignore[arg-type]
            if found:
                shapes[link.get("name", "")] = found
        return shapes

    def without_links(self, links: Collection[str | None]) -> str:
        """The URDF text without ``links`` and the joints whose child they are."""
        root = ET.fromstring(ET.tostring(self._root, encoding="unicode"))  # a copy
        for joint in root.findall("joint"):
            if _attr(joint.find("child"), "link") in links:
                root.remove(joint)
        for link in root.findall("link"):
            if link.get("name") in links:
                root.remove(link)
        return ET.tostring(root, encoding="unicode")


def _attr(element: ET.Element | None, name: str) -> str | None:
    return None if element is None else element.get(name)


def parse_urdf(text: str, source: str = "<urdf>") -> Urdf:
    """Parse URDF text; ``source`` names it in error messages.

    Raises :class:`naowbc.errors.ModelError` for text that is not a URDF document.
    """
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise ModelError(f"{source}: not a readable URDF file ({exc})") from None
    return Urdf(root, source)


def read_urdf(urdf_path: str | Path) -> Urdf:
    """Read a URDF file (cached while the file's size and modification time stay).

    Raises :class:`naowbc.errors.ModelError` when the file cannot be read or parsed.
    """
    path = Path(urdf_path).resolve()
    try:
        stat = path.stat()
    except OSError as exc:
        raise ModelError(f"{urdf_path}: cannot read the model ({exc.strerror})") from None
    return _read_cached(str(path), stat.st_mtime_ns, stat.st_size)


@functools.lru_cache(maxsize=32)
def _read_cached(path: str, _mtime_ns: int, _size: int) -> Urdf:
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as exc:
        raise ModelError(f"{path}: not a readable URDF file ({exc})") from None
    return Urdf(root, path)


@dataclasses.dataclass(frozen=True)
class ModelNames:
    """Names in a robot model: all links, and the movable (non-fixed) joints.

    ``link_order`` and ``joint_order`` keep the URDF's order for messages. ``limits`` maps
    a joint to its URDF position limits ``(lower, upper)`` (revolute and prismatic joints
    with a ``<limit>`` element; a missing bound is 0, as the URDF parser of Pinocchio
    reads it).
    """

    links: frozenset[str]
    joints: frozenset[str]
    link_order: tuple[str, ...] = dataclasses.field(default=(), compare=False)
    joint_order: tuple[str, ...] = dataclasses.field(default=(), compare=False)
    limits: Mapping[str, tuple[float, float]] = dataclasses.field(
        default_factory=dict, compare=False
    )

    def listed_links(self) -> tuple[str, ...]:
        """The link names in file order (sorted if no order is known)."""
        return self.link_order or tuple(sorted(self.links))

    def listed_joints(self) -> tuple[str, ...]:
        """The joint names in file order (sorted if no order is known)."""
        return self.joint_order or tuple(sorted(self.joints))


def model_names(urdf_path: str | Path) -> ModelNames:
    """Link names and non-fixed joint names of a URDF file, with the joints' limits.

    Raises :class:`naowbc.errors.ModelError` when the file cannot be read or parsed.
    """
    urdf = read_urdf(urdf_path)
    joints = urdf.movable_joints
    return ModelNames(frozenset(urdf.links), frozenset(joints), urdf.links, joints, urdf.limits)
