// Undo touches only what an edit names: with the statue mesh in the pipeline, undoing an edge,
// a parameter or another node's change reads no file and recompiles no untouched node's shader.
#include <gtest/gtest.h>

#include "BuiltinRegistry.h"
#include "GlTestContext.h"
#include "gratin/engine/edit/GraphEdit.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/generic/GenericNode.h"
#include "gratin/engine/gl/Program.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/readers/ReadCount.h"

using namespace gratin;
using gratin::testing::builtinRegistry;

namespace {

/** The statue drawn by an object node, shaded by "shade"; "tint" reads nothing yet. */
class UndoCountersTest : public ::testing::Test {
protected:
    void SetUp() override {
        GRATIN_REQUIRE_CONTEXT();
        m_graph.setDefaultOutputSize({48, 48});
        auto object = builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
        object->setSetting("mesh", std::string(GRATIN_TEST_DATA_DIR) + "/Angel_decimated.vtp");
        m_statue = m_graph.addNode(std::move(object), "statue");
        m_shade = addImageNode("shade", "result = texture(image, texcoord) * gain;");
        auto& shade = dynamic_cast<GenericNode&>(m_graph.node(m_shade));
        Parameter gain("gain", ParameterType::Float);
        gain.setValue({1.0});
        shade.addUserParameter(gain);
        m_tint = addImageNode("tint", "result = texture(image, texcoord).bgra;");
        m_graph.connect(m_statue, 0, m_shade, 0);
        ASSERT_EQ(m_graph.evaluate().failed, 0);
        m_files = readers::filesRead();
        m_builds = gl::Program::buildCount();
    }

    NodeId addImageNode(const std::string& name, const std::string& body) {
        auto node = builtinRegistry().create(GenericImageNode::kTypeId, 1);
        auto& generic = dynamic_cast<GenericNode&>(*node);
        generic.setPortNames({"image"}, {"result"});
        generic.setSource(gl::ShaderStage::Fragment, "void main() { " + body + " }\n");
        return m_graph.addNode(std::move(node), name);
    }

    /** Applies, evaluates, reverts, evaluates: the text is back and nothing failed. */
    void applyAndUndo(GraphEdit& edit) {
        const std::string before = serializePipeline(m_graph);
        edit.apply(m_graph);
        ASSERT_EQ(m_graph.evaluate().failed, 0);
        edit.revert(m_graph);
        ASSERT_EQ(m_graph.evaluate().failed, 0);
        EXPECT_EQ(serializePipeline(m_graph), before);
    }

    Graph m_graph;
    NodeId m_statue{}, m_shade{}, m_tint{};
    std::uint64_t m_files = 0, m_builds = 0;
};

}  // namespace

TEST_F(UndoCountersTest, UndoingAConnectionReadsNoFileAndCompilesNothing) {
    ConnectEdit edge({m_statue, 0}, {m_tint, 0});
    applyAndUndo(edge);
    EXPECT_EQ(readers::filesRead(), m_files) << "the statue was not read again";
    EXPECT_EQ(gl::Program::buildCount(), m_builds) << "an edge changes no shader";
}

TEST_F(UndoCountersTest, UndoingAParameterEditReadsNoFileAndCompilesNothing) {
    // What the workbench's parameter command does, value and undo.
    ParameterSet& parameters = m_graph.node(m_shade).parameters();
    parameters.setValue("gain", {0.5});
    ASSERT_EQ(m_graph.evaluate().failed, 0);
    parameters.setValue("gain", {1.0});
    ASSERT_EQ(m_graph.evaluate().failed, 0);
    EXPECT_EQ(readers::filesRead(), m_files);
    EXPECT_EQ(gl::Program::buildCount(), m_builds) << "a parameter is a uniform";
}

TEST_F(UndoCountersTest, UndoingAnotherNodesChangeRebuildsThatNodeAlone) {
    ChangeNodeEdit ports(
        m_tint,
        [](Node& n) {
            dynamic_cast<GenericNode&>(n).setPortNames({"image", "mask"}, {"result"});
        },
        builtinRegistry());
    applyAndUndo(ports);
    EXPECT_EQ(readers::filesRead(), m_files) << "the statue node was not touched";
    EXPECT_EQ(gl::Program::buildCount(), m_builds + 2) << "tint compiled after the change and "
                                                          "after the undo, nothing else";
    RemoveNodesEdit remove({m_shade});
    applyAndUndo(remove);
    EXPECT_EQ(readers::filesRead(), m_files);
}

TEST_F(UndoCountersTest, UndoingTheMeshFileReadsTheStatueOnceMore) {
    // The counter counts: a setting that names another file does read it, and its undo reads
    // the statue again, because the mesh node is the one the edit names.
    SetSettingEdit mesh(m_statue, "mesh", std::string(GRATIN_TEST_DATA_DIR) + "/tetrahedron.obj");
    applyAndUndo(mesh);
    EXPECT_EQ(readers::filesRead(), m_files + 2);
    EXPECT_EQ(dynamic_cast<nodes::GenericObjectNode&>(m_graph.node(m_statue)).triangleCount(),
              35804u);
}
