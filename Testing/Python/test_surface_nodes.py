"""The surface-enhancement nodes of the node library (Nodes/library/surface-*.gratin-node) on
g-buffers whose answers are known: spheres, bowls, planes and folds made in numpy."""
import numpy as np
import pytest

import gratin

SIZE = 64


def grid():
    """Pixel centres in [-1, 1], y up (the arrays' row 0 is the top)."""
    c = (np.arange(SIZE) + 0.5) / SIZE * 2 - 1
    x, y = np.meshgrid(c, -c)
    return x, y


def gbuffer(n, depth=None, covered=None):
    """View-space normals (alpha 1 where covered) and positions for an image of SIZE pixels."""
    x, y = grid()
    covered = np.ones_like(x, bool) if covered is None else covered
    normal = np.zeros((SIZE, SIZE, 4), np.float32)
    normal[..., :3] = n / np.linalg.norm(n, axis=-1, keepdims=True)
    normal[..., 3] = covered
    normal[~covered] = 0
    position = np.zeros((SIZE, SIZE, 4), np.float32)
    z = -10.0 + (depth if depth is not None else 0.0)
    position[..., 0], position[..., 1], position[..., 2], position[..., 3] = x, y, z, covered
    return normal, position


def sphere(radius=0.75, inward=False):
    """A sphere (or, inward, a bowl) of `radius` (image half-widths) seen from the front."""
    x, y = grid()
    inside = x * x + y * y < radius * radius
    z = np.sqrt(np.clip(radius * radius - x * x - y * y, 0, None))
    n = np.stack([x, y, z], -1) if not inward else np.stack([-x, -y, z], -1)
    return gbuffer(n, depth=z if not inward else -z, covered=inside)


def fold(slope, valley=False):
    """Two planes meeting along x = 0: a ridge (convex) or a valley, `slope` dz/dx."""
    x, _ = grid()
    side = np.sign(x) * (-1 if valley else 1)
    n = np.stack([side * slope, np.zeros_like(x), np.ones_like(x)], -1)
    return gbuffer(n, depth=-side * slope * x)


def run(node_type, inputs, **parameters):
    p = gratin.Pipeline()
    p.size = (SIZE, SIZE)
    node = p.add(node_type, "node")
    for port, image in inputs.items():
        p.add_image(port + "In", np.ascontiguousarray(image, np.float32))
        p.connect(port + "In", "node." + port)
    for name, value in parameters.items():
        node.set(name, value)
    return p.render("node")


def constant(value):
    return np.full((SIZE, SIZE, 4), [value, value, value, 1.0], np.float32)


RS = "gratin.surface.radiance-scaling"


def test_radiance_scaling_sees_a_sphere_convex_a_bowl_concave_and_a_plane_flat():
    normal, _ = sphere()
    out = run(RS, {"normal": normal, "shading": constant(0.5)}, display=1, curvatureScale=3.0)
    centre = out[SIZE // 2, SIZE // 2]
    # At the centre of a sphere of R pixels the curvature is 2/R: 1 - tanh(3 * 2 / 24).
    expected = 1 - np.tanh(3.0 * 2 / (0.75 * SIZE / 2))
    assert centre[0] == pytest.approx(1.0)
    assert centre[1] == pytest.approx(expected, abs=0.02)
    bowl, _ = sphere(inward=True)
    out = run(RS, {"normal": bowl, "shading": constant(0.5)}, display=1, curvatureScale=3.0)
    assert out[SIZE // 2, SIZE // 2, 2] == pytest.approx(1.0)
    assert out[SIZE // 2, SIZE // 2, 0] == pytest.approx(expected, abs=0.02)
    flat, _ = gbuffer(np.dstack([np.zeros((SIZE, SIZE, 2)), np.ones((SIZE, SIZE))]))
    out = run(RS, {"normal": flat, "shading": constant(0.5)}, display=1)
    np.testing.assert_allclose(out[..., :3], 1.0, atol=1e-5)


def test_radiance_scaling_brightens_convex_light_darkens_convex_shade_and_keeps_the_invariant():
    normal, _ = sphere()
    c = SIZE // 2
    for shade, direction in [(0.9, 1), (0.1, -1), (0.3, 0)]:
        out = run(RS, {"normal": normal, "shading": constant(shade)}, invariance=0.3)
        d = 0.2126 * shade + 0.7152 * shade + 0.0722 * shade
        # The formula at the centre, from the curvature the display mode shows there.
        k = np.tanh(30 * 2 / (0.75 * SIZE / 2))
        e = np.exp(-1.5 * k)
        a = 0.3
        s = (a * e + d * (1 - a * (1 + e))) / (a + d * (e - a * (1 + e)))
        assert out[c, c, 0] == pytest.approx(shade * s, rel=0.03)
        assert np.sign(round(out[c, c, 0] - shade, 4)) == direction
    # Off the surface the shading goes through untouched.
    assert out[0, 0, 0] == pytest.approx(0.3)


def test_lines_ink_the_outline_and_a_crease_sharper_than_the_angle_only():
    normal, position = sphere()
    white = constant(1.0)
    out = run("gratin.surface.lines", {"shading": white, "normal": normal, "position": position},
              creaseAngle=180.0)
    x, y = grid()
    r = np.hypot(x, y) * SIZE / 2
    rim = (r > 0.75 * SIZE / 2 - 1.5) & (r < 0.75 * SIZE / 2 - 0.5)
    assert out[..., 0][rim].max() < 0.2, "the outline is inked on the surface side"
    assert out[..., 0][r < 0.75 * SIZE / 2 - 4].min() == pytest.approx(1.0)
    assert out[..., 0][r > 0.75 * SIZE / 2 + 1].min() == pytest.approx(1.0), "outside untouched"
    # Two planes 2 * atan(0.75) = 74 degrees apart: a crease at 50 degrees, none at 80.
    normal, position = fold(0.75)
    inputs = {"shading": white, "normal": normal, "position": position}
    middle = SIZE // 2
    sharp = run("gratin.surface.lines", inputs, creaseAngle=50.0)
    assert sharp[SIZE // 2, middle - 1, 0] < 0.2 and sharp[SIZE // 2, middle, 0] < 0.2
    assert sharp[SIZE // 2, 10, 0] == pytest.approx(1.0)
    blunt = run("gratin.surface.lines", inputs, creaseAngle=80.0)
    assert blunt[SIZE // 2, 4:-4, 0].min() == pytest.approx(1.0)


def test_ambient_occlusion_darkens_a_valley_and_leaves_a_plane_and_a_ridge_open():
    for slope in (0.5, 1.0):
        valley = run("gratin.surface.ambient-occlusion", dict(zip(("normal", "position"),
                                                                 fold(slope, valley=True))))
        ridge = run("gratin.surface.ambient-occlusion", dict(zip(("normal", "position"),
                                                                fold(slope))))
        c = SIZE // 2
        assert valley[c, c, 0] < 0.9, f"slope {slope}: the valley's floor is occluded"
        assert valley[c, c, 0] < valley[c, 4, 0], "less occluded away from the fold"
        assert ridge[c, c, 0] == pytest.approx(1.0), "nothing above a ridge"
    flat = gbuffer(np.dstack([np.zeros((SIZE, SIZE, 2)), np.ones((SIZE, SIZE))]))
    plane = run("gratin.surface.ambient-occlusion", dict(zip(("normal", "position"), flat)))
    np.testing.assert_allclose(plane[..., 0], 1.0)


def test_exaggerated_shading_follows_its_formula():
    x, _ = grid()
    flat = np.dstack([np.zeros((SIZE, SIZE, 2)), np.ones((SIZE, SIZE))])
    # Fine detail: the mesh normal tilts by +-0.05 in x (12 * 0.05 is not clamped), every
    # smoother scale is flat.
    tilt = np.where(x < 0, -0.05, 0.05)
    fine = np.stack([tilt, np.zeros_like(x), np.ones_like(x)], -1)
    fine_n, _ = gbuffer(fine)
    flat_n, _ = gbuffer(flat)
    inputs = {"normal": fine_n, "normal1": flat_n, "normal2": flat_n, "normal3": flat_n}
    params = dict(azimuth=90.0, elevation=30.0, exaggeration=12.0, detail=-0.5, ambient=0.05,
                  albedo=[1.0, 1.0, 1.0, 1.0])
    light = np.array([np.cos(np.radians(30)), 0.0, np.sin(np.radians(30))])  # from the right

    def expected(n0, exaggeration):
        n = [n0 / np.linalg.norm(n0)] + [np.array([0.0, 0.0, 1.0])] * 3
        k = [2 ** (i * -0.5) for i in range(4)]
        total = 0.0
        for i in range(4):
            if i < 3:
                t = light - light.dot(n[i + 1]) * n[i + 1]
                c = np.clip(exaggeration * n[i].dot(t / np.linalg.norm(t)), -1, 1)
            else:
                c = n[3].dot(light)
            total += k[i] * c
        return (0.05 + 0.95 * (0.5 + 0.5 * total / sum(k))) ** 2.2

    c = SIZE // 2
    for exaggeration in (12.0, 4.0):
        params["exaggeration"] = exaggeration
        out = run("gratin.surface.exaggerated", inputs, **params)
        for column, side in ((c + 8, 0.05), (c - 8, -0.05)):
            assert out[c, column, 0] == pytest.approx(
                expected(np.array([side, 0, 1]), exaggeration), rel=1e-3)
        assert out[c, c + 8, 0] > out[c, c - 8, 0], "the side facing the light is brighter"


def test_matcap_looks_the_normal_up_on_the_sphere_picture():
    u = (np.arange(SIZE) + 0.5) / SIZE
    matcap = np.zeros((SIZE, SIZE, 4), np.float32)
    matcap[..., 0] = u[None, :]          # red: the picture's u
    matcap[..., 1] = u[::-1][:, None]    # green: its v (row 0 is the top, v = 1)
    matcap[..., 3] = 1
    tilted = np.broadcast_to(np.array([0.5, -0.3, np.sqrt(1 - 0.34)]), (SIZE, SIZE, 3))
    normal, _ = gbuffer(np.array(tilted))
    out = run("gratin.surface.matcap", {"normal": normal, "matcap": matcap})
    c = SIZE // 2
    assert out[c, c, 0] == pytest.approx(0.5 + 0.5 * 0.98 * 0.5, abs=1.0 / SIZE)
    assert out[c, c, 1] == pytest.approx(0.5 - 0.5 * 0.98 * 0.3, abs=1.0 / SIZE)
