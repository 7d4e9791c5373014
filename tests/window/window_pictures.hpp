// window_pictures.hpp: the window tests' F12 pictures: a bash line that presses F12
// and waits for its Nth picture, and the pictures an editor log says it saved, read
// back in order (a name saved twice is a failure: two F12s in one second once wrote
// one file twice, and the two pictures matched). Shared by the window test files;
// not a test itself.
#pragma once

#include "assets/image_io.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

namespace furlab::test {

// Bash: F12, waits for its Nth picture.
inline std::string shot(int n) {
    return "xdotool key F12\nwait_count 'furlab-event: saved furlab-' " + std::to_string(n) + " || exit 1\n";
}

inline std::vector<Image> pictures(const std::filesystem::path& dir, const std::string& log) {
    std::vector<Image> out;
    const std::regex saved(R"(furlab-event: saved (furlab-[0-9-]+\.png))");
    std::vector<std::string> names;
    for (std::sregex_iterator it(log.begin(), log.end(), saved), end; it != end; ++it) {
        EXPECT_EQ(std::find(names.begin(), names.end(), (*it)[1].str()), names.end()) << "overwritten: " << (*it)[1];
        names.push_back((*it)[1].str());
        std::string err;
        std::optional<Image> img = read_png((dir / (*it)[1].str()).string(), err);
        EXPECT_TRUE(img) << err;
        if (img) out.push_back(std::move(*img));
    }
    return out;
}

}  // namespace furlab::test
