#include "ObjCheck.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

// vtkOBJReader (VTK 9.1) reads a line with fgets into a buffer of 256 KiB.
constexpr std::size_t kMaxLine = 1024 * 256;

enum Kind { kVertex, kTexture, kNormal };
const char* const kKinds[] = {"vertex", "texture coordinate", "normal"};

/** One index of a p, l or f line, as vtkOBJReader turns it into an array index. */
struct Reference {
    int line;
    Kind kind;
    int written;          // as sscanf read it
    std::int64_t before;  // how many of its kind the file defined before the line
    std::string text;     // what sscanf read it from
};

/** The file as fgets hands it to vtkOBJReader: lines with their '\n', cut at kMaxLine - 1. */
std::vector<std::string> linesOf(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream contents;
    contents << in.rdbuf();
    const std::string bytes = contents.str();
    std::vector<std::string> lines;
    for (std::size_t at = 0; at < bytes.size();) {
        std::size_t end = bytes.find('\n', at);
        end = end == std::string::npos ? bytes.size() : end + 1;
        end = std::min(end, at + kMaxLine - 1);
        lines.push_back(bytes.substr(at, end - at));
        at = end;
    }
    return lines;
}

bool space(char c) {
    return std::isspace(static_cast<unsigned char>(c)) != 0;
}

}  // namespace

/*
 * vtkOBJReader (VTK 9.1) reads each index of a p, l or f line with sscanf from where the word
 * starts to the end of the line, trying "%d/%d/%d", "%d//%d", "%d/%d" and "%d" in turn (l:
 * "%d/%d" and "%d"; p: "%d"), then skips to the next blank. %d skips blanks itself, so "3/ 4"
 * reads as vertex 3, texture coordinate 4 (and 4 again as the next vertex), and an index too
 * large for an int wraps. A negative index counts back from the vertices, texture coordinates
 * or normals read so far; a positive one is 1-based into all of them. VTK indexes its arrays
 * with the result unchecked (a texture coordinate the file lacks read from an empty vector:
 * SEGV, found by fuzzing). Every v, vt and vn line counts, parsed or not, as VTK counts them.
 * The same sscanf calls on the same lines here, so each index is what VTK will use.
 */
void checkObj(const std::string& path) {
    const std::vector<std::string> lines = linesOf(path);
    std::array<std::int64_t, 3> defined{0, 0, 0};
    std::vector<Reference> references;
    const auto context = [&](int line) { return ErrorContext{.file = path, .line = line}; };
    for (std::size_t l = 0; l < lines.size(); ++l) {
        int number = int(l) + 1;
        if (lines[l].find('\0') != std::string::npos)
            throw Error("a NUL byte in the line (not a text OBJ file)", context(number));
        if (lines[l].size() == kMaxLine - 1 && lines[l].back() != '\n')
            throw Error("the line is longer than " + std::to_string(kMaxLine - 2) +
                            " characters (VTK's OBJ reader refuses it)",
                        context(number));
        std::string buffer = lines[l];
        const char* line = buffer.c_str();
        std::size_t at = 0, end = buffer.size();
        while (at < end && space(line[at])) ++at;
        const std::size_t command = at;
        while (at < end && !space(line[at])) ++at;
        if (at < end) buffer[at++] = '\0';
        const std::string cmd(line + command);
        if (cmd == "v" || cmd == "vt" || cmd == "vn") {
            ++defined[cmd == "v" ? kVertex : cmd == "vt" ? kTexture : kNormal];
            continue;
        }
        if (cmd != "f" && cmd != "l" && cmd != "p") continue;
        while (at < end) {
            while (at < end && space(line[at])) ++at;
            if (at >= end) break;
            const char* word = line + at;
            int v = 0, t = 0, n = 0, used = 0;
            const auto add = [&](Kind kind, int index) {
                references.push_back({number, kind, index, defined[kind], std::string(word, used)});
            };
            if (cmd == "f" && std::sscanf(word, "%d/%d/%d%n", &v, &t, &n, &used) == 3) {
                add(kVertex, v);
                add(kTexture, t);
                add(kNormal, n);
            } else if (cmd == "f" && std::sscanf(word, "%d//%d%n", &v, &n, &used) == 2) {
                add(kVertex, v);
                add(kNormal, n);
            } else if (cmd != "p" && std::sscanf(word, "%d/%d%n", &v, &t, &used) == 2) {
                add(kVertex, v);
                if (cmd == "f") add(kTexture, t);  // an l line's is ignored
            } else if (std::sscanf(word, "%d%n", &v, &used) == 1) {
                add(kVertex, v);
            } else if (std::strcmp(word, "\\\n") == 0) {  // continued on the next line
                if (l + 1 >= lines.size())
                    throw Error("the line ends in '\\' but no line follows", context(number));
                buffer = lines[++l];
                number = int(l) + 1;
                if (buffer.find('\0') != std::string::npos)
                    throw Error("a NUL byte in the line (not a text OBJ file)", context(number));
                line = buffer.c_str();
                at = 0;
                end = buffer.size();
                continue;
            } else {
                std::size_t stop = at;
                while (stop < end && !space(line[stop])) ++stop;
                throw Error("'" + buffer.substr(at, stop - at) + "' is not an index",
                            context(number));
            }
            while (at < end && !space(line[at])) ++at;
        }
    }
    for (const Reference& r : references) {
        const std::int64_t count = r.written < 0 ? r.before : defined[r.kind];
        const std::int64_t index = r.written < 0 ? r.before + r.written : r.written - 1;
        if (index < 0 || index >= count)
            throw Error(std::string("an index names ") + kKinds[r.kind] + " " +
                            std::to_string(r.written) + " of " + std::to_string(count) +
                            (r.written < 0 ? " defined before it" : "") + " (read from '" + r.text +
                            "')",
                        context(r.line));
    }
}

}  // namespace gratin::readers
