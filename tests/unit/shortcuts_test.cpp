// shortcuts_test.cpp: the one shortcut table (ui/shortcuts.hpp) against the code that
// reads the keys: every key editor_input.cpp reacts to has its row, and the editor's
// --help prints every row, so the F1 help and --help cannot leave a key out.
#include "ui/shortcuts.hpp"

#include "tests/cli_runner.hpp"
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <set>

using namespace furlab;

namespace {
// Whether `key` ("F", "F12", "Z") is a whole key name in a row's keys ("Ctrl+Z").
bool listed(const std::string& key) {
    const std::regex word("(^|[+ ,])" + key + "($|[+ ,])");
    for (const Shortcut& s : editor_keys())
        if (std::regex_search(s.keys, word)) return true;
    return false;
}
}  // namespace

TEST(Shortcuts, EveryKeyTheEditorReadsIsInTheTable) {
    const std::string input = test::read_all(std::string(FURLAB_TEST_SOURCE_DIR) + "/app/editor/editor_input.cpp");
    const std::regex key(R"(GLFW_KEY_(\w+))");
    std::set<std::string> keys;
    for (std::sregex_iterator it(input.begin(), input.end(), key), end; it != end; ++it) keys.insert((*it)[1]);
    ASSERT_GE(keys.size(), 10u) << "the key reading moved out of editor_input.cpp?";
    for (const std::string& k : keys) EXPECT_TRUE(listed(k == "ESCAPE" ? "Escape" : k == "SPACE" ? "Space" : k)) << "no row for " << k;
}

TEST(Shortcuts, TheEditorsHelpPrintsEveryRow) {
    test::CliRun r = test::run_cli({"--help-editor"});
    ASSERT_EQ(r.rc, 0) << r.err;
    for (auto table : {editor_keys(), editor_mouse()})
        for (const Shortcut& s : table) {
            EXPECT_NE(r.out.find(s.keys), std::string::npos) << s.keys;
            EXPECT_NE(r.out.find(s.action), std::string::npos) << s.action;
        }
    EXPECT_NE(shortcuts_as_text(4).find("    F1  "), std::string::npos) << shortcuts_as_text(4);
}
