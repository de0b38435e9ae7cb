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

    /** @brief The text of VTK's last message since construction (without VTK's file, line and
     *         object prefix); "" when VTK said nothing. */
    std::string text() const;

private:
    struct Impl;
    Impl* m_impl;
};

}  // namespace gratin::readers
