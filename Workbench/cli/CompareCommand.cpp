#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "CommandLine.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/ImageCompare.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::cli {
namespace {

const char* kHelp =
    "usage: gratin compare A B [--threshold T] [--max M] [--mean E]\n"
    "                          [--max-outliers N [--outlier-threshold D]] [--mask FILE]\n"
    "                          [--diff FILE] [--diff-scale S]\n"
    "\n"
    "Compares two images (EXR or PNG) of the same size and prints the RMSE over all RGBA\n"
    "components, the worst channel's RMSE, the largest absolute difference with its pixel, the\n"
    "PSNR (peak 1.0), how many pixels differ by more than D in some channel, and each channel's\n"
    "RMSE, mean and largest absolute difference.\n"
    "\n"
    "options:\n"
    "  --threshold T          largest RMSE of any one channel that passes (default 0.001)\n"
    "  --max M                also fail when some component differs by more than M\n"
    "  --mean E               also fail when a channel's mean absolute difference is above E\n"
    "  --mask FILE            compare only where FILE's red channel is not black (same size);\n"
    "                         a mask that leaves no pixel fails\n"
    "  --max-outliers N       also fail when more than N pixels differ by more than D (a small\n"
    "                         block far off, which an RMSE averages away); default: no limit\n"
    "  --outlier-threshold D  what an outlier differs by (default 0.25)\n"
    "  --diff FILE            write |A - B| * S as an image (EXR or PNG)\n"
    "  --diff-scale S         scale of the difference image (default 1)\n"
    "\n"
    "Exit status: 0 pass, 1 fail (a channel's RMSE above T, a difference above M, a mean\n"
    "above E, too many outliers, or sizes differ), 2 error (unreadable file...).\n";

double parseNumber(const std::string& option, const std::string& text) {
    double value = 0.0;
    auto r = std::from_chars(text.data(), text.data() + text.size(), value);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(value) ||
        value < 0)
        throw Error(option + " expects a non-negative number, got '" + text + "'");
    return value;
}

std::optional<double> optionalNumber(const Arguments& args, const std::string& option) {
    if (auto text = args.value(option)) return parseNumber(option, *text);
    return std::nullopt;
}

}  // namespace

int runCompare(const std::vector<std::string>& rawArgs) {
    const CommandSpec spec{"compare",
                           kHelp,
                           {"--threshold", "--max-outliers", "--outlier-threshold", "--diff",
                            "--diff-scale", "--max", "--mean", "--mask"},
                           {},
                           2,
                           "two image files"};
    return runCommand(spec, rawArgs, [](const Arguments& args) {
        const double threshold =
            parseNumber("--threshold", args.value("--threshold").value_or("0.001"));
        const double scale = parseNumber("--diff-scale", args.value("--diff-scale").value_or("1"));
        const double outlierThreshold =
            parseNumber("--outlier-threshold", args.value("--outlier-threshold").value_or("0.25"));
        const std::optional<double> maxOutliers = optionalNumber(args, "--max-outliers");
        const std::optional<double> maxDifference = optionalNumber(args, "--max");
        const std::optional<double> maxMean = optionalNumber(args, "--mean");
        const Image a = readImage(args.positionals()[0]);
        const Image b = readImage(args.positionals()[1]);
        std::optional<Image> mask;
        if (auto file = args.value("--mask")) {
            mask = readImage(*file);
            if (mask->width != a.width || mask->height != a.height)
                throw Error("--mask " + *file + " is " + std::to_string(mask->width) + "x" +
                            std::to_string(mask->height) + ", the images " +
                            std::to_string(a.width) + "x" + std::to_string(a.height));
        }
        if (a.width != b.width || a.height != b.height) {
            std::cout << "FAIL: sizes differ: " << a.width << "x" << a.height << " vs " << b.width
                      << "x" << b.height << "\n";
            return kFailure;
        }
        const ImageDifference d = compareImages(a, b, outlierThreshold, mask ? &*mask : nullptr);
        static const char* channels = "RGBA";
        char line[256];
        std::snprintf(line, sizeof line,
                      "RMSE %.6g  max |A-B| %.6g at pixel (%d, %d) channel %c  PSNR %s dB\n",
                      d.rmse, d.maxAbs, d.maxX, d.maxY, channels[d.maxChannel],
                      std::isinf(d.psnr) ? "inf" : std::to_string(d.psnr).c_str());
        std::cout << line;
        const int worst = int(std::max_element(d.channelRmse.begin(), d.channelRmse.end()) -
                              d.channelRmse.begin());
        std::snprintf(line, sizeof line,
                      "worst channel %c RMSE %.6g  %d pixels off by more than %g\n",
                      channels[worst], d.worstChannelRmse(), d.outliers, outlierThreshold);
        std::cout << line;
        for (int c = 0; c < 4; ++c) {
            std::snprintf(line, sizeof line, "channel %c  RMSE %.6g  mean %.6g  max %.6g\n",
                          channels[c], d.channelRmse[std::size_t(c)], d.channelMean[std::size_t(c)],
                          d.channelMax[std::size_t(c)]);
            std::cout << line;
        }
        if (mask) std::cout << d.pixels << " pixels compared (the mask's)\n";
        if (auto diff = args.value("--diff"))
            writeImage(*diff, differenceImage(a, b, float(scale)));
        bool pass = true;
        if (mask && d.pixels == 0) {
            std::cout << "FAIL (the mask leaves no pixel to compare)\n";
            pass = false;
        }
        if (d.worstChannelRmse() > threshold) {
            std::cout << "FAIL (channel " << channels[worst] << " RMSE > " << threshold << ")\n";
            pass = false;
        }
        if (maxDifference && d.maxAbs > *maxDifference) {
            std::cout << "FAIL (a difference of " << d.maxAbs << " > " << *maxDifference << ")\n";
            pass = false;
        }
        const double worstMean = *std::max_element(d.channelMean.begin(), d.channelMean.end());
        if (maxMean && worstMean > *maxMean) {
            std::cout << "FAIL (a channel's mean difference " << worstMean << " > " << *maxMean
                      << ")\n";
            pass = false;
        }
        if (maxOutliers && d.outliers > *maxOutliers) {
            std::cout << "FAIL (" << d.outliers << " outlier pixels > " << *maxOutliers << ")\n";
            pass = false;
        }
        if (!pass) return kFailure;
        std::cout << "PASS (every channel's RMSE <= " << threshold
                  << (maxDifference ? ", differences <= " + formatDouble(*maxDifference) : "")
                  << (maxMean ? ", means <= " + formatDouble(*maxMean) : "")
                  << (maxOutliers ? ", outliers <= " + std::to_string(int(*maxOutliers)) : "")
                  << ")\n";
        return kSuccess;
    });
}

}  // namespace gratin::cli
