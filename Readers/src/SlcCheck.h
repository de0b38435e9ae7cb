#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief Checks an SLC volume before vtkSLCReader reads it: the header's sizes, the icon, and
 *        each slice, raw or run-length encoded, must decode to exactly one slice of voxels
 *        within the bytes the file has. vtkSLCReader's decoder writes past its slice buffer on
 *        a corrupt run (heap corruption, found by flipping bytes of neghip.slc).
 * @throws Error naming the file, the slice and what is wrong.
 */
void checkSlc(const std::string& path);

}  // namespace gratin::readers
