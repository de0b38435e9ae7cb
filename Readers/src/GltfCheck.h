#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief Checks a glTF 2.0 file (.gltf or .glb) for what VTK 9.1's glTF loader does not, before
 *        it reads it: an external buffer that is missing crashes the loader, a buffer shorter
 *        than its byteLength is silently padded with zeros, and out-of-range views, accessors or
 *        indices are not caught. Checked: the GLB container, the JSON, the glTF version, every
 *        buffer's bytes against its byteLength, every buffer view against its buffer, every
 *        accessor against its view, and the indices that meshes, nodes and scenes use.
 * @throws Error naming the file and what is wrong ("buffer 0 holds 40 bytes, 104 declared").
 */
void checkGltf(const std::string& path);

}  // namespace gratin::readers
