// Batch rendering split across processes: the animated flame rendered to an image sequence by
// one process, and by 1 and 2 mpirun ranks, each llvmpipe given LP_NUM_THREADS threads, so that
// processes and llvmpipe's own threads can be compared on the same cores, in the same run.
//
//   gratin-bench-batch [--frames=N] [--size=WxH] [Google Benchmark options]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Options {
    int frames = 24;
    std::string size = "512x768";
};

/** Runs @p command through the shell; false when it fails. */
bool run(const std::string& command) {
    return std::system((command + " > /dev/null 2>&1").c_str()) == 0;
}

void BM_BatchRender(benchmark::State& state, const Options& options, int ranks, int threads) {
    const fs::path folder =
        fs::temp_directory_path() / ("gratin-bench-batch-" + std::to_string(ranks));
    fs::remove_all(folder);
    fs::create_directories(folder);
    std::string command =
        "cd " + folder.string() + " && LP_NUM_THREADS=" + std::to_string(threads) + " ";
    if (ranks > 0)
        command += std::string(GRATIN_MPIEXEC) + " --oversubscribe --allow-run-as-root -n " +
                   std::to_string(ranks) + " ";
    command += std::string(GRATIN_EXECUTABLE) + " render " + GRATIN_FLAME + " --size " +
               options.size + " --frames 0-" + std::to_string(options.frames - 1) +
               " --output 'f-####.png'";
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        if (!run(command)) return state.SkipWithError(("failed: " + command).c_str());
        state.SetIterationTime(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    std::size_t written = 0;
    for (const auto& entry : fs::directory_iterator(folder))
        written += entry.path().extension() == ".png";
    fs::remove_all(folder);
    if (written != std::size_t(options.frames))
        return state.SkipWithError(("wrote " + std::to_string(written) + " frames").c_str());
    state.counters["fps"] = benchmark::Counter(double(options.frames) * double(state.iterations()),
                                               benchmark::Counter::kIsRate);
}

}  // namespace

int main(int argc, char** argv) {
    static Options options;
    std::vector<char*> rest{argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg.rfind("--frames=", 0) == 0)
            options.frames = std::max(1, std::atoi(arg.c_str() + 9));
        else if (arg.rfind("--size=", 0) == 0)
            options.size = arg.substr(7);
        else
            rest.push_back(argv[i]);
    }
    int count = int(rest.size());
    benchmark::Initialize(&count, rest.data());
    benchmark::AddCustomContext(
        "frames", std::to_string(options.frames) + " of the flame at " + options.size);
    // One process with one and with two llvmpipe threads; one and two ranks of one thread each.
    for (auto [name, ranks, threads] :
         {std::tuple{"one_process/threads:1", 0, 1}, std::tuple{"one_process/threads:2", 0, 2},
          std::tuple{"mpirun/ranks:1/threads:1", 1, 1},
          std::tuple{"mpirun/ranks:2/threads:1", 2, 1}})
        benchmark::RegisterBenchmark((std::string("BM_BatchRender/") + name).c_str(),
                                     BM_BatchRender, options, ranks, threads)
            ->Unit(benchmark::kMillisecond)
            ->UseManualTime()
            ->Iterations(1);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
