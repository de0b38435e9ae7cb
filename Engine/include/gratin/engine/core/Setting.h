#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gratin/engine/core/EnumNames.h"
#include "gratin/engine/core/Size.h"

namespace gratin {

/** @brief What a node setting holds; each type has one text form (files, CLI, undo). */
enum class SettingType {
    File,     ///< a path, relative to the pipeline's folder unless absolute
    Integer,  ///< a whole number in [minimum, maximum]
    Enum,     ///< one of a list of item names
    Flag,     ///< "true" or "false"
    Text,     ///< free text
    Size      ///< "WxH", each side between 1 and kMaxTextureSize
};
inline constexpr auto kSettingTypeNames =
    enumNames<SettingType>("file", "integer", "enum", "flag", "text", "size");
inline const char* toString(SettingType type) {
    return kSettingTypeNames(type);
}

/** @brief What a file setting names, for the file picker and the catalogue. */
enum class FileKind { Any, Image, Mesh, Volume, Terrain };
inline constexpr auto kFileKindNames =
    enumNames<FileKind>("any", "image", "mesh", "volume", "terrain");
inline const char* toString(FileKind kind) {
    return kFileKindNames(kind);
}

/** @brief Whether the node reads the file or writes it (open or save dialog). */
enum class FileMode { Read, Write };

/**
 * @brief A declared node setting: what is not a GLSL uniform but changes what a node does (its
 *        file, a resolution, an order). The declaration says the type, the range or the choices,
 *        and the file kind with the extensions its readers accept; it is bound to the node's own
 *        getter and setter. Pipeline files, `gratin info`, `gratin render --set`, the catalogue
 *        and the workbench's settings editor all work from the declaration, so a node kind with
 *        settings needs no code in any of them.
 *
 * Every setting reads and writes one text form (Setting::text, Setting::setText), checked here
 * against the declaration before the node's setter sees it.
 */
class Setting {
public:
    static Setting file(std::string name, FileKind kind, std::vector<std::string> extensions,
                        FileMode mode = FileMode::Read);
    static Setting integer(std::string name, int minimum, int maximum);
    static Setting enumeration(std::string name, std::vector<std::string> items);
    static Setting flag(std::string name);
    static Setting text(std::string name);
    static Setting size(std::string name);

    Setting& setLabel(std::string label);
    Setting& setHelp(std::string help);
    /** @brief A setting that pipeline files must write out (a loader's file: "" is allowed and
     *         means "not chosen yet"); others take their default when the file omits them. */
    Setting& setRequired(bool required = true);
    /** @brief A setting that pipeline files write only when it is not at its default: one every
     *         node of a kind has (an output precision) stays out of simple nodes' files. */
    Setting& setOmittedAtDefault(bool omitted = true);

    /** @name Binding to the node's state (done once, by the node that declares the setting)
     *  @{ */
    Setting& bindText(std::function<std::string()> get,
                      std::function<void(const std::string&)> set);
    Setting& bindInteger(std::function<int()> get, std::function<void(int)> set);
    Setting& bindFlag(std::function<bool()> get, std::function<void(bool)> set);
    Setting& bindSize(std::function<gratin::Size()> get, std::function<void(gratin::Size)> set);
    /** @} */

    const std::string& name() const { return m_name; }
    const std::string& label() const { return m_label.empty() ? m_name : m_label; }
    const std::string& help() const { return m_help; }
    SettingType type() const { return m_type; }
    bool required() const { return m_required; }
    bool omittedAtDefault() const { return m_omittedAtDefault; }
    FileKind fileKind() const { return m_fileKind; }
    FileMode fileMode() const { return m_fileMode; }
    /** @brief Lower-case extensions without the dot ("exr", "png"); empty for any file. */
    const std::vector<std::string>& extensions() const { return m_extensions; }
    int minimum() const { return m_min; }
    int maximum() const { return m_max; }
    const std::vector<std::string>& items() const { return m_items; }
    /** @brief The value a new node has (taken when the node declared the setting). */
    const std::string& defaultText() const { return m_default; }

    /** @brief The current value in its text form. */
    std::string text() const;
    /** @brief @p text in canonical form ("007" is "7", "1" is "true").
     *  @throws Error naming the setting and what it expects when @p text does not fit. */
    std::string normalize(const std::string& text) const;
    /** @brief Checks @p text, then hands it to the node's setter (which may refuse it too). */
    void setText(const std::string& text) const;
    /** @brief One line saying what values are accepted ("an integer from 1 to 4096"). */
    std::string expects() const;

private:
    friend class SettingSet;
    Setting(std::string name, SettingType type);

    std::string m_name;
    std::string m_label;
    std::string m_help;
    SettingType m_type;
    bool m_required = false;
    bool m_omittedAtDefault = false;
    FileKind m_fileKind = FileKind::Any;
    FileMode m_fileMode = FileMode::Read;
    std::vector<std::string> m_extensions;
    int m_min = 0;
    int m_max = 0;
    std::vector<std::string> m_items;
    std::string m_default;
    std::function<std::string()> m_get;
    std::function<void(const std::string&)> m_set;
};

/** @brief A node's declared settings, in declaration order (the order files write them in), those
 *         omitted at their default last. */
class SettingSet {
public:
    /** @brief Adds a bound setting and records its current value as the default.
     *  @throws Error when the name is taken or the setting is not bound. */
    void declare(Setting setting);
    const Setting* find(const std::string& name) const;
    /** @throws Error listing the settings there are when there is no @p name. */
    const Setting& at(const std::string& name) const;
    bool empty() const { return m_settings.empty(); }
    std::size_t size() const { return m_settings.size(); }
    std::vector<Setting>::const_iterator begin() const { return m_settings.begin(); }
    std::vector<Setting>::const_iterator end() const { return m_settings.end(); }

private:
    std::vector<Setting> m_settings;
};

}  // namespace gratin
