// A test plugin whose registration throws: the message comes back, the process survives.
#include <stdexcept>

#include "gratin/engine/library/Plugin.h"

namespace {
void registerNodes(gratin::NodeRegistry&) {
    throw std::runtime_error("the dongle is missing");
}
}  // namespace

GRATIN_PLUGIN("test-throwing", registerNodes)
