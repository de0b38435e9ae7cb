#include "gratin/engine/io/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "gratin/engine/core/Error.h"

namespace gratin {

void writeAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
    const std::string temporary = path + ".tmp-" + std::to_string(::getpid());
    try {
        // Whatever has the temporary's name (a symbolic link planted beside the output, say)
        // goes first: the writers open the name, and would follow a link outside the folder.
        std::error_code absent;
        std::filesystem::remove(temporary, absent);
        write(temporary);
        // On the disk before the rename: after a power cut the file is the old one or the new
        // one, never an empty one under the new name.
        if (const int fd = ::open(temporary.c_str(), O_RDONLY); fd >= 0) {
            ::fsync(fd);
            ::close(fd);
        }
        std::error_code ec;
        std::filesystem::rename(temporary, path, ec);
        if (ec) throw Error("cannot replace the file: " + ec.message(), ErrorContext{.file = path});
    } catch (...) {
        std::error_code ignored;  // the first error is the one to report
        std::filesystem::remove(temporary, ignored);
        throw;
    }
}

void writeFileAtomically(const std::string& path, const std::string& contents) {
    writeAtomically(path, [&](const std::string& temporary) {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out)
            throw Error("cannot write (is the folder missing or read-only?)",
                        ErrorContext{.file = path});
        out.write(contents.data(), std::streamsize(contents.size()));
        out.close();
        if (!out) throw Error("writing failed (disk full?)", ErrorContext{.file = path});
    });
}

}  // namespace gratin
