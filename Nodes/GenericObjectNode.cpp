#include "gratin/nodes/GenericObjectNode.h"

#include <algorithm>
#include <filesystem>
#include <limits>
#include <sstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/Log.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/generic/ShaderHeader.h"
#include "gratin/readers/MeshCurvature.h"
#include "gratin/readers/MeshDecimation.h"
#include "gratin/readers/MeshReader.h"
#include "gratin/readers/MeshSmoothing.h"

namespace gratin::nodes {

std::shared_ptr<NodeHandle> GenericObjectNode::makeHandle() {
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
        "they hold code. The file's other per-vertex arrays (a PLY's custom properties and\n"
        "colours, VTP and VTK point arrays) are vertex attributes of their own names, from\n"
        "location 4, each with NAME_range (its min and max); the 'attributes' setting chooses\n"
        "which; 'curvature' adds meanCurvature, gaussianCurvature, k1, k2, k1Direction and\n"
        "k2Direction; 'normalScales' adds smoothed normals normal1...normalN; 'triangles'\n"
        "decimates the mesh (OpenMesh, quadric error) to at most that many. A new node, or\n"
        "another mesh file, frames the mesh; the camera is saved with the node.";
    info.outputs = {"color"};
    return makeNodeHandle<GenericObjectNode>(std::move(info));
}

GenericObjectNode::GenericObjectNode(const NodeHandle& handle) : GenericMeshNode(handle) {
    declareSetting(Setting::file("mesh", FileKind::Mesh, readers::meshFileExtensions())
                       .setLabel("Mesh")
                       .setHelp("the mesh file to draw")
                       .bindText([this] { return m_file; },
                                 [this](const std::string& path) { setMeshFile(path); }));
    declareSetting(Setting::text("attributes")
                       .setLabel("Attributes")
                       .setHelp("the mesh's per-vertex arrays given to the vertex shader, by name "
                                "(empty: all of them)")
                       .bindText([this] { return m_attributeChoice; },
                                 [this](const std::string& names) { setAttributeChoice(names); }));
    declareSetting(Setting::integer("triangles", 0, std::numeric_limits<int>::max())
                       .setLabel("Triangles")
                       .setHelp("decimates the mesh to at most this many triangles (OpenMesh, "
                                "quadric error); 0 keeps them all")
                       .bindInteger([this] { return m_triangleTarget; },
                                    [this](int n) { setTriangleTarget(n); }));
    declareSetting(Setting::flag("curvature")
                       .setLabel("Curvature")
                       .setHelp("adds meanCurvature, gaussianCurvature, k1, k2 and the principal "
                                "directions k1Direction, k2Direction (OpenMesh, Meyer et al.'s "
                                "operators)")
                       .bindFlag([this] { return m_curvature; },
                                 [this](bool on) { setComputesCurvature(on); }));
    declareSetting(
        Setting::integer("normalScales", 0, readers::kMaxNormalScales)
            .setLabel("Normal scales")
            .setHelp("adds this many smoothed copies of the normals, normal1 (finest) "
                     "to normalN, each about twice as wide as the one before "
                     "(OpenMesh one-ring averaging), for multi-scale shading")
            .bindInteger([this] { return m_normalScales; }, [this](int n) { setNormalScales(n); }));
    for (gl::ShaderStage stage : editableStages()) setSource(stage, defaultSource(stage));
}

void GenericObjectNode::setTriangleTarget(int triangles) {
    if (triangles < 0) throw Error("a triangle target is 0 (all of them) or more");
    if (triangles == m_triangleTarget) return;
    m_triangleTarget = triangles;
    m_loaded.clear();  // read again and decimate to the new target
    m_givenUploaded = false;
    markDirty();
}

void GenericObjectNode::setNormalScales(int scales) {
    if (scales < 0 || scales > readers::kMaxNormalScales)
        throw Error("normal scales are 0 to " + std::to_string(readers::kMaxNormalScales));
    if (scales == m_normalScales) return;
    m_normalScales = scales;
    m_loaded.clear();  // read again, with the new scales
    m_givenUploaded = false;
    markDirty();
}

void GenericObjectNode::setComputesCurvature(bool on) {
    if (on == m_curvature) return;
    m_curvature = on;
    m_loaded.clear();  // read again, with or without it
    m_givenUploaded = false;
    markDirty();
}

// The setters only say what to draw; the GPU mesh is replaced by mesh(), inside apply(), where
// the node's context is current (a setter may run while another API's context is).

void GenericObjectNode::setMeshFile(std::string path) {
    if (m_given) {
        m_given.reset();
        m_loaded.clear();  // read the file at the next run
        m_cameraChosen = false;
        markDirty();
    }
    if (path == m_file) return;
    // Another mesh is framed anew (a saved camera fits the mesh it was saved with); the same file
    // named from another folder (Save As) keeps the camera, and so does the first file of a node
    // whose camera was set in code before it had one.
    if (!m_file.empty() && resolvePath(path) != resolvePath(m_file)) m_cameraChosen = false;
    m_file = std::move(path);
    markDirty();
}

void GenericObjectNode::setAttributeChoice(std::string names) {
    if (names == m_attributeChoice) return;
    m_attributeChoice = std::move(names);
    m_loaded.clear();  // read again: the mesh on the GPU holds the arrays chosen before
    m_givenUploaded = false;
    markDirty();
}

void GenericObjectNode::setMeshData(MeshData mesh) {
    checkMesh(mesh);
    if (mesh.normals.empty()) computeNormals(mesh);
    // Like another file: framed anew, unless a camera was chosen while the node had no mesh.
    if (m_given || !m_file.empty()) m_cameraChosen = false;
    m_given = std::make_unique<MeshData>(std::move(mesh));
    m_givenUploaded = false;
    m_file.clear();
    m_loaded.clear();
    m_summary.clear();
    markDirty();
}

const gl::Mesh& GenericObjectNode::mesh() {
    if (m_given) {
        if (!m_mesh || !m_givenUploaded) adopt(*m_given, "mesh given in code");
        m_givenUploaded = true;
        return *m_mesh;
    }
    if (m_file.empty()) throw Error("no mesh file set");
    const std::string resolved = resolvePath(m_file);
    if (!m_mesh || resolved != m_loaded) {
        adopt(readers::readMesh(resolved), std::filesystem::path(resolved).filename().string());
        m_loaded = resolved;
    }
    return *m_mesh;
}

void GenericObjectNode::adopt(MeshData data, const std::string& source) {
    checkMesh(data);  // before any state changes: a mesh that fails leaves the node as it was
    if (m_triangleTarget > 0 && data.indices.size() / 3 > std::size_t(m_triangleTarget)) {
        data = readers::decimate(data, std::size_t(m_triangleTarget));
        computeTangents(data);
    }
    if (m_curvature) readers::addCurvature(data);
    readers::addSmoothedNormals(data, m_normalScales);
    // The arrays chosen, in the file's order; "" chooses every one.
    std::vector<std::string> chosen;
    {
        std::string names = m_attributeChoice;
        std::replace(names.begin(), names.end(), ',', ' ');
        std::istringstream words(names);
        for (std::string name; words >> name;) chosen.push_back(name);
    }
    std::string there;
    for (const VertexAttribute& a : data.attributes) there += (there.empty() ? "" : ", ") + a.name;
    for (const std::string& name : chosen)
        if (std::none_of(data.attributes.begin(), data.attributes.end(),
                         [&](const VertexAttribute& a) { return a.name == name; }))
            throw Error("the mesh has no vertex attribute '" + name + "' (it has " +
                        (there.empty() ? std::string("none") : there) + ")");
    if (!chosen.empty())
        std::erase_if(data.attributes, [&](const VertexAttribute& a) {
            return std::find(chosen.begin(), chosen.end(), a.name) == chosen.end();
        });
    if (data.attributes.size() > gl::Mesh::kMaxAttributes)
        throw Error("the mesh has " + std::to_string(data.attributes.size()) +
                    " vertex attributes (" + there + "); choose at most " +
                    std::to_string(gl::Mesh::kMaxAttributes) + " in the 'attributes' setting");
    std::vector<MeshAttribute> declared;
    // A name the header, a port or a parameter already uses gets '_' after it, as does the
    // second of two file names that make the same identifier.
    const std::vector<std::string> header = headerNames();
    auto taken = [&](const std::string& name) {
        return std::find(header.begin(), header.end(), name) != header.end() ||
               isReservedName(name) || inputIndex(name) >= 0 || outputIndex(name) >= 0 ||
               parameters().find(name) || parameters().find(name + "_range") ||
               isInputMetadataName(name, inputNames()) ||
               std::any_of(declared.begin(), declared.end(),
                           [&](const MeshAttribute& d) { return d.name == name; });
    };
    for (const VertexAttribute& a : data.attributes) {
        std::string name = glslIdentifier(a.name);
        while (taken(name)) name += "_";
        declared.push_back({name, a.components, a.range});
    }
    if (declared != m_attributes) {
        m_attributes = std::move(declared);
        invalidateProgram();  // the vertex header declares them
    }
    m_mesh = std::make_unique<gl::Mesh>(data);
    m_bounds = bounds(data);
    m_summary = describeMesh(*m_mesh, m_bounds);
    for (std::size_t i = 0; i < m_attributes.size(); ++i)
        m_summary += (i == 0 ? "; attributes " : ", ") + m_attributes[i].name +
                     (m_attributes[i].components > 1
                          ? " (" + std::to_string(m_attributes[i].components) + ")"
                          : std::string()) +
                     " " + formatFloat(m_attributes[i].range.x) + " to " +
                     formatFloat(m_attributes[i].range.y);
    logInfo(source + ": " + m_summary);
    if (!m_cameraChosen) {
        Camera framed = camera();
        framed.fit(m_bounds.first, m_bounds.second);
        frameCamera(framed);
        m_cameraChosen = true;  // framed once; from now on the camera is the user's
    }
}

std::string GenericObjectNode::describeMesh(const gl::Mesh& mesh,
                                            const std::pair<glm::vec3, glm::vec3>& box) {
    const auto& [lo, hi] = box;
    auto point = [](const glm::vec3& p) {
        return "(" + formatFloat(p.x) + ", " + formatFloat(p.y) + ", " + formatFloat(p.z) + ")";
    };
    return std::to_string(mesh.vertexCount()) + " vertices, " +
           std::to_string(mesh.triangleCount()) + " triangles, bounds " + point(lo) + " to " +
           point(hi) + ", " + formatBytes(mesh.gpuBytes()) + " on the GPU";
}

std::string GenericObjectNode::summary() const {
    // What was read: a mesh is read at the node's first run, never for a description.
    const bool current = m_given || m_loaded == resolvePath(m_file);
    return m_mesh && current ? m_summary : std::string();
}

std::optional<std::pair<glm::vec3, glm::vec3>> GenericObjectNode::sceneBounds() const {
    if (!m_mesh) return std::nullopt;
    return m_bounds;
}

void GenericObjectNode::releaseMesh() {
    m_mesh.reset();
    m_givenUploaded = false;
    m_loaded.clear();
}

}  // namespace gratin::nodes
