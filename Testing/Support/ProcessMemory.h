#pragma once

#include <unistd.h>

#include <fstream>

namespace gratin::testing {

/** @brief Resident memory of this process, in MiB (/proc/self/statm): what leak and soak checks
 *         compare before and after. */
inline double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    long size = 0, resident = 0;
    statm >> size >> resident;
    return double(resident) * double(::sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

}  // namespace gratin::testing
