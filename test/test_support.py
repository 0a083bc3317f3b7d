"""Support polygons and eq. 6 ZMP bounds: hand-computed distances, hulls, boxes, time variation."""

import numpy as np
import pytest
from scipy.optimize import minimize

from dmp_kick.core import support

# Left sole convex hull, nao_parameters.md §4 (mm, sole frame, CCW). Kept here rather than read
# from the model table so these tests pin the geometry the docs give.
LEFT_SOLE_HULL_MM = [
    (-50.72, -21.38), (-42.62, -30.60), (-32.97, -34.35), (57.70, -38.77), (73.95, -37.29),
    (87.65, -31.48), (96.87, -18.80), (99.42, -10.15), (98.99, 8.69), (94.00, 24.18),
    (84.54, 36.10), (65.68, 46.15), (49.91, 48.18), (-31.25, 50.02), (-49.05, 37.60),
]  # fmt: skip
RIGHT_SOLE_REST = np.array([0.0, -0.100])  # docs/CONVENTIONS.md, in S


@pytest.fixture
def left_sole() -> np.ndarray:
    return np.array(LEFT_SOLE_HULL_MM) / 1000.0


@pytest.fixture
def right_sole(left_sole) -> np.ndarray:
    return (left_sole * [1.0, -1.0])[::-1]  # mirror y, keep CCW


def polygon_area(p: np.ndarray) -> float:
    return 0.5 * float(np.sum(p[:, 0] * np.roll(p[:, 1], -1) - np.roll(p[:, 0], -1) * p[:, 1]))


def box_corners(lower, upper) -> np.ndarray:
    return np.array([lower, [upper[0], lower[1]], upper, [lower[0], upper[1]]])


UNIT_SQUARE = np.array([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)])


def test_signed_distance_unit_square_by_hand():
    # Edges in order: bottom y=0, right x=1, top y=1, left x=0.
    np.testing.assert_allclose(
        support.edge_distances([(0.25, 0.5)], UNIT_SQUARE), [[0.5, 0.75, 0.5, 0.25]]
    )
    points = [(0.5, 0.5), (0.25, 0.5), (1.0, 0.5), (1.5, 0.5), (2.0, 2.0)]
    # Outside a corner the distance is to the vertex (√2), not to an edge line (1).
    expected = [0.5, 0.25, 0.0, -0.5, -np.sqrt(2.0)]
    np.testing.assert_allclose(support.signed_distance(points, UNIT_SQUARE), expected, atol=1e-15)


def test_signed_distance_sole_by_hand(left_sole):
    # Sole origin to the inner edge (−32.97, −34.35)→(57.70, −38.77) mm, the nearest one:
    # |x1·y2 − y1·x2| / |p2 − p1| = (1278.2469 + 1981.9950) / 90.7777 = 35.9146 mm.
    # (0, 60) mm lies beyond the outer edge (49.91, 48.18)→(−31.25, 50.02), whose line has
    # y = 49.3126 mm at x = 0 and slope −0.02267: (60 − 49.3126)·cos(atan 0.02267) = 10.6857 mm.
    d = support.signed_distance([(0.0, 0.0), (0.0, 0.060)], left_sole)
    np.testing.assert_allclose(d * 1000.0, [35.9146, -10.6857], atol=1e-4)


def test_polygon_validation(left_sole):
    np.testing.assert_array_equal(support.ccw_polygon(left_sole[::-1]), left_sole)
    with pytest.raises(ValueError, match="not convex"):
        support.ccw_polygon([(0, 0), (1, 0), (0.2, 0.2), (0, 1)])
    with pytest.raises(ValueError):
        support.ccw_polygon([(0, 0), (1, 1), (2, 2)])
    # The hull of the sole outline's convex hull vertices is the same polygon, and its area
    # is the 11 861 mm² that nao_parameters.md §4 gives.
    hull = support.convex_hull(left_sole)
    assert len(hull) == len(left_sole)
    assert polygon_area(hull) * 1e6 == pytest.approx(11861.1104, abs=1e-3)


def test_double_support_hull(left_sole, right_sole):
    hull = support.double_support_polygon(left_sole, right_sole, RIGHT_SOLE_REST)
    both = np.vstack([left_sole, right_sole + RIGHT_SOLE_REST])
    # Every sole vertex is in the hull, every hull vertex is a sole vertex.
    assert np.all(support.signed_distance(both, hull) >= -1e-15)
    assert all(np.any(np.all(np.isclose(v, both), axis=1)) for v in hull)
    assert support.ccw_polygon(hull).shape == (18, 2)
    # The soles are mirror images 100 mm apart, so the bridges at the toes and at the heels are
    # the segments x = 99.42 mm and x = −50.72 mm between y = −10.15/−89.85 and −21.38/−78.62.
    toe = np.array([(0.09942, -0.08985), (0.09942, -0.01015)])
    heel = np.array([(-0.05072, -0.02138), (-0.05072, -0.07862)])
    for a, b in (toe, heel):
        i = int(np.flatnonzero(np.all(np.isclose(hull, a), axis=1))[0])
        np.testing.assert_allclose(hull[(i + 1) % len(hull)], b)
    # Hull = both soles + the gap between them; the gap is at most the 100 mm × 150 mm strip.
    gap = polygon_area(hull) - 2.0 * polygon_area(left_sole)
    assert 0.0 < gap < 0.100 * 0.150


def test_shrink_square_and_sole(left_sole):
    np.testing.assert_allclose(
        support.shrink(UNIT_SQUARE, 0.1), [(0.1, 0.1), (0.9, 0.1), (0.9, 0.9), (0.1, 0.9)]
    )
    for margin in (0.005, 0.015, 0.030):
        shrunk = support.shrink(left_sole, margin)
        # Erosion: every vertex at exactly the margin from the boundary, none further inside
        # than the margin along its nearest edge (short heel edges vanish on the way).
        d = support.signed_distance(shrunk, left_sole)
        np.testing.assert_allclose(d, margin, atol=1e-12)
    with pytest.raises(ValueError, match="no area"):
        support.shrink(left_sole, 0.050)


def test_inscribed_box_known_answers():
    # Diamond |x| + |y| ≤ 1: the best rectangle has corners on the edges at (±½, ±½).
    diamond = np.array([(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)])
    lower, upper = support.inscribed_box(diamond)
    np.testing.assert_allclose([lower, upper], [(-0.5, -0.5), (0.5, 0.5)], atol=1e-9)
    # Right triangle x, y ≥ 0, x + y ≤ 1: area a·(1 − a) is largest at a = ½.
    lower, upper = support.inscribed_box([(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])
    np.testing.assert_allclose([lower, upper], [(0.0, 0.0), (0.5, 0.5)], atol=1e-9)


@pytest.mark.parametrize("margin", [0.0, 0.005, 0.010, 0.020])
@pytest.mark.parametrize("double", [False, True])
def test_support_box_inside_polygon_and_largest(margin, double, left_sole, right_sole):
    polygon = (
        support.double_support_polygon(left_sole, right_sole, RIGHT_SOLE_REST)
        if double
        else left_sole
    )
    lower, upper = support.support_box(polygon, margin)
    corners = box_corners(lower, upper)
    # Inside with the margin; the interior-point iterates are strictly feasible, so no slack.
    assert np.all(support.signed_distance(corners, polygon) >= margin)
    # Largest area: an independent SLSQP solve of the same problem gets no more.
    normals, offsets = support.edge_halfplanes(support.shrink(polygon, margin))
    g = np.column_stack([normals, np.maximum(normals, 0.0)])
    reference = minimize(
        lambda v: -np.log(v[2]) - np.log(v[3]),
        x0=[lower[0] + 1e-3, lower[1] + 1e-3, 0.01, 0.01],
        constraints=[{"type": "ineq", "fun": lambda v: offsets - g @ v}],
        method="SLSQP",
        options={"ftol": 1e-14, "maxiter": 500},
    )
    area = float(np.prod(upper - lower))
    assert area == pytest.approx(reference.x[2] * reference.x[3], rel=1e-7)


def kick_heights(n: int = 200) -> np.ndarray:
    heights = np.zeros(n)
    heights[60:140] = 0.04 * np.sin(np.linspace(0.0, np.pi, 80)) + 0.006
    return heights


def test_bounds_switch_to_single_support_when_lifted(left_sole, right_sole):
    heights = kick_heights()
    positions = np.tile(RIGHT_SOLE_REST, (len(heights), 1))
    positions[60:140, 0] = 0.15  # the swing goes anywhere; it must not matter while lifted
    margin = 0.010
    lower, upper = support.zmp_bounds(heights, left_sole, right_sole, positions, margin)
    single = support.support_box(left_sole, margin)
    double = support.support_box(
        support.double_support_polygon(left_sole, right_sole, RIGHT_SOLE_REST), margin
    )
    lifted = heights > 0.005
    assert lifted.sum() == 80
    np.testing.assert_array_equal(lower[lifted], np.tile(single[0], (80, 1)))
    np.testing.assert_array_equal(upper[lifted], np.tile(single[1], (80, 1)))
    np.testing.assert_allclose(lower[~lifted], np.tile(double[0], (120, 1)), atol=1e-12)
    np.testing.assert_allclose(upper[~lifted], np.tile(double[1], (120, 1)), atol=1e-12)
    # The double-support box reaches the midpoint between the feet, where a standing NAO
    # has its ZMP; the single-support box does not.
    assert double[0][1] < -0.05 < double[1][1]
    assert single[0][1] > -0.05
    # Contact flags give the same bounds.
    flags = support.zmp_bounds(~lifted, left_sole, right_sole, positions, margin)
    np.testing.assert_array_equal(flags[0], lower)
    np.testing.assert_array_equal(flags[1], upper)


def test_bounds_transition_is_smooth_and_safe(left_sole, right_sole):
    heights = kick_heights()
    positions = np.tile(RIGHT_SOLE_REST, (len(heights), 1))
    margin = 0.010
    lower, upper = support.zmp_bounds(
        heights, left_sole, right_sole, positions, margin, transition_samples=20
    )
    single = support.support_box(left_sole, margin)
    hull = support.double_support_polygon(left_sole, right_sole, RIGHT_SOLE_REST)
    # Lifted: exactly the single-support box, ramp or not.
    np.testing.assert_array_equal(lower[60:140], np.tile(single[0], (80, 1)))
    # Ramps only inside double support: 20 samples before lift-off and after touch-down.
    step = np.abs(np.diff(lower[:, 1]))
    assert np.all(step[:39] < 1e-12) and np.all(step[160:] < 1e-12)
    assert np.all(step[39:60] > 0.0) and np.max(step) < 0.2 * (single[0][1] - lower[0, 1])
    # Every blended box is inside the double-support polygon with the margin.
    for lo, hi in zip(lower, upper, strict=True):
        assert np.all(support.signed_distance(box_corners(lo, hi), hull) >= margin - 1e-12)


def test_the_landing_margin_narrows_the_bounds_from_the_touch_down_on(left_sole, right_sole):
    heights = kick_heights()
    positions = np.tile(RIGHT_SOLE_REST, (len(heights), 1))
    margin, landing = 0.010, 0.008
    plain = support.zmp_bounds(
        heights, left_sole, right_sole, positions, margin, transition_samples=20
    )
    landed = support.zmp_bounds(
        heights, left_sole, right_sole, positions, margin, transition_samples=20,
        landing_margin=landing,
    )  # fmt: skip
    # Up to the touch-down (sample 140) nothing changes.
    for plain_bound, landed_bound in zip(plain, landed, strict=True):
        np.testing.assert_array_equal(landed_bound[:140], plain_bound[:140])
    # From it on: the boxes of margin + landing, blended as before.
    single = support.support_box(left_sole, margin + landing)
    double = support.support_box(
        support.double_support_polygon(left_sole, right_sole, RIGHT_SOLE_REST), margin + landing
    )
    np.testing.assert_allclose(landed[0][140], single[0], atol=5e-4)  # the blend's first step
    np.testing.assert_allclose(landed[1][-1], double[1], atol=1e-12)
    # Narrower (each inscribed box is chosen anew, so not by the landing margin on each side).
    assert np.all(landed[0][140:] >= plain[0][140:]) and np.all(landed[1][140:] <= plain[1][140:])
    assert np.all(landed[1][140:, 1] - landed[0][140:, 1] < plain[1][140:, 1] - plain[0][140:, 1])
    hull = support.double_support_polygon(left_sole, right_sole, RIGHT_SOLE_REST)
    for lo, hi in zip(landed[0][140:], landed[1][140:], strict=True):
        corners = box_corners(lo, hi)
        assert np.all(support.signed_distance(corners, hull) >= margin + landing - 1e-12)
    with pytest.raises(ValueError, match="landing_margin must be non-negative"):
        support.zmp_bounds(heights, left_sole, right_sole, positions, margin, landing_margin=-1.0)


def test_bounds_with_creeping_contact_stay_inside_every_placement(left_sole, right_sole):
    heights = kick_heights()
    positions = np.tile(RIGHT_SOLE_REST, (len(heights), 1))
    # The planned foot moves 3.2 mm back while still below the lift height.
    positions[45:60, 0] = np.linspace(0.0, -0.0032, 15)
    margin = 0.010
    lower, upper = support.zmp_bounds(heights, left_sole, right_sole, positions, margin)
    for k in range(60):
        hull = support.double_support_polygon(left_sole, right_sole, positions[k])
        corners = box_corners(lower[k], upper[k])
        assert np.all(support.signed_distance(corners, hull) >= margin - 1e-12)
    # A sole that cannot survive the creep leaves the single-support box in place.
    positions[20:60, 0] = np.linspace(0.0, -0.2, 40)
    lower, _ = support.zmp_bounds(heights, left_sole, right_sole, positions, margin)
    np.testing.assert_array_equal(
        lower[:60], np.tile(support.support_box(left_sole, margin)[0], (60, 1))
    )


def test_the_compiled_point_depth_is_the_signed_distance() -> None:
    rng = np.random.default_rng(7)
    hull = support.ccw_polygon(support.convex_hull(rng.normal(size=(30, 2)) * [0.1, 0.05]))
    points = rng.uniform(-0.3, 0.3, size=(500, 2))
    depths = [support.point_depth(x, y, hull) for x, y in points]
    np.testing.assert_allclose(depths, support.signed_distance(points, hull), atol=1e-15)
    assert min(depths) < 0.0 < max(depths)
