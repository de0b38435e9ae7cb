#include "gratin/engine/generic/GenericVolumeNode.h"

#include <algorithm>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Setting.h"
#include "gratin/engine/generic/ShaderHeader.h"

namespace gratin {

std::string volumeDeclarations() {
    return R"(uniform sampler3D volume;
uniform vec3 volumeSize;       // voxels along i, j, k
uniform vec3 volumeSpacing;    // world units between voxel centres
uniform int volumeComponents;  // 1 to 4
uniform float volumeScale;     // original value = texture value * volumeScale
uniform vec4 volumeMin;        // original range of each component
uniform vec4 volumeMax;
uniform mat4 worldToVolume;    // world -> texture coordinates (voxel centres at (i + 0.5) / n)
uniform mat4 volumeToWorld;
uniform mat3 volumeGradientToWorld;
uniform vec3 volumeBoxLo;      // the box of voxel centres (a one-voxel axis: its thickness),
uniform vec3 volumeBoxHi;      // in texture coordinates
uniform mat4 view;
uniform mat4 proj;
uniform mat4 inverseViewProj;
uniform vec3 eye;
uniform vec2 viewportSize;
uniform float stepSize;        // world units between ray samples
uniform float voxelSize;       // the smallest spacing: the unit of a transfer function's opacity
in vec2 texcoord;

struct Ray {
    vec3 origin;     // the eye
    vec3 direction;  // unit, world units
    float tEnter;    // distances along the ray where it enters and leaves the box (>= 0);
    float tExit;     // tExit < tEnter when it misses
};

Ray pixelRay() {
    vec4 near = inverseViewProj * vec4(texcoord * 2.0 - 1.0, -1.0, 1.0);
    vec4 far = inverseViewProj * vec4(texcoord * 2.0 - 1.0, 1.0, 1.0);
    Ray ray;
    ray.origin = eye;
    ray.direction = normalize(far.xyz / far.w - near.xyz / near.w);
    vec3 o = (worldToVolume * vec4(ray.origin, 1.0)).xyz;
    vec3 d = mat3(worldToVolume) * ray.direction;
    d = mix(d, vec3(1e-20), lessThan(abs(d), vec3(1e-20)));
    vec3 t0 = (volumeBoxLo - o) / d, t1 = (volumeBoxHi - o) / d;
    vec3 lo = min(t0, t1), hi = max(t0, t1);
    ray.tEnter = max(max(lo.x, lo.y), max(lo.z, 0.0));
    ray.tExit = min(hi.x, min(hi.y, hi.z));
    return ray;
}

// The samples of a ray: t = tEnter + i * stepSize for i < raySteps(ray) (at most 100000). An
// integer count, because t += stepSize stops moving once t is 2^24 steps from the eye.
int raySteps(Ray ray) {
    return ray.tExit > ray.tEnter ? int(min(ceil((ray.tExit - ray.tEnter) / stepSize), 100000.0))
                                  : 0;
}

vec3 worldToTexture(vec3 p) { return (worldToVolume * vec4(p, 1.0)).xyz; }
vec4 volumeValues(vec3 p) { return texture(volume, worldToTexture(p)) * volumeScale; }
float volumeValue(vec3 p) { return volumeValues(p).x; }
float volumeNormalized(vec3 p) {
    return (volumeValue(p) - volumeMin.x) / max(volumeMax.x - volumeMin.x, 1e-30);
}
vec3 volumeGradient(vec3 p) {
    vec3 t = worldToTexture(p), h = 1.0 / volumeSize;
    vec3 g = vec3(texture(volume, t + vec3(h.x, 0, 0)).x - texture(volume, t - vec3(h.x, 0, 0)).x,
                  texture(volume, t + vec3(0, h.y, 0)).x - texture(volume, t - vec3(0, h.y, 0)).x,
                  texture(volume, t + vec3(0, 0, h.z)).x - texture(volume, t - vec3(0, 0, h.z)).x);
    return volumeGradientToWorld * (0.5 * volumeScale * g);
}
vec4 transferAt(sampler2D transferFunction, float v) {
    float w = float(textureSize(transferFunction, 0).x);
    return texture(transferFunction, vec2((clamp(v, 0.0, 1.0) * (w - 1.0) + 0.5) / w, 0.5));
}
float windowDepth(vec3 p) {
    vec4 clip = proj * view * vec4(p, 1.0);
    return clip.z / clip.w * 0.5 + 0.5;
}
float rayDistanceAtDepth(Ray ray, float depth) {
    vec4 q = inverseViewProj * vec4(texcoord * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
    return dot(q.xyz / q.w - ray.origin, ray.direction);
}
)";
}

GenericVolumeNode::GenericVolumeNode(const NodeHandle& handle) : GenericCameraNode(handle) {}

void GenericVolumeNode::declareMarchingSettings() {
    declareSetting(
        Setting::integer("samples", 1, kMaxSamplesPerVoxel)
            .setLabel("Samples per voxel")
            .setHelp("ray samples per voxel spacing: stepSize = voxelSize / samples")
            .bindInteger([this] { return m_samples; }, [this](int n) { setSamplesPerVoxel(n); }));
    declareSetting(
        Setting::enumeration("filter", {"linear", "nearest"})
            .setLabel("Filter")
            .setHelp("how the volume is sampled between voxel centres")
            .bindText(
                [this] {
                    return std::string(m_filter == gl::Filter::Linear ? "linear" : "nearest");
                },
                [this](const std::string& f) {
                    setVolumeFilter(f == "nearest" ? gl::Filter::Nearest : gl::Filter::Linear);
                }));
}

std::vector<std::string> GenericVolumeNode::headerNames() const {
    return {"volume",
            "volumeSize",
            "volumeSpacing",
            "volumeComponents",
            "volumeScale",
            "volumeMin",
            "volumeMax",
            "worldToVolume",
            "volumeToWorld",
            "volumeGradientToWorld",
            "volumeBoxLo",
            "volumeBoxHi",
            "view",
            "proj",
            "inverseViewProj",
            "eye",
            "viewportSize",
            "stepSize",
            "voxelSize",
            "Ray",
            "pixelRay",
            "raySteps",
            "worldToTexture",
            "volumeValues",
            "volumeValue",
            "volumeNormalized",
            "volumeGradient",
            "transferAt",
            "windowDepth",
            "rayDistanceAtDepth"};
}

std::vector<gl::ShaderStage> GenericVolumeNode::editableStages() const {
    return {gl::ShaderStage::Fragment};
}

std::string GenericVolumeNode::header(gl::ShaderStage stage) const {
    if (stage != gl::ShaderStage::Fragment) return {};
    return versionDirective(glslVersion()) + fragmentOutputs(outputNames()) +
           samplerUniforms(inputNames()) + parameterUniforms(&parameters()) + timeUniforms() +
           volumeDeclarations();
}

std::string GenericVolumeNode::defaultSource(gl::ShaderStage stage) const {
    if (stage != gl::ShaderStage::Fragment) return {};
    const auto& in = inputNames();
    const bool transfer = std::find(in.begin(), in.end(), "transfer") != in.end();
    std::string body =
        "// Composite ray marching, front to back" +
        std::string(transfer ? ", coloured by the transfer function.\n"
                             : ": a grey ramp (connect a transfer function to colour it).\n") +
        "void main() {\n"
        "    Ray ray = pixelRay();\n"
        "    vec4 sum = vec4(0.0);\n"
        "    for (int i = 0; i < raySteps(ray) && sum.a < 0.99; ++i) {\n"
        "        float t = ray.tEnter + float(i) * stepSize;\n"
        "        float v = volumeNormalized(ray.origin + t * ray.direction);\n" +
        std::string(transfer ? "        vec4 c = transferAt(transfer, v);\n"
                             : "        vec4 c = vec4(v, v, v, 0.1 * v);\n") +
        "        c.a = 1.0 - pow(1.0 - c.a, stepSize / voxelSize);  // opacity per voxel\n"
        "        sum += (1.0 - sum.a) * vec4(c.rgb * c.a, c.a);\n"
        "    }\n";
    for (const std::string& out : outputNames()) body += "    " + out + " = sum;\n";
    return body + "}\n";
}

std::vector<gl::ShaderSource> GenericVolumeNode::programSources() const {
    return {{gl::ShaderStage::Vertex, gl::FullscreenTriangle::vertexShader(glslVersion())},
            {gl::ShaderStage::Fragment,
             header(gl::ShaderStage::Fragment) + source(gl::ShaderStage::Fragment)}};
}

Size GenericVolumeNode::resolveOutputSize() const {
    if (sizeOverride()) return *sizeOverride();
    return graph() ? graph()->defaultOutputSize() : Size{512, 512};
}

void GenericVolumeNode::setSamplesPerVoxel(int samples) {
    if (samples < 1 || samples > kMaxSamplesPerVoxel)
        throw Error("samples per voxel must be 1 to " + std::to_string(kMaxSamplesPerVoxel) +
                    ", not " + std::to_string(samples));
    if (samples == m_samples) return;
    m_samples = samples;
    markDirty();
}

void GenericVolumeNode::setVolumeFilter(gl::Filter filter) {
    if (filter == m_filter) return;
    m_filter = filter;
    if (m_texture) m_texture.setFilter(filter);
    markDirty();
}

std::optional<std::pair<glm::vec3, glm::vec3>> GenericVolumeNode::sceneBounds() const {
    if (!m_texture) return std::nullopt;
    return m_bounds;
}

std::optional<gl::VolumeFormat> GenericVolumeNode::gpuFormat() const {
    if (!m_texture) return std::nullopt;
    return m_format;
}

void GenericVolumeNode::adoptVolume(const VolumeData& volume) {
    m_format = gl::volumeFormat(volume);  // once: it may scan the voxels for SNORM's minimum
    m_texture = gl::uploadVolume(volume, m_format);
    m_texture.setFilter(m_filter);
    m_indexToWorld = volume.indexToWorld();
    m_dims = glm::vec3(float(volume.dims[0]), float(volume.dims[1]), float(volume.dims[2]));
    m_spacing = volume.spacing;
    const auto [lo, hi] = indexBox(volume);  // texture coordinate of index i: (i + 0.5) / n
    m_boxLo = (lo + 0.5f) / m_dims;
    m_boxHi = (hi + 0.5f) / m_dims;
    m_components = volume.components;
    m_min = glm::vec4(0.f);
    m_max = glm::vec4(1.f);
    for (std::size_t c = 0; c < volume.ranges.size() && c < 4; ++c) {
        m_min[int(c)] = float(volume.ranges[c].x);
        m_max[int(c)] = float(volume.ranges[c].y);
    }
    m_bounds = bounds(volume);
    if (!m_cameraChosen) {
        Camera framed = camera();
        framed.fit(m_bounds.first, m_bounds.second);
        frameCamera(framed);
        m_cameraChosen = true;  // framed once; from now on the camera is the user's
    }
}

void GenericVolumeNode::init() {
    m_triangle = std::make_unique<gl::FullscreenTriangle>();
}

void GenericVolumeNode::apply() {
    const Size size = resolveOutputSize();
    updateVolume();  // first: a bad file leaves the last good picture
    m_targets.ensure(size, outputCount(), false, outputFormat());
    prepareTargets(m_targets, true);
    const gl::Program* program = ensureProgram();
    if (!program) return;
    // Texture coordinates put voxel centre i at (i + 0.5) / n.
    const glm::mat4 indexToTexture =
        glm::scale(glm::mat4(1.f), 1.f / m_dims) * glm::translate(glm::mat4(1.f), glm::vec3(0.5f));
    const glm::mat4 worldToVolume = indexToTexture * glm::inverse(m_indexToWorld);
    const glm::mat4 view = camera().view();
    const glm::mat4 proj = camera().projection(float(size.width) / float(size.height));
    const float voxel = std::min({m_spacing.x, m_spacing.y, m_spacing.z});
    program->use();
    bindInputsAndParameters(*program);
    const GLuint unit = GLuint(inputCount());
    m_texture.bind(unit);
    program->setUniform("volume", int(unit));
    program->setUniform("volumeSize", m_dims);
    program->setUniform("volumeSpacing", m_spacing);
    program->setUniform("volumeComponents", m_components);
    program->setUniform("volumeScale", m_format.valueScale);
    program->setUniform("volumeMin", m_min);
    program->setUniform("volumeMax", m_max);
    program->setUniform("worldToVolume", worldToVolume);
    program->setUniform("volumeToWorld", glm::inverse(worldToVolume));
    program->setUniform("volumeGradientToWorld", glm::inverseTranspose(glm::mat3(m_indexToWorld)));
    program->setUniform("volumeBoxLo", m_boxLo);
    program->setUniform("volumeBoxHi", m_boxHi);
    program->setUniform("view", view);
    program->setUniform("proj", proj);
    program->setUniform("inverseViewProj", glm::inverse(proj * view));
    program->setUniform("eye", camera().eye());
    program->setUniform("viewportSize", glm::vec2(float(size.width), float(size.height)));
    program->setUniform("stepSize", voxel / float(m_samples));
    program->setUniform("voxelSize", voxel);
    m_targets.bind();
    glDisable(GL_DEPTH_TEST);
    gl::applyBlend(renderSettings().blend);
    m_triangle->draw();
    glDisable(GL_BLEND);
}

void GenericVolumeNode::clean() {
    m_texture = gl::Texture3D(gl::NoCreate);
    m_triangle.reset();
    m_targets.release();
    GenericNode::clean();
}

}  // namespace gratin
