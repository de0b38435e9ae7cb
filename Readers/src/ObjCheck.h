#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief Checks an OBJ file's faces before vtkOBJReader reads it: every vertex, texture
 *        coordinate and normal index of an `f` line must name one that exists (1-based, or
 *        negative from the end). vtkOBJReader wrote past its arrays on a face naming a vertex
 *        that is not there (heap corruption, found by flipping bytes of a file).
 * @throws Error naming the file, the line and the index.
 */
void checkObj(const std::string& path);

}  // namespace gratin::readers
