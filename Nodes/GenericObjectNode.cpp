#include "gratin/nodes/GenericObjectNode.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/readers/MeshReader.h"

namespace gratin::nodes {

std::unique_ptr<NodeHandle> GenericObjectNode::makeHandle() {
    NodeTypeInfo info;
    info.id = kTypeId;
    info.version = kVersion;
    info.name = "Object";
    info.path = "Generic/";
    info.description = "A mesh file drawn with your vertex and fragment shaders.";
    info.help =
        "Reads the 'mesh' file (.obj, .ply, .stl, .vtp, .vtk, .gltf, .glb; relative to the\n"
        "pipeline's folder), triangulated, with normals computed when the file has none (a glTF\n"
        "scene's meshes are merged, placed by their nodes). The vertex shader gets inVertex,\n"
        "inNormal, inTexcoord and the camera's model, view, proj, normalMatrix, viewportSize;\n"
        "several outputs make a g-buffer (normals, depth, positions...). Optional tessellation\n"
        "control and evaluation stages (patches of 3 vertices) and geometry stage are used when\n"
        "they hold code. A new node, or another mesh file, frames the mesh; the camera is saved\n"
        "with the node.";
    info.outputs = {"color"};
    return makeNodeHandle<GenericObjectNode>(std::move(info));
}

GenericObjectNode::GenericObjectNode(const NodeHandle& handle) : GenericMeshNode(handle) {
    declareSetting(Setting::file("mesh", FileKind::Mesh, readers::meshFileExtensions())
                       .setLabel("Mesh")
                       .setHelp("the mesh file to draw")
                       .bindText([this] { return m_file; },
                                 [this](const std::string& path) { setMeshFile(path); }));
    for (gl::ShaderStage stage : editableStages()) setSource(stage, defaultSource(stage));
}

void GenericObjectNode::setMeshFile(std::string path) {
    if (path == m_file) return;
    // Another mesh is framed anew (a saved camera fits the mesh it was saved with); the same file
    // named from another folder (Save As) keeps the camera.
    if (resolvePath(path) != resolvePath(m_file)) m_cameraFromFile = false;
    m_file = std::move(path);
    markDirty();
}

const gl::Mesh& GenericObjectNode::mesh() {
    if (m_file.empty()) throw Error("no mesh file set");
    const std::string resolved = resolvePath(m_file);
    if (!m_mesh || resolved != m_loaded) {
        const MeshData data = readers::readMesh(resolved);
        m_mesh = std::make_unique<gl::Mesh>(data);
        m_loaded = resolved;
        if (!m_cameraFromFile) {
            Camera framed = camera();
            const auto [lo, hi] = bounds(data);
            framed.fit(lo, hi);
            setCamera(framed);
            m_cameraFromFile = true;  // framed once; from now on the camera is the user's
        }
    }
    return *m_mesh;
}

void GenericObjectNode::releaseMesh() {
    m_mesh.reset();
    m_loaded.clear();
}

}  // namespace gratin::nodes
