// .gratin-node files: a node type loaded from one must make nodes that save and load again.

#include "FuzzSupport.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/io/NodeFile.h"
#include "gratin/engine/io/PipelineFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace gratin;
    const std::string path = fuzzing::writeInput(fuzzing::text(data, size), "input.gratin-node");
    std::shared_ptr<NodeHandle> type;
    try {
        type = loadNodeFile(path, fuzzing::registry());
    } catch (const Error&) {
        return 0;
    }
    std::unique_ptr<Node> node;
    try {
        node = type->createInstance();
    } catch (const Error&) {
        return 0;  // e.g. a stored group whose inner node refuses its settings
    }
    // The saved node names the file's type: load it back with that type installed.
    NodeRegistry withType = fuzzing::registry();
    try {
        withType.add(type);
    } catch (const Error&) {
        return 0;  // the file reuses an installed id and version: refused when installing
    }
    // A node gets its name in a graph.
    Graph graph;
    const std::string saved = serializeNode(graph.node(graph.addNode(std::move(node))));
    try {
        parseNode(saved, withType, "/fuzz");
    } catch (const Error& e) {
        fuzzing::finding(std::string("a node made from a node file does not load again: ") +
                         e.what() + "\n" + saved);
    }
    return 0;
}
