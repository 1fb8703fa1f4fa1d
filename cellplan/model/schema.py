"""The cell file format as pydantic models (validated, frozen, SI units).

This module and :mod:`cellplan.model.loader` are the only code that knows the
file format. Field descriptions here feed the JSON Schema that
``cellplan schema`` prints; docs/cell-format.md documents the same keys.

Every value is in SI after validation: lengths in m, angles in rad, times in s,
speeds in m/s, masses in kg, rates in parts/s.
"""



from typing import Literal

from pydantic import Field, ValidationInfo, field_validator, model_validator

from .types import (
    Acceleration,
    Angle,
    Direction,
    FilePath,
    Force,
    Inertia,
    Length,
    Mass,
    Power,
    Ratio,
    RawQuantity,
    Speed,
    SpeedRatio,
    Temperature,
    Time,
    Torque,
    convert_raw,
)



from .schema_equipment import Latency, PickPose, Pallet, RotatingTable, Feeder, ConveyorStop, Conveyor, FeederKind, ConveyorKind  # noqa: F401 - part of the schema
from .schema_equipment import AllowedContact, Collision, Control, Drive, Requirements, Scenario  # noqa: F401 - part of the schema
from .schema_base import Name, Vec2, Vec3, Model, Units, World, ReachChecks, Checks, CellInfo, Pose, Shape  # noqa: F401 - part of the schema
from .schema_payload import PayloadPoint, Inertia6, com_field, inertia_field, diagram_field  # noqa: F401 - part of the schema
from .schema_safety import (Gate, Fence, Approach, Device, DEVICES, LightCurtain, FloorMat, FieldSet, AreaScanner,  # noqa: F401
                            InterlockedGuard, Zone, Safety, SafetyCore, CORE_ABSENT)  # noqa: F401 - of the schema
from .schema_maker import MakerGeometry, MakerLink  # noqa: F401 - part of the schema


# --------------------------------------------------------------------------- #
# robots

JointType = Literal["R", "T"]


def _limit_dimension(info: ValidationInfo) -> str:
    return "length" if info.data.get("type") == "T" else "angle"


class JointBase(Model):
    name: Name | None = Field(None, description="joint name (default j1, j2, ...)")
    type: JointType = Field(..., description="R rotational, T translational")
    limits: tuple[RawQuantity, RawQuantity] | None = Field(
        None, description="[min, max] position: deg for R, mm for T (default: unlimited)"
    )
    velocity: RawQuantity | None = Field(None, description="maximum speed: deg/s for R, mm/s for T")
    acceleration: RawQuantity | None = Field(None, description="maximum acceleration: deg/s^2 for R, mm/s^2 for T "
                                             "(default for the simulation: the velocity reached in 0.25 s, CP130)")
    jerk: RawQuantity | None = Field(None, description="maximum jerk: deg/s^3 for R, mm/s^3 for T "
                                     "(for `--profile jerk_limited`)")
    effort: float | None = Field(None, gt=0, description="maximum torque (Nm) or force (N)")

    @field_validator("limits", mode="after")
    @classmethod
    def _limits_si(cls, v, info: ValidationInfo):
        if v is None:
            return v
        dim = _limit_dimension(info)
        lo, hi = (convert_raw(x, dim, info) for x in v)
        return (lo, hi)

    @field_validator("velocity", mode="after")
    @classmethod
    def _velocity_si(cls, v, info: ValidationInfo):
        if v is None:
            return v
        dim = "speed" if info.data.get("type") == "T" else "angular_speed"
        out = convert_raw(v, dim, info)
        if out <= 0:
            raise ValueError("joint velocity must be positive")
        return _at_least_motion(v, out, dim)

    @field_validator("acceleration", "jerk", mode="after")
    @classmethod
    def _acceleration_si(cls, v, info: ValidationInfo):
        """Acceleration (and jerk: acceleration per second, its extra 1/s the file's own) in SI, positive."""
        if v is None:
            return v
        dim = "acceleration" if info.data.get("type") == "T" else "angular_acceleration"
        out = convert_raw(v, dim, info)
        if out <= 0:
            raise ValueError(f"joint {info.field_name} must be positive")
        return _at_least_motion(v, out, dim) if info.field_name == "acceleration" else out


def _at_least_motion(raw, v: float, dim: str) -> float:
    """``v`` (SI) unless below the physical minimum of types.MIN_MOTION (a unit slip or a broken value)."""
    from .types import MIN_MOTION

    lo, k, unit = MIN_MOTION[dim]
    if v < lo:
        raise ValueError(f"{raw!r} is {v * k:.3g} {unit}: below the physical minimum of {lo * k:g} {unit} (nothing "
                         "moves that slowly); check the unit")
    return v


class VectorJoint(JointBase):
    """method.md §2: joint vector e_i and segment vector b_{i-1}."""

    e: Direction = Field(..., description="joint axis: x, y, z, -x, -y, -z or a unit vector")
    b: Vec3 = Field((0.0, 0.0, 0.0), description="segment vector b_{i-1} from the previous frame to this joint")


class VectorKinematics(Model):
    joints: tuple[VectorJoint, ...] = Field(..., min_length=1, description="joints from the base outwards")
    end: Vec3 = Field((0.0, 0.0, 0.0), description="b_n: from the last joint to the flange")
    flange: Pose = Field(default_factory=Pose.model_construct, description="orientation (and further offset) of the mechanical interface "
                         "frame after b_n; ISO 9787 puts its z away from the flange, toward the tool")


class DHJoint(JointBase):
    d: Length = Field(0.0, description="link offset along z (the variable of a T joint is added to it)")
    a: Length = Field(0.0, description="link length along x")
    alpha: Angle = Field(0.0, description="link twist about x")
    theta: Angle = Field(0.0, description="joint angle of a T joint (the variable of an R joint is added to it)")
    offset: RawQuantity = Field(0.0, description="added to the joint variable: deg for R, mm for T")

    @field_validator("offset", mode="after")
    @classmethod
    def _offset_si(cls, v, info: ValidationInfo):
        return convert_raw(v, _limit_dimension(info), info)


class DHKinematics(Model):
    convention: Literal["standard", "modified"] = Field(
        "standard", description="standard (distal) DH, or modified (proximal, Craig) DH"
    )
    joints: tuple[DHJoint, ...] = Field(..., min_length=1, description="one row per joint")
    flange: Pose = Field(default_factory=Pose.model_construct, description="from the last DH frame to the mechanical interface (flange)")


class URDFKinematics(Model):
    file: FilePath = Field(..., description="URDF file, relative to this file")
    base_link: Name = Field(..., description="link the chain starts at (the robot base frame)")
    tip_link: Name = Field(..., description="link the chain ends at (the flange)")
    package_dirs: tuple[FilePath, ...] = Field(
        (), description="folders searched for package://NAME/... mesh paths (NAME is a folder in one of them)"
    )


class Kinematics(Model):
    vector: VectorKinematics | None = Field(None, description="vector parameters (method.md §2)")
    dh: DHKinematics | None = Field(None, description="a Denavit-Hartenberg table")
    urdf: URDFKinematics | None = Field(None, description="a chain of a URDF file")

    @model_validator(mode="after")
    def _exactly_one(self):
        given = [k for k in ("vector", "dh", "urdf") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one kinematic model: `vector`, `dh` or `urdf`"
                + (f" (got {', '.join(given)})" if given else "")
            )
        return self

    @property
    def kind(self) -> str:
        return next(k for k in ("vector", "dh", "urdf") if getattr(self, k) is not None)


class Tool(Model):
    gripper: Name | None = Field(None, description="a gripper of `grippers:` whose TCP becomes the robot's TCP")
    tcp: Pose | None = Field(None, description="TCP pose in the flange frame (overrides the gripper's)")


class LinkGeometry(Model):
    link: int | Name = Field(..., description="link index (0 = base, i = after joint i) or joint name")
    shapes: tuple[Shape, ...] = Field((), description="collision shapes in the link frame")
    mass: Mass | None = Field(None, ge=0, description="link mass")
    com: Vec3 | None = Field(None, description="centre of mass in the link frame")
    inertia: tuple[Inertia, Inertia, Inertia, Inertia, Inertia, Inertia] | None = Field(
        None, description="[Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass, kg m^2"
    )


class Encoder(Model):
    joint: int = Field(..., ge=1, description="joint number, 1-based")
    counts_per_turn: int = Field(..., gt=0, description="encoder counts per turn")
    gear_ratio: float = Field(1.0, gt=0, description="reducer ratio k_r between encoder and joint")
    side: Literal["motor", "joint"] = Field("motor", description="encoder before (motor) or after the reducer")
    absolute: bool = Field(False, description="absolute (multi-turn) encoder")
    lead: Length | None = Field(None, gt=0, description="T joints: travel per joint-side turn (screw lead)")


class Stopping(Model):
    time: Time | None = Field(None, ge=0, description="stopping time (ISO 10218-1 category 0/1)")
    distance: Length | None = Field(None, ge=0, description="stopping distance at the TCP")
    reaction: Time = Field(0.0, ge=0, description="time before the robot starts to stop (T_r of ISO/TS 15066)")


RobotApplication = Literal[
    "material_handling", "assembly", "spot_welding", "arc_welding", "machining",
    "spray_painting", "adhesive_application", "tool_manipulation", "inspection", "palletizing",
]


Motion = Literal["ptp", "linear", "circular"]  # a program move's: sim.motions.MOTIONS has one row per name
TaskMotion = Literal["ptp", "linear"]  # a task's long moves and via points (no point to pass through)


class ProgramMove(Model):
    """A move of an explicit program: to a frame (a target, a feeder's pick pose, a conveyor stop) or joints."""

    to: Name | None = Field(None, description="a target, feeder, FEEDER.PICK or CONVEYOR.STOP frame")
    joints: tuple[RawQuantity, ...] | None = Field(None, description="joint values (deg for R, mm for T)")
    motion: Motion = Field("ptp", description="joint-space, straight-line or circular move (an arc through `through`)")
    through: Name | None = Field(None, description="a circular move's point on the arc between where it starts and "
                                 "`to` (a target or other frame; its position only)")
    speed: SpeedRatio = Field(1.0, gt=0, le=1, description="percent of the robot's speed limits (100)")
    tcp_speed: Speed | None = Field(None, gt=0, description="TCP speed of a linear or circular move (default "
                                    "max_tcp_speed)")
    offset: Length = Field(0.0, description="stop this far back along the tool axis (-z of the TCP): an approach point")

    @model_validator(mode="after")
    def _one_goal(self):
        if (self.to is None) == (self.joints is None):
            raise ValueError("a move needs exactly one of `to` and `joints`")
        if self.motion == "circular" and (self.through is None or self.to is None):
            raise ValueError("a circular move needs `to:` (where it ends) and `through:` (a point on the arc), "
                             "e.g. `move: {to: place, motion: circular, through: above_bin}`")
        if self.through is not None and self.motion != "circular":
            raise ValueError("`through:` is a circular move's point on the arc: write `motion: circular` or "
                             "remove `through`")
        return self


class Instruction(Model):
    """One line of a robot program: exactly one of move, grip, release, dwell, wait, set."""

    move: ProgramMove | None = Field(None, description="move to a frame or to joint values")
    grip: bool | None = Field(None, description="close the gripper (its `close_time`)")
    release: bool | None = Field(None, description="open the gripper (its `open_time`)")
    dwell: Time | None = Field(None, ge=0, description="wait this long")
    wait: Name | None = Field(None, description="wait for a signal another program `set`s, or for a station: a "
                              "conveyor stop's part, a feeder's part, a rotating table in position")
    set: Name | None = Field(None, description="raise a signal (once per unit)")
    at: Name | None = Field(None, description="with grip or release: the station (feeder or CONVEYOR.STOP) picked "
                            "from or put into (default: the one the last move went to)")

    @model_validator(mode="after")
    def _exactly_one(self):
        given = [k for k in ("move", "grip", "release", "dwell", "wait", "set") if getattr(self, k) is not None]
        if self.at is not None and not (self.grip or self.release):
            raise ValueError("`at` names the station of a grip or a release: use it on a `grip` or `release` line")
        if len(given) != 1:
            raise ValueError("a program line holds exactly one of move, grip, release, dwell, wait, set"
                             + (f" (got {', '.join(given)})" if given else ""))
        return self


class Robot(Model):
    name: Name = Field(..., description="unique robot name, also the name of its base frame")
    model: str | None = Field(None, description="a template from templates/robots (e.g. ur5e) or a path to one")
    manufacturer: str | None = Field(None, description="shown in ISO 9946 / ISO 9283 reports")
    serial_number: str | None = Field(None, description="shown in ISO 9283 reports")
    base: Pose = Field(default_factory=Pose.model_construct, description="base frame in the world (or relative_to) frame")
    kinematics: Kinematics | None = Field(None, description="the kinematic model (or take it from `model`)")
    payload: Mass | None = Field(None, gt=0, description="rated payload")
    payload_diagram: tuple[PayloadPoint, ...] = diagram_field()
    max_tcp_speed: Speed | None = Field(None, gt=0, description="maximum TCP speed")
    max_tcp_acceleration: Acceleration | None = Field(
        None, gt=0, description="maximum TCP acceleration of linear moves (default: max_tcp_speed reached in 0.25 s)")
    home: tuple[RawQuantity, ...] | None = Field(
        None, description="home joint values (deg for R, mm for T): where the cycle starts and ends; its arm "
        "configuration (IK branch) is kept from pose to pose (docs/simulate.md)")
    speed_override: SpeedRatio = Field(1.0, gt=0, le=1, description="speed override of every move, percent (100)")
    program: tuple[Instruction, ...] = Field((), description="an explicit program run once per unit (instead of "
                                             "the robot's tasks): move, grip, release, dwell, wait, set")
    tool: Tool = Field(default_factory=Tool.model_construct, description="the tool on the flange and its TCP")
    links: tuple[LinkGeometry, ...] = Field((), description="link geometry (collision) and mass data")
    encoders: tuple[Encoder, ...] = Field((), description="encoder data per joint, for ISO 9946 resolution")
    stopping: Stopping = Field(default_factory=Stopping.model_construct, description="stopping time and distance (safety distances)")
    drives: tuple[Drive, ...] = Field((), description="gears, motor inertia and friction per joint (virtual ISO 9283 "
                                      "test)")
    control: Control = Field(default_factory=Control.model_construct, description="the joint controller of the virtual ISO 9283 test")
    applications: tuple[RobotApplication, ...] = Field((), description="ISO 9946 application classes")
    power: Power | None = Field(None, gt=0, description="maximum power drawn")
    power_source: Literal["electric", "hydraulic", "pneumatic"] | None = Field(None, description="ISO 9946 power source")
    controller: str | None = Field(None, description="control system")
    programming: tuple[str, ...] = Field((), description="programming methods (teach pendant, offline ...)")
    max_torque: Torque | None = Field(None, gt=0, description="rated torque at the flange")
    max_inertia: Inertia | None = Field(None, gt=0, description="rated moment of inertia at the flange")
    max_thrust: Force | None = Field(None, gt=0, description="rated thrust")


class RobotTemplate(Robot):
    """A robot model in templates/robots: a robot without a name or base."""

    name: Name = "template"
    maker_geometry: MakerGeometry | None = Field(None, description="the maker's collision meshes, read at run time")


# --------------------------------------------------------------------------- #
# grippers

GripperKind = Literal[
    "two_finger_parallel", "two_finger_angular", "multi_finger", "vacuum", "magnetic",
    "perforation", "adhesive", "twofold",
]


class VacuumCup(Model):
    xyz: Vec3 = Field((0.0, 0.0, 0.0), description="cup centre in the gripper frame")
    diameter: Length = Field(..., gt=0, description="cup diameter")


class Vacuum(Model):
    source: Literal["venturi", "pump"] = Field("venturi", description="Venturi (~70 % vacuum) or pump (~90 %)")
    level: Ratio | None = Field(None, gt=0, le=1, description="vacuum level; default 70 % (venturi) or 90 % (pump)")
    cups: tuple[VacuumCup, ...] = Field((), description="cup positions in the gripper frame")
    pattern: tuple[int, int] | None = Field(None, description="cups as rows x columns (with `pitch`)")
    pitch: Vec2 | None = Field(None, description="pattern: distance between cups [along x, along y]")
    cup_diameter: Length | None = Field(None, gt=0, description="pattern: cup diameter")

    @property
    def effective_level(self) -> float:
        return self.level if self.level is not None else (0.7 if self.source == "venturi" else 0.9)


class Magnetic(Model):
    type: Literal["electro", "permanent"] = Field("electro", description="electromagnet or permanent magnet")
    max_temperature: Temperature | None = Field(
        None, description="defaults: electromagnet ~100 degC, permanent magnet ~500 degC"
    )

    @property
    def effective_max_temperature(self) -> float:
        if self.max_temperature is not None:
            return self.max_temperature
        return 100.0 if self.type == "electro" else 500.0


class Gripper(Model):
    name: Name = Field(..., description="unique gripper name")
    kind: GripperKind = Field(..., description="gripper principle (method.md §8)")
    grip: Literal["external", "internal", "intermediate"] = Field("external", description="where the fingers hold the part")
    closure: Literal["form", "force"] = Field("force", description="form closure or force (friction) closure")
    fingers: int | None = Field(None, ge=2, description="multi-finger: number of fingers")
    payload: Mass | None = Field(None, gt=0, description="heaviest part it holds")
    mass: Mass = Field(0.0, ge=0, description="its own mass (counts against the robot payload)")
    com: Vec3 | None = com_field("flange")
    inertia: Inertia6 | None = inertia_field()
    stroke: Length | None = Field(None, gt=0, description="finger stroke")
    force: Force | None = Field(None, gt=0, description="grip force")
    open_time: Time = Field(0.0, ge=0, description="time to release")
    close_time: Time = Field(0.0, ge=0, description="time to grip")
    tcp: Pose = Field(default_factory=Pose.model_construct, description="TCP in the flange frame")
    shapes: tuple[Shape, ...] = Field((), description="collision shapes in the flange frame")
    vacuum: Vacuum | None = Field(None, description="vacuum grippers: source, level, cups")
    magnetic: Magnetic | None = Field(None, description="magnetic grippers: magnet type, temperature limit")


# --------------------------------------------------------------------------- #
# obstacles and safety


class Obstacle(Shape):
    """A fixed obstacle: a shape with a name (also a frame name)."""

    name: Name = Field(..., description="unique name")


ConnectionKind = Literal["plane", "cylindrical", "prismatic", "screw", "press_fit", "weld", "snap"]
RESIDUAL_DOF = {"plane": 3, "cylindrical": 2, "prismatic": 1, "screw": 0, "press_fit": 0, "weld": 0, "snap": 0}


class Part(Model):
    name: Name = Field(..., description="part name, unique in its product")
    mass: Mass | None = Field(None, ge=0, description="part mass (checked against payloads)")
    com: Vec3 | None = com_field("part")
    inertia: Inertia6 | None = inertia_field()
    shape: Shape | None = Field(None, description="shape or mesh, in the part frame")
    pose: Pose = Field(default_factory=Pose.model_construct, description="pose in the product frame")


class Connection(Model):
    name: Name | None = Field(None, description="default c1, c2, ... in file order")
    parts: tuple[Name, Name] = Field(..., description="the two parts it joins")
    kind: ConnectionKind = Field(..., description="plane (3 residual DOF), cylindrical (2), prismatic (1), screw / press_fit / weld / snap (0)")
    dof: int | None = Field(None, ge=0, le=6, description="residual degrees of freedom (default from kind)")
    cost: float | None = Field(None, ge=0, description="cost of the task that makes this connection")
    duration: Time | None = Field(None, ge=0, description="duration of that task")
    free: tuple[Direction, ...] | None = Field(
        None, description="directions in which the first part can translate away from the second (omitted: any)"
    )

    @property
    def residual_dof(self) -> int:
        return self.dof if self.dof is not None else RESIDUAL_DOF[self.kind]


class Blocking(Model):
    parts: tuple[Name, Name] = Field(..., description="the first part cannot move in `directions` relative to the second")
    directions: tuple[Direction, ...] = Field(..., min_length=1, description="blocked directions of motion")


class Precedence(Model):
    before: Name = Field(..., description="a connection (by name) that must be made first")
    after: Name = Field(..., description="a connection (by name) that must be made later")


class Product(Model):
    name: Name = Field(..., description="product name")
    parts: tuple[Name | Part, ...] = Field(..., min_length=1, description="part names, or part mappings")
    connections: tuple[Connection, ...] = Field((), description="the graph of connections (method.md §9)")
    blocking: tuple[Blocking, ...] = Field((), description="extra geometric blocking between parts")
    precedence: tuple[Precedence, ...] = Field((), description="connections that must be made before others")
    gravity: Direction | None = Field(None, description="the direction of gravity in the product's frame (e.g. -z): "
                                      "every state of the best sequence is then one whose parts are supported "
                                      "(docs/assembly.md, stability)")

    @property
    def part_names(self) -> tuple[str, ...]:
        return tuple(p if isinstance(p, str) else p.name for p in self.parts)

    def connection_name(self, index: int) -> str:
        c = self.connections[index]
        return c.name or f"c{index + 1}"


class Target(Model):
    """A named TCP pose for reach checks; also a frame name."""

    name: Name = Field(..., description="target name")
    robot: Name | None = Field(None, description="robot that must reach it (default: every robot)")
    xyz: Vec3 = Field(..., description="TCP position")
    rpy: tuple[Angle, Angle, Angle] = Field((0.0, 0.0, 0.0), description="TCP orientation [roll, pitch, yaw]")
    relative_to: Name | None = Field(None, description="frame the pose is given in (default world)")
    tolerance: Angle | None = Field(None, ge=0, description="accepted orientation error (default: exact)")

    @property
    def pose(self) -> Pose:
        # the values are SI already: construct without validating (which would read them as mm / deg)
        return Pose.model_construct(xyz=self.xyz, rpy=self.rpy, relative_to=self.relative_to)


class Offset(Model):
    distance: Length = Field(..., description="along `direction`")
    direction: Direction = Field("-z", description="in the TCP frame (default -z: back along the tool axis)")


class Via(Pose):
    """A point a task's robot passes between the pick and the place: a named frame (`to`: a target, feeder, ...;
    the pose then is relative to it) or a pose."""

    to: Name | None = Field(None, description="a target or other frame to pass (xyz/rpy: an offset in it)")
    motion: TaskMotion | None = Field(None, description="the move to it (default the task's `motion`)")


class LegSpeeds(Model):
    """The TCP speed of each linear leg of a task (each one not given: the task's `tcp_speed`)."""

    pick_approach: Speed | None = Field(None, gt=0, description="the linear move down to the pick")
    pick_retreat: Speed | None = Field(None, gt=0, description="the linear move away from the pick")
    place_approach: Speed | None = Field(None, gt=0, description="the linear move down to the place")
    place_retreat: Speed | None = Field(None, gt=0, description="the linear move away from the place")


class Task(Model):
    """One pick-and-place operation of a robot."""

    name: Name = Field(..., description="task name")
    robot: Name = Field(..., description="the robot that does it")
    part: Name | None = Field(None, description="the part it moves")
    product: Name | None = Field(None, description="the product of that part (default: any)")
    source: Name | None = Field(None, alias="from", description="feeder, or conveyor.stop, the part is taken from")
    pick: int | Name | None = Field(None, description="pick pose of the feeder: index (1-based) or name")
    to: Name | None = Field(None, description="a target, feeder, or conveyor.stop the part is placed at")
    place: Pose | None = Field(None, description="place pose (default: the `to` frame)")
    gripper: Name | None = Field(None, description="gripper used (default: the robot's tool)")
    approach: Offset | Length | None = Field(None, description="approach offset before pick and place")
    retreat: Offset | Length | None = Field(None, description="retreat offset after pick and place")
    pick_approach: Offset | Length | None = Field(None, description="the pick's approach, if not `approach`")
    pick_retreat: Offset | Length | None = Field(None, description="the pick's retreat, if not `retreat`")
    place_approach: Offset | Length | None = Field(None, description="the place's approach, if not `approach`")
    place_retreat: Offset | Length | None = Field(None, description="the place's retreat, if not `retreat`")
    duration: Time | None = Field(None, ge=0, description="task duration, if known")
    connection: Name | None = Field(None, description="the product connection this task makes")
    motion: TaskMotion = Field("ptp", description="the long moves (to the pick and place approach)")
    speed: SpeedRatio = Field(1.0, gt=0, le=1, description="speed of the moves, percent of the robot's limits (100)")
    tcp_speed: Speed | None = Field(None, gt=0, description="TCP speed of the linear moves (default max_tcp_speed)")
    leg_speed: LegSpeeds = Field(default_factory=LegSpeeds.model_construct, description="TCP speed per linear leg (pick and place approach and "
                                 "retreat), where it is not `tcp_speed`")
    blend: Length = Field(0.0, ge=0, description="fly-by radius at the approach points (0: stop there)")
    dwell: Time = Field(0.0, ge=0, description="a pause at the end of the task")
    after: tuple[Name, ...] = Field((), description="tasks (of the same unit) that must be done before this one starts "
                                    "(a name or a list)")
    repeat: int = Field(1, ge=1, le=10000, description="how many times per unit (e.g. every slot of a pallet)")
    via: tuple[Via, ...] = Field((), description="points passed between the pick retreat and the place approach, "
                                 "in order (a target name or a pose each)")
    via_back: tuple[Via, ...] = Field((), description="points passed after the place retreat, on the way back to "
                                      "the next pick (in order)")

    @field_validator("after", mode="before")
    @classmethod
    def _one_after(cls, v):
        """`after: load` means `after: [load]`."""
        return (v,) if isinstance(v, str) else v

    @field_validator("via", "via_back", mode="before")
    @classmethod
    def _via_names(cls, v):
        """A bare name is a frame to pass: `via: [over_fence]` means `via: [{to: over_fence}]`."""
        if isinstance(v, (list, tuple)):
            return tuple({"to": x} if isinstance(x, str) else x for x in v)
        return v


class Cycle(Model):
    """What `cellplan simulate` checks and how far it runs."""

    takt: Time | None = Field(None, gt=0, description="the cycle time the cell must hold (exit 1 when missed)")
    units: int | None = Field(None, ge=1, le=50, description="units to simulate (default: until the timeline "
                              "repeats, at most 50)")


class IOTable(Model):
    """The digital inputs and outputs of one robot's exported program (docs/export.md): each signal's number."""

    robot: Name = Field(description="the robot whose program uses these numbers")
    inputs: dict[str, int] = Field({}, description="input of each wait: a `wait:` signal, `source:STATION` (a part "
                                   "is there), `place:STATION` (the place is free)")
    outputs: dict[str, int] = Field({}, description="output of the gripper (its name), a `set:` signal, "
                                    "`source_done:STATION`, `place_done:STATION` (the station's work done)")

    @field_validator("inputs", "outputs")
    @classmethod
    def _numbers(cls, v: dict) -> dict:
        bad = sorted(k for k, n in v.items() if not 0 <= n <= 4095)
        if bad:
            raise ValueError(f"signal numbers go from 0 to 4095 ({', '.join(bad)})")
        return v


class Cell(Model):
    """A whole cell file. Every section is optional."""

    cell: CellInfo = Field(default_factory=CellInfo.model_construct, description="name, units, world frame, check thresholds")
    robots: tuple[Robot, ...] = Field((), description="the robots")
    targets: tuple[Target, ...] = Field((), description="named poses to reach")
    grippers: tuple[Gripper, ...] = Field((), description="end-effectors")
    feeders: tuple[Feeder, ...] = Field((), description="fixture tables, pallets, rotating tables, bowl and magazine feeders")
    conveyors: tuple[Conveyor, ...] = Field((), description="chain, belt and roller conveyors")
    obstacles: tuple[Obstacle, ...] = Field((), description="fixed obstacles")
    safety: Safety = Field(default_factory=Safety.model_construct, description="fences, light curtains, floor mats, zones")
    products: tuple[Product, ...] = Field((), description="products: parts and connections")
    tasks: tuple[Task, ...] = Field((), description="pick-and-place tasks")
    cycle: Cycle = Field(default_factory=Cycle.model_construct, description="takt and how many units `cellplan simulate` runs")
    collision: Collision = Field(default_factory=Collision.model_construct, description="certified collision checking: link radius, tolerance, "
                                 "clearance, allowed contacts")
    scenarios: tuple[Scenario, ...] = Field((), description="presence scenarios: a person interrupts a device")
    requirements: Requirements = Field(default_factory=Requirements.model_construct, description="what `cellplan check` gates the cell on")
    io: tuple[IOTable, ...] = Field((), description="the digital I/O numbers of the exported robot programs "
                                    "(docs/export.md; default: the gripper 0, then in the order of use)")
    robot_descriptions: tuple[FilePath, ...] = Field(
        (), description="folders holding robot description packages (ROS `package://NAME` folders, or folders "
        "holding them one level down): where template robots find their makers' collision meshes (#41; also "
        "CELLPLAN_ROBOT_DESCRIPTIONS)")

    def robot(self, name: str) -> Robot:
        for r in self.robots:
            if r.name == name:
                return r
        raise KeyError(name)

    def gripper(self, name: str) -> Gripper:
        for g in self.grippers:
            if g.name == name:
                return g
        raise KeyError(name)


class CellCore(Cell):
    """:class:`Cell` with :class:`SafetyCore` (model.loader: a file whose `safety` names neither section)."""

    safety: SafetyCore = Field(default_factory=SafetyCore.model_construct, description=Cell.model_fields["safety"].description)

