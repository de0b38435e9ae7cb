// The volume kind and the transfer function, as a program uses them: volumes given in code
// (every voxel type), checked against the values they were given, and rays checked against a
// CPU slab test with the same camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

#include "gratin/Pipeline.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/gl/Texture.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "gratin/nodes/VolumeNode.h"
#include "gratin/nodes/VolumeProbe.h"

using namespace gratin;
using nodes::TransferFunctionNode;
using nodes::VolumeNode;

namespace {

/** A volume of @p dims whose value c of voxel v is @p value(v, c), stored as @p T. */
template <class T>
VolumeData makeVolume(VoxelType type, std::array<int, 3> dims, int components,
                      const std::function<double(std::size_t, int)>& value) {
    VolumeData volume;
    volume.dims = dims;
    volume.components = components;
    volume.type = type;
    volume.voxels.resize(volume.expectedBytes());
    for (std::size_t v = 0; v < volume.voxelCount(); ++v)
        for (int c = 0; c < components; ++c) {
            const T x = T(value(v, c));
            std::memcpy(
                volume.voxels.data() + (v * std::size_t(components) + std::size_t(c)) * sizeof(T),
                &x, sizeof x);
        }
    return volume;
}

/** A fragment body writing the original values of slice @p k (one output pixel per voxel). */
std::string sliceBody(int k, int depth) {
    return "void main() {\n"
           "    vec3 t = vec3(texcoord, " +
           std::to_string((float(k) + 0.5f) / float(depth)) +
           ");\n"
           "    color = volumeValues((volumeToWorld * vec4(t, 1.0)).xyz);\n"
           "}\n";
}

/** Renders slice @p k of @p volume through a volume node and compares every voxel's components
 *  with the values given, to float rounding. */
void expectSliceExact(const VolumeData& volume, int k, const std::string& what) {
    Pipeline p;
    p.setSize({volume.dims[0], volume.dims[1]});
    auto& node = p.add<VolumeNode>("volume");
    node.setVolumeFilter(gl::Filter::Nearest);
    node.setVolumeData(volume);
    node.setSource(gl::ShaderStage::Fragment, sliceBody(k, volume.dims[2]));
    const Image image = p.render("volume");
    ASSERT_EQ(image.width, volume.dims[0]);
    int wrong = 0;
    for (int j = 0; j < volume.dims[1]; ++j)
        for (int i = 0; i < volume.dims[0]; ++i) {
            const float* got = image.pixel(i, volume.dims[1] - 1 - j);  // images top row first
            const std::size_t voxel =
                std::size_t(i) +
                std::size_t(volume.dims[0]) * (std::size_t(j) + std::size_t(volume.dims[1] * k));
            for (int c = 0; c < volume.components; ++c) {
                const double want = volume.value(voxel, c);
                if (std::abs(got[c] - want) > 1e-6 * std::max(1.0, std::abs(want)) && ++wrong < 5)
                    ADD_FAILURE() << what << ": voxel (" << i << ", " << j << ", " << k
                                  << ") component " << c << " is " << got[c] << ", not " << want;
            }
        }
    EXPECT_EQ(wrong, 0) << what;
}

}  // namespace

TEST(VolumeKind, EveryVoxelTypeReachesTheShaderWithItsOriginalValues) {
    const std::array<int, 3> dims{5, 4, 3};
    auto ramp = [](double lo, double hi) {
        return [=](std::size_t v, int c) {
            return lo + (hi - lo) * double((v * 7 + c * 13) % 60) / 59;
        };
    };
    struct Case {
        VolumeData volume;
        GLenum format;
        bool converted;
    };
    Case cases[] = {
        {makeVolume<std::uint8_t>(VoxelType::UInt8, dims, 1, ramp(0, 255)), GL_R8, false},
        {makeVolume<std::int8_t>(VoxelType::Int8, dims, 2, ramp(-127, 127)), GL_RG8_SNORM, false},
        // -128 is -127 to SNORM: such data goes as float.
        {makeVolume<std::int8_t>(VoxelType::Int8, dims, 1, ramp(-128, 127)), GL_R32F, true},
        {makeVolume<std::uint16_t>(VoxelType::UInt16, dims, 1, ramp(0, 65535)), GL_R16, false},
        {makeVolume<std::int16_t>(VoxelType::Int16, dims, 3, ramp(-32767, 32767)), GL_RGB16_SNORM,
         false},
        {makeVolume<std::int16_t>(VoxelType::Int16, dims, 1, ramp(-32768, 3000)), GL_R32F, true},
        {makeVolume<std::int32_t>(VoxelType::Int32, dims, 1, ramp(-1e6, 1e6)), GL_R32F, true},
        {makeVolume<float>(VoxelType::Float32, dims, 4, ramp(-1e-3, 7.5)), GL_RGBA32F, false},
        {makeVolume<double>(VoxelType::Float64, dims, 1, ramp(-2.5, 0.125)), GL_R32F, true}};
    for (Case& c : cases) {
        const std::string what =
            std::string(toString(c.volume.type)) + " x" + std::to_string(c.volume.components);
        const gl::VolumeFormat format = gl::volumeFormat(c.volume);
        EXPECT_EQ(format.internalFormat, c.format)
            << what << ": " << gl::formatName(format.internalFormat);
        EXPECT_EQ(format.converted, c.converted) << what;
        for (int k = 0; k < dims[2]; ++k) expectSliceExact(c.volume, k, what);
    }
}

TEST(VolumeKind, TheVolumeIsUploadedOnceAndNeverReadBack) {
    Pipeline p;
    p.setSize({32, 32});
    auto& node = p.add<VolumeNode>("volume");
    node.setVolumeData(makeVolume<std::uint16_t>(VoxelType::UInt16, {16, 16, 16}, 1,
                                                 [](std::size_t v, int) { return double(v); }));
    gl::resetTransferStats();
    p.evaluate();
    EXPECT_EQ(gl::transferStats().uploads, 1u);
    EXPECT_EQ(gl::transferStats().bytes, 16u * 16 * 16 * 2) << "R16: two bytes a voxel";
    Camera turned = node.camera();
    turned.orbit(0.5f, 0.2f);
    for (int samples = 1; samples <= 4; ++samples) {
        node.setCamera(turned);
        node.setSamplesPerVoxel(samples);
        node.setVolumeFilter(samples % 2 ? gl::Filter::Nearest : gl::Filter::Linear);
        turned.orbit(0.1f, 0.f);
        EXPECT_EQ(p.evaluate().executed, 1u);
    }
    EXPECT_EQ(gl::transferStats().uploads, 1u) << "camera, step and filter changes upload nothing";
    EXPECT_EQ(gl::transferStats().readbacks, 0u);
}

TEST(VolumeKind, RaysEnterAndLeaveTheBoxWhereASlabTestSaysWithARotatedVolume) {
    Pipeline p;
    const Size size{40, 30};
    p.setSize(size);
    auto& node = p.add<VolumeNode>("volume");
    VolumeData volume = makeVolume<std::uint8_t>(VoxelType::UInt8, {10, 20, 5}, 1,
                                                 [](std::size_t, int) { return 1.0; });
    volume.spacing = {0.5f, 0.25f, 1.f};
    volume.origin = {-2.f, 1.f, 0.5f};
    const float a = 0.6f;  // i turned in the xy plane, k along z
    volume.direction = glm::mat3(glm::vec3(std::cos(a), std::sin(a), 0.f),
                                 glm::vec3(-std::sin(a), std::cos(a), 0.f), glm::vec3(0, 0, 1));
    node.setVolumeData(volume);
    node.setSource(gl::ShaderStage::Fragment,
                   "void main() {\n"
                   "    Ray r = pixelRay();\n"
                   "    color = vec4(r.tEnter, r.tExit, r.direction.x, r.direction.z);\n"
                   "}\n");
    const Image image = p.render("volume");
    // The CPU slab test in index space, with the node's camera (framed on the box).
    const Camera camera = node.camera();
    const glm::mat4 inverse =
        glm::inverse(camera.projection(float(size.width) / float(size.height)) * camera.view());
    const glm::mat4 toIndex = glm::inverse(volume.indexToWorld());
    int hits = 0;
    for (int y = 0; y < size.height; y += 3)
        for (int x = 0; x < size.width; x += 3) {
            const glm::vec2 ndc((float(x) + 0.5f) / float(size.width) * 2.f - 1.f,
                                (float(y) + 0.5f) / float(size.height) * 2.f - 1.f);
            glm::vec4 n = inverse * glm::vec4(ndc, -1.f, 1.f),
                      f = inverse * glm::vec4(ndc, 1.f, 1.f);
            const glm::vec3 dir = glm::normalize(glm::vec3(f) / f.w - glm::vec3(n) / n.w);
            const glm::vec3 o = glm::vec3(toIndex * glm::vec4(camera.eye(), 1.f));
            const glm::vec3 d = glm::mat3(toIndex) * dir;
            float enter = 0.f, exit = std::numeric_limits<float>::max();
            for (int axis = 0; axis < 3; ++axis) {
                const float hi = float(volume.dims[std::size_t(axis)] - 1);
                float t0 = (0.f - o[axis]) / d[axis], t1 = (hi - o[axis]) / d[axis];
                if (t0 > t1) std::swap(t0, t1);
                enter = std::max(enter, t0);
                exit = std::min(exit, t1);
            }
            const float* got = image.pixel(x, size.height - 1 - y);
            EXPECT_NEAR(got[2], dir.x, 1e-4f);
            EXPECT_NEAR(got[3], dir.z, 1e-4f);
            if (enter < exit) {
                ++hits;
                EXPECT_NEAR(got[0], enter, 1e-3f * exit) << x << ", " << y;
                EXPECT_NEAR(got[1], exit, 1e-3f * exit) << x << ", " << y;
            } else {
                EXPECT_GE(got[0], got[1] - 1e-3f * std::abs(got[1]))
                    << "a miss, at " << x << ", " << y;
            }
        }
    EXPECT_GT(hits, 20) << "the framed box covers the middle of the view";
}

TEST(VolumeKind, AVolumeLargerThanTheGpuAllowsIsAClearErrorAndTheNodeStaysUsable) {
    Pipeline p;
    p.setSize({8, 8});
    auto& node = p.add<VolumeNode>("volume");
    p.makeContextCurrent();
    const int limit = gl::max3DTextureSize();
    node.setVolumeData(makeVolume<std::uint8_t>(VoxelType::UInt8, {limit + 1, 1, 1}, 1,
                                                [](std::size_t, int) { return 0.0; }));
    try {
        p.evaluate();
        ADD_FAILURE() << "a volume wider than GL_MAX_3D_TEXTURE_SIZE uploaded";
    } catch (const EvaluationError& e) {
        ASSERT_EQ(e.failures().size(), 1u);
        const std::string& message = e.failures()[0].message;
        EXPECT_NE(message.find(std::to_string(limit + 1) + "x1x1"), std::string::npos) << message;
        EXPECT_NE(message.find(std::to_string(limit) + " voxels a side at most"), std::string::npos)
            << message;
    }
    node.setVolumeData(makeVolume<std::uint8_t>(VoxelType::UInt8, {4, 4, 4}, 1,
                                                [](std::size_t, int) { return 9.0; }));
    EXPECT_NO_THROW(p.evaluate());
}

TEST(TransferFunction, TheRampHoldsThePointsAtItsTexelsAndTheWindowMovesIt) {
    Pipeline p;
    auto& tf = p.add<TransferFunctionNode>("tf");
    tf.setPreset("custom");
    tf.setPointsText("0 0 0 0 0; 0.3 1 0.5 0 0.2; 0.6 0 1 0.25 0.6; 1 1 1 1 1");
    tf.setResolution(21);
    const std::vector<nodes::TransferPoint> points = tf.points();
    auto expectRamp = [&](float lo, float hi) {
        const Image ramp = p.render("tf");
        ASSERT_EQ(ramp.width, 21);
        ASSERT_EQ(ramp.height, 1);
        for (int i = 0; i < 21; ++i) {
            const float v = float(i) / 20.f;
            const glm::vec4 want = nodes::evaluateTransfer(points, (v - lo) / (hi - lo));
            for (int c = 0; c < 4; ++c)
                EXPECT_NEAR(ramp.pixel(i, 0)[c], want[c], 1e-5f)
                    << "texel " << i << " window " << lo << " " << hi;
        }
    };
    expectRamp(0.f, 1.f);
    p.set("tf.window", "0.2 0.7");
    expectRamp(0.2f, 0.7f);
    EXPECT_THROW(tf.setPointsText("0 0 0 0 0; 0.5 1 1 1"), Error);
    EXPECT_THROW(tf.setPointsText("0.5 0 0 0 0; 0.2 1 1 1 1"), Error);
    EXPECT_THROW(tf.setPreset("rainbow"), Error);
}

TEST(VolumeKind, TransferAtReadsTheRampExactlyAtItsTexels) {
    // A volume whose slice holds the values 0, 0.1 ... 1 (normalized) sampled through a ramp.
    Pipeline p;
    p.setSize({11, 1});
    auto& tf = p.add<TransferFunctionNode>("tf");
    tf.setPreset("viridis");
    tf.setResolution(11);
    auto& node = p.add<VolumeNode>("volume");
    node.setVolumeData(makeVolume<float>(VoxelType::Float32, {11, 1, 1}, 1,
                                         [](std::size_t v, int) { return double(v) / 10.0; }));
    node.setVolumeFilter(gl::Filter::Nearest);
    node.setSource(gl::ShaderStage::Fragment,
                   "void main() {\n"
                   "    vec3 p = (volumeToWorld * vec4(texcoord, 0.5, 1.0)).xyz;\n"
                   "    color = transferAt(transfer, volumeNormalized(p));\n"
                   "}\n");
    p.connect("tf", "volume.transfer");
    const Image image = p.render("volume");
    ASSERT_EQ(image.width, 11) << "the volume node keeps the pipeline's size, not the ramp's";
    for (int i = 0; i < 11; ++i) {
        const glm::vec4 want = nodes::evaluateTransfer(tf.points(), float(i) / 10.f);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(image.pixel(i, 0)[c], want[c], 1e-5f) << i;
    }
}

TEST(VolumeKind, AVolumeOneVoxelThickIsStillDrawn) {
    // A single slice (a 2D MetaImage, one DICOM image): its box is the voxel's thickness.
    Pipeline p;
    p.setSize({32, 32});
    auto& node = p.add<VolumeNode>("slice");
    node.setVolumeData(makeVolume<std::uint8_t>(VoxelType::UInt8, {8, 8, 1}, 1,
                                                [](std::size_t v, int) { return double(v % 7); }));
    node.setSource(gl::ShaderStage::Fragment,
                   "void main() {\n"
                   "    Ray r = pixelRay();\n"
                   "    color = vec4(r.tEnter < r.tExit ? 1.0 : 0.0);\n"
                   "}\n");
    const Image image = p.render("slice");
    int hit = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) hit += image.pixels[i] > 0.5f;
    EXPECT_GT(hit, 32 * 32 / 10) << "the rays that cross the slice's box enter it";
    ASSERT_TRUE(node.sceneBounds());
    EXPECT_FLOAT_EQ(node.sceneBounds()->second.z - node.sceneBounds()->first.z, 1.f);
}

TEST(VolumeProbe, TheFirstVisibleVoxelUnderAPixelIsFoundOnTheCpuAsTheRayMeetsIt) {
    // A cube of 200 in voxels 3 and 4 of every axis, in an empty 8^3 volume.
    Pipeline p;
    p.setSize({64, 48});
    auto& node = p.add<VolumeNode>("cube");
    node.setVolumeData(
        makeVolume<std::uint8_t>(VoxelType::UInt8, {8, 8, 8}, 1, [](std::size_t v, int) {
            const std::size_t i = v % 8, j = v / 8 % 8, k = v / 64;
            return i >= 3 && i <= 4 && j >= 3 && j <= 4 && k >= 3 && k <= 4 ? 200.0 : 0.0;
        }));
    p.evaluate();  // frames the volume
    const auto opacity = nodes::transferOpacity(node);
    const auto centre = nodes::firstVisibleSample(node, {0.5f, 0.5f}, {64, 48}, opacity);
    ASSERT_TRUE(centre);
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(centre->voxel[axis], 3);
        EXPECT_LE(centre->voxel[axis], 4);
    }
    EXPECT_EQ(centre->values.x, 200.f);
    // The hit is on the cube's side facing the eye: nearer the eye than the cube's centre.
    const glm::vec3 middle(3.5f);
    EXPECT_LT(glm::length(centre->world - node.camera().eye()),
              glm::length(middle - node.camera().eye()));
    EXPECT_FALSE(nodes::firstVisibleSample(node, {0.02f, 0.02f}, {64, 48}, opacity))
        << "a corner ray meets only zeros, or misses the box";
    // Through a ramp opaque only between 0.3 and 0.6 of the range (0 to 200), nothing shows;
    // its window moved to [0.5, 1.5], the cube's 200 (1 of the range) falls at 0.5: it shows.
    auto& tf = p.add<TransferFunctionNode>("tf");
    tf.setPreset("custom");
    tf.setPointsText("0 1 1 1 0; 0.3 1 1 1 0; 0.31 1 1 1 1; 0.6 1 1 1 1; 0.61 1 1 1 0; 1 1 1 1 0");
    p.connect("tf", "cube.transfer");
    EXPECT_FALSE(
        nodes::firstVisibleSample(node, {0.5f, 0.5f}, {64, 48}, nodes::transferOpacity(node)));
    p.set("tf.window", "0.5 1.5");
    EXPECT_TRUE(
        nodes::firstVisibleSample(node, {0.5f, 0.5f}, {64, 48}, nodes::transferOpacity(node)));
}

TEST(VolumeKind, NamesTheHeaderDeclaresAreRefusedForParametersAndPorts) {
    Pipeline p;
    auto& node = p.add<VolumeNode>("volume");
    for (const char* name : {"eye", "view", "volume", "stepSize", "pixelRay", "raySteps"}) {
        Parameter clash(name, ParameterType::Float);
        try {
            node.addUserParameter(clash);
            ADD_FAILURE() << name;
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("reserved by the header"), std::string::npos)
                << e.what();
        }
    }
    EXPECT_THROW(node.setPortNames({"transfer", "eye"}, {"color"}), Error);
    EXPECT_NO_THROW(node.addUserParameter(Parameter("gain", ParameterType::Float)));
}
