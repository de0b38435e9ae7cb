// The built-in filter nodes, built as a plugin through the same API a user plugin uses.
#include "ColorTransferNode.h"
#include "FftNode.h"
#include "GaussianBlurNode.h"
#include "PoissonNode.h"
#include "gratin/engine/library/Plugin.h"

namespace {

void registerFilters(gratin::NodeRegistry& registry) {
    registry.add(gratin::nodes::GaussianBlurNode::makeHandle());
    registry.add(gratin::nodes::FftNode::makeHandle());
    registry.add(gratin::nodes::PoissonNode::makeHandle());
    registry.add(gratin::nodes::ColorTransferNode::makeHandle());
}

}  // namespace

GRATIN_PLUGIN("gratin-filters", registerFilters)
