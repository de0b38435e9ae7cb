#include "FrameOutput.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <vector>

#include "gratin/engine/core/Error.h"
#include "gratin/engine/core/Text.h"
#include "gratin/engine/io/ImageFile.h"

namespace gratin::cli {
namespace {

std::string shellQuote(const std::string& text) {
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

bool isVideoPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".mp4" || ext == ".mkv" || ext == ".webm" || ext == ".mov" || ext == ".gif";
}

std::string VideoEncoder::findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "/usr/bin:/bin");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
        if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    }
    return {};
}

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, double fps)
    : m_path(path), m_width(width), m_height(height) {
    const std::string ffmpeg = findFfmpeg();
    if (ffmpeg.empty())
        throw Error(
            "video output needs ffmpeg (Debian package 'ffmpeg'); install it or write an "
            "image sequence (e.g. --output frame-####.png)",
            ErrorContext{.file = path});
    std::ostringstream command;
    command << shellQuote(ffmpeg) << " -y -loglevel error -f rawvideo -pix_fmt rgba -s " << width
            << "x" << height << " -r " << fps << " -i -"
            << " -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2'"
            << (isVideoPath(path) && path.ends_with(".gif") ? "" : " -pix_fmt yuv420p") << " "
            << shellQuote(path);
    m_pipe = ::popen(command.str().c_str(), "w");
    if (!m_pipe) throw Error("cannot start ffmpeg", ErrorContext{.file = path});
}

VideoEncoder::~VideoEncoder() {
    if (m_pipe) ::pclose(m_pipe);
}

void VideoEncoder::addFrame(const Image& image) {
    if (image.width != m_width || image.height != m_height)
        throw Error("frame size " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + " differs from the video's " +
                        std::to_string(m_width) + "x" + std::to_string(m_height),
                    ErrorContext{.file = m_path});
    std::vector<unsigned char> bytes(image.pixels.size());
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        float v = image.pixels[i];
        if (!std::isfinite(v)) v = 0.f;
        v = std::clamp(v, 0.f, 1.f);
        if (i % 4 != 3) v = linearToSrgb(v);  // alpha stays linear
        bytes[i] = static_cast<unsigned char>(std::lround(v * 255.f));
    }
    if (std::fwrite(bytes.data(), 1, bytes.size(), m_pipe) != bytes.size())
        throw Error("ffmpeg stopped accepting frames", ErrorContext{.file = m_path});
}

void VideoEncoder::finish() {
    const int status = ::pclose(m_pipe);
    m_pipe = nullptr;
    if (status != 0)
        throw Error("ffmpeg failed (status " + std::to_string(status) + ")",
                    ErrorContext{.file = m_path});
}

Progress::Progress(int total) : m_total(total), m_terminal(::isatty(STDERR_FILENO) == 1) {}

void Progress::done(const std::string& what, int count) {
    m_done += count;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
    const double left = elapsed / m_done * (m_total - m_done);
    if (!m_terminal) {
        std::fprintf(stderr, "%s (%d/%d, %.0f s left)\n", what.c_str(), m_done, m_total, left);
        return;
    }
    constexpr int kWidth = 40;
    const int filled = m_total > 0 ? m_done * kWidth / m_total : kWidth;
    // Padded, so that a shorter line covers the one before.
    std::fprintf(stderr, "\r[%s%s] %d/%d, %.0f s left: %-40.40s",
                 std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(kWidth - filled), '.').c_str(), m_done, m_total, left,
                 what.c_str());
    std::fflush(stderr);
}

void Progress::finish() {
    if (m_terminal) std::fputc('\n', stderr);
}

}  // namespace gratin::cli
