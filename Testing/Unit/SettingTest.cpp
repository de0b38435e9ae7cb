#include <gtest/gtest.h>

#include "BuiltinRegistry.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/core/Setting.h"
#include "gratin/engine/generic/GenericGridNode.h"
#include "gratin/engine/generic/GenericPyramidNode.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageLoaderNode.h"

using namespace gratin;
using gratin::testing::builtinRegistry;

namespace {

/** A setting bound to a string, for testing the declaration alone. */
struct Bound {
    std::string value;
    Setting bind(Setting s) {
        return std::move(
            s.bindText([this] { return value; }, [this](const std::string& v) { value = v; }));
    }
};

std::string refusal(const Setting& s, const std::string& text) {
    try {
        s.normalize(text);
    } catch (const Error& e) {
        return e.message();
    }
    return "";
}

}  // namespace

TEST(Setting, EachTypeHasOneCanonicalTextAndRefusesWhatDoesNotFit) {
    Bound v;
    const Setting integer = v.bind(Setting::integer("levels", 1, 8));
    EXPECT_EQ(integer.normalize("007"), "7");
    EXPECT_EQ(refusal(integer, "9"), "setting 'levels' must be an integer from 1 to 8, got '9'");
    EXPECT_NE(refusal(integer, "2.5"), "");
    EXPECT_NE(refusal(integer, ""), "");
    const Setting choice = v.bind(Setting::enumeration("order", {"up", "down"}));
    EXPECT_EQ(choice.normalize("down"), "down");
    EXPECT_EQ(refusal(choice, "Down"), "setting 'order' must be one of up, down, got 'Down'");
    const Setting flag = v.bind(Setting::flag("clamp"));
    EXPECT_EQ(flag.normalize("1"), "true");
    EXPECT_EQ(flag.normalize("false"), "false");
    EXPECT_NE(refusal(flag, "yes"), "");
    const Setting size = v.bind(Setting::size("resolution"));
    EXPECT_EQ(size.normalize("64X32"), "64x32");
    EXPECT_NE(refusal(size, "0x32"), "");
    EXPECT_NE(refusal(size, "64x"), "");
    const Setting file = v.bind(Setting::file("mesh", FileKind::Mesh, {"obj", "ply"}));
    EXPECT_EQ(file.normalize("any/where.txt"), "any/where.txt") << "the reader judges the file";
    EXPECT_EQ(file.expects(), "a path to a .obj, .ply file");
}

TEST(Setting, DeclarationsAreCheckedAndRecordTheirDefault) {
    Bound v{"first"};
    SettingSet set;
    set.declare(v.bind(Setting::text("name")));
    v.value = "later";
    EXPECT_EQ(set.at("name").defaultText(), "first");
    EXPECT_EQ(set.at("name").text(), "later");
    EXPECT_THROW(set.declare(v.bind(Setting::text("name"))), LogicError);
    EXPECT_THROW(set.declare(Setting::text("unbound")), LogicError);
    try {
        set.at("nmae");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.message(), "no setting 'nmae' (settings: name)");
    }
}

TEST(Setting, NodesDeclareTheirSettingsWithTheReadersExtensions) {
    auto object = builtinRegistry().create(nodes::GenericObjectNode::kTypeId, 1);
    const Setting& mesh = object->settings().at("mesh");
    EXPECT_EQ(mesh.type(), SettingType::File);
    EXPECT_EQ(mesh.fileKind(), FileKind::Mesh);
    EXPECT_EQ(mesh.extensions(),
              (std::vector<std::string>{"obj", "ply", "stl", "vtp", "vtk", "gltf", "glb"}));
    auto loader = builtinRegistry().create(nodes::ImageLoaderNode::kTypeId, 1);
    EXPECT_EQ(loader->settings().at("file").fileKind(), FileKind::Image);
    EXPECT_TRUE(loader->settings().at("file").required());
    auto grid = builtinRegistry().create(GenericGridNode::kTypeId, 1);
    EXPECT_EQ(grid->settings().at("resolution").maximum(), GenericGridNode::kMaxResolution);
    auto pyramid = builtinRegistry().create(GenericPyramidNode::kTypeId, 1);
    pyramid->setSetting("order", "coarse-to-fine");
    EXPECT_EQ(dynamic_cast<GenericPyramidNode&>(*pyramid).order(),
              GenericPyramidNode::Order::CoarseToFine);
}

TEST(Setting, ASettingChangeMarksTheNodeDirtyOnlyWhenTheValueChanges) {
    // A group's input proxy: a node with a setting whose apply() needs no GL.
    Graph graph;
    const NodeId id = graph.addNode(GroupInputNode::handle().createInstance(), "in");
    Node& proxy = graph.node(id);
    proxy.setSetting("port", "image");
    graph.evaluate();
    proxy.setSetting("port", "image");
    EXPECT_FALSE(graph.isDirty(id));
    proxy.setSetting("port", "mask");
    EXPECT_TRUE(graph.isDirty(id));
    EXPECT_EQ(dynamic_cast<GroupInputNode&>(proxy).port(), "mask");
    EXPECT_THROW(proxy.setSetting("port", "two words"), Error) << "refused by the node";
    EXPECT_EQ(dynamic_cast<GroupInputNode&>(proxy).port(), "mask") << "and nothing changed";
    auto grid = builtinRegistry().create(GenericGridNode::kTypeId, 1);
    EXPECT_THROW(grid->setSetting("resolution", "0"), Error) << "refused by the declaration";
    EXPECT_EQ(dynamic_cast<GenericGridNode&>(*grid).resolution(),
              std::stoi(grid->settings().at("resolution").defaultText()));
}

TEST(Setting, FilesNameTheAttributeOfABadSetting) {
    auto load = [](const std::string& settings) {
        const std::string text =
            "<?xml version=\"1.0\"?>\n<gratin format=\"1\">\n"
            "  <node type=\"gratin.generic.grid\" version=\"1\" name=\"g\">\n"
            "    <settings " +
            settings + "><output name=\"color\" /></settings>\n  </node>\n</gratin>\n";
        try {
            parsePipeline(text, builtinRegistry(), "grid.gratin");
        } catch (const Error& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(load("resolution=\"many\""),
              "grid.gratin:4: <settings>: node 'g': attribute 'resolution' must be an integer "
              "from 1 to " +
                  std::to_string(GenericGridNode::kMaxResolution) + ", got 'many'");
    EXPECT_NE(load("resolutoin=\"8\"").find("unknown attribute 'resolutoin'"), std::string::npos);
    EXPECT_EQ(load("resolution=\"8\""), "");
}
