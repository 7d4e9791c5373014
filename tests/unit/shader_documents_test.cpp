// shader_documents_test.cpp: the in-app shader editor's files, with real files and a
// real folder watch: the list holds the shader files only; a save is atomic and is
// not reported back by the watch (one save, one reload), while a save from another
// editor is; a clean document follows the disk, one with edits asks; a failed save
// leaves the file as it was; diagnostics land on the document they name.
#include "live/shader_documents.hpp"
#include "ui/shader_editor_panel.hpp"  // marked_lines
#include "tests/test_files.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Documents : public ::testing::Test {
protected:
    void SetUp() override {
        dir = test::fresh_dir(std::string("docs-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        write("shell.frag", "void main() {}\n");
        write("lighting.glsl", "vec3 light() { return vec3(1); }\n");
        write("README.txt", "not a shader\n");
    }
    void TearDown() override { fs::remove_all(dir); }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir / name, std::ios::trunc) << text; }
    std::string read(const std::string& name) { return test::read_all(dir / name); }
    std::vector<fs::path> watch_for(ShaderWatch& w, double seconds) {
        std::vector<fs::path> got;
        const double end = now() + seconds;
        while (now() < end) {
            for (const fs::path& p : w.poll(now())) got.push_back(p.filename());
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        return got;
    }
    ShaderDocument& doc(const std::string& name) {
        int i = find_document(state, (dir / name).string());
        EXPECT_GE(i, 0) << name;
        return state.docs.at(static_cast<size_t>(i));
    }
    fs::path dir;
    ShaderDocumentSet state;
};

}  // namespace

TEST_F(Documents, ListsTheShaderFilesSortedAndKeepsEdits) {
    refresh_documents(state, dir);
    ASSERT_EQ(state.docs.size(), 2u);
    EXPECT_EQ(state.docs[0].name, "lighting.glsl");
    EXPECT_EQ(state.docs[1].name, "shell.frag");
    EXPECT_FALSE(state.docs[0].loaded) << "read when opened";
    std::string error;
    ASSERT_TRUE(open_document(doc("shell.frag"), error)) << error;
    state.current = find_document(state, (dir / "shell.frag").string());
    doc("shell.frag").text += "// edit\n";
    write("fin.frag", "void main() {}\n");
    refresh_documents(state, dir);
    ASSERT_EQ(state.docs.size(), 3u);
    EXPECT_EQ(state.docs[0].name, "fin.frag");
    EXPECT_TRUE(doc("shell.frag").dirty()) << "the edit survives a refresh";
    EXPECT_EQ(state.docs[static_cast<size_t>(state.current)].name, "shell.frag") << "still the open one";
}

TEST_F(Documents, OwnSaveIsAtomicAndNotReportedBackButAnotherEditorsIs) {
    refresh_documents(state, dir);
    ShaderWatch watch(dir);
    std::string error;
    ShaderDocument& d = doc("lighting.glsl");
    ASSERT_TRUE(open_document(d, error)) << error;
    d.text = "vec3 light() { return vec3(0.5); }\n";
    ASSERT_TRUE(d.dirty());
    ASSERT_TRUE(save_document(d, &watch, error)) << error;
    EXPECT_FALSE(d.dirty());
    EXPECT_EQ(read("lighting.glsl"), d.text);
    EXPECT_TRUE(watch_for(watch, 0.4).empty()) << "the editor reloads its own save itself";
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << "left " << e.path();
    write("lighting.glsl", "vec3 light() { return vec3(0.25); }\n");  // another editor
    std::vector<fs::path> got = watch_for(watch, 0.4);
    ASSERT_EQ(got.size(), 1u);
    EXPECT_EQ(got[0], "lighting.glsl");
}

TEST_F(Documents, CleanDocumentFollowsTheDiskOneWithEditsAsks) {
    refresh_documents(state, dir);
    std::string error;
    ShaderDocument& clean = doc("shell.frag");
    ShaderDocument& edited = doc("lighting.glsl");
    ASSERT_TRUE(open_document(clean, error) && open_document(edited, error)) << error;
    edited.text += "// mine\n";

    write("shell.frag", "void main() { /* theirs */ }\n");
    write("lighting.glsl", "vec3 light() { return vec3(2); } // theirs\n");
    document_changed_on_disk(state, dir / "shell.frag");
    document_changed_on_disk(state, dir / "lighting.glsl");
    EXPECT_EQ(clean.text, "void main() { /* theirs */ }\n");
    EXPECT_FALSE(clean.dirty());
    EXPECT_FALSE(clean.disk_changed);
    EXPECT_NE(edited.text.find("// mine"), std::string::npos) << "edits are never dropped silently";
    ASSERT_TRUE(edited.disk_changed);
    EXPECT_EQ(*edited.disk_changed, read("lighting.glsl"));

    // A new shader file appears in the list.
    write("extra.glsl", "float extra() { return 1.0; }\n");
    EXPECT_GE(document_changed_on_disk(state, dir / "extra.glsl"), 0);
    EXPECT_GE(find_document(state, (dir / "extra.glsl").string()), 0);
}

TEST_F(Documents, RevertReadsTheDiskAgain) {
    refresh_documents(state, dir);
    std::string error;
    ShaderDocument& d = doc("shell.frag");
    ASSERT_TRUE(open_document(d, error));
    d.text = "garbage";
    ASSERT_TRUE(revert_document(d, error)) << error;
    EXPECT_EQ(d.text, "void main() {}\n");
    EXPECT_FALSE(d.dirty());
}

TEST_F(Documents, FailedSaveLeavesTheFileAndSaysWhy) {
    refresh_documents(state, dir);
    std::string error;
    ShaderDocument& d = doc("shell.frag");
    ASSERT_TRUE(open_document(d, error));
    d.text = "void main() { /* new */ }\n";
    // The folder is replaced by a file of the same name: no write can succeed there,
    // whoever runs the test (root ignores a read-only folder).
    const fs::path moved = dir.string() + "-moved";
    fs::remove_all(moved);
    fs::rename(dir, moved);
    std::ofstream(dir) << "a file where the folder was\n";
    EXPECT_FALSE(save_document(d, nullptr, error));
    EXPECT_NE(error.find("shell.frag"), std::string::npos) << error;
    EXPECT_TRUE(d.dirty()) << "the edit is still there to save again";
    fs::remove(dir);
    fs::rename(moved, dir);
    EXPECT_EQ(read("shell.frag"), "void main() {}\n") << "the file is as it was";
}

TEST_F(Documents, DiagnosticsMarkTheLinesOfTheFileTheyName) {
    refresh_documents(state, dir);
    ShaderDiagnostic a{(dir / "lighting.glsl").string(), 3, "error", "'x' : undeclared identifier"};
    ShaderDiagnostic b{(dir / "." / "lighting.glsl").string(), 7, "error", "syntax error"};
    ShaderDiagnostic c{"", 0, "error", "link failed"};
    set_marks(state, {a, b, c});
    const std::string path = (dir / "lighting.glsl").string();
    EXPECT_EQ(marked_lines(state.marks, path), (std::vector<int>{3, 7})) << "the same file by another spelling";
    EXPECT_TRUE(marked_lines(state.marks, (dir / "shell.frag").string()).empty());
    EXPECT_EQ(state.marks.size(), 3u) << "a message without a line is still listed";
    set_marks(state, {});
    EXPECT_TRUE(state.marks.empty()) << "a good build clears them";
}

TEST_F(Documents, ShowDocumentOpensKeepsEditsAndScrolls) {
    refresh_documents(state, dir);
    std::string error;
    EXPECT_EQ(show_document(state, (dir / "nope.glsl").string(), 3, error), -1);
    EXPECT_TRUE(error.empty()) << "not in the folder is not a read error";
    const int index = show_document(state, (dir / "lighting.glsl").string(), 7, error);
    ASSERT_GE(index, 0) << error;
    EXPECT_EQ(state.current, index);
    EXPECT_EQ(state.scroll_to_line, 7);
    EXPECT_TRUE(doc("lighting.glsl").loaded);
    doc("lighting.glsl").text += "// edit\n";
    state.current = -1;
    EXPECT_EQ(show_document(state, (dir / "lighting.glsl").string(), 0, error), index);
    EXPECT_TRUE(doc("lighting.glsl").dirty()) << "an open document keeps its edits";
    EXPECT_EQ(state.scroll_to_line, 7) << "line 0 leaves the scroll alone";
}
