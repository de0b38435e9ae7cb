#include "SlcCheck.h"

#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include "gratin/engine/core/Error.h"

namespace gratin::readers {

void checkSlc(const std::string& path) {
    auto fail = [&](const std::string& message) {
        throw Error("corrupt SLC file: " + message, ErrorContext{.file = path});
    };
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                         std::fclose);
    if (!file) fail("cannot open it");
    std::FILE* fp = file.get();
    // The header as vtkSLCReader scans it: magic, sizes, bits, spacing, unit, origin,
    // modification, compression; then the icon's size and its three planes.
    int magic = 0, size[3] = {0, 0, 0}, bits = 0, unit = 0, origin = 0, modified = 0,
        compression = -1;
    double spacing[3];
    if (std::fscanf(fp, "%d", &magic) != 1 || magic != 11111) fail("no 11111 magic number");
    if (std::fscanf(fp, "%d %d %d %d", &size[0], &size[1], &size[2], &bits) != 4)
        fail("the header's sizes are cut short");
    if (std::fscanf(fp, "%lf %lf %lf", &spacing[0], &spacing[1], &spacing[2]) != 3 ||
        std::fscanf(fp, "%d %d %d %d\n", &unit, &origin, &modified, &compression) != 4)
        fail("the header is cut short");
    for (int s : size)
        if (s <= 0 || s > 65536)
            fail("sizes " + std::to_string(size[0]) + " " + std::to_string(size[1]) + " " +
                 std::to_string(size[2]) + " are not 1 to 65536");
    if (compression != 0 && compression != 1)
        fail("unknown compression " + std::to_string(compression));
    const std::uint64_t plane = std::uint64_t(size[0]) * std::uint64_t(size[1]);
    int iconWidth = -1, iconHeight = -1;
    if (std::fscanf(fp, "%d %d X", &iconWidth, &iconHeight) != 2 || iconWidth < 0 ||
        iconHeight < 0 || std::uint64_t(iconWidth) * std::uint64_t(iconHeight) > (1u << 26))
        fail("the icon's size is missing or wrong");
    std::vector<unsigned char> bytes(std::size_t(iconWidth) * std::size_t(iconHeight));
    for (int c = 0; c < 3; ++c)
        if (std::fread(bytes.data(), 1, bytes.size(), fp) != bytes.size())
            fail("the icon is cut short");
    std::vector<unsigned char> slice;
    for (int z = 0; z < size[2]; ++z) {
        const std::string which = "slice " + std::to_string(z) + " of " + std::to_string(size[2]);
        if (compression == 0) {
            slice.resize(std::size_t(plane));
            if (std::fread(slice.data(), 1, slice.size(), fp) != slice.size())
                fail(which + " is cut short");
            continue;
        }
        int compressed = -1;
        if (std::fscanf(fp, "%d X", &compressed) != 1 || compressed < 0 ||
            std::uint64_t(compressed) > 4 * plane + 16)
            fail(which + ": its compressed size is missing or wrong");
        slice.resize(std::size_t(compressed));
        if (std::fread(slice.data(), 1, slice.size(), fp) != slice.size())
            fail(which + " is cut short");
        // Runs: a byte whose low 7 bits count voxels (0 ends the slice), high bit set for
        // that many literal bytes, else one byte repeated.
        std::uint64_t decoded = 0;
        std::size_t at = 0;
        for (;;) {
            if (at >= slice.size()) fail(which + ": its runs end without an end mark");
            const unsigned char code = slice[at++];
            const unsigned count = code & 0x7f;
            if (count == 0) break;
            const std::size_t need = (code & 0x80) ? count : 1;
            if (slice.size() - at < need) fail(which + ": a run reads past its compressed bytes");
            at += need;
            decoded += count;
            if (decoded > plane)
                fail(which + " decodes to more than its " + std::to_string(plane) + " voxels");
        }
        if (decoded != plane)
            fail(which + " decodes to " + std::to_string(decoded) + " voxels, not " +
                 std::to_string(plane));
    }
}

}  // namespace gratin::readers
