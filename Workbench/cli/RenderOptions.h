#pragma once

#include <string>

#include "CommandLine.h"

namespace gratin::cli {

/** @brief `gratin render`'s help text, options and flags. */
const CommandSpec& renderCommandSpec();

/** @brief A range of frames, both ends included. */
struct FrameRange {
    int first;
    int last;
};

/** @throws Error naming @p option when @p text is not a whole integer. */
int parseInteger(const std::string& option, const std::string& text);
/** @brief "A-B" with A <= B (A may be negative: "-10-20"); a single "N" is the range N-N.
 *  @throws Error naming --frames for anything else. */
FrameRange parseFrames(const std::string& text);
/** @throws Error naming @p option when @p text is not a number of seconds above 0. */
double parseSeconds(const std::string& option, const std::string& text);

}  // namespace gratin::cli
