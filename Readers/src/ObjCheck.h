#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief Checks an OBJ file's p, l and f lines before vtkOBJReader reads it: every vertex,
 *        texture coordinate and normal index, read the way VTK 9.1 reads it (sscanf from the
 *        word to the end of the line, so "3/ 4" is vertex 3, texture coordinate 4), must name
 *        one that exists (1-based into all of them, or negative back from those before the
 *        line). vtkOBJReader indexes its arrays with them unchecked: it wrote past them on a
 *        face naming a vertex that is not there (heap corruption, found by flipping bytes of a
 *        file), and read a texture coordinate from an empty vector (SEGV, found by fuzzing).
 *        Lines VTK cannot read (a NUL byte, over 256 KiB, a word that is not an index, a '\'
 *        continuing past the end) are refused too.
 * @throws Error naming the file, the line and the index.
 */
void checkObj(const std::string& path);

}  // namespace gratin::readers
