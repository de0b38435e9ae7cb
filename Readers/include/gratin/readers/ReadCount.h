#pragma once

#include <cstdint>

namespace gratin::readers {

/** @brief How many files readMesh() and readImageFile() were asked to read in this process:
 *         tests prove with it that an edit or an undo re-reads nothing. */
std::uint64_t filesRead();

/** @brief Counts one read (called by the readers). */
void countFileRead();

}  // namespace gratin::readers
