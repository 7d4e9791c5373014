// module_rules_test.cpp: the architecture, checked on the sources themselves: which
// module may include which (CONTRIBUTING.md's arrows), which libraries each may not
// see (no GLFW, ImGui or JSON in the renderer; no ImGui or GLFW in live/; no GL in
// ui/ ...), files of at most 400 lines (data tables exempt), and each file opening
// with "// <its name>: what it is for".
#include "io/file_read.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Rule {
    std::set<std::string> may_include;   // our modules, besides itself
    std::vector<std::string> forbidden;  // system headers by prefix
};

const std::map<std::string, Rule>& rules() {
    static const std::map<std::string, Rule> r = {
        {"io", {{}, {"epoxy/", "GLFW/", "imgui", "backends/", "nlohmann/"}}},
        {"params", {{}, {"epoxy/", "GLFW/", "imgui", "backends/", "nlohmann/"}}},
        {"geometry", {{"params", "io"}, {"epoxy/", "EGL/", "GLFW/", "imgui", "backends/", "nlohmann/"}}},
        {"assets", {{"geometry", "params", "io"}, {"epoxy/", "EGL/", "GLFW/", "imgui", "backends/", "nlohmann/"}}},
        {"renderer", {{"assets", "geometry", "params", "io"}, {"GLFW/", "imgui", "backends/", "nlohmann/"}}},
        {"live", {{"renderer", "assets", "geometry", "params", "io"}, {"GLFW/", "imgui", "backends/", "nlohmann/"}}},
        // The brushes: GL-free and windowless; strokes files are JSON.
        {"groom", {{"assets", "geometry", "params", "io"}, {"epoxy/", "EGL/", "GLFW/", "imgui", "backends/"}}},
        {"presets", {{"params", "io"}, {"epoxy/", "GLFW/", "imgui", "backends/"}}},
        {"ui", {{"live", "presets", "groom", "params"}, {"epoxy/", "GLFW/", "backends/", "EGL/"}}},
        {"app", {{"ui", "live", "presets", "groom", "renderer", "assets", "geometry", "params", "io"}, {}}},
    };
    return r;
}

std::vector<fs::path> sources() {
    std::vector<fs::path> out;
    for (const auto& [module, rule] : rules())
        for (const auto& e : fs::recursive_directory_iterator(fs::path(FURLAB_TEST_SOURCE_DIR) / module)) {
            const auto ext = e.path().extension();
            if (e.is_regular_file() && (ext == ".cpp" || ext == ".hpp")) out.push_back(e.path());
        }
    std::sort(out.begin(), out.end());
    return out;
}

std::string module_of(const fs::path& file) {
    return *fs::relative(file, FURLAB_TEST_SOURCE_DIR).begin();
}

}  // namespace

TEST(ModuleRules, EachModuleIncludesOnlyWhatItMay) {
    const auto files = sources();
    ASSERT_GT(files.size(), 60u);
    for (const fs::path& file : files) {
        const std::string module = module_of(file);
        const Rule& rule = rules().at(module);
        std::string error;
        auto text = furlab::read_text(file, 1 << 20, error);
        ASSERT_TRUE(text) << error;
        std::istringstream in(*text);
        std::string line;
        int n = 0;
        while (std::getline(in, line)) {
            ++n;
            if (line.rfind("#include", 0) != 0) continue;
            const size_t q = line.find('"'), a = line.find('<');
            if (q != std::string::npos) {
                const std::string target = line.substr(q + 1, line.find('/', q + 1) - q - 1);
                EXPECT_TRUE(target == module || rule.may_include.count(target))
                    << file << ":" << n << ": " << module << "/ may not include " << target << "/";
            } else if (a != std::string::npos) {
                const std::string header = line.substr(a + 1);
                for (const std::string& bad : rule.forbidden)
                    EXPECT_NE(header.rfind(bad, 0), 0u) << file << ":" << n << ": " << module << "/ may not use <" << bad;
            }
        }
    }
}

TEST(ModuleRules, FilesAreShortAndSayWhatTheyAreFor) {
    for (const fs::path& file : sources()) {
        std::string error;
        auto text = furlab::read_text(file, 1 << 20, error);
        ASSERT_TRUE(text) << error;
        const auto lines = std::count(text->begin(), text->end(), '\n');
        if (file.filename() != "teapot_data.cpp") {  // a data table: Newell's patches
            EXPECT_LE(lines, 400) << file << " has " << lines << " lines";
        }
        const std::string opening = "// " + file.filename().string() + ":";
        EXPECT_EQ(text->rfind(opening, 0), 0u) << file << " does not open with \"" << opening << " what it is for\"";
    }
}
