#pragma once

#include <chrono>
#include <cstdio>
#include <string>

#include "gratin/engine/core/Image.h"

namespace gratin::cli {

/** @brief True for outputs encoded as video (.mp4, .mkv, .webm, .mov, .gif). */
bool isVideoPath(const std::string& path);

/**
 * @brief Encodes frames into a video by piping 8-bit sRGB RGBA to ffmpeg (Debian package
 *        ffmpeg). Odd sizes are padded to even ones, as H.264 needs.
 */
class VideoEncoder {
public:
    /** @throws Error when ffmpeg is not installed or cannot start. */
    VideoEncoder(const std::string& path, int width, int height, double fps);
    ~VideoEncoder();
    VideoEncoder(const VideoEncoder&) = delete;
    VideoEncoder& operator=(const VideoEncoder&) = delete;

    /** @brief Adds one frame (same size as the first); throws Error if ffmpeg went away. */
    void addFrame(const Image& image);
    /** @brief Waits for ffmpeg; throws Error when it failed. */
    void finish();

    /** @brief The ffmpeg found on PATH, "" when none. */
    static std::string findFfmpeg();

private:
    std::string m_path;
    int m_width;
    int m_height;
    std::FILE* m_pipe = nullptr;
};

/**
 * @brief Progress of a batch (frames, variants) on standard error, with the time left at the
 *        pace so far: a bar redrawn in place on a terminal, one plain line per image otherwise
 *        (logs, CI).
 */
class Progress {
public:
    explicit Progress(int total);
    /** @brief @p count more images done (every rank's, in a distributed render); @p what names
     *         one ("frame 12, gain=0.5"). */
    void done(const std::string& what, int count = 1);
    void finish();

private:
    int m_total;
    int m_done = 0;
    bool m_terminal;
    std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
};

}  // namespace gratin::cli
