#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace gratin::testing {

/** @brief A fresh temporary folder "gratin-NAME-PID", removed with the object. */
struct TempDir {
    std::filesystem::path path;
    explicit TempDir(const std::string& name)
        : path(std::filesystem::temp_directory_path() /
               ("gratin-" + name + "-" + std::to_string(::getpid()))) {
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~TempDir() { std::filesystem::remove_all(path); }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

}  // namespace gratin::testing
