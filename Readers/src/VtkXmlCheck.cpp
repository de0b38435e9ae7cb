#include "VtkXmlCheck.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

/** The value of attribute @p name in the start tag @p tag, if it is there. */
std::optional<std::string> attribute(std::string_view tag, const std::string& name) {
    for (std::size_t at = tag.find(name + "="); at != std::string_view::npos;
         at = tag.find(name + "=", at + 1)) {
        if (at > 0 && !std::isspace(static_cast<unsigned char>(tag[at - 1]))) continue;
        const std::size_t open = at + name.size() + 1;
        if (open >= tag.size() || (tag[open] != '"' && tag[open] != '\'')) return std::nullopt;
        const std::size_t close = tag.find(tag[open], open + 1);
        if (close == std::string_view::npos) return std::nullopt;
        return std::string(tag.substr(open + 1, close - open - 1));
    }
    return std::nullopt;
}

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
}

/** Where an array's data is: raw bytes, or base64 text that stops at '<' (VTK's encoding
 *  starts again at each part, so a part is decoded from where the previous one ended). */
class DataStream {
public:
    DataStream(std::string_view data, bool base64) : m_data(data), m_base64(base64) {}

    /** The next @p count bytes, or nullopt when fewer are left. */
    std::optional<std::string> read(std::size_t count) {
        if (!m_base64) {
            if (m_data.size() - m_at < count) return std::nullopt;
            const std::string out(m_data.substr(m_at, count));
            m_at += count;
            return out;
        }
        std::string out;
        unsigned bits = 0;
        int held = 0;
        while (out.size() < count && m_at < m_data.size() && m_data[m_at] != '<') {
            const char c = m_data[m_at++];
            const int v = base64Value(c);
            if (v < 0) continue;  // white space, '=' padding
            bits = (bits << 6) | unsigned(v);
            held += 6;
            if (held >= 8) {
                held -= 8;
                out.push_back(char((bits >> held) & 0xff));
            }
        }
        // A part ends on a whole group of 4 characters: skip its padding.
        while (m_at < m_data.size() && (m_data[m_at] == '=')) ++m_at;
        if (out.size() < count) return std::nullopt;
        return out;
    }

    /** The bytes left, decoded (an upper bound for base64: its characters × 3 / 4). */
    std::uint64_t left() const {
        if (!m_base64) return m_data.size() - m_at;
        const std::size_t end = std::min(m_data.find('<', m_at), m_data.size());
        return std::uint64_t(end - m_at) * 3 / 4;
    }

private:
    std::string_view m_data;
    bool m_base64;
    std::size_t m_at = 0;
};

}  // namespace

void checkVtkXml(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return;  // VTK says it cannot open it
    const std::string file{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t fileTag = file.find("<VTKFile");
    if (fileTag == std::string::npos) return;  // VTK says it is not a VTK XML file
    const std::string_view header =
        std::string_view(file).substr(fileTag, file.find('>', fileTag) - fileTag);
    if (!attribute(header, "compressor")) return;  // only compressed arrays have block headers
    const std::size_t word = attribute(header, "header_type") == "UInt64" ? 8 : 4;
    const bool bigEndian = attribute(header, "byte_order") == "BigEndian";
    auto value = [&](const std::string& bytes, std::size_t index) {
        std::uint64_t v = 0;
        for (std::size_t k = 0; k < word; ++k) {
            const std::size_t at = index * word + (bigEndian ? k : word - 1 - k);
            v = (v << 8) | static_cast<unsigned char>(bytes[at]);
        }
        return v;
    };
    // The appended section: its data start after the '_' that follows the tag.
    std::string_view appended;
    bool appendedBase64 = false;
    if (const std::size_t tag = file.find("<AppendedData"); tag != std::string::npos) {
        const std::size_t tagEnd = file.find('>', tag);
        const std::size_t mark = file.find('_', tagEnd);
        if (tagEnd != std::string::npos && mark != std::string::npos) {
            appendedBase64 =
                attribute(std::string_view(file).substr(tag, tagEnd - tag), "encoding") != "raw";
            appended = std::string_view(file).substr(mark + 1);
        }
    }
    for (std::size_t tag = file.find("<DataArray"); tag != std::string::npos;
         tag = file.find("<DataArray", tag + 1)) {
        const std::size_t tagEnd = file.find('>', tag);
        if (tagEnd == std::string::npos) return;  // VTK's XML parser says where
        const std::string_view element = std::string_view(file).substr(tag, tagEnd - tag);
        const std::optional<std::string> format = attribute(element, "format");
        std::optional<DataStream> data;
        if (format == "binary") {
            data.emplace(std::string_view(file).substr(tagEnd + 1), true);
        } else if (format == "appended") {
            std::uint64_t offset = 0;
            try {
                offset = std::stoull(attribute(element, "offset").value_or("0"));
            } catch (const std::exception&) {
                continue;  // VTK reports it
            }
            if (offset > appended.size()) offset = appended.size();
            data.emplace(appended.substr(offset), appendedBase64);
        } else {
            continue;  // ASCII
        }
        const int line =
            int(std::count(file.begin(), file.begin() + std::ptrdiff_t(tag), '\n')) + 1;
        const std::string name = attribute(element, "Name").value_or("(unnamed)");
        auto bad = [&](const std::string& what) {
            throw Error("DataArray '" + name + "': " + what,
                        ErrorContext{.file = path, .line = line});
        };
        const std::optional<std::string> start = data->read(3 * word);
        if (!start) bad("its compressed data ends inside its header");
        const std::uint64_t blocks = value(*start, 0);
        if (blocks > data->left() / word)
            bad("its header declares " + std::to_string(blocks) + " compressed blocks, but " +
                std::to_string(data->left()) + " bytes follow");
        const std::optional<std::string> sizes = data->read(std::size_t(blocks) * word);
        if (!sizes) bad("its compressed data ends inside its block sizes");
        std::uint64_t compressed = 0;
        for (std::size_t b = 0; b < blocks; ++b)
            if (__builtin_add_overflow(compressed, value(*sizes, b), &compressed))
                bad("its block sizes add up past 2^64");
        if (compressed > data->left())
            bad("its blocks declare " + std::to_string(compressed) + " compressed bytes, but " +
                std::to_string(data->left()) + " follow");
    }
}

}  // namespace gratin::readers
