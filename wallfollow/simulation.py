"""Closed loop: a small 2D simulator in which a learned model steers the robot.

A round robot of the SCITOS G5's size drives in a polygonal room with
differential-drive (unicycle) kinematics, stepped at the data's 9 Hz. Its 24
range sensors are simulated by ray casting. Each step the readings go through
the same feature construction as the data (the 24 raw readings, or the
simplified distances of :func:`wallfollow.datasets.simplify`), the controller
predicts one of the four actions, and the action's velocity command moves the
robot.

Sensor directions. The dataset chapter found which raw sensors each
simplified distance summarises (:data:`wallfollow.datasets.SIMPLIFIED_ARCS`):
front ``US11``-``US15``, left ``US18``-``US20``, right ``US5``-``US9``, back
``US23``-``US24``. The simulated ring puts them there: ``US13`` faces forward
and the numbers grow counter-clockwise (seen from above) in 15° steps, so
``US19`` faces left, ``US7`` right and ``US1`` backwards. That is the ring of
the dataset's description reflected front to back; it is the only 15° ring in
which all four arcs face the way their names say.

The action commands are not in the data; :data:`ACTION_COMMANDS` are this
project's choice (walking-pace speeds, turns of about 0.5 m radius for the
slight turns and nearly on the spot for the sharp one).

Examples
--------
>>> from sklearn.tree import DecisionTreeClassifier
>>> from wallfollow import datasets
>>> X, y = datasets.load(2)
>>> tree = DecisionTreeClassifier(random_state=0).fit(X.to_numpy(), y)
>>> run = simulate(tree, n_sensors=2, seconds=60)
>>> run.collisions, len(run.actions)
(0, 540)
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from wallfollow import datasets

__all__ = ["ACTION_COMMANDS", "ROBOT_RADIUS", "ROOMS", "Room", "SENSOR_BEARINGS",
           "SimulationResult", "cast_rays", "simulate", "step_pose"]

#: Radius of the simulated robot, metres: the SCITOS G5's base is about 0.58 m across.
ROBOT_RADIUS = 0.29

#: Direction of each sensor ``US1`` .. ``US24`` relative to the heading, radians,
#: counter-clockwise positive (``US13`` forward, ``US19`` left, ``US7`` right).
SENSOR_BEARINGS = np.radians(15.0 * (np.arange(1, 25) - 13))

#: (linear m/s, angular rad/s) per action, in :data:`wallfollow.datasets.CLASSES` order;
#: negative angular velocities turn right (clockwise).
ACTION_COMMANDS = {
    "Move-Forward": (0.30, 0.0),
    "Slight-Right-Turn": (0.20, -0.40),
    "Sharp-Right-Turn": (0.05, -1.20),
    "Slight-Left-Turn": (0.20, 0.40),
}


@dataclass(frozen=True)
class Room:
    """A room: its wall polygon and a start pose.

    A lap is a clockwise circuit along the walls: the robot must pass, in
    order, within :attr:`checkpoint_radius` of a checkpoint beside each wall
    (its midpoint, :attr:`checkpoint_offset` into the room), and back to the
    first one. Driving in circles in the middle of the room completes none.

    Parameters
    ----------
    name : str
    vertices : sequence of (x, y)
        The walls, counter-clockwise (metres); the polygon is closed automatically.
    start : (x, y, heading)
        Start pose, heading in radians.
    checkpoint_offset, checkpoint_radius : float, default 0.7 and 1.0

    Examples
    --------
    >>> room = Room("box", ((0, 0), (4, 0), (4, 4), (0, 4)), start=(2.0, 0.7, math.pi))
    >>> room.segments.shape, room.checkpoints.shape
    ((4, 2, 2), (4, 2))
    """

    name: str
    vertices: tuple
    start: tuple
    checkpoint_offset: float = 0.7
    checkpoint_radius: float = 1.0

    @property
    def segments(self):
        """Walls as an array of shape (n_walls, 2, 2): start and end points."""
        points = np.asarray(self.vertices, dtype=float)
        return np.stack([points, np.roll(points, -1, axis=0)], axis=1)

    @property
    def checkpoints(self):
        """One point per wall, in the order a clockwise lap passes them."""
        segments = self.segments
        edge = segments[:, 1] - segments[:, 0]
        inward = np.stack([-edge[:, 1], edge[:, 0]], axis=1) / np.linalg.norm(edge, axis=1)[:, None]
        points = segments.mean(axis=1) + self.checkpoint_offset * inward
        return points[::-1]


#: Rooms to drive in. The default, ``"L"``, is 6 m by 5 m with one inner corner;
#: ``"square"`` is 5 m by 5 m; ``"U"`` is 8 m by 4 m with two 2 m wide arms.
ROOMS = {
    "L": Room("L", ((0, 0), (6, 0), (6, 3), (3, 3), (3, 5), (0, 5)), start=(4.5, 0.7, math.pi)),
    "square": Room("square", ((0, 0), (5, 0), (5, 5), (0, 5)), start=(2.5, 0.7, math.pi)),
    "U": Room("U", ((0, 0), (8, 0), (8, 4), (6, 4), (6, 1.6), (2, 1.6), (2, 4), (0, 4)),
              start=(5.0, 0.6, math.pi)),
}


class _LapCounter:
    def __init__(self, room, position):
        self.points, self.radius = room.checkpoints, room.checkpoint_radius
        self.first = int(np.argmin(np.linalg.norm(self.points - position, axis=1)))
        self.next, self.visited, self.laps = self.first, 0, 0

    def update(self, position):
        if np.linalg.norm(self.points[self.next] - position) <= self.radius:
            self.visited += 1
            self.next = (self.next + 1) % len(self.points)
            if self.visited == len(self.points) + 1:  # back at the first one
                self.laps += 1
                self.visited = 1


def cast_rays(origin, angles, segments, max_range=np.inf):
    """Distance from ``origin`` along each direction to the nearest wall.

    Parameters
    ----------
    origin : (x, y)
    angles : ndarray of shape (n_rays,)
        World directions, radians.
    segments : ndarray of shape (n_walls, 2, 2)
    max_range : float, default inf
        Rays that hit nothing nearer read this.

    Returns
    -------
    ndarray of shape (n_rays,)

    Examples
    --------
    >>> walls = ROOMS["square"].segments
    >>> cast_rays((1.0, 2.0), np.radians([0, 90, 180, 45]), walls).round(3).tolist()
    [4.0, 3.0, 1.0, 4.243]
    """
    origin = np.asarray(origin, dtype=float)
    directions = np.stack([np.cos(angles), np.sin(angles)], axis=-1)[:, None, :]
    start, edge = segments[:, 0], segments[:, 1] - segments[:, 0]
    offset = start - origin

    def cross(a, b):
        return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]

    denominator = cross(directions, edge)
    with np.errstate(divide="ignore", invalid="ignore"):
        distance = cross(offset, edge) / denominator
        along = cross(offset, directions) / denominator
    hit = (np.abs(denominator) > 1e-12) & (distance > 0) & (along >= 0) & (along <= 1)
    return np.where(hit, distance, np.inf).min(axis=1).clip(max=max_range)


def _clearance(position, segments):
    """Distance from a point to the nearest wall."""
    start, edge = segments[:, 0], segments[:, 1] - segments[:, 0]
    t = np.clip(((position - start) * edge).sum(axis=1) / (edge ** 2).sum(axis=1), 0.0, 1.0)
    return float(np.sqrt(((start + t[:, None] * edge - position) ** 2).sum(axis=1)).min())


def step_pose(pose, linear, angular, dt):
    """Exact unicycle motion over ``dt`` seconds at constant velocities.

    Examples
    --------
    >>> step_pose((0.0, 0.0, 0.0), 1.0, 0.0, 2.0)
    (2.0, 0.0, 0.0)
    >>> x, y, heading = step_pose((0.0, 0.0, 0.0), 1.0, math.pi / 2, 1.0)
    >>> round(x, 4), round(y, 4), round(heading, 4)  # a quarter circle of radius 2/pi
    (0.6366, 0.6366, 1.5708)
    """
    x, y, heading = pose
    if abs(angular) < 1e-12:
        return (x + linear * dt * math.cos(heading), y + linear * dt * math.sin(heading), heading)
    turned = heading + angular * dt
    radius = linear / angular
    return (x + radius * (math.sin(turned) - math.sin(heading)),
            y - radius * (math.cos(turned) - math.cos(heading)), turned)


@dataclass
class SimulationResult:
    """What a simulated run did.

    Attributes
    ----------
    poses : ndarray of shape (n_steps + 1, 3)
        x, y (metres) and heading (radians), from the start pose on.
    actions : ndarray of shape (n_steps,)
        Class codes (positions in :data:`wallfollow.datasets.CLASSES`).
    readings : ndarray of shape (n_steps, 24)
        The simulated sonar, ``US1`` .. ``US24``, before each action.
    laps : int
        Complete clockwise circuits of the room (see :class:`Room`).
    collisions : int
        Times the robot's disc touched a wall (each contact counted once).
    room : Room

    Examples
    --------
    >>> run = simulate(lambda features: np.zeros(len(features), int), 2, seconds=3)
    >>> run.poses.shape, run.actions.shape, run.readings.shape
    ((28, 3), (27,), (27, 24))
    """

    poses: np.ndarray
    actions: np.ndarray
    readings: np.ndarray
    laps: int
    collisions: int
    room: Room
    contact: np.ndarray = field(repr=False, default=None)

    @property
    def seconds(self):
        return len(self.actions) / datasets.SAMPLING_RATE_HZ

    def metrics(self):
        """One row of numbers: ``laps``, ``collisions``, ``seconds in contact``,
        ``left distance mean``/``std`` (metres, the simulated ``SD_left``), and the
        share of steps in each action.

        Examples
        --------
        >>> run = simulate(lambda features: np.zeros(len(features), int), 2, seconds=5)
        >>> run.metrics()["share Move-Forward"]
        1.0
        """
        left = datasets.simplify(self.readings, 4)[:, 1]
        shares = np.bincount(self.actions, minlength=len(datasets.CLASSES)) / len(self.actions)
        return {"laps": self.laps, "collisions": self.collisions,
                "seconds in contact": float(self.contact.sum() / datasets.SAMPLING_RATE_HZ),
                "left distance mean": float(left.mean()), "left distance std": float(left.std()),
                **{f"share {name}": float(s) for name, s in zip(datasets.CLASSES, shares)}}

    def agreement(self, reference, n_sensors=2):
        """Share of steps where ``reference`` (a fitted model or a function of the
        features) would have chosen the action that was taken."""
        features = datasets.simplify(self.readings, n_sensors)
        return float(np.mean(_predict(reference, features, n_sensors) == self.actions))


def _predict(controller, features, n_sensors):
    """Class codes from a fitted estimator (whose classes may be names or codes) or a
    plain function of the feature array."""
    if not hasattr(controller, "predict"):
        return np.asarray(controller(features), dtype=int)
    if hasattr(controller, "feature_names_in_"):
        features = pd.DataFrame(features, columns=list(datasets.FEATURE_NAMES[n_sensors]))
    predicted = np.asarray(controller.predict(features))
    if predicted.dtype.kind in "iu":
        return predicted.astype(int)
    codes = {name: i for i, name in enumerate(datasets.CLASSES)}
    return np.array([codes[p] for p in predicted])


def _sense(pose, segments, beam_offsets, max_range):
    x, y, heading = pose
    angles = heading + SENSOR_BEARINGS[:, None] + beam_offsets[None, :]
    distances = cast_rays((x, y), angles.ravel(), segments).reshape(angles.shape).min(axis=1)
    return np.clip(distances - ROBOT_RADIUS, 0.0, max_range)


def simulate(controller, n_sensors, room=None, seconds=120, seed=0, *, noise=0.0,
             failed_sensors=(), failure_mode="max", beam_width=15.0, rays_per_sensor=3,
             commands=None, stop_on_collision=False):
    """Let a controller drive the robot round a room.

    Parameters
    ----------
    controller : fitted estimator or callable
        Predicts actions from features of ``n_sensors`` columns: a fitted
        model of the package (classes as names or as codes), or a function
        from a feature array to class codes.
    n_sensors : {24, 4, 2}
        The format the controller was trained on.
    room : str or Room, optional
        A name in :data:`ROOMS` (default ``"L"``) or a :class:`Room`.
    seconds : float, default 120
    seed : int, default 0
        Seeds the sensor noise.
    noise : float, default 0
        Standard deviation (metres) of Gaussian noise on every reading, as in
        :func:`wallfollow.robustness.add_noise`.
    failed_sensors : sequence of int, default ()
        Positions (0 .. 23) of failed sensors, as in
        :func:`wallfollow.robustness.fail_sensors`.
    failure_mode : {"max", "zero"}, default "max"
    beam_width : float, default 15
        Sonar cone, degrees: a sensor reads the nearest of ``rays_per_sensor``
        rays spread over it.
    rays_per_sensor : int, default 3
    commands : dict, optional
        Overrides :data:`ACTION_COMMANDS`.
    stop_on_collision : bool, default False
        End the run at the first contact; otherwise a move into a wall is
        refused (the robot turns on the spot) and the contact is counted.

    Returns
    -------
    SimulationResult

    Examples
    --------
    >>> run = simulate(lambda features: np.full(len(features), 2), 2, seconds=10)  # spin
    >>> run.laps, run.collisions
    (0, 0)
    """
    from wallfollow import robustness

    if n_sensors not in datasets.SENSOR_FORMATS:
        raise ValueError(f"n_sensors={n_sensors!r}; allowed values: "
                         f"{', '.join(map(str, datasets.SENSOR_FORMATS))}")
    if isinstance(room, str) or room is None:
        name = room or "L"
        if name not in ROOMS:
            raise ValueError(f"unknown room {name!r}; allowed rooms: {', '.join(ROOMS)}")
        room = ROOMS[name]
    commands = {**ACTION_COMMANDS, **(commands or {})}
    velocity = np.array([commands[name] for name in datasets.CLASSES], dtype=float)
    segments = room.segments
    dt = 1.0 / datasets.SAMPLING_RATE_HZ
    n_steps = int(round(seconds * datasets.SAMPLING_RATE_HZ))
    beam = np.radians(beam_width)
    offsets = np.linspace(-beam / 2, beam / 2, rays_per_sensor) if rays_per_sensor > 1 else np.zeros(1)
    rng = np.random.default_rng(seed)
    pose = tuple(float(v) for v in room.start)
    poses, actions, readings, contact = [pose], [], [], []
    laps = _LapCounter(room, np.array(pose[:2]))
    collisions, touching = 0, False
    for _ in range(n_steps):
        sensed = _sense(pose, segments, offsets, robustness.MAX_RANGE)
        if noise:
            sensed = np.clip(sensed + rng.normal(0.0, noise, sensed.shape), 0.0, robustness.MAX_RANGE)
        if len(failed_sensors):
            sensed = robustness.fail_sensors(sensed[None, :], failed_sensors, failure_mode)[0]
        action = int(_predict(controller, datasets.simplify(sensed[None, :], n_sensors), n_sensors)[0])
        candidate = step_pose(pose, *velocity[action], dt)
        hit = _clearance(np.array(candidate[:2]), segments) < ROBOT_RADIUS
        if hit:
            collisions += not touching
            candidate = (pose[0], pose[1], candidate[2])
        touching = hit
        readings.append(sensed)
        actions.append(action)
        contact.append(hit)
        laps.update(np.array(candidate[:2]))
        pose = candidate
        poses.append(pose)
        if hit and stop_on_collision:
            break
    return SimulationResult(poses=np.array(poses), actions=np.array(actions, dtype=int),
                            readings=np.array(readings), laps=laps.laps,
                            collisions=collisions, room=room, contact=np.array(contact))
