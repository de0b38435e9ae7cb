#pragma once

#include <string>
#include <vector>

namespace gratin::cli {

/** @brief One `--vary`: what it sets (NODE.PARAM or NODE:SETTING, as `--set`) and its values. */
struct Variation {
    std::string target;
    std::vector<std::string> values;
};

/**
 * @brief Parses `NODE.PARAM=A,B,C` (values as `--set` takes them; a vector's components are
 *        separated by spaces) or `NODE.PARAM=START:STOP:COUNT` (COUNT evenly spaced numbers, both
 *        ends included: `0:1:5` is 0, 0.25, 0.5, 0.75, 1).
 * @throws Error naming the option for a missing '=', an empty value or a bad range.
 */
Variation parseVariation(const std::string& text);

/**
 * @brief The Cartesian product of @p variations, each combination as the index of the value
 *        chosen in each variation, the first variation varying fastest (so that it runs along
 *        a sheet's rows, the second down its columns). One empty combination when there is no
 *        variation.
 * @throws Error when there would be more than a million combinations.
 */
std::vector<std::vector<std::size_t>> combinations(const std::vector<Variation>& variations);

/** @brief What a combination sets, as `--set` assignments ("rings.frequency=2"). */
std::vector<std::string> assignments(const std::vector<Variation>& variations,
                                     const std::vector<std::size_t>& choice);

/** @brief The label of a combination: "frequency=2  gain=0.5" (the parameter's or setting's
 *         name; the whole target where two variations share a name). */
std::string label(const std::vector<Variation>& variations, const std::vector<std::size_t>& choice,
                  const std::string& separator = "  ");

/** @brief @p path with the combination's values before its extension:
 *         "fig.png" → "fig-frequency-2-gain-0.5.png" (characters other than letters, digits,
 *         '.', '+' and '-' become '_'). @p path itself without variations. */
std::string variantPath(const std::string& path, const std::vector<Variation>& variations,
                        const std::vector<std::size_t>& choice);

}  // namespace gratin::cli
