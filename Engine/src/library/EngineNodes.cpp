#include "gratin/engine/library/EngineNodes.h"

#include "gratin/engine/core/GroupNode.h"
#include "gratin/engine/generic/GenericGridNode.h"
#include "gratin/engine/generic/GenericImageNode.h"
#include "gratin/engine/generic/GenericPingPongNode.h"
#include "gratin/engine/generic/GenericPyramidNode.h"
#include "gratin/engine/generic/GenericSplatNode.h"

namespace gratin {

void registerEngineNodes(NodeRegistry& registry) {
    registry.add(GenericImageNode::makeHandle());
    registry.add(GenericPingPongNode::makeHandle());
    registry.add(GenericGridNode::makeHandle());
    registry.add(GenericSplatNode::makeHandle());
    registry.add(GenericPyramidNode::makeHandle());
    for (const NodeHandle* group :
         {&GroupNode::handle(), &GroupInputNode::handle(), &GroupOutputNode::handle()})
        registry.add(
            std::make_shared<BasicNodeHandle>(dynamic_cast<const BasicNodeHandle&>(*group)));
}

}  // namespace gratin
