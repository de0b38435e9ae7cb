// .gratin text up to a graph of nodes (no GL: nodes are created and read; init waits for a
// context). A pipeline that loads must save to text that loads back to the same text.

#include "FuzzSupport.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/PipelineFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace gratin;
    const std::string text(fuzzing::text(data, size));
    std::unique_ptr<Graph> graph;
    try {
        graph = parsePipeline(text, fuzzing::registry(), "/fuzz/input.gratin");
    } catch (const Error&) {
        return 0;  // a clean error: what bad files must get
    }
    const std::string saved = serializePipeline(*graph);
    try {
        const std::string again =
            serializePipeline(*parsePipeline(saved, fuzzing::registry(), "/fuzz/input.gratin"));
        if (again != saved)
            fuzzing::finding("saving a loaded pipeline twice gave different text:\n" + saved +
                             "\n---\n" + again);
    } catch (const Error& e) {
        fuzzing::finding(std::string("a saved pipeline does not load: ") + e.what() + "\n" + saved);
    }
    return 0;
}
