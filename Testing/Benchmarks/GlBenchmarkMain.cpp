// main() of the GPU benchmarks: a headless context first, its renderer in the report's context.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>

#include "BenchmarkContext.h"

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    try {
        benchmark::AddCustomContext("renderer", gratin::testing::benchmarkContext().description());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
