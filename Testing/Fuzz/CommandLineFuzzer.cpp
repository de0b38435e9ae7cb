// gratin render's options: the arguments (one per line) parsed with the command's own option
// list, then each value by its option's parser, as far as a render goes before it needs a
// context: --set on a small graph, --vary up to the names of the files of its combinations.

#include <algorithm>
#include <sstream>

#include "Distribution.h"
#include "FuzzSupport.h"
#include "RenderOptions.h"
#include "Sweep.h"
#include "gratin/engine/core/Assignment.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/io/PipelineFile.h"

namespace {

using namespace gratin;

const char* kGraph =
    "<gratin format=\"1\" width=\"16\" height=\"16\">\n"
    "<node type=\"gratin.generic.image\" version=\"1\" name=\"n\" x=\"0\" y=\"0\">\n"
    "<parameter name=\"f\" type=\"float\" value=\"0\" />\n"
    "<parameter name=\"c\" type=\"color\" value=\"1 0 0 1\" />\n"
    "<parameter name=\"e\" type=\"enum\" value=\"0\" items=\"a|b\" />\n"
    "</node>\n</gratin>\n";

/** Everything that uses the parsed options; an Error is the clean refusal of a bad value. */
void useValues(const cli::Arguments& args) {
    if (auto size = args.value("--size")) parseSize(*size);
    if (auto frames = args.value("--frames")) cli::parseFrames(*frames);
    if (auto frame = args.value("--frame")) cli::parseInteger("--frame", *frame);
    if (auto timeout = args.value("--timeout")) cli::parseSeconds("--timeout", *timeout);
    if (auto shard = args.value("--shard")) cli::Distribution{shard};
    auto graph = parsePipeline(kGraph, fuzzing::registry(), "/fuzz/input.gratin");
    for (const std::string& set : args.values("--set")) {
        const auto eq = set.find('=');
        if (eq != std::string::npos) assign(*graph, set.substr(0, eq), set.substr(eq + 1));
    }
    std::vector<cli::Variation> variations;
    for (const std::string& vary : args.values("--vary"))
        variations.push_back(cli::parseVariation(vary));
    // The product alone past 4096: combinations() refuses past a million without building
    // them, and below builds up to a million lists, seconds under ASan for a valid sweep (a
    // "finding" that was the target's own cost).
    std::size_t product = 1;
    for (const cli::Variation& v : variations)
        product = v.values.empty() ? 0 : std::min<std::size_t>(product * v.values.size(), 1u << 30);
    if (product > 4096 && product <= 1000000) return;
    const auto choices = cli::combinations(variations);
    for (std::size_t i = 0; i < choices.size() && i < 64; ++i) {
        for (const std::string& set : cli::assignments(variations, choices[i])) {
            const auto eq = set.find('=');
            assign(*graph, set.substr(0, eq), set.substr(eq + 1));
        }
        cli::label(variations, choices[i]);
        cli::variantPath(args.value("--output").value_or("out.png"), variations, choices[i]);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> arguments;
    std::istringstream lines{std::string(fuzzing::text(data, size))};
    for (std::string line; std::getline(lines, line);) arguments.push_back(line);
    const cli::CommandSpec& spec = cli::renderCommandSpec();
    std::optional<cli::Arguments> parsed;
    try {
        parsed.emplace(arguments, spec.valueOptions, spec.flags);
    } catch (const std::invalid_argument&) {
        return 0;  // an unknown option or one without its value
    }
    try {
        useValues(*parsed);
    } catch (const Error&) {
    }
    return 0;
}
