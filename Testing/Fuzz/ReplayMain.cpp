// Runs a fuzz target on files, without libFuzzer: `gratin-fuzz-X FILE|DIR...` feeds each file
// (each file of each folder, in name order) to LLVMFuzzerTestOneInput(). A finding aborts, so
// ctest sees the regression inputs of Testing/Data/Bad/Fuzz fail if their bug comes back.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

namespace fs = std::filesystem;

void runOn(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in),
                                  std::istreambuf_iterator<char>()};
    std::fprintf(stderr, "%s (%zu bytes)\n", file.c_str(), bytes.size());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
    int count = 0;
    for (int i = 1; i < argc; ++i) {
        const fs::path path = argv[i];
        if (!fs::is_directory(path)) {
            runOn(path);
            ++count;
            continue;
        }
        std::vector<fs::path> files;
        for (const auto& entry : fs::recursive_directory_iterator(path))
            if (entry.is_regular_file()) files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        for (const fs::path& file : files) runOn(file);
        count += int(files.size());
    }
    std::fprintf(stderr, "%d inputs, no finding\n", count);
    return count > 0 ? 0 : 1;  // no input at all: a mistake in the test, not a pass
}
