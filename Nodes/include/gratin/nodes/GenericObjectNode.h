#pragma once

#include <memory>
#include <string>

#include "gratin/engine/generic/GenericMeshNode.h"

namespace gratin::nodes {

/**
 * @brief The generic object node (paper 4.2): a triangle mesh read from a file (OBJ, PLY, STL,
 *        VTP, legacy VTK, glTF, through Readers/) drawn with the user's shaders by GenericMeshNode.
 *        It lives in Nodes/ because reading the file needs Readers/ (VTK), which the engine
 *        does not depend on. The file is read again only when its path changes. A new mesh is
 *        framed by the camera at the run that reads it, unless a camera was chosen for it
 *        (setCamera(), the pipeline file); framing does not make the node run again.
 */
class GenericObjectNode final : public GenericMeshNode {
public:
    static constexpr const char* kTypeId = "gratin.generic.object";
    static constexpr int kVersion = 1;
    static std::shared_ptr<NodeHandle> makeHandle();

    explicit GenericObjectNode(const NodeHandle& handle);

    const std::string& meshFile() const { return m_file; }
    /** @brief Draws the mesh of file @p path (the "mesh" setting); a mesh given before is
     *         dropped. */
    void setMeshFile(std::string path);
    /**
     * @brief Draws @p mesh, given by a program, instead of a file (the "mesh" setting becomes
     *        empty; a saved pipeline does not keep the mesh). Normals are computed when it has
     *        none. Framed like a new file.
     * @throws Error when the mesh cannot be drawn (see checkMesh()).
     */
    void setMeshData(MeshData mesh);
    std::size_t triangleCount() const { return m_mesh ? m_mesh->triangleCount() : 0; }
    /** @brief Bytes of GPU memory the mesh drawn holds (gl::Mesh::gpuBytes()). */
    std::size_t meshGpuBytes() const { return m_mesh ? m_mesh->gpuBytes() : 0; }
    /** @brief Which of the mesh's own per-vertex arrays reach the vertex shader (the
     *         "attributes" setting): names separated by spaces or commas, "" for all of them
     *         (up to gl::Mesh::kMaxAttributes). */
    const std::string& attributeChoice() const { return m_attributeChoice; }
    void setAttributeChoice(std::string names);
    std::vector<MeshAttribute> meshAttributes() const override { return m_attributes; }
    /** @brief Adds the curvature attributes meanCurvature, gaussianCurvature, k1, k2,
     *         k1Direction, k2Direction (readers::addCurvature(), computed once per mesh read;
     *         the "curvature" setting). */
    bool computesCurvature() const { return m_curvature; }
    /** @brief Decimates the mesh read to at most @p triangles (readers::decimate(), once per
     *         mesh read; the "triangles" setting); 0 keeps every triangle. */
    int triangleTarget() const { return m_triangleTarget; }
    void setTriangleTarget(int triangles);
    void setComputesCurvature(bool on);
    /** @brief Adds the smoothed normals normal1 … normalN (readers::addSmoothedNormals(), once
     *         per mesh read; the "normalScales" setting), 0 to readers::kMaxNormalScales. */
    int normalScales() const { return m_normalScales; }
    void setNormalScales(int scales);
    /** @brief Vertex and triangle counts and bounds of the mesh read (also logged when read);
     *         "" before the first run. */
    std::string summary() const override;
    std::optional<std::pair<glm::vec3, glm::vec3>> sceneBounds() const override;

protected:
    const gl::Mesh& mesh() override;
    void releaseMesh() override;
    void cameraChosen() override { m_cameraChosen = true; }

private:
    static std::string describeMesh(const gl::Mesh& mesh,
                                    const std::pair<glm::vec3, glm::vec3>& box);

    /** Keeps only the attributes chosen (throws Error naming one the mesh does not have), then
     *  uploads @p data, says what it holds in the log (@p source names it) and frames it. */
    void adopt(MeshData data, const std::string& source);

    std::string m_file;
    std::string m_attributeChoice;
    bool m_curvature = false;
    int m_triangleTarget = 0;
    int m_normalScales = 0;
    std::vector<MeshAttribute> m_attributes;  ///< of the mesh in m_mesh, as the header declares
    std::string m_loaded;
    std::unique_ptr<MeshData> m_given;  ///< setMeshData()'s, drawn instead of a file
    bool m_givenUploaded = false;       ///< m_mesh holds m_given
    bool m_cameraChosen = false;        ///< by code, file or trackball: not framed over
    std::unique_ptr<gl::Mesh> m_mesh;
    std::string m_summary;                       ///< describeMesh() of m_loaded
    std::pair<glm::vec3, glm::vec3> m_bounds{};  ///< of the mesh in m_mesh
};

}  // namespace gratin::nodes
