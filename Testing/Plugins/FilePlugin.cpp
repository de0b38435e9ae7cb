// A test plugin whose node reads a file: it declares a file setting and a choice, and gets the
// file picker, Save As rebasing, `gratin info` and `--set` with no code outside the plugin.
#include <fstream>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/library/Plugin.h"
#include "gratin/engine/library/PluginNode.h"

namespace {

/** Fills its output with the number written in a text file, in the chosen channel. */
class FileValueNode final : public gratin::PluginNode {
public:
    explicit FileValueNode(const gratin::NodeHandle& handle) : PluginNode(handle) {
        using gratin::Setting;
        declareSetting(Setting::file("values", gratin::FileKind::Any, {"txt"})
                           .setLabel("Values")
                           .setHelp("a text file holding one number")
                           .setRequired()
                           .bindText([this] { return m_file; },
                                     [this](const std::string& file) { m_file = file; }));
        declareSetting(Setting::enumeration("channel", {"red", "green", "blue"})
                           .setLabel("Channel")
                           .setHelp("where the number goes")
                           .bindText([this] { return m_channel; },
                                     [this](const std::string& channel) { m_channel = channel; }));
    }
    void init() override {
        m_program = fullscreenProgram(
            "#version 450 core\nlayout(location = 0) out vec4 o;\nuniform vec4 value;\n"
            "void main() { o = value; }\n");
    }
    void apply() override {
        std::ifstream in(resolvePath(m_file));
        float number = 0.f;
        if (!(in >> number)) throw gratin::Error("cannot read a number from '" + m_file + "'");
        glm::vec4 value(0.f, 0.f, 0.f, 1.f);
        value[m_channel == "red" ? 0 : m_channel == "green" ? 1 : 2] = number;
        m_program.setUniform("value", value);
        drawFullscreen(m_program,
                       outputs(graph() ? graph()->defaultOutputSize() : gratin::Size{1, 1}));
    }
    void clean() override {
        m_program = gratin::gl::Program(gratin::gl::NoCreate);
        PluginNode::clean();
    }

private:
    std::string m_file;
    std::string m_channel = "red";
    gratin::gl::Program m_program{gratin::gl::NoCreate};
};

void registerNodes(gratin::NodeRegistry& registry) {
    gratin::NodeTypeInfo info;
    info.id = "test.file-value";
    info.version = 1;
    info.name = "File value";
    info.path = "Test/";
    info.outputs = {"value"};
    registry.add(gratin::makeNodeHandle<FileValueNode>(info));
}

}  // namespace

GRATIN_PLUGIN("test-file", registerNodes)
