#include "gratin/nodes/BuiltinNodes.h"

#include "gratin/nodes/ImageLoaderNode.h"

namespace gratin::nodes {

void registerBuiltinNodes(NodeRegistry& registry) {
    registerEngineNodes(registry);
    registry.add(ImageLoaderNode::makeHandle());
}

}  // namespace gratin::nodes
