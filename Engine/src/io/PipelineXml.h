#pragma once

// The XML dialect shared by pipeline files and node files: reading with file/line errors,
// writing in canonical form. Internal to the engine.
#include <pugixml.hpp>
#include <sstream>
#include <string>

#include "LineIndex.h"
#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Graph.h"
#include "gratin/engine/core/NodeRegistry.h"

namespace gratin {

/** Everything a reader needs to say where a problem is. */
class XmlReader {
public:
    XmlReader(const std::string& text, std::string fileName)
        : m_lines(text), m_file(std::move(fileName)) {}

    [[noreturn]] void fail(const pugi::xml_node& at, const std::string& message,
                           const std::string& nodeName = "") const {
        throw Error(message, ErrorContext{.file = m_file.empty() ? "<pipeline>" : m_file,
                                          .line = m_lines.lineOf(at),
                                          .element = at.name(),
                                          .node = nodeName});
    }

    const char* required(const pugi::xml_node& at, const char* attribute,
                         const std::string& nodeName = "") const {
        pugi::xml_attribute a = at.attribute(attribute);
        if (!a) fail(at, std::string("missing attribute '") + attribute + "'", nodeName);
        return a.value();
    }

    int requiredInt(const pugi::xml_node& at, const char* attribute,
                    const std::string& nodeName = "") const {
        int value = 0;
        const char* text = required(at, attribute, nodeName);
        if (!parseInt(text, value))
            fail(
                at,
                std::string("attribute '") + attribute + "' must be an integer, got '" + text + "'",
                nodeName);
        return value;
    }

    float optionalFloat(const pugi::xml_node& at, const char* attribute, float fallback,
                        const std::string& nodeName = "") const {
        pugi::xml_attribute a = at.attribute(attribute);
        if (!a) return fallback;
        float value = 0.f;
        if (!parseFloat(a.value(), value))
            fail(at,
                 std::string("attribute '") + attribute + "' must be a number, got '" + a.value() +
                     "'",
                 nodeName);
        return value;
    }

    double requiredDouble(const pugi::xml_node& at, const char* attribute,
                          const std::string& nodeName = "") const {
        double value = 0.0;
        const char* text = required(at, attribute, nodeName);
        if (!parseDouble(text, value))
            fail(at,
                 std::string("attribute '") + attribute + "' must be a number, got '" + text + "'",
                 nodeName);
        return value;
    }

    double optionalDouble(const pugi::xml_node& at, const char* attribute, double fallback,
                          const std::string& nodeName = "") const {
        return at.attribute(attribute) ? requiredDouble(at, attribute, nodeName) : fallback;
    }

    /** Parses "dt dv" into a Bézier handle. */
    Handle optionalHandle(const pugi::xml_node& at, const char* attribute,
                          const std::string& nodeName) const {
        pugi::xml_attribute a = at.attribute(attribute);
        if (!a) return {};
        std::istringstream in(a.value());
        std::string dt, dv, extra;
        Handle h;
        if (!(in >> dt >> dv) || (in >> extra) || !parseDouble(dt.c_str(), h.dt) ||
            !parseDouble(dv.c_str(), h.dv))
            fail(at,
                 std::string("attribute '") + attribute + "' must be two numbers 'dt dv', got '" +
                     a.value() + "'",
                 nodeName);
        return h;
    }

private:
    LineIndex m_lines;
    std::string m_file;
};

/** @brief A document holding the XML declaration and a root element named @p root. */
pugi::xml_node startDocument(pugi::xml_document& doc, const char* root);
/** @brief The canonical text of @p doc (two-space indents, UTF-8). */
std::string documentText(const pugi::xml_document& doc);
/**
 * @brief Parses @p text into @p doc and returns its root element, checking that it is named
 *        @p root with a `format` between 1 and @p newestFormat.
 * @throws Error naming @p fileName and the line: malformed XML, another root, another format.
 */
pugi::xml_node openDocument(pugi::xml_document& doc, const std::string& text,
                            const std::string& fileName, const char* root, const char* what,
                            int newestFormat);

/** @brief Reads position, size, settings and parameters of element @p e into node @p n. */
void readNodeContents(const XmlReader& r, const pugi::xml_node& e, Node& n,
                      const NodeRegistry& registry, const std::string& baseDirectory);

/** @brief Reads the <node> and <connection> children of @p parent into @p graph. With
 *         @p skipTimeline, a <timeline> child is left to the caller. */
void readGraphElements(const XmlReader& r, const pugi::xml_node& parent,
                       const NodeRegistry& registry, Graph& graph, bool skipTimeline = false);

/** @brief Appends the <node> element of @p n to @p parent. */
void writeNodeElement(const Node& n, pugi::xml_node& parent);
/** @brief Appends every node, then every connection, of @p graph to @p parent. */
void writeGraphElements(const Graph& graph, pugi::xml_node& parent);

}  // namespace gratin
