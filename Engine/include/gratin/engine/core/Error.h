#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace gratin {

/**
 * @brief Where an expected failure happened: any subset of file and line, XML element,
 *        node and port, shader stage and line of the user's code.
 */
struct ErrorContext {
    std::string file;
    std::optional<int> line;
    std::string element;
    std::string node;
    std::string port;
    std::string stage;
    std::optional<int> shaderLine;
};

/**
 * @brief The exception thrown at API boundaries for expected failures (bad files, bad
 *        pipelines, shaders that do not compile). what() is the context followed by the message,
 *        e.g. "scene.gratin:12: <connection>: node 'blur': no input port 'img3'".
 */
class Error : public std::runtime_error {
public:
    explicit Error(std::string message, ErrorContext context = {});

    const std::string& message() const { return m_message; }
    const ErrorContext& context() const { return m_context; }

private:
    std::string m_message;
    ErrorContext m_context;
};

/**
 * @brief Misuse of the API by the calling code (an id that names no node, a setting declared
 *        twice): a bug to fix in the program, not a bad file or a bad edit to report to a user.
 */
class LogicError : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

/** @brief Formats a context as the prefix used by Error::what(); empty for an empty context. */
std::string formatContext(const ErrorContext& context);

}  // namespace gratin
