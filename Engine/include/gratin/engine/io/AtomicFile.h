#pragma once

#include <functional>
#include <string>

namespace gratin {

/**
 * @brief Lets @p write fill a temporary file in the folder of @p path, then renames it over
 *        @p path: readers never see a half-written file, and a failure leaves the previous file
 *        untouched and no temporary behind. Errors (from @p write or the rename) throw Error.
 */
void writeAtomically(const std::string& path,
                     const std::function<void(const std::string& temporary)>& write);

/** @brief writeAtomically() of a text or binary string. */
void writeFileAtomically(const std::string& path, const std::string& contents);

}  // namespace gratin
