// shader_build_gltest.cpp: shader files are read at run time; a broken one is reported
// as file:line and builds no renderer; a working replacement is what gets drawn.
#include "assets/image_io.hpp"
#include "renderer/renderer.hpp"
#include "tests/gl/gl_environment.hpp"
#include "renderer/shader_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

fs::path copy_shaders(const std::string& name) {
    fs::path dir = fs::temp_directory_path() / ("furlab-test-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const auto& e : fs::directory_iterator(FURLAB_TEST_SHADER_DIR)) fs::copy(e.path(), dir / e.path().filename());
    return dir;
}

void write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

}  // namespace

TEST(ShaderBuild, CompileErrorNamesFileAndLine) {
    fs::path dir = copy_shaders("broken");
    std::string err;
    std::string src = *read_text_file(dir / "shell.frag", err);
    // Break line 5 (replace it with a statement that does not compile).
    std::vector<std::string> lines;
    size_t start = 0;
    while (start <= src.size()) {
        size_t end = src.find('\n', start);
        if (end == std::string::npos) end = src.size();
        lines.push_back(src.substr(start, end - start));
        start = end + 1;
    }
    size_t main_line = 0;
    for (size_t i = 0; i < lines.size(); ++i)
        if (lines[i].rfind("void main()", 0) == 0) main_line = i;
    ASSERT_GT(main_line, 0u);
    lines.insert(lines.begin() + static_cast<long>(main_line) + 1, "    this_is_not_glsl = 1.0;");
    std::string broken;
    for (auto& l : lines) broken += l + "\n";
    write(dir / "shell.frag", broken);

    std::vector<ShaderDiagnostic> diags;
    auto r = Renderer::create(dir, diags, test::assets());
    EXPECT_EQ(r, nullptr);
    ASSERT_FALSE(diags.empty());
    bool found = false;
    for (auto& d : diags) {
        if (d.severity == "error" && d.file == (dir / "shell.frag").string() &&
            d.line == static_cast<int>(main_line) + 2)
            found = true;
    }
    EXPECT_TRUE(found) << diags.front().to_string();
    fs::remove_all(dir);
}

TEST(ShaderBuild, MissingFileIsReported) {
    fs::path dir = copy_shaders("missing");
    fs::remove(dir / "shell.vert");
    std::vector<ShaderDiagnostic> diags;
    EXPECT_EQ(Renderer::create(dir, diags, test::assets()), nullptr);
    ASSERT_EQ(diags.size(), 1u);
    EXPECT_NE(diags[0].to_string().find("shell.vert: cannot open"), std::string::npos) << diags[0].to_string();
    fs::remove_all(dir);
}

TEST(ShaderBuild, ReplacementShaderIsWhatRenders) {
    fs::path dir = copy_shaders("magenta");
    write(dir / "shell.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0, 0.0, 1.0, 1.0); }\n");
    std::vector<ShaderDiagnostic> diags;
    auto r = Renderer::create(dir, diags, test::assets());
    ASSERT_NE(r, nullptr);
    RenderTarget target;
    std::string err;
    ASSERT_TRUE(target.create(64, 48, err));
    Look p;
    p.view.tonemap = Tonemap::none;  // the filmic curve would roll magenta's 1 off to 214
    r->draw(p, r->default_camera(p, 64.0f / 48), 0.0, target);
    Image img = target.read_pixels();
    const uint8_t* centre = img.at(32, 24);
    EXPECT_EQ(centre[0], 255);
    EXPECT_EQ(centre[1], 0);
    EXPECT_EQ(centre[2], 255);
    fs::remove_all(dir);
}
