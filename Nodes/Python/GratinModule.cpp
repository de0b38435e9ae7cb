// The Python bindings (pybind11): gratin.Pipeline and gratin.Node over gratin::Pipeline, numpy
// arrays for images and meshes, Gratin's errors as Python exceptions. Documentation/python.md.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <bit>

#include "gratin/Pipeline.h"
#include "gratin/engine/core/ImageCompare.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/io/ImageFile.h"
#include "gratin/engine/io/WriteAccess.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageInputNode.h"
#include "gratin/nodes/Provenance.h"
#include "gratin/nodes/VolumeNode.h"
#include "gratin/readers/ImageReader.h"

namespace py = pybind11;
using namespace gratin;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

/** A numpy image (H x W, or H x W x C with C from 1 to 4, top row first) as a Gratin image:
 *  uint8 is sRGB-encoded colour (what image files hold), decoded to linear with alpha / 255;
 *  every other type is values, kept. */
Image imageFromArray(const py::array& array) {
    if (array.ndim() != 2 && array.ndim() != 3)
        throw Error("an image array must be H x W or H x W x C, got " +
                    std::to_string(array.ndim()) + " dimensions");
    const FloatArray values = FloatArray::ensure(array);
    if (!values) throw Error("an image array must hold numbers");
    return imageFromInterleaved(
        values.data(), std::size_t(values.size()),
        {.width = int(array.shape(1)),
         .height = int(array.shape(0)),
         .channels = array.ndim() == 3 ? int(array.shape(2)) : 1,
         .srgb8 = array.dtype().kind() == 'u' && array.dtype().itemsize() == 1});
}

/** H x W x 4 float32, top row first: a copy the caller owns. */
py::array_t<float> arrayFromImage(const Image& image) {
    py::array_t<float> out({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)});
    std::copy(image.pixels.begin(), image.pixels.end(), out.mutable_data());
    return out;
}

/** A parameter or setting value as the text files use: numbers, booleans, sequences of them,
 *  or text as it is. */
std::string valueText(const py::handle& value) {
    if (py::isinstance<py::str>(value)) return value.cast<std::string>();
    if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(value)) return std::to_string(value.cast<long long>());
    if (py::isinstance<py::float_>(value)) return formatDouble(value.cast<double>());
    const bool array = py::isinstance<py::array>(value);
    if (array && py::reinterpret_borrow<py::array>(value).ndim() == 0)
        return valueText(value.attr("item")());  // a numpy scalar: np.float32(0.5)
    if (py::isinstance<py::sequence>(value) || array) {
        std::vector<std::string> parts;
        for (const py::handle item : py::iter(value)) parts.push_back(valueText(item));
        return join(parts, " ");
    }
    if (py::hasattr(value, "item")) return valueText(value.attr("item")());  // np.int64(3)
    throw Error("cannot use a " + std::string(py::str(value.get_type().attr("__name__"))) +
                " as a value: give a number, a bool, a sequence of numbers or text");
}

/** A node of a pipeline, found again by its path at every use: a removed node is an error,
 *  never a dangling reference. */
struct NodeRef {
    Pipeline* pipeline;
    std::string path;
    Node& get() const { return pipeline->node(path); }
    GenericCameraNode& mesh() const {
        Node& n = get();
        if (auto* m = dynamic_cast<GenericCameraNode*>(&n)) return *m;
        throw Error("node '" + path + "' (" + n.typeInfo().id +
                    ") has no camera (only mesh and volume nodes have one)");
    }
    GenericNode& generic() const {
        Node& n = get();
        if (auto* g = dynamic_cast<GenericNode*>(&n)) return *g;
        throw Error("node '" + path + "' (" + n.typeInfo().id +
                    ") is not a generic node: it has no shaders or ports of yours");
    }
};

gl::ShaderStage stageFromName(const std::string& name) {
    if (auto stage = gl::kShaderStageNames.parse(name)) return *stage;
    throw Error("no shader stage '" + name + "' (stages: " + gl::kShaderStageNames.list() + ")");
}

py::dict parameterValues(const Node& node) {
    py::dict values;
    for (const Parameter& p : node.parameters()) {
        if (p.size() == 1) {
            values[py::str(p.name())] = p.component(0);
        } else {
            py::list components;
            for (int i = 0; i < p.size(); ++i) components.append(p.component(i));
            values[py::str(p.name())] = components;
        }
    }
    return values;
}

/** A numpy volume, k slowest and i fastest: (nz, ny, nx) or (nz, ny, nx, components). */
VolumeData volumeFromArray(const py::array& voxels, const std::array<float, 3>& spacing,
                           const std::array<float, 3>& origin) {
    static const std::pair<char, std::pair<int, VoxelType>> kTypes[] = {
        {'B', {1, VoxelType::UInt8}},   {'b', {1, VoxelType::Int8}},
        {'H', {2, VoxelType::UInt16}},  {'h', {2, VoxelType::Int16}},
        {'I', {4, VoxelType::UInt32}},  {'i', {4, VoxelType::Int32}},
        {'f', {4, VoxelType::Float32}}, {'d', {8, VoxelType::Float64}}};
    const auto contiguous = py::array::ensure(voxels, py::array::c_style);
    if (!contiguous) throw Error("a volume must be a numpy array");
    if (contiguous.ndim() != 3 && contiguous.ndim() != 4)
        throw Error("a volume is a (nz, ny, nx) or (nz, ny, nx, components) array, not " +
                    std::to_string(contiguous.ndim()) + "-dimensional");
    if (contiguous.dtype().byteorder() == (std::endian::native == std::endian::little ? '>' : '<'))
        throw Error(
            "a volume's voxels must be in the machine's byte order: convert them with "
            "a.astype(a.dtype.newbyteorder('='))");
    VolumeData volume;
    const char kind = contiguous.dtype().char_();
    bool known = false;
    for (const auto& [code, type] : kTypes)
        if (code == kind && std::size_t(type.first) == std::size_t(contiguous.itemsize())) {
            volume.type = type.second;
            known = true;
        }
    if (!known)
        throw Error(
            "a volume's dtype is uint8, int8, uint16, int16, uint32, int32, float32 or "
            "float64, not " +
            std::string(py::str(contiguous.dtype())));
    volume.dims = {int(contiguous.shape(2)), int(contiguous.shape(1)), int(contiguous.shape(0))};
    volume.components = contiguous.ndim() == 4 ? int(contiguous.shape(3)) : 1;
    volume.spacing = glm::vec3(spacing[0], spacing[1], spacing[2]);
    volume.origin = glm::vec3(origin[0], origin[1], origin[2]);
    const auto* bytes = static_cast<const std::uint8_t*>(contiguous.data());
    volume.voxels.assign(bytes, bytes + contiguous.nbytes());
    return volume;
}

MeshData meshFromArrays(const FloatArray& positions, const py::array_t<std::uint32_t>& triangles,
                        const std::optional<FloatArray>& normals,
                        const std::optional<FloatArray>& texcoords) {
    auto rows = [](const py::array& a, int columns, const char* what) {
        if (a.ndim() != 2 || a.shape(1) != columns)
            throw Error(std::string(what) + " must be an N x " + std::to_string(columns) +
                        " array");
        return std::size_t(a.shape(0));
    };
    MeshData mesh;
    const std::size_t n = rows(positions, 3, "positions");
    const float* p = positions.data();
    for (std::size_t i = 0; i < n; ++i)
        mesh.positions.emplace_back(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
    const auto ids =
        py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>::ensure(triangles);
    const std::size_t t = rows(ids, 3, "triangles");
    mesh.indices.assign(ids.data(), ids.data() + 3 * t);
    if (normals) {
        const std::size_t m = rows(*normals, 3, "normals");
        for (std::size_t i = 0; i < m; ++i)
            mesh.normals.emplace_back(normals->data()[3 * i], normals->data()[3 * i + 1],
                                      normals->data()[3 * i + 2]);
    }
    if (texcoords) {
        const std::size_t m = rows(*texcoords, 2, "texcoords");
        for (std::size_t i = 0; i < m; ++i)
            mesh.texcoords.emplace_back(texcoords->data()[2 * i], texcoords->data()[2 * i + 1]);
    }
    return mesh;
}

}  // namespace

PYBIND11_MODULE(_gratin, m) {
    m.doc() = "Gratin: GPU shading pipelines of your own GLSL, scripted from Python.";

    // Never destroyed: a static's destructor would release them after the interpreter ended.
    static auto& error = *new py::exception<Error>(m, "Error");
    static auto& evaluationError =
        *new py::exception<EvaluationError>(m, "EvaluationError", error.ptr());
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const EvaluationError& e) {
            py::object instance =
                py::reinterpret_borrow<py::object>(evaluationError.ptr())(e.what());
            py::list failures;
            for (const auto& f : e.failures()) failures.append(py::make_tuple(f.node, f.message));
            instance.attr("failures") = failures;
            PyErr_SetObject(evaluationError.ptr(), instance.ptr());
        } catch (const Error& e) {
            error(e.what());
        }
    });

    py::class_<NodeRef>(m, "Node", "A node of a Pipeline (found by its name at each use).")
        .def_property_readonly("name", [](const NodeRef& r) { return r.get().name(); })
        .def_property_readonly("type", [](const NodeRef& r) { return r.get().typeInfo().id; })
        .def_property_readonly("inputs", [](const NodeRef& r) { return r.get().inputNames(); })
        .def_property_readonly("outputs", [](const NodeRef& r) { return r.get().outputNames(); })
        .def_property_readonly("error", [](const NodeRef& r) { return r.get().error(); })
        .def_property_readonly("summary", [](const NodeRef& r) { return r.get().summary(); })
        .def_property_readonly(
            "output_size",
            [](const NodeRef& r) {
                const Size s = r.get().outputSize();
                return py::make_tuple(s.width, s.height);
            },
            "(width, height) as last rendered, (0, 0) before the first evaluation.")
        .def(
            "metadata",
            [](const NodeRef& r, int port) -> py::object {
                const RasterMetadata* m = r.get().outputMetadata(port);
                if (!m) return py::none();
                py::dict d;
                d["min"] = m->minValue;
                d["max"] = m->maxValue;
                d["unit"] = m->valueUnit;
                d["cell_size"] = py::make_tuple(m->cellSizeMetres.x, m->cellSizeMetres.y);
                d["z_factor"] = m->zFactor;
                d["crs"] = m->crsWkt;
                d["geotransform"] = m->geoTransform;
                return d;
            },
            py::arg("port") = 0,
            "What a data raster says about itself (a DEM's range, unit, cell size in metres, "
            "CRS, geotransform), None for plain images.")
        .def_property_readonly(
            "parameters", [](const NodeRef& r) { return parameterValues(r.get()); },
            "Current values: a float, or a list for vectors and colours.")
        .def_property_readonly("settings",
                               [](const NodeRef& r) {
                                   py::dict d;
                                   for (const Setting& s : r.get().settings())
                                       d[py::str(s.name())] = s.text();
                                   return d;
                               })
        .def(
            "set",
            [](const NodeRef& r, const std::string& parameter, const py::object& value) {
                r.pipeline->set(r.path + "." + parameter, valueText(value));
            },
            py::arg("parameter"), py::arg("value"), "Sets a parameter: 0.5, (1, 0, 0, 1), 'z'.")
        .def(
            "set_setting",
            [](const NodeRef& r, const std::string& setting, const py::object& value) {
                r.pipeline->set(r.path + ":" + setting, valueText(value));
            },
            py::arg("setting"), py::arg("value"),
            "Sets a setting (a file, a size...); a relative file is relative to the current "
            "directory.")
        .def(
            "add_parameter",
            [](const NodeRef& r, const std::string& name, const std::string& type,
               const std::optional<py::object>& value, std::optional<double> minimum,
               std::optional<double> maximum) {
                const auto parsed = parameterTypeFromString(type);
                if (!parsed) throw Error("no parameter type '" + type + "'");
                Parameter p(name, *parsed);
                if (minimum || maximum)
                    p.setRange(minimum.value_or(p.minimum()), maximum.value_or(p.maximum()));
                if (value) p.setDefault(p.parse(valueText(*value)));
                r.get().addUserParameter(p);
            },
            py::arg("name"), py::arg("type") = "float", py::arg("value") = py::none(),
            py::arg("min") = py::none(), py::arg("max") = py::none(),
            "Declares a parameter of a generic node (a uniform of its shaders).")
        .def(
            "set_ports",
            [](const NodeRef& r, std::vector<std::string> inputs,
               std::vector<std::string> outputs) {
                r.generic().setPortNames(std::move(inputs), std::move(outputs));
            },
            py::arg("inputs"), py::arg("outputs"), "A generic node's input and output names.")
        .def(
            "set_source",
            [](const NodeRef& r, const std::string& stage, std::string code) {
                r.generic().setSource(stageFromName(stage), std::move(code));
            },
            py::arg("stage"), py::arg("code"), "A generic node's GLSL for one stage.")
        .def(
            "source",
            [](const NodeRef& r, const std::string& stage) {
                return r.generic().source(stageFromName(stage));
            },
            py::arg("stage"))
        .def_property(
            "camera",
            [](const NodeRef& r) {
                const Camera& c = r.mesh().camera();
                py::dict d;
                d["target"] = py::make_tuple(c.target.x, c.target.y, c.target.z);
                d["distance"] = c.distance;
                d["yaw"] = c.yaw;
                d["pitch"] = c.pitch;
                d["fov"] = c.fovY;
                return d;
            },
            [](const NodeRef& r, const py::dict& d) {
                Camera c = r.mesh().camera();
                if (d.contains("target")) {
                    const auto t = d["target"].cast<std::array<float, 3>>();
                    c.target = {t[0], t[1], t[2]};
                }
                if (d.contains("distance")) c.distance = d["distance"].cast<float>();
                if (d.contains("yaw")) c.yaw = d["yaw"].cast<float>();
                if (d.contains("pitch")) c.pitch = d["pitch"].cast<float>();
                if (d.contains("fov")) c.fovY = d["fov"].cast<float>();
                // The rules of a camera in a file: finite, distance > 0, 0 < fov < 180, the
                // pitch clamped short of the poles.
                const std::optional<Camera> checked = Camera::parse(c.format());
                if (!checked)
                    throw Error("a camera needs finite values, distance > 0 and 0 < fov < 180");
                r.mesh().setCamera(*checked);
            },
            "A mesh node's trackball camera, z up: target, distance, yaw and pitch (radians), "
            "fov (degrees). Setting a dict changes the keys it has.")
        .def(
            "set_keyframe",
            [](const NodeRef& r, const std::string& parameter, int frame, double value,
               int component, const std::string& interpolation) {
                Node& n = r.get();
                const Parameter& p = n.parameters().at(parameter);
                const auto kind = kInterpolationNames.parse(interpolation);
                if (!kind)
                    throw Error("no interpolation '" + interpolation +
                                "' (choose: " + kInterpolationNames.list() + ")");
                Curve curve = p.curve(component) ? *p.curve(component) : Curve();
                Keyframe key;
                key.time = double(frame) / n.graph()->timeline().fps;
                key.value = value;
                key.interpolation = *kind;
                curve.setKey(key);
                n.parameters().setCurve(parameter, component, std::move(curve));
                n.graph()->setFrame(n.graph()->frame());  // the value at the current frame
            },
            py::arg("parameter"), py::arg("frame"), py::arg("value"), py::arg("component") = 0,
            py::arg("interpolation") = "linear",
            "Keys one component of a parameter at a frame (time = frame / fps).")
        .def("__repr__", [](const NodeRef& r) {
            return "<gratin.Node '" + r.path + "' " + r.get().typeInfo().id + ">";
        });

    py::class_<Pipeline>(m, "Pipeline",
                         "A pipeline with its own GPU context (headless EGL), node types and "
                         "graph.")
        .def(py::init([](const std::optional<std::string>& file, bool nodeLibrary) {
                 PipelineOptions options;
                 options.nodeLibrary = nodeLibrary;
                 // VTK's windows draw on the same thread between calls.
                 options.restoreCallersContext = true;
                 return file ? std::make_unique<Pipeline>(*file, options)
                             : std::make_unique<Pipeline>(options);
             }),
             py::arg("file") = py::none(), py::arg("node_library") = true,
             "An empty pipeline, or the one of a .gratin file.")
        .def(
            "add",
            [](Pipeline& p, const std::string& type, const std::string& name) {
                return NodeRef{&p, p.add(type, name).name()};
            },
            py::arg("type"), py::arg("name") = "", py::keep_alive<0, 1>(),
            "Adds a node of a type id ('gratin.generic.image', 'gratin.filter.sharpen'...).")
        .def(
            "add_image",
            [](Pipeline& p, const std::string& name, const py::array& image) {
                return NodeRef{&p, p.addImage(name, imageFromArray(image)).name()};
            },
            py::arg("name"), py::arg("image"), py::keep_alive<0, 1>(),
            "An image input node holding a numpy image (H x W [x C]; uint8 is sRGB).")
        .def(
            "set_image",
            [](Pipeline& p, const std::string& name, const py::array& image) {
                p.node<nodes::ImageInputNode>(name).setImage(imageFromArray(image));
            },
            py::arg("name"), py::arg("image"), "Gives an image input node a new image.")
        .def(
            "add_mesh",
            [](Pipeline& p, const std::string& name, const FloatArray& positions,
               const py::array_t<std::uint32_t>& triangles, std::optional<FloatArray> normals,
               std::optional<FloatArray> texcoords) {
                return NodeRef{
                    &p, p.addMesh(name, meshFromArrays(positions, triangles, normals, texcoords))
                            .name()};
            },
            py::arg("name"), py::arg("positions"), py::arg("triangles"),
            py::arg("normals") = py::none(), py::arg("texcoords") = py::none(),
            py::keep_alive<0, 1>(),
            "An object node drawing a mesh: N x 3 positions, M x 3 vertex indices.")
        .def(
            "add_volume",
            [](Pipeline& p, const std::string& name, const py::array& voxels,
               std::array<float, 3> spacing, std::array<float, 3> origin) {
                return NodeRef{&p,
                               p.addVolume(name, volumeFromArray(voxels, spacing, origin)).name()};
            },
            py::arg("name"), py::arg("voxels"), py::arg("spacing") = std::array<float, 3>{1, 1, 1},
            py::arg("origin") = std::array<float, 3>{0, 0, 0}, py::keep_alive<0, 1>(),
            "A volume node drawing a (nz, ny, nx) or (nz, ny, nx, components) array of voxels "
            "(i fastest), spacing and origin in x, y, z.")
        .def(
            "node",
            [](Pipeline& p, const std::string& path) {
                p.node(path);  // an error now if there is none
                return NodeRef{&p, path};
            },
            py::arg("name"), py::keep_alive<0, 1>(), "The node of that name ('group/inner').")
        .def_property_readonly("nodes",
                               [](Pipeline& p) {
                                   std::vector<std::string> names;
                                   for (NodeId id : p.graph().nodeIds())
                                       names.push_back(p.graph().node(id).name());
                                   return names;
                               })
        .def("remove", &Pipeline::remove, py::arg("name"))
        .def("connect", &Pipeline::connect, py::arg("source"), py::arg("target"),
             "Connects 'node.output' (or 'node') to 'node.input' (or 'node').")
        .def("disconnect", &Pipeline::disconnect, py::arg("target"))
        .def(
            "set",
            [](Pipeline& p, const std::string& target, const py::object& value) {
                p.set(target, valueText(value));
            },
            py::arg("target"), py::arg("value"),
            "'node.param' or 'node:setting' to a value, as gratin render --set.")
        .def_property(
            "size",
            [](const Pipeline& p) {
                const Size s = p.graph().defaultOutputSize();
                return py::make_tuple(s.width, s.height);
            },
            [](Pipeline& p, std::pair<int, int> size) {
                p.setSize({size.first, size.second});
            },
            "Output size (width, height) of nodes without inputs.")
        .def_property(
            "frame", [](const Pipeline& p) { return p.graph().frame(); }, &Pipeline::setFrame)
        .def_property(
            "keep_intermediates", [](const Pipeline& p) { return !p.graph().transientOutputs(); },
            &Pipeline::setKeepIntermediates,
            "False: each render() keeps only the node it reads and frees every other output\n"
            "once read, as gratin render does (memory follows the graph's width).")
        .def_property(
            "fps", [](const Pipeline& p) { return p.graph().timeline().fps; },
            [](Pipeline& p, double fps) {
                Timeline t = p.graph().timeline();
                t.fps = fps;
                p.graph().setTimeline(t);
            })
        .def(
            "evaluate",
            [](Pipeline& p) {
                const EvaluationStats stats = p.evaluate();
                py::dict d;
                d["executed"] = stats.executed;
                d["failed"] = stats.failed;
                return d;
            },
            "Runs what changed; returns {'executed': n, 'failed': 0}. Raises EvaluationError.")
        .def(
            "render",
            [](Pipeline& p, const std::string& node, const std::string& port) {
                return arrayFromImage(p.render(node, port));
            },
            py::arg("node"), py::arg("port") = "",
            "Evaluates and returns the output as an H x W x 4 float32 array, top row first.")
        .def("write_image", &Pipeline::writeImage, py::arg("file"), py::arg("node"),
             py::arg("port") = "",
             "Renders and writes the output (EXR, PNG, GeoTIFF) with its provenance: "
             "`gratin render FILE` makes it again.")
        .def("save", &Pipeline::save, py::arg("file"));

    m.def(
        "read_image",
        [](const std::string& path) { return arrayFromImage(readers::readImageFile(path)); },
        py::arg("path"), "An image file (EXR, PNG, JPEG, TIFF) as H x W x 4 linear float32.");
    m.def(
        "write_image",
        [](const std::string& path, const py::array& image) {
            writeImage(path, imageFromArray(image));
        },
        py::arg("path"), py::arg("image"), "Writes EXR (float) or PNG (8-bit sRGB).");
    m.def(
        "image_provenance",
        [](const std::string& path) -> py::object {
            const auto p = nodes::Provenance::fromText(readImageText(path));
            if (!p) return py::none();
            py::dict d;
            d["pipeline"] = p->pipeline;
            d["pipeline_file"] = p->pipelineFile;
            d["assignments"] = p->assignments;
            d["frame"] = p->frame;
            d["node"] = p->node;
            d["port"] = p->port;
            d["size"] = p->size;
            d["version"] = p->version;
            d["renderer"] = p->renderer;
            d["written_by"] = p->writtenBy;
            py::list inputs;
            for (const auto& i : p->inputs)
                inputs.append(py::make_tuple(i.where, i.given, i.sha256));
            d["inputs"] = inputs;
            return d;
        },
        py::arg("path"),
        "What a PNG or EXR that Gratin wrote records to make it again (a dict), or None.");
    m.def("allow_writes_inside", &allowWritesInside, py::arg("folder"),
          "Lets the saver nodes of pipelines loaded from files write inside folder too (they "
          "write only inside the pipeline's folder otherwise).");
    m.def(
        "compare",
        [](const py::array& a, const py::array& b, double outlierThreshold) {
            const ImageDifference d =
                compareImages(imageFromArray(a), imageFromArray(b), outlierThreshold);
            py::dict out;
            out["rmse"] = d.rmse;
            out["channel_rmse"] = py::make_tuple(d.channelRmse[0], d.channelRmse[1],
                                                 d.channelRmse[2], d.channelRmse[3]);
            out["max"] = d.maxAbs;
            out["max_at"] = py::make_tuple(d.maxX, d.maxY, d.maxChannel);
            out["psnr"] = d.psnr;
            out["outliers"] = d.outliers;
            return out;
        },
        py::arg("a"), py::arg("b"), py::arg("outlier_threshold") = kDefaultOutlierThreshold,
        "How two images differ: RMSE (all, per channel), max, PSNR, outlier pixels.");
}
