#include "gratin/nodes/BuiltinNodes.h"

#include "gratin/engine/library/EngineNodes.h"
#include "gratin/nodes/GenericObjectNode.h"
#include "gratin/nodes/ImageInputNode.h"
#include "gratin/nodes/ImageLoaderNode.h"
#include "gratin/nodes/ImageSaverNode.h"
#include "gratin/nodes/TerrainLoaderNode.h"
#include "gratin/nodes/TransferFunctionNode.h"
#include "gratin/nodes/VolumeNode.h"

namespace gratin::nodes {

void registerBuiltinNodes(NodeRegistry& registry) {
    registerEngineNodes(registry);
    registry.add(ImageInputNode::makeHandle());
    registry.add(ImageLoaderNode::makeHandle());
    registry.add(ImageSaverNode::makeHandle());
    registry.add(GenericObjectNode::makeHandle());
    registry.add(TerrainLoaderNode::makeHandle());
    registry.add(VolumeNode::makeHandle());
    registry.add(TransferFunctionNode::makeHandle());
}

std::unique_ptr<NodeRegistry> loadNodeTypes(LibraryReport& report) {
    auto registry = std::make_unique<NodeRegistry>();
    registerBuiltinNodes(*registry);
    report = NodeLibrary::load(*registry, NodeLibrary::searchPath());
    return registry;
}

}  // namespace gratin::nodes
