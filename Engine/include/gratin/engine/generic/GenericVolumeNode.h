#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "gratin/engine/core/VolumeData.h"
#include "gratin/engine/generic/GenericCameraNode.h"
#include "gratin/engine/gl/FullscreenTriangle.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/gl/RenderTargets.h"
#include "gratin/engine/gl/Texture.h"

namespace gratin {

/**
 * @brief Base of the generic volume kind: the user's fragment shader runs once per output pixel
 *        (a ray marcher, a slice, a projection) over a node-owned 3D texture, seen through the
 *        node's trackball camera. Edges stay 2D: the 2D inputs (a transfer function, a mesh's
 *        depth) and outputs are those of every generic kind. A subclass supplies the volume.
 *
 * The fragment header declares, after the outputs, 2D samplers, parameters and time:
 * `uniform sampler3D volume;` with its size, spacing, components, range and transforms; the
 * camera (`view`, `proj`, `eye`, `viewportSize`); `stepSize` and `voxelSize`; `in vec2
 * texcoord;`; and helpers: `Ray pixelRay()`, `volumeValue()`, `volumeNormalized()`,
 * `volumeGradient()`, `transferAt()`, `windowDepth()`, `rayDistanceAtDepth()`
 * (Documentation/volumes.md lists them all).
 */
class GenericVolumeNode : public GenericCameraNode {
public:
    static constexpr int kMaxSamplesPerVoxel = 16;

    explicit GenericVolumeNode(const NodeHandle& handle);

    std::vector<gl::ShaderStage> editableStages() const override;
    std::string header(gl::ShaderStage stage) const override;
    std::string defaultSource(gl::ShaderStage stage) const override;
    std::vector<std::string> headerNames() const override;

    /** @brief Ray samples per voxel spacing (stepSize = smallest spacing / this), 1 to
     *         kMaxSamplesPerVoxel. */
    int samplesPerVoxel() const { return m_samples; }
    void setSamplesPerVoxel(int samples);
    /** @brief Nearest or linear (trilinear) sampling of the volume. */
    gl::Filter volumeFilter() const { return m_filter; }
    void setVolumeFilter(gl::Filter filter);

    /** @brief The box of voxel centres in world units, once a volume is on the GPU. */
    std::optional<std::pair<glm::vec3, glm::vec3>> sceneBounds() const override;
    /** @brief How the volume on the GPU is stored (format, scale); nullopt before the first run. */
    std::optional<gl::VolumeFormat> gpuFormat() const;

    void init() override;
    void apply() override;
    void clean() override;
    bool releaseOutputs() override {
        m_targets.release();
        return true;
    }
    const gl::Texture2D* outputTexture(int port) const override { return m_targets.texture(port); }
    Size outputSize() const override { return m_targets.size(); }

protected:
    /** @brief Brings the volume up to date, inside apply() with the node's context current:
     *         reads what its settings name when they changed and calls adoptVolume() with it.
     *         Throws Error when there is none. */
    virtual void updateVolume() = 0;
    /** @brief Declares the "samples" and "filter" settings (after the subclass's own, which
     *         say what volume to draw). */
    void declareMarchingSettings();
    /** @brief Uploads @p volume (once: the texture stays until another volume is adopted),
     *         keeps its geometry and ranges for the header's uniforms, and frames it unless a
     *         camera was chosen for it. */
    void adoptVolume(const VolumeData& volume);
    /** @brief True once adoptVolume() has run since the last clean(). */
    bool hasVolume() const { return bool(m_texture); }
    /** @brief Forgets the choice of camera: the next volume adopted is framed. */
    void frameNextVolume() { m_cameraChosen = false; }
    void cameraChosen() override { m_cameraChosen = true; }
    std::vector<gl::ShaderSource> programSources() const override;
    /** @brief The size override, else the pipeline's size, like a mesh node: the inputs are a
     *         transfer function (N x 1) or a mesh's depth, not a picture whose size to follow. */
    Size resolveOutputSize() const override;

private:
    int m_samples = 2;
    gl::Filter m_filter = gl::Filter::Linear;
    bool m_cameraChosen = false;
    gl::Texture3D m_texture{gl::NoCreate};
    gl::VolumeFormat m_format;
    // What the uniforms say about the volume in m_texture.
    glm::mat4 m_indexToWorld{1.f};
    glm::vec3 m_dims{1.f};
    glm::vec3 m_spacing{1.f};
    glm::vec3 m_boxLo{0.f}, m_boxHi{1.f};  ///< indexBox(), in texture coordinates
    int m_components = 1;
    glm::vec4 m_min{0.f}, m_max{1.f};
    std::pair<glm::vec3, glm::vec3> m_bounds{};
    std::unique_ptr<gl::FullscreenTriangle> m_triangle;
    gl::RenderTargets m_targets;
};

/** @brief The volume kind's declarations and helpers (what header() puts after the common
 *         uniforms). */
std::string volumeDeclarations();

}  // namespace gratin
