#include "VolumeHeaderCheck.h"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {
namespace {

namespace fs = std::filesystem;

/** Fails naming @p path and, when positive, the header's line @p line. */
[[noreturn]] void fail(const std::string& path, int line, const std::string& message) {
    throw Error(message, ErrorContext{.file = path,
                                      .line = line > 0 ? std::optional<int>(line) : std::nullopt});
}

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t\r");
    const auto last = s.find_last_not_of(" \t\r");
    return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

std::vector<std::string> wordsOf(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> words;
    for (std::string word; in >> word;) words.push_back(word);
    return words;
}

std::string lowercase(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/** A header's fields: value and line, by key. */
struct Fields {
    struct Field {
        std::string value;
        int line = 0;
    };
    std::map<std::string, Field> byKey;
    const Field* find(const std::string& key) const {
        const auto it = byKey.find(key);
        return it == byKey.end() ? nullptr : &it->second;
    }
};

/** The whole numbers of @p text ("48 62 42"), each from 1 to INT_MAX (VTK keeps sizes in ints),
 *  and their product; nullopt when one is not such a number or the product overflows. */
std::optional<std::uint64_t> sizeProduct(const std::string& text, int& count) {
    std::istringstream in(text);
    std::uint64_t total = 1;
    std::string word;
    count = 0;
    while (in >> word) {
        std::size_t used = 0;
        long long n = 0;
        try {
            n = std::stoll(word, &used);
        } catch (const std::exception&) {
            return std::nullopt;
        }
        if (used != word.size() || n < 1 || n > INT_MAX) return std::nullopt;
        if (__builtin_mul_overflow(total, std::uint64_t(n), &total)) return std::nullopt;
        ++count;
    }
    return total;
}

/** @p a * @p b, failing with @p what when it overflows. */
std::uint64_t times(std::uint64_t a, std::uint64_t b, const std::string& path, int line,
                    const std::string& what) {
    std::uint64_t product = 0;
    if (__builtin_mul_overflow(a, b, &product)) fail(path, line, what + " is too large");
    return product;
}

std::uint64_t fileSize(const fs::path& path) {
    std::error_code ec;
    const auto size = fs::file_size(path, ec);
    return ec ? 0 : std::uint64_t(size);
}

/** What inflating a stretch of a file gave: the bytes out (counted up to a limit), the bytes
 *  in that the streams used, whether the last stream ended, and whether the data is corrupt. */
struct Inflated {
    std::uint64_t bytes = 0;
    std::uint64_t used = 0;
    bool ended = false;
    bool corrupt = false;
};

/**
 * Inflates @p length bytes of @p path from @p offset (zlib, or gzip when @p gzip, whose
 * members may follow each other), in chunks, stopping once more than @p limit bytes came out.
 */
Inflated inflateFile(const fs::path& path, std::uint64_t offset, std::uint64_t length, bool gzip,
                     std::uint64_t limit) {
    Inflated result;
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(offset));
    z_stream z{};
    if (inflateInit2(&z, gzip ? 16 + MAX_WBITS : MAX_WBITS) != Z_OK) {
        result.corrupt = true;
        return result;
    }
    std::vector<char> input(1 << 20);
    std::vector<Bytef> output(1 << 16);
    std::uint64_t left = length;
    bool streamOpen = true;
    while (result.bytes <= limit) {
        if (z.avail_in == 0) {
            if (left == 0 || !in) break;
            in.read(input.data(), std::streamsize(std::min<std::uint64_t>(input.size(), left)));
            const auto got = std::uint64_t(in.gcount());
            if (got == 0) break;
            left -= got;
            z.next_in = reinterpret_cast<Bytef*>(input.data());
            z.avail_in = uInt(got);
        }
        if (!streamOpen) {  // another gzip member follows the one that ended
            if (!gzip) break;
            inflateReset(&z);
            streamOpen = true;
            result.ended = false;
        }
        const uInt before = z.avail_in;
        z.next_out = output.data();
        z.avail_out = uInt(output.size());
        const int status = inflate(&z, Z_NO_FLUSH);
        result.bytes += output.size() - z.avail_out;
        result.used += before - z.avail_in;
        if (status == Z_STREAM_END) {
            result.ended = true;
            streamOpen = false;
        } else if (status != Z_OK && status != Z_BUF_ERROR) {
            result.corrupt = true;
            break;
        }
    }
    inflateEnd(&z);
    return result;
}

std::string sizeText(std::uint64_t bytes) {
    return std::to_string(bytes) + " bytes";
}

/**
 * The files of a NRRD slice pattern "format min max step": @p format holds literal text and
 * exactly one integer conversion (%d, %i or %u, with an optional zero-padded width; %% for a
 * percent sign); min, max and step are ints with step > 0, as vtkNrrdReader reads them.
 * Anything else is an error: the format must never reach a printf unchecked.
 */
std::vector<std::string> patternFiles(const std::string& value, const std::string& path, int line) {
    auto bad = [&](const std::string& why) -> std::vector<std::string> {
        fail(path, line, "data file '" + value + "': " + why);
    };
    std::istringstream words(value);
    std::string format;
    long long first = 0, last = 0, step = 0;
    if (!(words >> format >> first >> last >> step))
        return bad("a numbered list is 'format min max step'");
    if (first < INT_MIN || first > INT_MAX || last < INT_MIN || last > INT_MAX || step > INT_MAX)
        return bad("min, max and step must be ints");
    if (step <= 0) return bad("the step must be positive");
    if ((last - first) / step > 100000) return bad("more than 100000 files");
    std::string before, after;
    int width = 0;
    bool zero = false, found = false;
    for (std::size_t i = 0; i < format.size(); ++i) {
        if (format[i] != '%') {
            (found ? after : before) += format[i];
            continue;
        }
        if (i + 1 < format.size() && format[i + 1] == '%') {
            (found ? after : before) += '%';
            ++i;
            continue;
        }
        if (found) return bad("the name has more than one number conversion");
        std::size_t j = i + 1;
        zero = j < format.size() && format[j] == '0';
        // The width is counted up to 1000 at most (found by fuzzing: '%1111111111d' made
        // the count overflow an int).
        while (j < format.size() && std::isdigit(static_cast<unsigned char>(format[j])))
            width = std::min(width * 10 + (format[j++] - '0'), 1000);
        if (j >= format.size() || (format[j] != 'd' && format[j] != 'i' && format[j] != 'u'))
            return bad("the only conversion allowed is %d (with an optional width, %03d)");
        if (width > 32) return bad("the number's width is more than 32 characters");
        found = true;
        i = j;
    }
    if (!found) return bad("the name has no %d for the number");
    std::vector<std::string> files;
    for (long long n = first; n <= last; n += step) {
        std::string digits = std::to_string(n < 0 ? -n : n);
        if (int(digits.size()) < width)
            digits.insert(0, std::size_t(width) - digits.size(), zero ? '0' : ' ');
        files.push_back(before + (n < 0 ? "-" : "") + digits + after);
    }
    return files;
}

/** A MetaImage HeaderSize: the bytes to skip in a data file (0 for none, -1, or not a size). */
std::uint64_t headerSkip(const Fields& fields) {
    long long skip = 0;
    if (const auto* h = fields.find("HeaderSize")) std::istringstream(h->value) >> skip;
    return skip > 0 ? std::uint64_t(skip) : 0;
}

/**
 * The slice files of a MetaImage "ElementDataFile = LIST [n]D", one name a line after the
 * header (@p in is there, past line @p line), read as MetaIO reads them: the files are of n
 * dimensions (the word after LIST; 0, none or more than the axes: one less than the axes), as
 * many as the sizes of the other axes make. MetaIO reads before its buffer on an empty name
 * (found by fuzzing) and on a negative n, reads a name in 1023 characters at most, and leaves
 * the slices of missing or short files unread. @p skip: the bytes before the data in each
 * file; nullopt for compressed files, whose sizes are left to MetaIO.
 */
void checkMetaImageList(const std::string& path, std::istream& in, int line,
                        const Fields::Field& file, const Fields::Field& dims, int axes,
                        std::uint64_t voxelBytes, std::optional<std::uint64_t> skip) {
    const std::string value = file.value.substr(0, file.value.find('\0'));  // MetaIO's C string
    const std::vector<std::string> words = wordsOf(value);
    // MetaIO casts the word's double to an int: out of an int's range that is undefined (found
    // by fuzzing: 6.2e14), and in practice INT_MIN, before its buffer.
    const double word = words.size() > 1 ? std::atof(words[1].c_str()) : 0;
    if (!(word > double(INT_MIN) - 1 && word < double(INT_MAX) + 1))
        fail(path, file.line,
             "ElementDataFile '" + value + "': files of " + words[1] + " dimensions for DimSize " +
                 dims.value + " (0 to " + std::to_string(axes - 1) + ")");
    int fileAxes = int(word);
    if (fileAxes == 0 || fileAxes > axes) fileAxes = axes - 1;
    if (fileAxes < 0 || fileAxes == axes)
        fail(path, file.line,
             "ElementDataFile '" + value + "': files of " + std::to_string(fileAxes) +
                 " dimensions for DimSize " + dims.value + " (0 to " + std::to_string(axes - 1) +
                 ")");
    std::vector<std::uint64_t> sizes;
    for (const std::string& word : wordsOf(dims.value)) sizes.push_back(std::stoull(word));
    std::uint64_t count = 1, sliceBytes = voxelBytes;
    for (int axis = 0; axis < axes; ++axis)
        (axis < fileAxes ? sliceBytes : count) *= sizes[std::size_t(axis)];
    const fs::path folder = fs::path(path).parent_path();
    std::uint64_t listed = 0;
    for (std::string name; listed < count && std::getline(in, name);) {
        if (in.eof()) break;  // MetaIO reads no name from a last line without its end
        ++line;
        if (name.size() >= 1023)
            fail(path, line, "a slice file name of 1023 characters or more (MetaIO's limit)");
        name = name.substr(0, name.find('\0'));
        // MetaIO strips white space and unprintable characters from the end, never the first.
        while (name.size() > 1 && (std::isspace(static_cast<unsigned char>(name.back())) ||
                                   !std::isprint(static_cast<unsigned char>(name.back()))))
            name.pop_back();
        if (name.empty())
            fail(path, line, "an empty line in the LIST of slice files (MetaIO reads past it)");
        const fs::path slice = fs::path(name).is_absolute() ? fs::path(name) : folder / name;
        std::error_code ec;
        if (!fs::is_regular_file(slice, ec))
            fail(path, line,
                 "slice file '" + name + "' not found (looked for " + slice.string() + ")");
        if (skip && *skip + sliceBytes > fileSize(slice))  // compressed: left to MetaIO
            fail(slice.string(), 0,
                 "truncated slice file: DimSize " + dims.value + " needs " +
                     sizeText(*skip + sliceBytes) + " a file, " + sizeText(fileSize(slice)) +
                     " found");
        ++listed;
    }
    if (listed < count)
        fail(path, file.line,
             "ElementDataFile LIST names " + std::to_string(listed) + " slice files, DimSize " +
                 dims.value + " needs " + std::to_string(count));
}

}  // namespace

void checkMetaImage(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the volume file");
    static const std::map<std::string, int> kElementSizes = {
        {"MET_CHAR", 1},  {"MET_UCHAR", 1},  {"MET_SHORT", 2},     {"MET_USHORT", 2},
        {"MET_INT", 4},   {"MET_UINT", 4},   {"MET_LONG", 4},      {"MET_ULONG", 4},
        {"MET_FLOAT", 4}, {"MET_DOUBLE", 8}, {"MET_LONG_LONG", 8}, {"MET_ULONG_LONG", 8}};
    Fields fields;
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
        ++number;
        // MetaIO ends a field's name at '=' or ':', whichever comes first.
        const auto equals = line.find_first_of("=:");
        if (equals == std::string::npos) {
            if (trimmed(line).empty()) continue;
            fail(path, number, "not a MetaImage header line (no '='): " + trimmed(line));
        }
        // MetaIO copies the name of a field it does not know into 255 bytes (found by fuzzing).
        const std::size_t nameStart = line.find_first_not_of(" \t\r");
        if (equals - std::min(nameStart, equals) > 254)
            fail(path, number,
                 "a MetaImage field name of " + std::to_string(equals - nameStart) +
                     " bytes (at most 254)");
        const std::string key = trimmed(line.substr(0, equals));
        fields.byKey[key] = {trimmed(line.substr(equals + 1)), number};
        if (key == "ElementDataFile") break;  // the header's last field: the data may follow
        if (number > 1000) fail(path, number, "not a MetaImage header (no ElementDataFile)");
    }
    const std::uint64_t headerEnd = in.good() ? std::uint64_t(in.tellg()) : fileSize(path);
    const auto* dims = fields.find("DimSize");
    const auto* type = fields.find("ElementType");
    const auto* file = fields.find("ElementDataFile");
    if (!dims) fail(path, number, "the MetaImage header has no DimSize");
    if (!type) fail(path, number, "the MetaImage header has no ElementType");
    if (!file) fail(path, number, "the MetaImage header has no ElementDataFile");
    int axes = 0;
    const std::optional<std::uint64_t> voxels = sizeProduct(dims->value, axes);
    if (!voxels || axes < 1 || axes > 3)
        fail(path, dims->line,
             "DimSize '" + dims->value + "' is not 1 to 3 sizes from 1 to " +
                 std::to_string(INT_MAX) + " (or their product is too large)");
    if (const auto* n = fields.find("NDims"); n && n->value != std::to_string(axes))
        fail(path, n->line,
             "NDims = " + n->value + " but DimSize has " + std::to_string(axes) + " sizes");
    if (!kElementSizes.count(type->value))
        fail(path, type->line, "unsupported ElementType '" + type->value + "'");
    std::uint64_t channels = 1;
    if (const auto* c = fields.find("ElementNumberOfChannels")) {
        int n = 0;
        const auto count = sizeProduct(c->value, n);
        if (!count || n != 1 || *count > 4)
            fail(path, c->line,
                 "ElementNumberOfChannels '" + c->value + "': a volume has 1 to 4 components");
        channels = *count;
    }
    const std::uint64_t expected =
        times(*voxels * channels, std::uint64_t(kElementSizes.at(type->value)), path, dims->line,
              "the volume of DimSize " + dims->value);
    const std::string described = "DimSize " + dims->value + " of " + type->value +
                                  (channels > 1 ? " x" + std::to_string(channels) : "");
    const auto* compressedField = fields.find("CompressedData");
    // MetaIO's rule: a value starting with T, t or 1 is true.
    const bool compressed = compressedField && !compressedField->value.empty() &&
                            (compressedField->value[0] == 'T' || compressedField->value[0] == 't' ||
                             compressedField->value[0] == '1');
    const auto* compressedSize = fields.find("CompressedDataSize");
    // The data: after the header (LOCAL), or in one file beside it. Lists and patterns of slice
    // files are left to VTK.
    fs::path data;
    std::uint64_t offset = 0;
    const bool local = lowercase(file->value) == "local";  // MetaIO takes LOCAL, Local, local
    if (local) {
        data = path;
        offset = headerEnd;
        // MetaIO cannot find the end of inline compressed data without its size.
        if (compressed && !compressedSize)
            fail(path, compressedField->line,
                 "inline compressed data (ElementDataFile = LOCAL) needs a CompressedDataSize");
    } else if (file->value.rfind("LIST", 0) == 0) {
        checkMetaImageList(path, in, number, *file, *dims, axes,
                           std::uint64_t(kElementSizes.at(type->value)) * channels,
                           compressed ? std::nullopt : std::optional(headerSkip(fields)));
        return;
    } else if (const std::vector<std::string> words = wordsOf(file->value);
               file->value.find('%') != std::string::npos && words.size() <= 4) {
        // MetaIO leaks its stream on each data file it cannot open (found by fuzzing): the
        // pattern's files must be there; their sizes are left to VTK. MetaIO's form is
        // "format [min [max [step]]]", min 1 and max the last size by default, at most one
        // file a slice; with three words its step is 0, and it divides by it.
        if (words.size() == 3)
            fail(path, file->line,
                 "ElementDataFile '" + file->value +
                     "': a numbered list needs its step after min and max");
        std::istringstream sizes(dims->value);
        std::string slices;
        while (sizes >> slices) {
        }
        const std::string pattern = words[0] + " " + (words.size() > 1 ? words[1] : "1") + " " +
                                    (words.size() > 2 ? words[2] : slices) + " " +
                                    (words.size() > 3 ? words[3] : "1");
        std::vector<std::string> names = patternFiles(pattern, path, file->line);
        if (names.size() > std::stoull(slices)) names.resize(std::stoull(slices));
        for (const std::string& name : names)
            if (std::error_code ec; !fs::is_regular_file(fs::path(path).parent_path() / name, ec))
                fail(path, file->line, "ElementDataFile '" + name + "' not found");
        return;
    } else {
        data = fs::path(path).parent_path() / file->value;
        std::error_code ec;
        if (!fs::is_regular_file(data, ec))
            fail(path, file->line,
                 "ElementDataFile '" + file->value + "' not found (looked for " + data.string() +
                     ")");
    }
    if (const auto* h = fields.find("HeaderSize"); h && !local) {
        long long skip = 0;
        std::istringstream(h->value) >> skip;
        if (skip > 0) offset += std::uint64_t(skip);
        if (skip == -1 && !compressed)  // the data is the file's last bytes
            offset = fileSize(data) >= expected ? fileSize(data) - expected : 0;
    }
    const std::uint64_t available = fileSize(data) > offset ? fileSize(data) - offset : 0;
    if (!compressed) {
        if (available < expected)
            fail(data.string(), 0,
                 "truncated volume data: " + described + " needs " + sizeText(expected) + ", " +
                     sizeText(available) + " found");
        return;
    }
    std::uint64_t declared = available;
    int declaredLine = compressedField->line;
    if (compressedSize) {
        int n = 0;
        const auto size = sizeProduct(compressedSize->value, n);
        declaredLine = compressedSize->line;
        if (!size || n != 1)
            fail(path, declaredLine,
                 "CompressedDataSize '" + compressedSize->value + "' is not a size");
        declared = *size;
        if (declared > available)
            fail(path, declaredLine,
                 "CompressedDataSize " + compressedSize->value + " is larger than the " +
                     sizeText(available) + " of compressed data in " + data.filename().string());
    }
    const Inflated inflated = inflateFile(data, offset, declared, false, expected);
    if (inflated.corrupt)
        fail(data.string(), 0, "corrupt compressed volume data (zlib cannot inflate it)");
    if (!inflated.ended || inflated.bytes != expected)
        fail(path, declaredLine,
             "the compressed data inflates to " + (inflated.ended ? "" : std::string("at least ")) +
                 sizeText(inflated.bytes) + ", " + described + " needs " + sizeText(expected) +
                 (compressedSize ? " (is CompressedDataSize right?)" : ""));
    if (compressedSize && inflated.used != declared)
        fail(path, declaredLine,
             "CompressedDataSize " + std::to_string(declared) + " does not match the " +
                 sizeText(inflated.used) + " of the compressed stream");
}

void checkNrrd(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, 0, "cannot open the volume file");
    std::string line;
    if (!std::getline(in, line) || line.rfind("NRRD", 0) != 0 ||
        line.find('\0') != std::string::npos)
        fail(path, 1, "not a NRRD file (no 'NRRD000x' magic)");
    int number = 1;
    Fields fields;
    // What VTK's reader makes of the axes, field by field (found by fuzzing: a header whose
    // 'sizes' VTK read otherwise left it reading a volume of no axes, SEGV): it reads as many
    // sizes as the dimension it holds on the 'sizes' line ('dimension', 'space dimension',
    // or 3 for 'space', whichever came last above it), and takes a first spacing of 0 (or a
    // first space direction of none) for an axis of components.
    int vtkDimension = 0;
    int dimensionLine = 0;
    int sizesDimension = 0;
    std::optional<double> firstSpacing;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) break;  // the data follows (attached header)
        // A header is text: VTK's reader looks for its end in a C string, and loops for ever
        // past a NUL (found by fuzzing).
        if (line.find('\0') != std::string::npos)
            fail(path, number, "a NUL byte in the NRRD header (is the file damaged?)");
        if (line[0] == '#') continue;
        // VTK, as the format, splits a field at the first ": " and takes the name before it as
        // it is; a line without one is a key/value pair (":=") or skipped.
        const auto delimiter = line.find(": ");
        if (delimiter == std::string::npos) {
            if (line.find(":=") != std::string::npos) continue;  // a key/value pair
            fail(path, number,
                 "not a NRRD field line (a field is 'name: value', a space after the colon; "
                 "VTK skips this line): " +
                     line);
        }
        std::string key = line.substr(0, delimiter);
        if (key != trimmed(key))
            fail(path, number,
                 "field '" + key +
                     "': a space around a NRRD field name (VTK reads it as another "
                     "field)");
        // VTK reads field names as the format spells them, in lower case (found by fuzzing:
        // "sizEs" left it without sizes).
        if (key != lowercase(key))
            fail(path, number, "field '" + key + "': NRRD field names are lower case");
        const std::string value = trimmed(line.substr(delimiter + 2));
        if (key == "datafile") key = "data file";
        if (key == "byteskip") key = "byte skip";
        if (key == "lineskip") key = "line skip";
        // VTK adds the files of every 'data file' field to its list.
        if (key == "data file" && fields.find("data file"))
            fail(path, number,
                 "a second 'data file' field (the first is on line " +
                     std::to_string(fields.find("data file")->line) +
                     "; VTK would read the files of both)");
        fields.byKey[key] = {value, number};
        const std::vector<std::string> words = wordsOf(value);
        if (key == "dimension" || key == "space dimension") {
            // As atoi reads it: strtol's long, cut to an int.
            vtkDimension = int(std::strtol(value.c_str(), nullptr, 10));
            dimensionLine = number;
        } else if (key == "space") {
            vtkDimension = 3;
            dimensionLine = number;
        }
        // VTK makes room for as many sizes (or spacings) as the dimension it holds on each such
        // line, read or not (found by fuzzing: 'dimension: -7' threw out of VTK, and a dimension
        // of 10^12 asked for 6 GB).
        if ((key == "sizes" || key == "spacings") && (vtkDimension < 0 || vtkDimension > 4))
            fail(path, number,
                 "'" + key + "' after a dimension of " + std::to_string(vtkDimension) + " (line " +
                     std::to_string(dimensionLine) +
                     "): VTK makes room for that many values, and a NRRD volume has 1 to 4 axes");
        if (key == "sizes") {
            sizesDimension = vtkDimension;
        } else if (key == "spacings") {
            firstSpacing.reset();
            if (vtkDimension > 0) firstSpacing = words.empty() ? 0.0 : std::atof(words[0].c_str());
        } else if (key == "space directions") {
            firstSpacing.reset();
            if (!words.empty()) {
                // "none", or "(x,y,z)": VTK keeps the length; any other word is 0 to it.
                const std::string& first = words[0];
                double length = 0;
                if (first.size() >= 2 && first.front() == '(' && first.back() == ')') {
                    std::istringstream parts(first.substr(1, first.size() - 2));
                    for (std::string part; std::getline(parts, part, ',');)
                        length += std::atof(part.c_str()) * std::atof(part.c_str());
                }
                firstSpacing = length;
            }
        }
        if (key == "data file" && value == "LIST") break;  // file names follow, one a line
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
    const auto* sizes = fields.find("sizes");
    const auto* type = fields.find("type");
    if (!sizes) fail(path, number, "the NRRD header has no 'sizes' field");
    if (!type) fail(path, number, "the NRRD header has no 'type' field");
    int axes = 0;
    const std::optional<std::uint64_t> elements = sizeProduct(sizes->value, axes);
    if (!elements || axes < 1 || axes > 4)
        fail(path, sizes->line,
             "sizes '" + sizes->value + "' are not 1 to 4 sizes from 1 to " +
                 std::to_string(INT_MAX) + " (or their product is too large)");
    if (!kTypeSizes.count(lowercase(type->value)))
        fail(path, type->line, "unsupported NRRD type '" + type->value + "'");
    // VTK's reader reads past its buffers without a dimension that matches (found by fuzzing).
    const auto* dimension = fields.find("dimension");
    if (!dimension) fail(path, number, "the NRRD header has no 'dimension' field");
    if (dimension->value != std::to_string(axes))
        fail(path, dimension->line,
             "dimension " + dimension->value + " for " + std::to_string(axes) + " sizes");
    if (sizesDimension != axes)
        fail(path, sizes->line,
             "sizes '" + sizes->value + "': VTK reads as many sizes as the dimension above them, " +
                 std::to_string(sizesDimension) +
                 " there ('dimension' must come before 'sizes', and 'space' or 'space dimension' "
                 "agree with it)");
    const std::uint64_t expected =
        times(*elements, std::uint64_t(kTypeSizes.at(lowercase(type->value))), path, sizes->line,
              "the volume of sizes " + sizes->value);
    const std::string described = "sizes " + sizes->value + " of " + type->value;
    const auto* encodingField = fields.find("encoding");
    const std::string encoding = encodingField ? lowercase(encodingField->value) : "raw";
    const bool gzip = encoding == "gzip" || encoding == "gz";
    // VTK 9.1's reader reads the header's bytes as voxels for the others.
    if (encoding != "raw" && !gzip)
        fail(path, encodingField->line,
             "NRRD encoding '" + encodingField->value + "' is not supported (raw or gzip)");
    for (const char* skip : {"byte skip", "line skip"})
        if (const auto* s = fields.find(skip); s && s->value != "0")
            fail(path, s->line,
                 std::string(skip) + " " + s->value +
                     " is not supported (VTK's NRRD reader reads from the start of the data)");
    // VTK's raw reader reads a file as 2D or 3D data and nothing else (it reads from a file it
    // never opened: SEGV, found by fuzzing), after taking a first axis of at most 9 (or of
    // spacing 0, or the fourth) for components; slice files are 2D each.
    const auto checkAxes = [&](std::size_t fileCount) {
        const int first = std::atoi(sizes->value.c_str());
        const bool components = axes > 3 || first <= 9 || (firstSpacing && *firstSpacing == 0);
        const int fileAxes = axes - (components ? 1 : 0) - (fileCount > 1 ? 1 : 0);
        if (fileAxes == 2 || (fileAxes == 3 && fileCount <= 1)) return;
        fail(path, sizes->line,
             "sizes '" + sizes->value + "' make " + std::to_string(fileAxes) + "D data" +
                 (fileCount > 1 ? " a file" : "") +
                 (components
                      ? " (VTK takes the first size, " + std::to_string(first) + ", for components)"
                      : "") +
                 ": VTK's NRRD reader reads " +
                 (fileCount > 1 ? "2D slice files" : "2D or 3D data"));
    };
    // The data files: the file itself (attached), one detached file, or a numbered list
    // ("quarter.%d 1 93 1"), each relative to the header's folder.
    const fs::path folder = fs::path(path).parent_path();
    std::vector<fs::path> files;
    std::uint64_t offset = 0;
    const auto* dataFile = fields.find("data file");
    const int dataLine = dataFile ? dataFile->line : 0;
    if (!dataFile) {
        files.push_back(path);
        offset = headerEnd;
    } else if (dataFile->value == "LIST") {
        // The file names follow, one a line, up to a blank line: left to VTK, but for their
        // number.
        std::size_t listed = 0;
        while (std::getline(in, line) && !line.empty() && line != "\r") ++listed;
        checkAxes(listed);
        return;
    } else if (dataFile->value.find(' ') != std::string::npos) {
        for (const std::string& name : patternFiles(dataFile->value, path, dataLine))
            files.push_back(folder / name);
        std::istringstream axisSizes(sizes->value);
        std::string lastSize;
        while (axisSizes >> lastSize) {
        }
        if (std::to_string(files.size()) != lastSize)
            fail(path, dataLine,
                 std::to_string(files.size()) + " files for " + lastSize +
                     " slices: VTK's NRRD reader reads one slice a file");
    } else {
        files.push_back(folder / dataFile->value);
    }
    checkAxes(files.size());
    std::uint64_t available = 0;
    for (const fs::path& file : files) {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec))
            fail(path, dataLine,
                 "data file '" + file.filename().string() + "' not found (looked for " +
                     file.string() + ")");
        const std::uint64_t size = fileSize(file);
        const std::uint64_t bytes = size > offset ? size - offset : 0;
        if (gzip) {
            const Inflated inflated = inflateFile(file, offset, bytes, true, expected - available);
            if (inflated.corrupt)
                fail(path, encodingField->line,
                     "corrupt gzip volume data in " + file.filename().string());
            available += inflated.bytes;
        } else {
            available += bytes;
        }
        if (available >= expected) break;
    }
    if (available < expected)
        fail(path, sizes->line,
             "truncated volume data: " + described + " needs " + sizeText(expected) + ", " +
                 sizeText(available) + " found" +
                 (files.size() > 1 ? " in " + std::to_string(files.size()) + " files" : ""));
}

namespace {

/** A NIfTI header's fields that say how many bytes of voxels follow, and where. */
struct NiftiHeader {
    int version = 0;  // 1 or 2
    std::int64_t dims[8] = {};
    int datatype = 0;
    double voxelOffset = 0;
};

/** The number of type @p T at @p offset of @p bytes, byte-swapped when @p swap. */
template <typename T>
T fieldAt(const unsigned char* bytes, std::size_t offset, bool swap) {
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes + offset, sizeof(T));
    if (swap) std::reverse(raw, raw + sizeof(T));
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return value;
}

/** The header of @p path, read through zlib so that .nii.gz and .nii read alike. */
NiftiHeader readNiftiHeader(const std::string& path) {
    const std::unique_ptr<gzFile_s, int (*)(gzFile)> file(gzopen(path.c_str(), "rb"), gzclose);
    if (!file) fail(path, 0, "cannot open the volume file");
    unsigned char bytes[540] = {};
    const int got = gzread(file.get(), bytes, sizeof(bytes));
    if (got < 348)
        fail(path, 0,
             "not a NIfTI volume: " + std::to_string(std::max(got, 0)) +
                 " bytes, shorter than a NIfTI header (348)");
    const auto size = fieldAt<std::int32_t>(bytes, 0, false);
    const bool swap = size != 348 && size != 540;
    NiftiHeader header;
    const auto sizeField = fieldAt<std::int32_t>(bytes, 0, swap);
    if (sizeField == 348 && std::memcmp(bytes + 344, "n+1\0", 4) == 0) {
        header.version = 1;
        for (int i = 0; i < 8; ++i) header.dims[i] = fieldAt<std::int16_t>(bytes, 40 + 2 * i, swap);
        header.datatype = fieldAt<std::int16_t>(bytes, 70, swap);
        header.voxelOffset = fieldAt<float>(bytes, 108, swap);
    } else if (sizeField == 540 && got == 540 && std::memcmp(bytes + 4, "n+2\0", 4) == 0) {
        header.version = 2;
        for (int i = 0; i < 8; ++i) header.dims[i] = fieldAt<std::int64_t>(bytes, 16 + 8 * i, swap);
        header.datatype = fieldAt<std::int16_t>(bytes, 12, swap);
        header.voxelOffset = double(fieldAt<std::int64_t>(bytes, 168, swap));
    } else {
        fail(path, 0,
             "not a single-file NIfTI volume (no 348-byte header with magic 'n+1' or 540-byte "
             "header with 'n+2'; an Analyze or .hdr/.img pair is not read)");
    }
    return header;
}

}  // namespace

void checkNifti(const std::string& path) {
    const NiftiHeader header = readNiftiHeader(path);
    // Bytes a voxel of each data type VTK reads (complex as two components).
    static const std::map<int, int> kVoxelBytes = {
        {2, 1},   {4, 2},   {8, 4},   {16, 4},   {32, 8},   {64, 8},    {128, 3},
        {256, 1}, {512, 2}, {768, 4}, {1024, 8}, {1280, 8}, {1792, 16}, {2304, 4}};
    const auto type = kVoxelBytes.find(header.datatype);
    if (type == kVoxelBytes.end())
        fail(path, 0, "unsupported NIfTI datatype " + std::to_string(header.datatype));
    const std::int64_t axes = header.dims[0];
    if (axes < 1 || axes > 7)
        fail(path, 0, "NIfTI dim[0] is " + std::to_string(axes) + ", not 1 to 7");
    std::uint64_t expected = std::uint64_t(type->second);
    std::string sizes;
    for (int i = 1; i <= axes; ++i) {
        const std::int64_t n = header.dims[i];
        if (n < 1 || n > INT_MAX)
            fail(path, 0,
                 "NIfTI dim[" + std::to_string(i) + "] is " + std::to_string(n) + ", not 1 to " +
                     std::to_string(INT_MAX));
        sizes += (i > 1 ? " " : "") + std::to_string(n);
        expected = times(expected, std::uint64_t(n), path, 0, "the volume of sizes " + sizes);
    }
    const double offset = header.voxelOffset;
    const double headerBytes = header.version == 1 ? 348 : 540;
    if (!(offset >= headerBytes) || offset > double(std::numeric_limits<std::int64_t>::max() / 2))
        fail(path, 0, "NIfTI vox_offset " + std::to_string(offset) + " is not past the header");
    const auto start = std::uint64_t(offset);
    std::uint64_t needed = 0;
    if (__builtin_add_overflow(start, expected, &needed))
        fail(path, 0, "the volume of sizes " + sizes + " is too large");
    // Gzipped or not by content, as zlib (and so VTK) tells them apart.
    char magic[2] = {};
    std::ifstream(path, std::ios::binary).read(magic, 2);
    const bool gzip = magic[0] == '\x1f' && magic[1] == '\x8b';
    std::uint64_t available = fileSize(path);
    if (gzip) {
        const Inflated inflated = inflateFile(path, 0, available, true, needed);
        if (inflated.corrupt) fail(path, 0, "corrupt gzip data in the NIfTI volume");
        available = inflated.bytes;
    }
    if (available < needed)
        fail(path, 0,
             "truncated volume data: NIfTI sizes " + sizes + " need " + sizeText(expected) +
                 " from byte " + std::to_string(start) + ", " +
                 sizeText(available > start ? available - start : 0) + " found");
}

}  // namespace gratin::readers
