#include "ObjCheck.h"

#include <array>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {

void checkObj(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    // Counts so far of v, vt and vn: an index names one defined before it (OBJ's rule; VTK
    // reads every vertex first, so the totals are what it can index).
    std::array<std::int64_t, 3> defined{0, 0, 0};
    std::string line;
    std::vector<std::pair<int, std::string>> faces;  // checked once every vertex is counted
    for (int number = 1; std::getline(in, line); ++number) {
        std::istringstream words(line);
        std::string key;
        words >> key;
        if (key == "v")
            ++defined[0];
        else if (key == "vt")
            ++defined[1];
        else if (key == "vn")
            ++defined[2];
        else if (key == "f" || key == "l" || key == "p")
            faces.emplace_back(number, line);
    }
    static const char* kinds[] = {"vertex", "texture coordinate", "normal"};
    for (const auto& [number, text] : faces) {
        std::istringstream words(text);
        std::string item;
        words >> item;  // the keyword
        while (words >> item) {
            // "v", "v/vt", "v//vn" or "v/vt/vn"
            std::size_t start = 0;
            for (int kind = 0; kind < 3 && start <= item.size(); ++kind) {
                const std::size_t slash = item.find('/', start);
                const std::string field = item.substr(
                    start, slash == std::string::npos ? std::string::npos : slash - start);
                start = slash == std::string::npos ? item.size() + 1 : slash + 1;
                if (field.empty()) continue;
                long long index = 0;
                std::size_t used = 0;
                try {
                    index = std::stoll(field, &used);
                } catch (const std::exception&) {
                    used = 0;
                }
                if (used != field.size())
                    throw Error("'" + field + "' is not an index",
                                ErrorContext{.file = path, .line = number});
                const std::int64_t count = defined[std::size_t(kind)];
                if (index == 0 || index > count || -index > count)
                    throw Error(std::string("an index names ") + kinds[kind] + " " + field +
                                    " of " + std::to_string(count),
                                ErrorContext{.file = path, .line = number});
            }
        }
    }
}

}  // namespace gratin::readers
