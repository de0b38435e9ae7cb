#include "gratin/readers/ReadCount.h"

#include <atomic>

namespace gratin::readers {
namespace {
std::atomic<std::uint64_t> g_reads{0};
}  // namespace

std::uint64_t filesRead() {
    return g_reads;
}

void countFileRead() {
    ++g_reads;
}

}  // namespace gratin::readers
