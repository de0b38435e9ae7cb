#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "TempDir.h"
#include "TestNodes.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/core/Grouping.h"
#include "gratin/engine/io/NodeFile.h"
#include "gratin/engine/io/PipelineFile.h"
#include "gratin/engine/library/EngineNodes.h"
#include "gratin/engine/library/NodeLibrary.h"
#include "gratin/engine/library/Plugin.h"

using namespace gratin;
using namespace gratin::testing;
namespace fs = std::filesystem;

namespace {

std::string plugin(const std::string& name) {
    return std::string(GRATIN_TEST_PLUGIN_DIR) + "/" + name + "/" + name + ".so";
}

std::unique_ptr<NodeRegistry> freshRegistry() {
    auto r = std::make_unique<NodeRegistry>();
    registerEngineNodes(*r);
    registerCountingNodes(*r);
    return r;
}

void expectError(const std::function<void()>& f, const std::string& fragment) {
    try {
        f();
        ADD_FAILURE() << "no error: " << fragment;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

/** The node type "user.twice": a group of two counting nodes in a chain. */
NodeTypeInfo twiceInfo() {
    NodeTypeInfo info;
    info.id = "user.twice";
    info.version = 3;
    info.name = "Twice";
    info.path = "User/";
    info.description = "Two counters in a row.";
    info.help = "Counts twice.";
    return info;
}

void saveTwice(const NodeRegistry& registry, const std::string& file) {
    Graph graph;
    const NodeId a = graph.addNode(registry.create("test.count1", 1), "first");
    const NodeId b = graph.addNode(registry.create("test.count1", 1), "second");
    const NodeId source = graph.addNode(registry.create("test.count0", 1), "source");
    const NodeId sink = graph.addNode(registry.create("test.count1", 1), "sink");
    graph.connect(source, 0, a, 0);
    graph.connect(a, 0, b, 0);
    graph.connect(b, 0, sink, 0);
    const NodeId group = groupNodes(graph, {a, b}, "twice");
    saveNodeFile(graph.node(group), twiceInfo(), file);
}

}  // namespace

TEST(Plugins, LoadsTypesWithTheirVersionsSideBySide) {
    auto registry = freshRegistry();
    const auto added = NodeLibrary::loadPlugin(*registry, plugin("GoodPlugin"));
    EXPECT_EQ(added, (std::vector<std::string>{"test.constant v1", "test.constant v2"}));
    EXPECT_EQ(registry->versions("test.constant"), (std::vector<int>{1, 2}));
    EXPECT_NE(registry->find("test.constant", 2)->info().library.find("GoodPlugin.so"),
              std::string::npos);
    auto node = registry->create("test.constant", 2);
    EXPECT_EQ(node->parameters().at("value").component(0), 2.0);
    EXPECT_EQ(node->typeInfo().library, registry->find("test.constant", 2)->info().library);
    expectError([&] { registry->create("test.constant", 3); },
                "version 3 of node type 'test.constant' is not installed (installed: 1, 2)");
    expectError([&] { NodeLibrary::loadPlugin(*registry, plugin("GoodPlugin")); },
                "already installed, skipped: test.constant v1, test.constant v2");
}

TEST(Plugins, APluginNodeDeclaresSettingsThatFilesReadAndWrite) {
    auto registry = freshRegistry();
    NodeLibrary::loadPlugin(*registry, plugin("FilePlugin"));
    auto node = registry->create("test.file-value", 1);
    const Setting& values = node->settings().at("values");
    EXPECT_EQ(values.type(), SettingType::File);
    EXPECT_EQ(values.extensions(), (std::vector<std::string>{"txt"}));
    EXPECT_EQ(node->settings().at("channel").items(),
              (std::vector<std::string>{"red", "green", "blue"}));
    const std::string text =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<gratin format=\"1\" width=\"512\" height=\"512\">\n"
        "  <timeline first=\"0\" last=\"100\" fps=\"25\" frame=\"0\" />\n"
        "  <node type=\"test.file-value\" version=\"1\" name=\"v\" x=\"0\" y=\"0\">\n"
        "    <settings values=\"numbers/one.txt\" channel=\"green\" />\n"
        "  </node>\n"
        "</gratin>\n";
    auto graph = parsePipeline(text, *registry, "p.gratin");
    EXPECT_EQ(graph->findNode("v")->settings().at("values").text(), "numbers/one.txt");
    EXPECT_EQ(serializePipeline(*graph), text);
    std::string bad = text;
    bad.replace(bad.find("green"), 5, "alpha");
    expectError([&] { parsePipeline(bad, *registry, "p.gratin"); },
                "p.gratin:5: <settings>: node 'v': attribute 'channel' must be one of red, "
                "green, blue, got 'alpha'");
    graph.reset();
}

TEST(Plugins, RefusesBadPluginsWithAClearMessage) {
    auto registry = freshRegistry();
    const std::size_t before = registry->handles().size();
    expectError([&] { NodeLibrary::loadPlugin(*registry, plugin("WrongAbiPlugin")); },
                "plugin built for plugin ABI " + std::to_string(GRATIN_PLUGIN_ABI_VERSION + 998) +
                    ", this Gratin has ABI " + std::to_string(GRATIN_PLUGIN_ABI_VERSION) +
                    ": rebuild it");
    expectError([&] { NodeLibrary::loadPlugin(*registry, plugin("ThrowingPlugin")); },
                "plugin 'test-throwing' failed to register its nodes: the dongle is missing");
    expectError([&] { NodeLibrary::loadPlugin(*registry, plugin("NotAPlugin")); },
                "not a Gratin plugin: no gratin_plugin_info() entry point");
    expectError([&] { NodeLibrary::loadPlugin(*registry, "/nonexistent/x.so"); },
                "/nonexistent/x.so");
    EXPECT_EQ(registry->handles().size(), before);
}

TEST(Plugins, ADirectoryWithBadFilesStillLoadsTheGoodOnes) {
    TempDir dir("plugins");
    for (const char* name : {"GoodPlugin", "WrongAbiPlugin", "NotAPlugin"})
        fs::copy_file(plugin(name), dir.path / (std::string(name) + ".so"));
    std::ofstream(dir.path / "broken.gratin-node") << "<gratin-node format=\"1\"";
    auto registry = freshRegistry();
    const LibraryReport report = NodeLibrary::load(*registry, {dir.path.string(), "/nonexistent"});
    EXPECT_EQ(report.loaded.size(), 1u);
    EXPECT_EQ(report.errors.size(), 3u);
    EXPECT_TRUE(registry->find("test.constant", 1));
}

TEST(NodeFiles, AGroupBecomesANodeTypeWithItsIdAndVersion) {
    TempDir dir("nodefiles");
    auto registry = freshRegistry();
    const std::string file = (dir.path / "twice.gratin-node").string();
    saveTwice(*registry, file);
    auto handle = loadNodeFile(file, *registry);
    EXPECT_EQ(handle->info().id, "user.twice");
    EXPECT_EQ(handle->info().version, 3);
    EXPECT_EQ(handle->info().path, "User/");
    EXPECT_EQ(handle->info().help, "Counts twice.");
    EXPECT_EQ(handle->info().inputs, std::vector<std::string>{"in0"});
    EXPECT_EQ(handle->info().outputs, std::vector<std::string>{"out"});
    EXPECT_EQ(fs::path(handle->info().library), fs::absolute(file));
    auto node = handle->createInstance();
    EXPECT_EQ(node->typeInfo().id, "user.twice");
    EXPECT_EQ(dynamic_cast<GroupNode&>(*node).inner().nodeCount(), 4u);
}

TEST(NodeFiles, PipelinesUsingThemRoundTrip) {
    TempDir dir("nodefiles-pipeline");
    auto registry = freshRegistry();
    saveTwice(*registry, (dir.path / "twice.gratin-node").string());
    ASSERT_TRUE(NodeLibrary::load(*registry, {dir.path.string()}).errors.empty());
    Graph graph;
    const NodeId source = graph.addNode(registry->create("test.count0", 1), "source");
    const NodeId twice = graph.addNode(registry->create("user.twice", 3), "t");
    graph.connect(source, 0, twice, 0);
    const std::string text = serializePipeline(graph);
    EXPECT_NE(text.find("type=\"user.twice\" version=\"3\""), std::string::npos);
    auto reloaded = parsePipeline(text, *registry);
    EXPECT_EQ(serializePipeline(*reloaded), text);
    expectError([&] { parsePipeline(text, *freshRegistry(), "p.gratin"); },
                "p.gratin:7: <node>: node 't': unknown node type 'user.twice'");
}

TEST(NodeFiles, NodeFilesMayUseEachOtherInAnyOrder) {
    TempDir dir("nodefiles-order");
    auto registry = freshRegistry();
    saveTwice(*registry, (dir.path / "b-twice.gratin-node").string());
    // "a-four" (read first) is a group of two "user.twice" nodes.
    auto withTwice = freshRegistry();
    withTwice->add(loadNodeFile((dir.path / "b-twice.gratin-node").string(), *withTwice));
    Graph graph;
    const NodeId x = graph.addNode(withTwice->create("user.twice", 3), "x");
    const NodeId y = graph.addNode(withTwice->create("user.twice", 3), "y");
    graph.connect(x, 0, y, 0);
    NodeTypeInfo four = twiceInfo();
    four.id = "user.four";
    four.version = 1;
    saveNodeFile(graph.node(groupNodes(graph, {x, y}, "four")), four,
                 (dir.path / "a-four.gratin-node").string());
    const LibraryReport report = NodeLibrary::load(*registry, {dir.path.string()});
    EXPECT_TRUE(report.errors.empty()) << report.errors.front();
    EXPECT_TRUE(registry->find("user.four", 1));
}

TEST(NodeFiles, BadFilesNameTheLine) {
    TempDir dir("nodefiles-bad");
    auto registry = freshRegistry();
    const std::string file = (dir.path / "bad.gratin-node").string();
    std::ofstream(file)
        << "<?xml version=\"1.0\"?>\n<gratin-node format=\"1\" id=\"x\" version=\"1\" name=\"X\">\n"
           "  <node type=\"test.nothing\" version=\"1\" name=\"n\" />\n</gratin-node>\n";
    expectError([&] { loadNodeFile(file, *registry); },
                "bad.gratin-node:3: <node>: unknown node type 'test.nothing'");
}

TEST(NodeLibrary, SearchPathHasTheBuiltInDirThenSettingsThenEnvironment) {
    TempDir config("config");
    fs::create_directories(config.path / "gratin");
    std::ofstream(config.path / "gratin" / "settings.ini")
        << "# user settings\nnode-path=/from/settings:/also\n";
    ::setenv("XDG_CONFIG_HOME", config.path.c_str(), 1);
    ::setenv("GRATIN_NODE_PATH", "/from/env", 1);
    const auto dirs = NodeLibrary::searchPath();
    ::unsetenv("XDG_CONFIG_HOME");
    ::unsetenv("GRATIN_NODE_PATH");
    ASSERT_EQ(dirs.size(), 4u);
    EXPECT_TRUE(dirs[0].ends_with("lib/gratin/nodes")) << dirs[0];
    EXPECT_EQ(dirs[1], "/from/settings");
    EXPECT_EQ(dirs[2], "/also");
    EXPECT_EQ(dirs[3], "/from/env");
}

namespace {

bool isMapped(const std::string& library) {
    std::ifstream maps("/proc/self/maps");
    for (std::string line; std::getline(maps, line);)
        if (line.find(library) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(NodeLibrary, APipelineCannotLoadALibrary) {
    // A hostile pipeline names a plugin file, as a type, a node file or a setting: it is a name
    // that matches no installed type, and nothing is loaded (plugins come only from the node path).
    const std::string library = plugin("GoodPlugin");
    ASSERT_TRUE(fs::exists(library));
    ASSERT_FALSE(isMapped(library));
    auto registry = freshRegistry();
    const std::string text = "<gratin format=\"1\">\n  <node type=\"" + library +
                             "\" version=\"1\" name=\"evil\" x=\"0\" y=\"0\" />\n</gratin>\n";
    expectError([&] { parsePipeline(text, *registry, "/tmp/evil.gratin"); },
                "unknown node type '" + library + "'");
    EXPECT_FALSE(isMapped(library));
}
