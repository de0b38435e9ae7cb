#include "gratin/engine/generic/GenericGridNode.h"

#include "gratin/engine/core/Error.h"

namespace gratin {

gl::MeshData makeGrid(int n) {
    gl::MeshData grid;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const glm::vec2 uv(float(i) / float(n), float(j) / float(n));
            grid.positions.emplace_back(2.f * uv - 1.f, 0.f);
            grid.normals.emplace_back(0.f, 0.f, 1.f);
            grid.texcoords.push_back(uv);
            grid.tangents.emplace_back(1.f, 0.f, 0.f);
        }
    auto at = [n](int i, int j) { return std::uint32_t(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            for (std::uint32_t v : {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j),
                                    at(i + 1, j + 1), at(i, j + 1)})
                grid.indices.push_back(v);
    return grid;
}

std::shared_ptr<NodeHandle> GenericGridNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Grid";
    info.path = "Generic/";
    info.description = "A planar grid drawn with your vertex and fragment shaders (height fields).";
    info.help =
        "A grid over [-1, 1]^2 at z = 0 ('resolution' quads per side) is drawn through the node's\n"
        "camera with a depth test. Displace its vertices in the vertex shader (inVertex,\n"
        "inNormal, inTexcoord; model, view, proj, normalMatrix, viewportSize are set), shade in\n"
        "the fragment shader; several outputs make a g-buffer. Optional tessellation control\n"
        "and evaluation stages (patches of 3 vertices) and geometry stage are used when they\n"
        "hold code. The camera is saved with the node.";
    info.inputs = {};
    info.outputs = {"color"};
    return makeNodeHandle<GenericGridNode>(std::move(info));
}

GenericGridNode::GenericGridNode(const NodeHandle& handle) : GenericMeshNode(handle) {
    declareSetting(
        Setting::integer("resolution", 1, kMaxResolution)
            .setLabel("Resolution")
            .setHelp("quads per side of the grid")
            .bindInteger([this] { return m_resolution; }, [this](int n) { setResolution(n); }));
    for (gl::ShaderStage stage : editableStages()) setSource(stage, defaultSource(stage));
}

void GenericGridNode::setResolution(int quadsPerSide) {
    if (quadsPerSide < 1 || quadsPerSide > kMaxResolution)
        throw Error("resolution must be between 1 and " + std::to_string(kMaxResolution) +
                    ", got " + std::to_string(quadsPerSide));
    if (quadsPerSide == m_resolution) return;
    m_resolution = quadsPerSide;
    markDirty();
}

const gl::Mesh& GenericGridNode::mesh() {
    if (!m_mesh || m_meshResolution != m_resolution) {
        m_mesh = std::make_unique<gl::Mesh>(makeGrid(m_resolution));
        m_meshResolution = m_resolution;
    }
    return *m_mesh;
}

}  // namespace gratin
