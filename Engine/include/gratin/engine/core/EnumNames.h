#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace gratin {

/**
 * @brief The names of an enum's values, listed in the order of the values (0, 1, 2 ...): one
 *        table gives the text of a value, the value of a text, and the list of choices for an
 *        error message. Every enum written in files or shown to users names itself this way.
 */
template <class E, std::size_t N>
struct EnumNames {
    std::array<const char*, N> names;

    constexpr const char* operator()(E value) const {
        const auto i = static_cast<std::size_t>(value);
        return i < N ? names[i] : "?";
    }
    std::optional<E> parse(std::string_view text) const {
        for (std::size_t i = 0; i < N; ++i)
            if (text == names[i]) return static_cast<E>(i);
        return std::nullopt;
    }
    /** @brief "none, add, alpha". */
    std::string list() const {
        std::string out;
        for (const char* name : names) out += (out.empty() ? "" : ", ") + std::string(name);
        return out;
    }
};

/** @brief Makes the table of @p E from its names, in the order of its values. */
template <class E, class... Names>
constexpr EnumNames<E, sizeof...(Names)> enumNames(Names... names) {
    return {{names...}};
}

}  // namespace gratin
