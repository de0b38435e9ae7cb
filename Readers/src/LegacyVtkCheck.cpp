#include "LegacyVtkCheck.h"

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

/** Bytes of one value of a legacy type in a BINARY file. */
std::size_t binarySize(const std::string& type) {
    static const std::map<std::string, std::size_t> kSizes = {
        {"bit", 1},          {"unsigned_char", 1}, {"char", 1},          {"unsigned_short", 2},
        {"short", 2},        {"unsigned_int", 4},  {"int", 4},           {"unsigned_long", 8},
        {"long", 8},         {"float", 4},         {"double", 8},        {"vtkidtype", 8},
        {"vtktypeint64", 8}, {"vtktypeint32", 4},  {"vtktypeuint64", 8}, {"vtktypeuint32", 4}};
    std::string lower;
    for (char c : type) lower += char(std::tolower(static_cast<unsigned char>(c)));
    const auto it = kSizes.find(lower);
    return it == kSizes.end() ? 0 : it->second;
}

/** Walks the body: header lines as words, then their values as words (ASCII) or bytes. */
class Walker {
public:
    Walker(std::string path, std::vector<char> bytes)
        : m_path(std::move(path)), m_bytes(std::move(bytes)) {}

    [[noreturn]] void fail(const std::string& message) const {
        throw Error("corrupt legacy VTK file: " + message, ErrorContext{.file = m_path});
    }
    bool atEnd() {
        skipSpace();
        return m_at >= m_bytes.size();
    }
    /** The rest of the current line, as it is. */
    std::string text() {
        skipSpace();
        std::string text;
        while (m_at < m_bytes.size() && m_bytes[m_at] != '\n') text += m_bytes[m_at++];
        if (m_at < m_bytes.size()) ++m_at;  // the newline; binary data starts right after it
        return text;
    }
    /** The rest of the current line, as words (a section's header). */
    std::vector<std::string> line() {
        std::istringstream in(text());
        std::vector<std::string> words;
        for (std::string w; in >> w;) words.push_back(w);
        return words;
    }
    /** Skips @p count values of @p type, saying @p what ran short. */
    void values(std::uint64_t count, const std::string& type, bool binary,
                const std::string& what) {
        if (binary) {
            const std::size_t size = binarySize(type);
            if (size == 0) fail(what + ": unknown data type '" + type + "'");
            const std::uint64_t bytes = count * size;
            if (count != 0 && bytes / count != size) fail(what + ": too many values");
            if (m_bytes.size() - m_at < bytes)
                fail(what + " declares " + std::to_string(count) + " values (" +
                     std::to_string(bytes) + " bytes), " + std::to_string(m_bytes.size() - m_at) +
                     " bytes are left");
            m_at += std::size_t(bytes);
            return;
        }
        for (std::uint64_t i = 0; i < count; ++i) {
            skipSpace();
            const std::size_t start = m_at;
            while (m_at < m_bytes.size() &&
                   !std::isspace(static_cast<unsigned char>(m_bytes[m_at])))
                ++m_at;
            const std::string word(m_bytes.data() + start, m_at - start);
            char* end = nullptr;
            if (word.empty() ||
                (std::strtod(word.c_str(), &end), end != word.c_str() + word.size()))
                fail(what + " declares " + std::to_string(count) + " values, " + std::to_string(i) +
                     " found");
        }
    }

    /** Reads @p count integers of @p type (big-endian in BINARY files, as VTK writes them). */
    std::vector<std::int64_t> integers(std::uint64_t count, const std::string& type, bool binary,
                                       const std::string& what) {
        const std::size_t start = m_at;
        values(count, type, binary, what);  // checks that they are there
        std::vector<std::int64_t> out;
        out.reserve(std::size_t(count));
        if (binary) {
            const std::size_t size = binarySize(type);
            for (std::uint64_t i = 0; i < count; ++i) {
                std::uint64_t v = 0;
                for (std::size_t b = 0; b < size; ++b)
                    v = (v << 8) | std::uint8_t(m_bytes[start + std::size_t(i) * size + b]);
                if (size < 8 && (v >> (8 * size - 1)) & 1) v |= ~std::uint64_t(0) << (8 * size);
                out.push_back(std::int64_t(v));
            }
        } else {
            std::istringstream words(std::string(m_bytes.data() + start, m_at - start));
            for (long long v; words >> v;) out.push_back(v);
            if (out.size() != count) fail(what + ": values that are not integers");
        }
        return out;
    }

private:
    void skipSpace() {
        while (m_at < m_bytes.size() && std::isspace(static_cast<unsigned char>(m_bytes[m_at])))
            ++m_at;
    }

    std::string m_path;
    std::vector<char> m_bytes;
    std::size_t m_at = 0;
};

std::uint64_t number(const Walker& w, const std::vector<std::string>& words, std::size_t i) {
    if (i >= words.size()) w.fail("'" + words[0] + "' lacks its counts");
    std::size_t used = 0;
    unsigned long long n = 0;
    try {
        n = std::stoull(words[i], &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != words[i].size() || words[i][0] == '-')
        w.fail("'" + words[0] + "': '" + words[i] + "' is not a count");
    // Far above any real file, and low enough that count x components x 8 cannot overflow.
    if (n > (1ull << 36)) w.fail("'" + words[0] + "': the count " + words[i] + " is too large");
    return n;
}

/** The data type word @p i of a section's header: VTK reads the next word wherever it is, so a
 *  type missing from its line would be read from the values (binary ones too; found by
 *  fuzzing). */
const std::string& dataType(const Walker& w, const std::vector<std::string>& words, std::size_t i) {
    if (i >= words.size()) w.fail("'" + words[0] + "' lacks its data type");
    return words[i];
}

/** @p word in upper case: VTK reads keywords in any case. */
std::string upper(std::string word) {
    for (char& c : word) c = char(std::toupper(static_cast<unsigned char>(c)));
    return word;
}

/** The section keyword @p word stands for, as VTK reads it: any case, and any word that starts
 *  with the keyword ("FIELDPOINTS" is a FIELD to vtkPolyDataReader; found by fuzzing). */
std::string keyword(const std::string& word) {
    static const char* const kKeywords[] = {"TEXTURE_COORDINATES",
                                            "TRIANGLE_STRIPS",
                                            "COLOR_SCALARS",
                                            "LOOKUP_TABLE",
                                            "POINT_DATA",
                                            "CELL_DATA",
                                            "POLYGONS",
                                            "VERTICES",
                                            "METADATA",
                                            "SCALARS",
                                            "VECTORS",
                                            "NORMALS",
                                            "TENSORS",
                                            "POINTS",
                                            "LINES",
                                            "FIELD"};
    const std::string up = upper(word);
    for (const char* k : kKeywords)
        if (up.rfind(k, 0) == 0) return k;
    return up;
}

}  // namespace

void checkLegacyVtk(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    Walker w(path, std::move(bytes));
    // The version decides how cells are laid out, as VTK reads it: the line as a C string, and
    // 0 when no "major.minor" follows (a 5.1 layout under an unreadable version crashed VTK).
    const std::string first = w.text();
    const std::string prefix = "# vtk DataFile Version";
    if (first.rfind(prefix, 0) != 0) w.fail("no '# vtk DataFile Version' line");
    int major = 0, minor = 0;
    if (std::sscanf(first.c_str() + prefix.size(), "%d.%d", &major, &minor) != 2) major = 0;
    const bool offsetsLayout = major >= 5;
    w.line();  // the title
    const std::vector<std::string> mode = w.line();
    if (mode.empty() || (upper(mode[0]) != "ASCII" && upper(mode[0]) != "BINARY"))
        w.fail("the third line is not ASCII or BINARY");
    const bool binary = upper(mode[0]) == "BINARY";
    // VTK takes any word starting with "dataset" and "polydata" for them ("DATASET(": found
    // by fuzzing). Other datasets are not meshes: vtkPolyDataReader refuses them itself.
    const std::vector<std::string> dataset = w.line();
    if (dataset.size() < 2 || upper(dataset[0]).rfind("DATASET", 0) != 0)
        w.fail("the fourth line is not 'DATASET POLYDATA'");
    if (upper(dataset[1]).rfind("POLYDATA", 0) != 0) return;
    std::uint64_t attributeCount = 0;  // tuples of the current POINT_DATA / CELL_DATA
    std::int64_t points = 0;
    auto times = [&](std::uint64_t a, std::uint64_t b, const std::string& what) {
        std::uint64_t product = 0;
        if (__builtin_mul_overflow(a, b, &product)) w.fail(what + ": too many values");
        return product;
    };
    auto checkIds = [&](const std::vector<std::int64_t>& ids, std::size_t from, std::size_t to,
                        const std::string& what) {
        for (std::size_t i = from; i < to; ++i)
            if (ids[i] < 0 || ids[i] >= points)
                w.fail(what + " names point " + std::to_string(ids[i]) + " of " +
                       std::to_string(points));
    };
    while (!w.atEnd()) {
        const std::vector<std::string> header = w.line();
        if (header.empty()) continue;
        const std::string key = keyword(header[0]);
        if (key == "POINTS") {
            points = std::int64_t(number(w, header, 1));
            w.values(number(w, header, 1) * 3, dataType(w, header, 2), binary, "POINTS");
        } else if (key == "VERTICES" || key == "LINES" || key == "POLYGONS" ||
                   key == "TRIANGLE_STRIPS") {
            const std::uint64_t first = number(w, header, 1), second = number(w, header, 2);
            if (offsetsLayout) {  // from 5.1 on: offsets, then connectivity
                std::vector<std::int64_t> parts[2];
                for (int part = 0; part < 2; ++part) {
                    const std::string name = part == 0 ? "OFFSETS" : "CONNECTIVITY";
                    const std::vector<std::string> array = w.line();
                    if (array.size() < 2 || array[0] != name)
                        w.fail(key + ": " + name + " expected");
                    parts[part] =
                        w.integers(part == 0 ? first : second, array[1], binary, key + " " + name);
                }
                const auto& offsets = parts[0];
                for (std::size_t i = 0; i < offsets.size(); ++i)
                    if ((i == 0 && offsets[i] != 0) || (i > 0 && offsets[i] < offsets[i - 1]) ||
                        offsets[i] > std::int64_t(second))
                        w.fail(key + " OFFSETS do not rise from 0 to " + std::to_string(second));
                if (!offsets.empty() && offsets.back() != std::int64_t(second))
                    w.fail(key + " OFFSETS end at " + std::to_string(offsets.back()) + ", not " +
                           std::to_string(second));
                checkIds(parts[1], 0, parts[1].size(), key);
            } else {  // before 5.1: for each cell, its point count and its points, as ints
                const std::vector<std::int64_t> cells = w.integers(second, "int", binary, key);
                // VTK imports every int of the size: walk them all, as exactly `first` cells.
                std::size_t at = 0;
                std::uint64_t cell = 0;
                for (; at < cells.size(); ++cell) {
                    const std::int64_t n = cells[at];
                    if (n < 0 || at + 1 + std::size_t(n) > cells.size())
                        w.fail(key + ": cell " + std::to_string(cell) + " claims " +
                               std::to_string(n) + " points, past the declared size");
                    checkIds(cells, at + 1, at + 1 + std::size_t(n), key);
                    at += 1 + std::size_t(n);
                }
                if (cell != first)
                    w.fail(key + " declares " + std::to_string(first) + " cells, its values hold " +
                           std::to_string(cell));
            }
        } else if (key == "POINT_DATA" || key == "CELL_DATA") {
            attributeCount = number(w, header, 1);
        } else if (key == "SCALARS") {
            const std::uint64_t components = header.size() > 3 ? number(w, header, 3) : 1;
            const std::vector<std::string> table = w.line();
            if (table.empty() || table[0] != "LOOKUP_TABLE") w.fail("SCALARS without LOOKUP_TABLE");
            w.values(times(attributeCount, components, "SCALARS"), dataType(w, header, 2), binary,
                     "SCALARS " + (header.size() > 1 ? header[1] : std::string()));
        } else if (key == "LOOKUP_TABLE") {
            w.values(number(w, header, 2) * 4, binary ? "unsigned_char" : "float", binary,
                     "LOOKUP_TABLE");
        } else if (key == "COLOR_SCALARS") {
            w.values(times(attributeCount, number(w, header, 2), key),
                     binary ? "unsigned_char" : "float", binary, "COLOR_SCALARS");
        } else if (key == "VECTORS" || key == "NORMALS") {
            w.values(attributeCount * 3, dataType(w, header, 2), binary, key);
        } else if (key == "TENSORS") {
            w.values(attributeCount * 9, dataType(w, header, 2), binary, key);
        } else if (key == "TEXTURE_COORDINATES") {
            w.values(times(attributeCount, number(w, header, 2), key), dataType(w, header, 3),
                     binary, key);
        } else if (key == "FIELD") {
            const std::uint64_t arrays = number(w, header, 2);
            for (std::uint64_t i = 0; i < arrays; ++i) {
                const std::vector<std::string> array = w.line();
                if (array.size() < 4)
                    w.fail("FIELD array " + std::to_string(i) + " lacks its counts");
                w.values(times(number(w, array, 1), number(w, array, 2), "FIELD"), array[3], binary,
                         "FIELD array '" + array[0] + "'");
            }
        } else if (key == "METADATA") {
            // INFORMATION blocks, up to a blank line: VTK's own, not checked.
            while (!w.atEnd()) {
                const std::vector<std::string> meta = w.line();
                if (meta.empty() || keyword(meta[0]) == "POINT_DATA" ||
                    keyword(meta[0]) == "CELL_DATA")
                    break;
            }
            return;
        } else {
            return;  // a section this check does not know: left to VTK
        }
    }
}

}  // namespace gratin::readers
