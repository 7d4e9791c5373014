// test_files.hpp: the tests' own folders and files: an empty folder per test run
// under the temporary directory, and a whole file read as text.
#pragma once

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

namespace furlab::test {

// An empty folder "furlab-NAME-PID" under the temporary directory (emptied if a
// previous run left it).
inline std::filesystem::path fresh_dir(const std::string& name) {
    std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("furlab-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

// A whole file as text ("" if it cannot be read).
inline std::string read_all(const std::filesystem::path& file) {
    std::stringstream s;
    s << std::ifstream(file).rdbuf();
    return s.str();
}

}  // namespace furlab::test
