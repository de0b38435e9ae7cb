#include "VolumeHeaderCheck.h"

#include <zlib.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"

namespace gratin::readers {
namespace {

namespace fs = std::filesystem;

/** Fails naming @p path and, when positive, the header's line @p line. */
[[noreturn]] void fail(const std::string& path, int line, const std::string& message) {
    throw Error(message, ErrorContext{.file = path,
                                      .line = line > 0 ? std::optional<int>(line) : std::nullopt});
}

std::string lowercase(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

std::string trimmed(std::string s) {
    const auto first = s.find_first_not_of(" \t\r");
    const auto last = s.find_last_not_of(" \t\r");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

/** The product of the whole numbers of @p text ("48 62 42"); 0 when one is not positive. */
std::uint64_t product(const std::string& text, int& count) {
    std::istringstream in(text);
    std::uint64_t total = 1;
    long long n = 0;
    count = 0;
    while (in >> n) {
        if (n <= 0 || n > (1LL << 31)) return 0;
        total *= std::uint64_t(n);
        ++count;
    }
    if (!in.eof()) return 0;
    return total;
}

std::uint64_t fileSize(const fs::path& path) {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    return ec ? 0 : std::uint64_t(size);
}

std::vector<char> readBytes(const fs::path& path, std::uint64_t offset, std::uint64_t count) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(offset));
    std::vector<char> bytes(count);
    in.read(bytes.data(), std::streamsize(count));
    bytes.resize(std::size_t(in.gcount()));
    return bytes;
}

/** How many bytes @p data inflates to (zlib, or gzip when @p gzip); also how many input bytes
 *  the stream used and whether it ended. */
struct Inflated {
    std::uint64_t bytes = 0;
    std::uint64_t used = 0;
    bool ended = false;
    bool corrupt = false;
};
Inflated inflateCount(const std::vector<char>& data, bool gzip, std::uint64_t limit) {
    Inflated result;
    z_stream z{};
    if (inflateInit2(&z, gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK) {
        result.corrupt = true;
        return result;
    }
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data()));
    z.avail_in = uInt(data.size());
    std::vector<Bytef> out(1 << 16);
    for (;;) {
        z.next_out = out.data();
        z.avail_out = uInt(out.size());
        const int status = inflate(&z, Z_NO_FLUSH);
        result.bytes += out.size() - z.avail_out;
        if (status == Z_STREAM_END) {
            result.ended = true;
            break;
        }
        if (status != Z_OK || result.bytes > limit) {
            result.corrupt = status != Z_OK && status != Z_BUF_ERROR;
            break;
        }
        if (z.avail_in == 0 && z.avail_out != 0) break;  // input ran out
    }
    result.used = data.size() - z.avail_in;
    inflateEnd(&z);
    return result;
}

std::string sizeText(std::uint64_t bytes) {
    return std::to_string(bytes) + " bytes";
}

}  // namespace

void checkMetaImage(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the volume file");
    static const std::map<std::string, int> kElementSizes = {
        {"MET_CHAR", 1},  {"MET_UCHAR", 1},  {"MET_SHORT", 2},     {"MET_USHORT", 2},
        {"MET_INT", 4},   {"MET_UINT", 4},   {"MET_LONG", 4},      {"MET_ULONG", 4},
        {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}, {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}};
    std::map<std::string, std::pair<std::string, int>> fields;  // value and line
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        const auto equals = line.find('=');
        if (equals == std::string::npos) {
            if (trimmed(line).empty()) continue;
            fail(path, number, "not a MetaImage header line (no '='): " + trimmed(line));
        }
        const std::string key = trimmed(line.substr(0, equals));
        fields[key] = {trimmed(line.substr(equals + 1)), number};
        if (key == "ElementDataFile") break;  // the header's last field: the data may follow
        if (number > 1000) fail(path, number, "not a MetaImage header (no ElementDataFile)");
    }
    const std::uint64_t headerEnd = in.good() ? std::uint64_t(in.tellg()) : fileSize(path);
    auto field = [&](const std::string& key) -> const std::pair<std::string, int>* {
        const auto it = fields.find(key);
        return it == fields.end() ? nullptr : &it->second;
    };
    const auto* dims = field("DimSize");
    const auto* type = field("ElementType");
    const auto* file = field("ElementDataFile");
    if (!dims) fail(path, number, "the MetaImage header has no DimSize");
    if (!type) fail(path, number, "the MetaImage header has no ElementType");
    if (!file) fail(path, number, "the MetaImage header has no ElementDataFile");
    int axes = 0;
    const std::uint64_t voxels = product(dims->first, axes);
    if (voxels == 0 || axes < 1 || axes > 3)
        fail(path, dims->second, "DimSize '" + dims->first + "' is not 1 to 3 positive sizes");
    if (!kElementSizes.count(type->first))
        fail(path, type->second, "unsupported ElementType '" + type->first + "'");
    std::uint64_t channels = 1;
    if (const auto* c = field("ElementNumberOfChannels")) {
        int n = 0;
        channels = product(c->first, n);
        if (n != 1 || channels < 1 || channels > 4)
            fail(path, c->second,
                 "ElementNumberOfChannels '" + c->first + "': a volume has 1 to 4 components");
    }
    const std::uint64_t expected = voxels * channels * std::uint64_t(kElementSizes.at(type->first));
    const std::string described = "DimSize " + dims->first + " of " + type->first +
                                  (channels > 1 ? " x" + std::to_string(channels) : "");
    // The data: after the header (LOCAL), or in one file beside it. Lists and patterns of slice
    // files are left to VTK.
    fs::path data;
    std::uint64_t offset = 0;
    if (file->first == "LOCAL") {
        data = path;
        offset = headerEnd;
    } else if (file->first.find(' ') != std::string::npos || file->first == "LIST" ||
               file->first.find('%') != std::string::npos) {
        return;
    } else {
        data = fs::path(path).parent_path() / file->first;
        std::error_code ec;
        if (!fs::is_regular_file(data, ec))
            fail(path, file->second,
                 "ElementDataFile '" + file->first + "' not found (looked for " + data.string() +
                     ")");
    }
    if (const auto* h = field("HeaderSize")) {
        long long skip = 0;
        std::istringstream(h->first) >> skip;
        if (skip > 0) offset += std::uint64_t(skip);
        if (skip == -1) offset = fileSize(data) >= expected ? fileSize(data) - expected : 0;
    }
    const std::uint64_t available = fileSize(data) > offset ? fileSize(data) - offset : 0;
    const auto* compressed = field("CompressedData");
    const bool isCompressed =
        compressed && (compressed->first == "True" || compressed->first == "true");
    if (!isCompressed) {
        if (available < expected)
            fail(data.string(), 0,
                 "truncated volume data: " + described + " needs " + sizeText(expected) + ", " +
                     sizeText(available) + " found");
        return;
    }
    std::uint64_t declared = available;
    int declaredLine = compressed->second;
    if (const auto* size = field("CompressedDataSize")) {
        int n = 0;
        declared = product(size->first, n);
        declaredLine = size->second;
        if (n != 1 || declared == 0)
            fail(path, size->second, "CompressedDataSize '" + size->first + "' is not a size");
        if (declared > available)
            fail(path, size->second,
                 "CompressedDataSize " + size->first + " is larger than the " +
                     sizeText(available) + " of compressed data in " + data.filename().string());
    }
    const Inflated inflated = inflateCount(readBytes(data, offset, declared), false, expected);
    if (inflated.corrupt)
        fail(data.string(), 0, "corrupt compressed volume data (zlib cannot inflate it)");
    if (!inflated.ended || inflated.bytes != expected)
        fail(path, declaredLine,
             "the compressed data inflates to " + (inflated.ended ? "" : std::string("at least ")) +
                 sizeText(inflated.bytes) + ", " + described + " needs " + sizeText(expected) +
                 (field("CompressedDataSize") ? " (is CompressedDataSize right?)" : ""));
    if (field("CompressedDataSize") && inflated.used != declared)
        fail(path, declaredLine,
             "CompressedDataSize " + std::to_string(declared) + " does not match the " +
                 sizeText(inflated.used) + " of the compressed stream");
}

void checkNrrd(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the volume file");
    std::string line;
    int number = 0;
    if (!std::getline(in, line) || line.rfind("NRRD", 0) != 0)
        fail(path, 1, "not a NRRD file (no 'NRRD000x' magic)");
    number = 1;
    std::map<std::string, std::pair<std::string, int>> fields;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) break;  // the data follows (attached header)
        if (line[0] == '#') continue;
        const auto colon = line.find(':');
        if (colon == std::string::npos) fail(path, number, "not a NRRD field line: " + line);
        std::string key = lowercase(trimmed(line.substr(0, colon)));
        std::string value = trimmed(line.substr(colon + 1));
        if (!value.empty() && value[0] == '=') continue;  // a key/value pair, not a field
        if (key == "datafile") key = "data file";
        fields[key] = {value, number};
        if (number > 1000) fail(path, number, "not a NRRD header (no blank line)");
    }
    const std::uint64_t headerEnd = in.good() ? std::uint64_t(in.tellg()) : fileSize(path);
    static const std::map<std::string, int> kTypeSizes = {{"signed char", 1},
                                                          {"int8", 1},
                                                          {"int8_t", 1},
                                                          {"uchar", 1},
                                                          {"unsigned char", 1},
                                                          {"uint8", 1},
                                                          {"uint8_t", 1},
                                                          {"short", 2},
                                                          {"short int", 2},
                                                          {"signed short", 2},
                                                          {"signed short int", 2},
                                                          {"int16", 2},
                                                          {"int16_t", 2},
                                                          {"ushort", 2},
                                                          {"unsigned short", 2},
                                                          {"unsigned short int", 2},
                                                          {"uint16", 2},
                                                          {"uint16_t", 2},
                                                          {"int", 4},
                                                          {"signed int", 4},
                                                          {"int32", 4},
                                                          {"int32_t", 4},
                                                          {"uint", 4},
                                                          {"unsigned int", 4},
                                                          {"uint32", 4},
                                                          {"uint32_t", 4},
                                                          {"float", 4},
                                                          {"double", 8}};
    auto field = [&](const std::string& key) -> const std::pair<std::string, int>* {
        const auto it = fields.find(key);
        return it == fields.end() ? nullptr : &it->second;
    };
    const auto* sizes = field("sizes");
    const auto* type = field("type");
    if (!sizes) fail(path, number, "the NRRD header has no 'sizes' field");
    if (!type) fail(path, number, "the NRRD header has no 'type' field");
    int axes = 0;
    const std::uint64_t elements = product(sizes->first, axes);
    if (elements == 0 || axes < 1 || axes > 4)
        fail(path, sizes->second, "sizes '" + sizes->first + "' are not 1 to 4 positive sizes");
    if (!kTypeSizes.count(lowercase(type->first)))
        fail(path, type->second, "unsupported NRRD type '" + type->first + "'");
    const std::uint64_t expected = elements * std::uint64_t(kTypeSizes.at(lowercase(type->first)));
    const std::string described = "sizes " + sizes->first + " of " + type->first;
    const auto* encodingField = field("encoding");
    const std::string encoding = encodingField ? lowercase(encodingField->first) : "raw";
    const bool gzip = encoding == "gzip" || encoding == "gz";
    if (encoding != "raw" && !gzip) return;  // ascii, hex, bzip2: left to VTK
    std::uint64_t skip = 0;
    if (const auto* s = field("byte skip")) {
        long long n = 0;
        std::istringstream(s->first) >> n;
        if (n == -1 && !gzip)
            skip = ~std::uint64_t(0);  // the data is the file's last bytes
        else if (n > 0)
            skip = std::uint64_t(n);
    }
    // The data files: the file itself (attached), one detached file, or a numbered list
    // ("quarter.%d 1 93 1"), each relative to the header's folder.
    const fs::path folder = fs::path(path).parent_path();
    std::vector<fs::path> files;
    std::uint64_t offset = 0;
    const auto* dataFile = field("data file");
    int dataLine = dataFile ? dataFile->second : 0;
    if (!dataFile) {
        files.push_back(path);
        offset = headerEnd;
    } else if (dataFile->first == "LIST") {
        return;  // file names follow the header: left to VTK
    } else if (dataFile->first.find('%') != std::string::npos) {
        std::istringstream words(dataFile->first);
        std::string format;
        long long first = 0, last = 0, step = 0;
        if (!(words >> format >> first >> last >> step) || step == 0 || (last - first) / step < 0 ||
            (last - first) / step > 100000)
            fail(path, dataLine,
                 "data file '" + dataFile->first + "' is not 'format min max step'");
        for (long long i = first; step > 0 ? i <= last : i >= last; i += step) {
            char name[4096];
            std::snprintf(name, sizeof name, format.c_str(), int(i));
            files.push_back(folder / name);
        }
    } else {
        files.push_back(folder / dataFile->first);
    }
    std::uint64_t available = 0;
    std::vector<char> compressed;
    for (const fs::path& file : files) {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
            fail(path, dataLine,
                 "data file '" + file.filename().string() + "' not found (looked for " +
                     file.string() + ")");
        const std::uint64_t size = fileSize(file);
        const std::uint64_t start = skip == ~std::uint64_t(0) ? 0 : offset + skip;
        if (gzip) {
            const std::vector<char> bytes = readBytes(file, start, size > start ? size - start : 0);
            compressed.insert(compressed.end(), bytes.begin(), bytes.end());
        } else {
            available += size > start ? size - start : 0;
        }
    }
    if (gzip) {
        const Inflated inflated = inflateCount(compressed, true, expected);
        if (inflated.corrupt)
            fail(path, encodingField->second, "corrupt gzip volume data (it cannot be inflated)");
        available = inflated.bytes;
    }
    if (available < expected)
        fail(path, sizes->second,
             "truncated volume data: " + described + " needs " + sizeText(expected) + ", " +
                 sizeText(available) + " found" +
                 (files.size() > 1 ? " in " + std::to_string(files.size()) + " files" : ""));
}

}  // namespace gratin::readers
