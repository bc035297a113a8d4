import math

import numpy as np
import pytest
from sklearn.tree import DecisionTreeClassifier

from wallfollow import datasets
from wallfollow.simulation import (ROBOT_RADIUS, ROOMS, SENSOR_BEARINGS, Room, cast_rays,
                                   simulate, step_pose)


@pytest.fixture(scope="module")
def tree_2():
    X, y = datasets.load(2)
    return DecisionTreeClassifier(random_state=0).fit(X.to_numpy(), y)


def test_rays_in_a_square_room_hit_the_hand_computed_walls():
    walls = ROOMS["square"].segments  # 5 m by 5 m
    angles = np.radians([0, 90, 180, 270, 45, 135])
    expected = [4.0, 3.0, 1.0, 2.0, 3 * math.sqrt(2), math.sqrt(2)]
    assert cast_rays((1.0, 2.0), angles, walls) == pytest.approx(expected)
    assert cast_rays((1.0, 2.0), np.radians([0]), walls, max_range=2.5).tolist() == [2.5]


def test_sensor_ring_puts_the_simplified_arcs_where_their_names_say():
    bearing = dict(zip(datasets.FEATURE_NAMES[24], np.degrees(SENSOR_BEARINGS)))
    centre = {name: np.mean([bearing[s] for s in sensors])
              for name, sensors in datasets.SIMPLIFIED_ARCS.items()}
    assert [round(centre[c], 6) for c in ("SD_front", "SD_left", "SD_right")] == [0, 90, -90]
    assert centre["SD_back"] > 135


def test_kinematics_straight_and_turning():
    assert step_pose((1.0, 1.0, math.pi / 2), 0.3, 0.0, 1.0) == pytest.approx((1.0, 1.3, math.pi / 2))
    pose = (0.0, 0.0, 0.0)
    for _ in range(100):  # a full circle of radius 1 at 1 rad/s in 2 pi seconds
        pose = step_pose(pose, 1.0, 1.0, 2 * math.pi / 100)
    assert pose[:2] == pytest.approx((0.0, 0.0), abs=1e-9)
    assert pose[2] == pytest.approx(2 * math.pi)


def test_a_robot_driving_straight_at_a_wall_collides_and_stops_there():
    room = Room("box", ((0, 0), (4, 0), (4, 4), (0, 4)), start=(2.0, 2.0, 0.0))
    run = simulate(lambda features: np.zeros(len(features), int), 2, room=room, seconds=20)
    assert run.collisions == 1
    assert run.poses[:, 0].max() <= 4 - ROBOT_RADIUS + 1e-9
    assert run.contact.sum() > 0
    stopped = simulate(lambda f: np.zeros(len(f), int), 2, room=room, seconds=20,
                       stop_on_collision=True)
    assert len(stopped.actions) < len(run.actions)


def test_the_two_sensor_tree_laps_the_default_room_without_collision(tree_2):
    run = simulate(tree_2, 2, seconds=120)
    assert run.laps >= 1
    assert run.collisions == 0
    assert run.agreement(tree_2) == 1.0


def test_a_controller_spinning_on_the_spot_completes_no_lap():
    run = simulate(lambda f: np.full(len(f), 2), 2, seconds=60)  # Sharp-Right-Turn forever
    assert run.laps == 0


def test_unknown_room_and_format_are_refused(tree_2):
    with pytest.raises(ValueError, match="unknown room 'attic'; allowed rooms: L, square, U"):
        simulate(tree_2, 2, room="attic")
    with pytest.raises(ValueError, match="n_sensors=3"):
        simulate(tree_2, 3)


def test_checkpoints_lie_inside_the_room_in_clockwise_order():
    points = ROOMS["square"].checkpoints
    # walls counter-clockwise from the bottom; a clockwise lap meets them in reverse
    assert points.round(3).tolist() == [[0.7, 2.5], [2.5, 4.3], [4.3, 2.5], [2.5, 0.7]]


def test_circling_in_the_middle_of_the_room_completes_no_lap():
    run = simulate(lambda f: np.full(len(f), 3), 2, room="square", seconds=120)  # left turns
    assert run.laps == 0
