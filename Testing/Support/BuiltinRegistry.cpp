#include "BuiltinRegistry.h"

#include "gratin/nodes/BuiltinNodes.h"

namespace gratin::testing {

const NodeRegistry& builtinRegistry() {
    static const NodeRegistry registry = [] {
        NodeRegistry r;
        nodes::registerBuiltinNodes(r);
        return r;
    }();
    return registry;
}

}  // namespace gratin::testing
