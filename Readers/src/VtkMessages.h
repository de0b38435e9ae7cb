#pragma once

#include <string>

namespace gratin::readers {

/**
 * @brief While alive, VTK's error and warning messages are collected instead of printed, so a
 *        reader's complaint can become part of an Error and not noise on the terminal.
 */
class VtkMessages {
public:
    VtkMessages();
    ~VtkMessages();
    VtkMessages(const VtkMessages&) = delete;
    VtkMessages& operator=(const VtkMessages&) = delete;

    /** @brief What VTK said since construction, first line first; "" when nothing. */
    std::string text() const;

private:
    struct Impl;
    Impl* m_impl;
};

}  // namespace gratin::readers
