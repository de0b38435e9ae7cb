#include "BuiltinRegistry.h"

#include "gratin/engine/core/Error.h"
#include "gratin/engine/library/NodeLibrary.h"
#include "gratin/nodes/BuiltinNodes.h"

namespace gratin::testing {

const NodeRegistry& builtinRegistry() {
    static const NodeRegistry registry = [] {
        NodeRegistry r;
        nodes::registerBuiltinNodes(r);
        // The built-in plugins of this build tree (the test runs from build/bin).
        const LibraryReport report = NodeLibrary::load(r, {NodeLibrary::searchPath().front()});
        if (!report.errors.empty()) throw Error("built-in plugins: " + report.errors.front());
        return r;
    }();
    return registry;
}

}  // namespace gratin::testing
