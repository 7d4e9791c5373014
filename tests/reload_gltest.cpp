// reload_gltest.cpp: shaders edited while furlab runs. A reload swaps the programs
// (the render changes); a broken edit keeps the last good programs drawing and
// reports the right file and line; fixing it reloads again.
#include "renderer/renderer.hpp"
#include "renderer/shader_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

const uint8_t* centre(const Image& img) { return img.at(img.width / 2, img.height / 2); }

Image draw(Renderer& r, const FurParams& p) {
    RenderTarget t;
    std::string err;
    EXPECT_TRUE(t.create(64, 48, err)) << err;
    r.draw(p, r.default_camera(p, 64.0f / 48), 0.0, t);
    return t.read_pixels();
}

void replace_in(const fs::path& file, const std::string& from, const std::string& to) {
    std::string err;
    std::string text = *read_text_file(file, err);
    size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(file, std::ios::trunc) << text;
}

}  // namespace

TEST(ShaderReload, SwapsProgramsKeepsTheLastGoodOneAndReportsErrors) {
    fs::path dir = fs::temp_directory_path() / ("furlab-reload-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    std::vector<ShaderDiagnostic> diags;
    auto r = Renderer::create(dir, diags);
    ASSERT_NE(r, nullptr);
    FurParams p;
    p.silhouette = static_cast<int>(Silhouette::none);
    Image before = draw(*r, p);

    // An edit that compiles: every fragment magenta.
    replace_in(dir / "shell.frag", "    frag_color = vec4(color, alpha);", "    frag_color = vec4(1.0, 0.0, 1.0, 1.0);");
    diags.clear();
    ASSERT_TRUE(r->reload_shaders(p, diags)) << (diags.empty() ? "" : diags[0].to_string());
    Image magenta = draw(*r, p);
    EXPECT_NE(before.rgba, magenta.rgba);
    EXPECT_EQ(centre(magenta)[0], 255);
    EXPECT_EQ(centre(magenta)[1], 0);

    // A broken edit in an included file: reported there, and the old program stays.
    replace_in(dir / "lighting.glsl", "    vec3 base_color = mix(u_root_color, u_tip_color, h);",
               "    vec3 base_color = mix(u_root_color, u_tip_color, h) oops;");
    diags.clear();
    EXPECT_FALSE(r->reload_shaders(p, diags));
    bool found = false;
    for (const ShaderDiagnostic& d : diags)
        found |= d.file == (dir / "lighting.glsl").string() && d.line > 0 && d.severity == "error";
    EXPECT_TRUE(found) << (diags.empty() ? "no diagnostics" : diags[0].to_string());
    EXPECT_EQ(draw(*r, p).rgba, magenta.rgba);

    // Fixed: reloads again.
    replace_in(dir / "lighting.glsl", " oops;", ";");
    diags.clear();
    EXPECT_TRUE(r->reload_shaders(p, diags));
    fs::remove_all(dir);
}
