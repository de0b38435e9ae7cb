#pragma once

// The entry point of a Gratin plugin: a shared library that registers node types.
//
//     #include <gratin/engine/library/Plugin.h>
//     static void registerMyNodes(gratin::NodeRegistry& registry) {
//         registry.add(MyNode::makeHandle());
//     }
//     GRATIN_PLUGIN("my-nodes", registerMyNodes)
//
// The engine looks the symbol up with dlsym, checks the ABI version before calling anything
// else, and refuses a plugin built against another ABI with a clear message. No exception
// crosses the C boundary: the macro catches them and hands the message back.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>

#include "gratin/engine/core/NodeRegistry.h"

/** Changes whenever the Node / NodeHandle / NodeRegistry classes change incompatibly.
 *  2: Node::outputMetadata() and Node::summary() (terrain metadata).
 *  3: handles held by std::shared_ptr, shared by their nodes. */
#define GRATIN_PLUGIN_ABI_VERSION 3

namespace gratin {

/** @brief What gratin_plugin_info() returns. Plain C layout. */
struct PluginInfo {
    std::uint32_t abiVersion;  ///< GRATIN_PLUGIN_ABI_VERSION of the headers it was built with
    const char* name;
    /** Adds the plugin's node types to @p registry; 0 on success, else a message in @p error. */
    int (*registerNodes)(NodeRegistry* registry, char* error, std::size_t errorSize);
};

}  // namespace gratin

/** The name of the one C entry point of a plugin. */
#define GRATIN_PLUGIN_ENTRY "gratin_plugin_info"

/** Defines the entry point of a plugin named NAME whose types FUNCTION(NodeRegistry&) adds. */
#define GRATIN_PLUGIN(NAME, FUNCTION)                                                  \
    extern "C" __attribute__((visibility("default"))) const gratin::PluginInfo*        \
    gratin_plugin_info() {                                                             \
        static const gratin::PluginInfo info{                                          \
            GRATIN_PLUGIN_ABI_VERSION, NAME,                                           \
            [](gratin::NodeRegistry* registry, char* error, std::size_t size) -> int { \
                try {                                                                  \
                    FUNCTION(*registry);                                               \
                    return 0;                                                          \
                } catch (const std::exception& e) {                                    \
                    std::snprintf(error, size, "%s", e.what());                        \
                } catch (...) {                                                        \
                    std::snprintf(error, size, "unknown exception");                   \
                }                                                                      \
                return 1;                                                              \
            }};                                                                        \
        return &info;                                                                  \
    }
