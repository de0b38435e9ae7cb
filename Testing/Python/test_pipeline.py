"""The Python bindings as a script uses them (run by ctest with PYTHONPATH=build/python)."""
import os

import numpy as np
import pytest

import gratin

EXAMPLES = os.environ["GRATIN_EXAMPLES_DIR"]


def scaled(pipeline, source="photo"):
    """A generic image node 'gain' multiplying its input by a parameter 'k'."""
    node = pipeline.add("gratin.generic.image", "gain")
    node.set_ports(["img"], ["scaled"])
    node.add_parameter("k", "float", 1.0, min=0, max=4)
    node.set_source("fragment", "void main() { scaled = texture(img, texcoord) * k; }\n")
    pipeline.connect(source, "gain.img")
    return node


def tetrahedron():
    positions = np.array([[1, 1, 1], [-1, -1, 1], [-1, 1, -1], [1, -1, -1]], np.float32)
    triangles = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]], np.uint32)
    return positions, triangles


def test_a_numpy_image_goes_through_and_comes_back_top_row_first():
    p = gratin.Pipeline()
    image = np.random.default_rng(1).random((6, 9, 4), dtype=np.float32)
    p.add_image("photo", image)
    scaled(p).set("k", 2)
    out = p.render("gain")
    assert out.shape == (6, 9, 4) and out.dtype == np.float32
    # Sampled at texel centres, the values come back within float rounding.
    np.testing.assert_allclose(out, 2 * image, atol=1e-5)


def test_rendered_arrays_start_at_the_top_row():
    # Not a round trip (which a flip on both ways would pass): texcoord.y is 1 at the top.
    p = gratin.Pipeline()
    p.size = (3, 8)
    height = p.add("gratin.generic.image", "height")
    height.set_ports([], ["y"])
    height.set_source("fragment", "void main() { y = vec4(texcoord.y); }\n")
    out = p.render("height")
    assert out[0, 1, 0] == pytest.approx(15 / 16) and out[7, 1, 0] == pytest.approx(1 / 16)


def test_numpy_scalars_are_values():
    p = gratin.Pipeline()
    p.add_image("photo", np.ones((2, 2), np.float32))
    scaled(p).set("k", np.float32(0.5))
    assert p.render("gain")[0, 0, 0] == pytest.approx(0.5)
    p.set("gain.k", np.int64(2))
    assert p.render("gain")[0, 0, 0] == pytest.approx(2.0)


def test_eight_bit_arrays_are_srgb_and_grey_arrays_fill_rgb():
    p = gratin.Pipeline()
    p.add_image("photo", np.full((2, 3), 188, np.uint8))
    scaled(p)
    out = p.render("gain")
    linear = ((188 / 255 + 0.055) / 1.055) ** 2.4  # IEC 61966-2-1
    assert out[0, 0, 0] == pytest.approx(linear, abs=1e-6)
    assert out[1, 2, 2] == out[1, 2, 0] and out[0, 0, 3] == 1.0


def test_an_edit_reruns_only_what_it_reaches():
    p = gratin.Pipeline()
    p.size = (32, 32)
    positions, triangles = tetrahedron()
    p.add_mesh("mesh", positions, triangles)
    scaled(p, "mesh")
    first = p.render("gain")
    assert (first[..., 3] > 0.5).mean() > 0.1, "the framed mesh covers part of the view"
    assert p.evaluate()["executed"] == 0
    p.set("gain.k", 0.5)
    assert p.evaluate()["executed"] == 1
    np.testing.assert_allclose(p.render("gain"), first * 0.5, atol=1e-6)


def test_without_intermediates_a_render_frees_what_it_has_read():
    p = gratin.Pipeline()
    p.add_image("photo", np.full((2, 3), 188, np.uint8))
    scaled(p)
    twice = p.add("gratin.generic.image", "twice")
    twice.set_ports(["img"], ["o"])
    twice.set_source("fragment", "void main() { o = texture(img, texcoord) * 2.0; }\n")
    p.connect("gain", "twice.img")
    assert p.keep_intermediates
    kept = p.render("gain")
    p.keep_intermediates = False
    np.testing.assert_allclose(p.render("twice"), kept * 2, atol=1e-6)
    # 'gain' was read and freed: it runs again for its reader, or when it is rendered.
    p.set("gain.k", 0.5)
    assert p.evaluate()["executed"] == 2
    np.testing.assert_allclose(p.render("gain"), kept * 0.5, atol=1e-6)
    np.testing.assert_allclose(p.render("twice"), kept, atol=1e-6)


def test_keyframes_give_the_value_of_each_frame():
    p = gratin.Pipeline()
    p.add_image("photo", np.ones((2, 2, 4), np.float32))
    node = scaled(p)
    node.set_keyframe("k", 0, 0.0)
    node.set_keyframe("k", 10, 2.0)
    p.frame = 5
    assert node.parameters["k"] == pytest.approx(1.0)
    assert p.render("gain")[0, 0, 0] == pytest.approx(1.0)
    p.frame = 10
    assert p.render("gain")[0, 0, 0] == pytest.approx(2.0)


def test_a_pipeline_file_loads_renders_and_saves(tmp_path):
    p = gratin.Pipeline(os.path.join(EXAMPLES, "pipelines", "pattern.gratin"))
    sink = p.nodes[-1]
    image = p.render(sink)
    assert image.shape[2] == 4 and image.shape[0] > 0
    saved = tmp_path / "pattern.gratin"
    p.save(str(saved))
    again = gratin.Pipeline(str(saved))
    np.testing.assert_array_equal(again.render(sink), image)
    assert gratin.compare(image, again.render(sink))["max"] == 0.0


def test_errors_are_python_exceptions_with_gratins_context():
    p = gratin.Pipeline()
    p.add_image("photo", np.zeros((2, 2, 4), np.float32))
    node = scaled(p)
    with pytest.raises(gratin.Error, match="node 'photo' has no output 'colour'"):
        p.connect("photo.colour", "gain.img")
    with pytest.raises(gratin.Error, match="no parameter 'kk'"):
        node.set("kk", 1)
    node.set_source("fragment", "void main() {\n  scaled = nonsense;\n}\n")
    with pytest.raises(gratin.EvaluationError) as caught:
        p.evaluate()
    assert caught.value.failures[0][0] == "gain"
    assert "line 2" in caught.value.failures[0][1]
    assert isinstance(caught.value, gratin.Error)
    p.remove("gain")
    with pytest.raises(gratin.Error, match="no node named 'gain'"):
        node.set("k", 1)  # a removed node is an error, never a dangling one
    with pytest.raises(gratin.Error, match="1 to 4 channels"):
        p.add_image("wide", np.zeros((2, 2, 5), np.float32))
    with pytest.raises(gratin.Error, match="needs vertices"):
        p.add_mesh("empty", np.zeros((0, 3), np.float32), np.zeros((0, 3), np.uint32))


def test_images_read_write_and_compare(tmp_path):
    image = np.zeros((4, 4, 4), np.float32)
    image[..., 0] = 0.25
    image[..., 3] = 1.0
    path = str(tmp_path / "x.exr")
    gratin.write_image(path, image)
    back = gratin.read_image(path)
    np.testing.assert_array_equal(back, image)
    other = back.copy()
    other[1, 2, 1] = 1.0
    d = gratin.compare(image, other)
    assert d["outliers"] == 1 and d["max"] == 1.0 and d["max_at"] == (2, 1, 1)


def test_a_numpy_volume_is_sliced_back_exactly_with_its_x_fastest():
    # 5 x 4 x 3 voxels (nz, ny, nx): the value tells each voxel's index.
    z, y, x = np.meshgrid(np.arange(5), np.arange(4), np.arange(3), indexing="ij")
    voxels = (100 * z + 10 * y + x).astype(np.uint16)
    p = gratin.Pipeline()
    p.size = (3, 4)
    node = p.add_volume("volume", voxels, spacing=(0.5, 1, 2), origin=(1, 2, 3))
    node.set_setting("filter", "nearest")
    node.set_source(
        "fragment",
        "void main() {\n"
        "    vec3 t = vec3(texcoord, 2.5 / 5.0);  // slice k = 2\n"
        "    color = volumeValues((volumeToWorld * vec4(t, 1.0)).xyz);\n"
        "}\n")
    out = p.render("volume")
    np.testing.assert_allclose(out[::-1, :, 0], voxels[2], atol=1e-3)  # rows come top first
    assert "3x4x5 uint16" in node.summary and "R16" in node.summary
    assert node.camera["target"] == pytest.approx([1 + 0.5, 2 + 1.5, 3 + 4])


def test_a_volume_of_an_unsupported_dtype_or_shape_is_a_clear_error():
    p = gratin.Pipeline()
    with pytest.raises(gratin.Error, match="dtype is uint8, int8"):
        p.add_volume("v", np.zeros((2, 2, 2), np.complex64))
    with pytest.raises(gratin.Error, match="not 2-dimensional"):
        p.add_volume("v", np.zeros((2, 2), np.float32))
    with pytest.raises(gratin.Error, match="1 to 4 components"):
        p.add_volume("v", np.zeros((2, 2, 2, 5), np.float32))
    with pytest.raises(gratin.Error, match="machine's byte order"):
        p.add_volume("v", np.zeros((2, 2, 2), ">u2"))
    assert p.nodes == []


def test_a_scripts_images_carry_their_pipeline(tmp_path):
    p = gratin.Pipeline(os.path.join(EXAMPLES, "pipelines", "pattern.gratin"))
    sink = p.nodes[-1]
    p.frame = 2
    for ext in ("png", "exr"):
        path = str(tmp_path / ("figure." + ext))
        p.write_image(path, sink)
        recorded = gratin.image_provenance(path)
        assert recorded["node"] == sink and recorded["frame"] == 2
        assert recorded["pipeline_file"].endswith("pattern.gratin")
        assert recorded["written_by"] == ""
        assert "OpenGL" in recorded["renderer"]
        # The pipeline recorded renders the same pixels.
        again = tmp_path / ("again-" + ext + ".gratin")
        again.write_text(recorded["pipeline"])
        q = gratin.Pipeline(str(again))
        q.frame = 2
        assert gratin.compare(q.render(sink), gratin.read_image(path))["max"] <= (
            0.0 if ext == "exr" else 0.01)  # a PNG keeps 8-bit sRGB
    plain = str(tmp_path / "plain.png")
    gratin.write_image(plain, np.zeros((2, 2, 4), np.float32))
    assert gratin.image_provenance(plain) is None
