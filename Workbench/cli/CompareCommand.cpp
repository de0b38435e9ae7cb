#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "CommandLine.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/ImageCompare.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin compare A B [--threshold T] [--diff FILE] [--diff-scale S]\n"
    "\n"
    "Compares two images (EXR or PNG) of the same size over all RGBA components and prints the\n"
    "RMSE, the largest absolute difference with its pixel, and the PSNR (peak 1.0).\n"
    "\n"
    "options:\n"
    "  --threshold T   largest RMSE that passes (default 0.001)\n"
    "  --diff FILE     write |A - B| * S as an image (EXR or PNG)\n"
    "  --diff-scale S  scale of the difference image (default 1)\n"
    "\n"
    "Exit status: 0 pass, 1 fail (RMSE above T, or sizes differ), 2 error (unreadable file...).\n";

double parseNumber(const std::string& option, const std::string& text) {
    double value = 0.0;
    auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(value) ||
        value < 0)
        throw Error(option + " expects a non-negative number, got '" + text + "'");
    return value;
}

}  // namespace

int runCompare(const std::vector<std::string>& rawArgs) {
    const CommandSpec spec{"compare", kHelp, {"--threshold", "--diff", "--diff-scale"},
                           {},        2,     "two image files"};
    return runCommand(spec, rawArgs, [](const Arguments& args) {
        const double threshold =
            parseNumber("--threshold", args.value("--threshold").value_or("0.001"));
        const double scale = parseNumber("--diff-scale", args.value("--diff-scale").value_or("1"));
        const Image a = readImage(args.positionals()[0]);
        const Image b = readImage(args.positionals()[1]);
        if (a.width != b.width || a.height != b.height) {
            std::cout << "FAIL: sizes differ: " << a.width << "x" << a.height << " vs " << b.width
                      << "x" << b.height << "\n";
            return kFailure;
        }
        const ImageDifference d = compareImages(a, b);
        static const char* channels = "RGBA";
        char line[256];
        std::snprintf(line, sizeof line,
                      "RMSE %.6g  max |A-B| %.6g at pixel (%d, %d) channel %c  PSNR %s dB\n",
                      d.rmse, d.maxAbs, d.maxX, d.maxY, channels[d.maxChannel],
                      std::isinf(d.psnr) ? "inf" : std::to_string(d.psnr).c_str());
        std::cout << line;
        if (auto diff = args.value("--diff"))
            writeImage(*diff, differenceImage(a, b, float(scale)));
        if (d.rmse <= threshold) {
            std::cout << "PASS (RMSE <= " << threshold << ")\n";
            return kSuccess;
        }
        std::cout << "FAIL (RMSE > " << threshold << ")\n";
        return kFailure;
    });
}

}  // namespace gratin::cli
