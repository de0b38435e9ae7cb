#include <gtest/gtest.h>

#include "GlTestContext.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/gl/GpuTransfer.h"
#include "gratin/engine/library/PluginNode.h"

using namespace gratin;

namespace {

/** A plugin-style node drawing a mesh of two triangles: a far red one, a near green one. */
class TwoTrianglesNode final : public PluginNode {
public:
    using PluginNode::PluginNode;
    void init() override {
        m_program = meshProgram(
            "#version 450 core\nlayout(location = 0) in vec3 position;\nlayout(location = 2) in "
            "vec2 uv;\n"
            "out vec2 colour;\nvoid main() { colour = uv; gl_Position = vec4(position, 1.0); }\n",
            "#version 450 core\nin vec2 colour;\nlayout(location = 0) out vec4 o;\n"
            "void main() { o = vec4(colour, 0.0, 1.0); }\n");
        gl::MeshData data;
        // Far (z 0.5) red triangle over the lower-left half; near (z -0.5) green one in the middle.
        data.positions = {{-1, -1, 0.5f},        {1, -1, 0.5f},        {-1, 1, 0.5f},
                          {-0.5f, -0.5f, -0.5f}, {0.5f, -0.5f, -0.5f}, {0, 0.5f, -0.5f}};
        data.texcoords = {{1, 0}, {1, 0}, {1, 0}, {0, 1}, {0, 1}, {0, 1}};
        data.indices = {3, 4, 5, 0, 1, 2};  // the near one first: the depth test must sort it out
        m_mesh = std::make_unique<gl::Mesh>(data);
    }
    void apply() override {
        drawMesh(m_program, *m_mesh, outputs({16, 16}, true), glm::vec4(0, 0, 1, 1));
    }
    void clean() override {
        m_mesh.reset();
        m_program = gl::Program(gl::NoCreate);
        PluginNode::clean();
    }

private:
    gl::Program m_program{gl::NoCreate};
    std::unique_ptr<gl::Mesh> m_mesh;
};

}  // namespace

TEST(PluginNode, DrawMeshUsesTheDepthTestAndTheMeshAttributes) {
    GRATIN_REQUIRE_CONTEXT();
    BasicNodeHandle handle(
        {"test.mesh", 1, "Mesh", "", "", "", {}, {"o"}, ""},
        [](const NodeHandle& h) { return std::make_unique<TwoTrianglesNode>(h); });
    Graph graph;
    const NodeId id = graph.addNode(handle.createInstance(), "mesh");
    ASSERT_EQ(graph.evaluate().failed, 0) << graph.node(id).error();
    const Image out = gl::readbackImage(*graph.node(id).outputTexture(0));
    auto at = [&](int x, int yFromBottom) { return out.pixel(x, 15 - yFromBottom); };
    EXPECT_EQ(at(7, 6)[1], 1.f) << "the near triangle wins in the middle";
    EXPECT_EQ(at(7, 6)[0], 0.f);
    EXPECT_EQ(at(1, 1)[0], 1.f) << "the far triangle elsewhere in its half";
    EXPECT_EQ(at(15, 15)[2], 1.f) << "the clear colour outside both";
    EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST(PluginNode, MeshDataIsChecked) {
    GRATIN_REQUIRE_CONTEXT();
    gl::MeshData data;
    EXPECT_THROW(gl::Mesh{data}, Error);
    data.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    data.indices = {0, 1, 3};
    EXPECT_THROW(gl::Mesh{data}, Error) << "index out of range";
    data.indices = {0, 1};
    EXPECT_THROW(gl::Mesh{data}, Error) << "not three per triangle";
    data.indices = {0, 1, 2};
    data.normals = {{0, 0, 1}};
    EXPECT_THROW(gl::Mesh{data}, Error) << "one normal for three vertices";
    data.normals.clear();
    EXPECT_EQ(gl::Mesh(data).triangleCount(), 1u);
}
