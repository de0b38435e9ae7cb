// A test plugin built for another plugin ABI: it must be refused before anything is called.
#include <cstdlib>

#include "gratin/engine/library/Plugin.h"

extern "C" __attribute__((visibility("default"))) const gratin::PluginInfo* gratin_plugin_info() {
    static const gratin::PluginInfo info{GRATIN_PLUGIN_ABI_VERSION + 998, "test-wrong-abi",
                                         [](gratin::NodeRegistry*, char*, std::size_t) -> int {
                                             std::abort();  // never reached
                                         }};
    return &info;
}
