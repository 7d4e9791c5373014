// gl_test_files.hpp: the GL tests' files: a folder for a test file's run, made once
// and shared by its tests; a PNG read back; `furlab render` run in-process to a PNG
// and its picture. Shared by the GL test files; not a test itself, and no GL of its
// own (the commands make theirs).
#pragma once

#include "assets/image_io.hpp"
#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace furlab::test {

// fresh_dir(name) on the first call, the same folder on every later one.
inline std::filesystem::path once_dir(const std::string& name) {
    static std::map<std::string, std::filesystem::path> dirs;
    auto it = dirs.find(name);
    if (it == dirs.end()) it = dirs.emplace(name, fresh_dir(name)).first;
    return it->second;
}

// The PNG at `file`; an empty Image, and a failed expectation, where it cannot be read.
inline Image png(const std::filesystem::path& file) {
    std::string err;
    std::optional<Image> img = read_png(file.string(), err);
    EXPECT_TRUE(img) << err;
    return img ? *img : Image{};
}

// `furlab render --size SIZE --out OUT EXTRA...` in-process (a failed expectation
// where it fails), and the picture it wrote.
inline Image render_png(const std::filesystem::path& out, const std::string& size,
                        const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"render", "--size", size, "--out", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    CliRun r = run_cli(args);
    EXPECT_EQ(r.rc, 0) << r.err;
    return png(out);
}

}  // namespace furlab::test
