#pragma once
// What the fuzz targets share. Each target defines LLVMFuzzerTestOneInput(); with clang's
// -fsanitize=fuzzer it is a libFuzzer program, otherwise ReplayMain.cpp runs it on files (the
// regression inputs of Testing/Data/Bad/Fuzz and the seeds), so every finding stays tested in
// the normal build too.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "gratin/engine/core/NodeRegistry.h"

namespace gratin::fuzzing {

/** @brief The input, as text. */
inline std::string_view text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

/** @brief Whether @p bytes start with @p prefix: the targets choose formats by magic numbers
 *         (write one holding a NUL as a "..."sv literal, or it stops there). */
inline bool startsWith(std::string_view bytes, std::string_view prefix) {
    return bytes.substr(0, prefix.size()) == prefix;
}

/**
 * @brief Writes the input to a file named @p name in this process's scratch folder (removed at
 *        exit) and returns its path: the readers take paths, and choose formats by extension.
 */
std::string writeInput(std::string_view bytes, const std::string& name);

/** @brief Every node type of the build tree (built-ins, plugins, the node library), made once. */
const NodeRegistry& registry();

/** @brief A bug the target checks for (not a clean error): prints @p what and aborts, so that
 *         libFuzzer keeps the input and the replay test fails. */
[[noreturn]] void finding(const std::string& what);

}  // namespace gratin::fuzzing
