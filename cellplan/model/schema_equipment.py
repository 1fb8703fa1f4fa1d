"""Cell equipment in the file format: feeders (pallets, rotating tables, bowls, magazines) and conveyors."""

from typing import Annotated, Literal, Union

from pydantic import Discriminator, Field, Tag, model_validator

from .schema_base import Model, Name, Pose, Shape, Vec2, Vec3
from .types import Angle, FilePath, Length, Rate, Ratio, Speed, Time


FeederKind = Literal["fixture_table", "pallet", "rotating_table", "vibratory_bowl", "magazine", "machine"]


class Latency(Model):
    """How late a robot learns that a station is ready: the sensor's response plus the PLC's scan."""

    sensor: Time = Field(0.0, ge=0, description="sensor response time")
    scan: Time = Field(0.0, ge=0, description="PLC scan (and bus) time")

    @property
    def total(self) -> float:
        return self.sensor + self.scan


class PickPose(Pose):
    """A pick pose of a feeder, in the feeder frame unless `relative_to` says otherwise."""

    name: Name | None = Field(None, description="name, to refer to it as FEEDER.NAME or in `tasks[].pick`")


class Pallet(Model):
    material: Literal["vacuum_formed", "injection_moulded", "metal"] = Field("injection_moulded", description="pallet kind (method.md §8)")
    rows: int = Field(1, ge=1, description="slots along the pallet y axis")
    columns: int = Field(1, ge=1, description="slots along the pallet x axis")
    layers: int = Field(1, ge=1, description="layers stacked along z")
    pitch: Vec2 = Field((0.0, 0.0), description="[row pitch along y, column pitch along x] in the pallet frame "
                        "(needed for a grid of more than one slot)")
    layer_height: Length = Field(0.0, description="distance between layers")
    first: Pose = Field(default_factory=Pose.model_construct, description="pick pose of slot (row 1, column 1) in the pallet frame")
    slots: tuple[Pose, ...] = Field((), description="a pattern instead of the grid: the pick poses of one layer's "
                                    "slots (position and yaw) in the pallet frame, in the order they are filled")
    rotate: tuple[Angle, ...] = Field((), description="per layer, bottom-up and cycled: the layer's pattern turned by "
                                      "this angle about its centre (e.g. [0, 90] interlocks the layers)")
    places: tuple[Pose, ...] = Field((), description="pallet places filled in turn, each a pallet's pose in the feeder "
                                     "frame (default: one, the feeder frame): a full pallet is exchanged "
                                     "(`reload_time`) while the next place fills (alternate A/B)")

    @model_validator(mode="after")
    def _grid_or_pattern(self):
        if not self.slots and self.rows * self.columns > 1 and "pitch" not in self.model_fields_set:
            raise ValueError("a grid of more than one slot needs `pitch` ([row pitch, column pitch]); or give `slots`")
        return self

    @property
    def count(self) -> int:
        """Slots in all: the pattern's (or the grid's) times the layers."""
        return (len(self.slots) or self.rows * self.columns) * self.layers

    @property
    def n_places(self) -> int:
        """Pallet places filled in turn (`places`, at least one)."""
        return max(1, len(self.places))


class RotatingTable(Model):
    positions: int = Field(..., ge=2, description="number of indexed positions")
    radius: Length = Field(..., gt=0, description="radius of the pick poses about the table axis")
    index_time: Time = Field(0.0, ge=0, description="time to index one position")
    work_position: int = Field(1, ge=1, description="the position the robot works at")
    pick: Pose = Field(default_factory=Pose.model_construct, description="pick pose at position 1, in the table frame")


class Door(Model):
    """A machine's door, interlocked: it opens before a robot reaches in and closes before the process runs."""

    open_time: Time = Field(..., ge=0, description="time to open")
    close_time: Time = Field(..., ge=0, description="time to close")


class Process(Model):
    """What a machine does with each part put into it (kind machine; docs/simulate.md, method.md §15)."""

    time: Time = Field(..., gt=0, description="process (cycle) time of one part")
    capacity: int = Field(1, ge=1, description="parts it holds (each processed on its own)")
    load_time: Time = Field(0.0, ge=0, description="the machine's own time after a part is put in, before the "
                            "process (clamping)")
    unload_time: Time = Field(0.0, ge=0, description="after the process, before the part may be picked (unclamping)")
    door: Door | None = Field(None, description="an interlocked door")
    start_on: Name | None = Field(None, description="a signal (a program's `set`) that must also be set, once per "
                                  "part, before the process starts")
    done: Name | None = Field(None, description="a signal the machine sets when a part's process has ended (a "
                              "program may `wait` for it)")


class Feeder(Model):
    name: Name = Field(..., description="unique name, also a frame name")
    kind: FeederKind = Field(..., description="feeder principle (method.md §8)")
    pose: Pose = Field(default_factory=Pose.model_construct, description="feeder frame")
    part: Name | None = Field(None, description="the product part this feeder presents")
    product: Name | None = Field(None, description="the product the part belongs to (default: the only one)")
    picks: tuple[PickPose, ...] = Field((), description="pick poses in the feeder frame")
    pallet: Pallet | None = Field(None, description="kind pallet: the slot grid")
    table: RotatingTable | None = Field(None, description="kind rotating_table: indexed positions")
    rate: Rate | None = Field(None, gt=0, description="parts per minute the feeder presents")
    capacity: int | None = Field(None, ge=1, description="parts it holds")
    reload_time: Time | None = Field(None, ge=0, description="time to refill it")
    tubes: int | None = Field(None, ge=1, description="magazine: number of tubes")
    process: Process | None = Field(None, description="kind machine: what it does with each part put into it")
    shapes: tuple[Shape, ...] = Field((), description="collision shapes in the feeder frame")
    latency: Latency = Field(default_factory=Latency.model_construct, description="signal latency of a part ready / the table in position")


ConveyorKind = Literal["chain", "belt", "roller"]


class ConveyorStop(Model):
    name: Name = Field(..., description="stop name; the frame CONVEYOR.NAME")
    at: Length | None = Field(None, ge=0, description="distance along the path from its start")
    pose: Pose | None = Field(None, description="the pick/place pose at the stop, in the conveyor frame")
    signal: Name | None = Field(None, description="a signal the stop sets when each part arrives (its part-present "
                                "sensor; a program may `wait` for it)")


class Conveyor(Model):
    name: Name = Field(..., description="unique name, also a frame name")
    kind: ConveyorKind = Field(..., description="sliding chain, belt or roller conveyor")
    pose: Pose = Field(default_factory=Pose.model_construct, description="conveyor frame; `path` is given in it")
    path: tuple[Vec3, ...] = Field(..., min_length=2, description="polyline of the transport path")
    width: Length | None = Field(None, gt=0, description="belt / chain width")
    speed: Speed = Field(..., gt=0, description="transport speed")
    stops: tuple[ConveyorStop, ...] = Field((), description="stop positions where robots pick or place")
    queue: int = Field(0, ge=0, description="pallets or parts that can wait in front of a stop")
    spacing: Length | None = Field(None, gt=0, description="distance between parts on the conveyor (arrivals every "
                                   "spacing / speed)")
    interval: Time | None = Field(None, gt=0, description="time between part arrivals (instead of spacing; default: "
                                  "a part is always waiting)")
    part: Name | None = Field(None, description="the part it carries")
    product: Name | None = Field(None, description="the product of that part")
    latency: Latency = Field(default_factory=Latency.model_construct, description="signal latency of a part arriving at a stop")




# --------------------------------------------------------------------------- #
# collision checking and presence scenarios (docs/collision.md)


class AllowedContact(Model):
    bodies: tuple[Name, Name] = Field(..., description="two bodies that may touch: an obstacle, feeder, conveyor or "
                                      "fence name, ROBOT (any of its bodies), ROBOT/LINK, ROBOT/gripper, ROBOT/part")
    reason: str | None = Field(None, description="why the contact is wanted (listed in the output)")


class Collision(Model):
    """How `cellplan simulate` certifies the cycle collision-free (docs/collision.md)."""

    link_radius: Length = Field(0.06, gt=0, description="radius of the capsules along links without geometry "
                                "(default 60 mm)")
    tolerance: Length = Field(1e-4, gt=0, description="a distance at most this is a contact (ε, default 0.1 mm)")
    clearance: Length = Field(0.0, ge=0, description="pairs closer than this over the cycle are a warning (default 0: "
                              "none)")
    fence_thickness: Length = Field(0.05, gt=0, description="thickness of the fence walls (default 50 mm)")
    decomposition_tolerance: Ratio = Field(0.10, gt=0, lt=1, description="a closed mesh whose slab hulls hold more "
                                           "air than this share of their volume is cut into convex pieces, each "
                                           "holding at most this share of air (default 10; docs/collision.md)")
    allowed_contacts: tuple[AllowedContact, ...] = Field((), description="contacts the cell wants (besides the "
                                                         "gripper and part at their pick and place)")


class Scenario(Model):
    """A presence scenario: a person interrupts a protective device at intervals (docs/collision.md)."""

    name: Name = Field(..., description="scenario name")
    device: Name = Field(..., description="the light curtain, floor mat or gate that is interrupted")
    every: int = Field(..., ge=1, description="once every this many units")
    duration: Time = Field(..., gt=0, description="how long the device stays interrupted")
    response: Literal["protective_stop", "reduced_speed"] = Field(
        "protective_stop", description="what the protected robots do: stop (with their `stopping` time) or slow down "
        "to the zone speed")
    speed: Ratio = Field(0.25, gt=0, le=1, description="reduced_speed: fraction of the programmed speed (default 25)")
    restart_delay: Time = Field(0.0, ge=0, description="after the device clears, before the robots resume")
    robots: tuple[Name, ...] = Field((), description="the robots it stops (default: the device's `protects`, else all)")


# --------------------------------------------------------------------------- #
# drives and control (the virtual ISO 9283 test, docs/iso9283.md)


class Drive(Model):
    joint: int = Field(..., ge=1, description="joint number, 1-based")
    gear_ratio: float = Field(1.0, gt=0, description="reducer ratio k_r (motor turns per joint turn)")
    motor_inertia: float = Field(0.0, ge=0, description="rotor inertia J_m on the motor side, kg m^2 (armature "
                                 "k_r^2 J_m)")
    viscous: float = Field(0.0, ge=0, description="viscous friction on the joint side, N m s/rad")
    coulomb: float = Field(0.0, ge=0, description="Coulomb friction on the joint side, N m")
    variation: Ratio = Field(0.0, ge=0, le=1, description="per-cycle random variation of the friction, percent "
                             "(uniform ±)")


class Control(Model):
    law: Literal["pd", "pd_gravity", "computed_torque"] = Field(
        "computed_torque", description="joint controller (method.md §7)")
    period: Time = Field(1e-3, gt=0, le=0.1, description="controller period (default 1 ms)")
    bandwidth: float = Field(10.0, gt=0, le=1000, description="closed-loop natural frequency, Hz: critically damped "
                             "gains K_p = ω², K_d = 2ω (scaled by the joint inertia for the PD laws)")
    kp: tuple[float, ...] | None = Field(None, description="per joint K_p instead of the bandwidth")
    kd: tuple[float, ...] | None = Field(None, description="per joint K_d instead of the bandwidth")


# --------------------------------------------------------------------------- #
# requirements (`cellplan check`)


class Clearances(Model):
    """`requirements.clearance` per class of pair (a class not given is not gated)."""

    environment: Length | None = Field(None, ge=0, description="a robot's link, gripper or held part against "
                                       "the fixed bodies: obstacles, fences, conveyors, feeders")
    robot: Length | None = Field(None, ge=0, description="bodies of two different robots")
    self: Length | None = Field(None, ge=0, description="two bodies of one robot (links, gripper, held part)")


class Requirements(Model):
    """What `cellplan check` gates a cell on, beyond its findings (docs/ci.md)."""

    takt: Time | None = Field(None, gt=0, description="the simulated cycle time must be at most this")
    clearance: Annotated[Union[Annotated[Annotated[Length, Field(ge=0)], Tag("length")],
                               Annotated[Clearances, Tag("classes")]],
                         Discriminator(lambda v: "classes" if isinstance(v, (dict, Clearances)) else "length")] | None = Field(
        None, description="every checked pair of bodies proven at least this far apart over the cycle: one length "
        "for every pair, or per class {environment, robot, self}")
    joint_margin: Angle | None = Field(None, ge=0, description="every task pose at least this far from a joint limit")
    manipulability: float | None = Field(None, ge=0, description="every task pose at least this manipulability")
    boundary_margin: Length | None = Field(None, ge=0, description="every task pose movable at least this far, its "
                                           "orientation held, before it is unreachable (the oriented margin; a pose "
                                           "without a solution: inside the workspace model at 20 mm)")
    safety_margin: Length | None = Field(None, ge=0, description="every light curtain and mat at least this much "
                                         "beyond its ISO 13855 distance")
    assembly: Literal["feasible"] | None = Field(None, description="feasible: every product can be assembled")
    iso9283: FilePath | None = Field(None, description="a spec YAML (as `iso9283 evaluate --spec` reads) the virtual "
                                     "ISO 9283 test of `iso9283_robot` must meet")
    iso9283_robot: Name | None = Field(None, description="the robot of the virtual test (default: the only robot)")
    severity: dict[str, Literal["error", "warning"]] = Field(
        {}, description="per requirement (takt, clearance, ...): error (default) or warning")

    @model_validator(mode="after")
    def _known_severities(self):
        unknown = sorted(set(self.severity) - {"takt", "clearance", "joint_margin", "manipulability", "safety_margin",
                                               "assembly", "boundary_margin", "iso9283"})
        if unknown:
            raise ValueError(f"`severity` names no requirement `{'`, `'.join(unknown)}`; use takt, clearance, "
                             "joint_margin, manipulability, boundary_margin, safety_margin, assembly, iso9283")
        return self
