#include "BenchmarkContext.h"

namespace gratin::testing {

gl::HeadlessContext& benchmarkContext() {
    static auto* context = gl::HeadlessContext::create().release();  // GL objects outlive main()
    return *context;
}

}  // namespace gratin::testing
