#include "Sweep.h"

#include <cctype>
#include <filesystem>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin::cli {
namespace {

/** The parameter's or setting's own name: after the last '.' or ':' of the target. */
std::string shortName(const std::string& target) {
    const auto at = target.find_last_of(".:");
    return at == std::string::npos ? target : target.substr(at + 1);
}

std::vector<std::string> names(const std::vector<Variation>& variations) {
    std::vector<std::string> out;
    for (const Variation& v : variations) out.push_back(shortName(v.target));
    for (std::size_t i = 0; i < out.size(); ++i)
        for (std::size_t j = 0; j < out.size(); ++j)
            if (i != j && shortName(variations[i].target) == shortName(variations[j].target))
                out[i] = variations[i].target;
    return out;
}

std::string fileSafe(const std::string& text) {
    std::string out = text;
    for (char& c : out)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '+' && c != '-')
            c = '_';
    return out;
}

}  // namespace

Variation parseVariation(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw Error("--vary expects NODE.PARAM=A,B,C or NODE.PARAM=START:STOP:COUNT, got '" + text +
                    "'");
    Variation v{text.substr(0, eq), {}};
    const std::string values = text.substr(eq + 1);
    const std::vector<std::string> range = split(values, ':');
    double start = 0, stop = 0;
    int count = 0;
    if (range.size() == 3 && values.find(',') == std::string::npos &&
        parseDouble(range[0].c_str(), start) && parseDouble(range[1].c_str(), stop)) {
        if (!parseInt(range[2].c_str(), count) || count < 1 || count > 10000)
            throw Error("--vary " + text + ": a range's COUNT is a whole number from 1 to 10000");
        for (int i = 0; i < count; ++i)
            v.values.push_back(
                formatDouble(count == 1 ? start : start + (stop - start) * i / (count - 1)));
        return v;
    }
    for (const std::string& value : split(values, ',')) {
        if (value.empty()) throw Error("--vary " + text + ": an empty value");
        v.values.push_back(value);
    }
    return v;
}

std::vector<std::vector<std::size_t>> combinations(const std::vector<Variation>& variations) {
    std::vector<std::vector<std::size_t>> all{std::vector<std::size_t>(variations.size(), 0)};
    if (variations.empty()) return all;
    // Each combination is a render: a product past a million is a mistake, not a batch (and
    // would take the memory of its list first: found by fuzzing).
    constexpr std::size_t kMaxCombinations = 1000000;
    std::size_t total = 1;
    std::string product;
    for (const Variation& v : variations) {
        product += (product.empty() ? "" : " x ") + std::to_string(v.values.size());
        if (v.values.size() > kMaxCombinations / total)
            throw Error("--vary: " + product + "... combinations, more than " +
                        std::to_string(kMaxCombinations) + ": fewer values, or several sweeps");
        total *= v.values.size();
    }
    all.clear();
    for (std::size_t n = 0; n < total; ++n) {
        std::vector<std::size_t> choice;
        std::size_t rest = n;
        for (const Variation& v : variations) {
            choice.push_back(rest % v.values.size());
            rest /= v.values.size();
        }
        all.push_back(std::move(choice));
    }
    return all;
}

std::vector<std::string> assignments(const std::vector<Variation>& variations,
                                     const std::vector<std::size_t>& choice) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < variations.size(); ++i)
        out.push_back(variations[i].target + "=" + variations[i].values[choice[i]]);
    return out;
}

std::string label(const std::vector<Variation>& variations, const std::vector<std::size_t>& choice,
                  const std::string& separator) {
    const std::vector<std::string> shown = names(variations);
    std::string out;
    for (std::size_t i = 0; i < variations.size(); ++i)
        out += (i ? separator : "") + shown[i] + "=" + variations[i].values[choice[i]];
    return out;
}

std::string variantPath(const std::string& path, const std::vector<Variation>& variations,
                        const std::vector<std::size_t>& choice) {
    if (variations.empty()) return path;
    const std::vector<std::string> shown = names(variations);
    std::string suffix;
    for (std::size_t i = 0; i < variations.size(); ++i)
        suffix += "-" + fileSafe(shown[i]) + "-" + fileSafe(variations[i].values[choice[i]]);
    const std::filesystem::path p(path);
    return (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
}

}  // namespace gratin::cli
