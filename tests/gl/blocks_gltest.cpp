// blocks_gltest.cpp: the uniform blocks of shaders/blocks.glsl, as the driver links
// them: every shading setting of the table is a member of one of them, the packer
// puts each value where the driver reads it (a float, a vec3, a matrix's columns, an
// array's elements at their stride), a coat's setting is refused in the frame block,
// and a shader folder whose blocks.glsl names a member furlab writes nothing to does
// not build (nor reload), with the member named.
#include "gl_environment.hpp"

#include "geometry/coverage.hpp"
#include "params/field_visit.hpp"
#include "renderer/shader_files.hpp"
#include "renderer/uniform_blocks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace furlab;
namespace fs = std::filesystem;

namespace {

ShaderProgram shell_program(const fs::path& dir, const Look& p = {}) {
    std::vector<ShaderDiagnostic> diags;
    ShaderProgram prog = ShaderProgram::from_files(dir / "shell.vert", dir / "shell.frag", diags, {}, variant_defines(p));
    EXPECT_TRUE(prog) << (diags.empty() ? "" : diags[0].to_string());
    return prog;
}

const BlockMember* member(const BlockLayout& layout, std::string_view name) {
    auto it = std::find_if(layout.members.begin(), layout.members.end(),
                           [&](const BlockMember& m) { return m.name == name; });
    return it == layout.members.end() ? nullptr : &*it;
}

template <class T> T read_at(const std::vector<std::byte>& bytes, GLint offset) {
    T v{};
    EXPECT_LE(static_cast<size_t>(offset) + sizeof v, bytes.size());
    std::memcpy(&v, bytes.data() + offset, sizeof v);
    return v;
}

}  // namespace

TEST(UniformBlocks, EveryShadingSettingIsAMemberOfABlock) {
    // Both patterns and both lighting models: between them every setting is read.
    Look strands;
    strands.coats[0].pattern = Pattern::strands;
    strands.coats[0].lighting = Lighting::kajiya_kay;
    const ShaderProgram prog = shell_program(test::renderer().shader_dir(), strands);
    const BlockLayout& frame = prog.block(kFrameBlock);
    const BlockLayout& coat = prog.block(kCoatBlock);
    ASSERT_TRUE(frame);
    ASSERT_TRUE(coat);
    EXPECT_TRUE(block_problems(prog).empty()) << block_problems(prog).front();
    for (const FieldInfo& f : fields()) {
        // Maps are samplers; the blur's radius is the post program's own uniform.
        if (!f.shades || f.type == FieldType::Path || f.key == "blur_radius") continue;
        const std::string name = "u_" + std::string(f.key);
        const bool in_coat = member(coat, name) != nullptr, in_frame = member(frame, name) != nullptr;
        EXPECT_TRUE(in_coat || in_frame) << name << " is in neither block";
        // A coat's own setting must be per coat.
        if (f.scope == Scope::coat) {
            EXPECT_TRUE(in_coat) << name << " is a coat's setting";
        }
    }
}

TEST(UniformBlocks, ValuesLieWhereTheDriverReadsThem) {
    const ShaderProgram prog = shell_program(test::renderer().shader_dir());
    Look p;
    p.coats[0].length = 0.23f;
    p.view.shells = 17;
    p.coats[0].root_color = {0.1f, 0.2f, 0.3f};
    p.scene.light_dir = {0.0f, 1.0f, 0.0f};
    FrameValues frame;
    frame.view_proj = glm::mat4(2.0f);
    frame.view_proj[3] = glm::vec4(5.0f, 6.0f, 7.0f, 1.0f);
    const BlockLayout& fl = prog.block(kFrameBlock);
    const std::vector<std::byte> fb = pack_frame_block(fl, p, frame);
    ASSERT_EQ(fb.size(), static_cast<size_t>(fl.size));
    const BlockMember* vp = member(fl, "u_view_proj");
    ASSERT_NE(vp, nullptr);
    EXPECT_EQ(read_at<float>(fb, vp->offset), 2.0f);
    EXPECT_EQ(read_at<float>(fb, vp->offset + 3 * vp->matrix_stride + 8), 7.0f);  // column 3, z
    EXPECT_EQ(read_at<float>(fb, member(fl, "u_light_dir")->offset + 4), 1.0f);

    SubpixelTables tables;
    tables.layer_alpha.assign(256, 0.0f);
    tables.layer_alpha[9] = 0.625f;
    tables.layer_mean.assign(256, 0.0f);
    CoatValues values;
    values.subpixel = &tables;
    const BlockLayout& cl = prog.block(kCoatBlock);
    std::vector<std::string> problems;
    const std::vector<std::byte> cb = pack_coat_block(cl, p, values, &problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_EQ(read_at<float>(cb, member(cl, "u_length")->offset), 0.23f);
    EXPECT_EQ(read_at<int>(cb, member(cl, "u_shells")->offset), 17);
    // The panel's sRGB 0.3 as linear light (IEC 61966-2-1), and as it is for display.
    EXPECT_NEAR(read_at<float>(cb, member(cl, "u_root_color")->offset + 8), 0.0732389f, 1e-6f);
    Look shown = p;
    shown.view.lighting_space = LightingSpace::display;
    EXPECT_EQ(read_at<float>(pack_coat_block(cl, shown, values, nullptr), member(cl, "u_root_color")->offset + 8), 0.3f);
    const BlockMember* alpha = member(cl, "u_subpixel_alpha");
    ASSERT_NE(alpha, nullptr);
    EXPECT_EQ(alpha->count, 256);
    EXPECT_EQ(read_at<float>(cb, alpha->offset + 9 * alpha->array_stride), 0.625f);
    EXPECT_EQ(read_at<float>(cb, member(cl, "u_frequency_s")->offset), wrapped_s_frequency(p.coats[0].frequency));

    // The coat block's layout packed as a frame block: every coat setting refused.
    problems.clear();
    pack_frame_block(cl, p, frame, &problems);
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const std::string& s) {
        return s.find("u_length: a coat's setting") != std::string::npos;
    }));
}

TEST(UniformBlocks, AMemberFurlabDoesNotWriteIsAnErrorThatNamesIt) {
    const fs::path dir = fs::temp_directory_path() / ("furlab-blocks-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    auto edit = [&](const std::string& from, const std::string& to) {
        std::string err;
        std::string text = *read_text_file(dir / "blocks.glsl", err);
        const size_t at = text.find(from);
        ASSERT_NE(at, std::string::npos);
        text.replace(at, from.size(), to);
        std::ofstream(dir / "blocks.glsl", std::ios::trunc) << text;
    };
    std::vector<ShaderDiagnostic> diags;
    std::unique_ptr<Renderer> r = Renderer::create(dir, diags, test::assets());
    ASSERT_TRUE(r);
    // A misspelt setting, used so that the driver keeps it.
    edit("    float u_length;\n", "    float u_length;\n    float u_lenght;\n");
    {
        std::ofstream(dir / "layers.glsl", std::ios::app) << "\nfloat furlab_typo() { return u_lenght; }\n";
    }
    diags.clear();
    EXPECT_FALSE(r->reload_shaders(Look{}, diags));
    auto names_it = [&] {
        return std::any_of(diags.begin(), diags.end(), [](const ShaderDiagnostic& d) {
            const std::string s = d.to_string();
            return s.find("blocks.glsl") != std::string::npos && s.find("FurCoat member u_lenght") != std::string::npos;
        });
    };
    EXPECT_TRUE(names_it()) << (diags.empty() ? "no diagnostics" : diags.front().to_string());
    diags.clear();
    EXPECT_FALSE(Renderer::create(dir, diags, test::assets()));
    EXPECT_TRUE(names_it());
    // A setting declared as another type than furlab writes.
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    edit("    float u_density;\n", "    int u_density;\n");
    diags.clear();
    EXPECT_FALSE(Renderer::create(dir, diags, test::assets()));
    EXPECT_TRUE(std::any_of(diags.begin(), diags.end(), [](const ShaderDiagnostic& d) {
        return d.to_string().find("u_density: declared as int, furlab writes float") != std::string::npos;
    })) << (diags.empty() ? "no diagnostics" : diags.front().to_string());
    fs::remove_all(dir);
}

TEST(UniformBlocks, AFolderFromBeforeTheBlocksIsRefusedWithWhy) {
    // A copy made before the blocks declared the settings as plain uniforms, which
    // furlab no longer sets: it must not build (silently zero settings), and say why.
    const fs::path dir = fs::temp_directory_path() / ("furlab-oldblocks-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(FURLAB_TEST_SHADER_DIR, dir);
    std::ofstream(dir / "blocks.glsl", std::ios::trunc)
        << "#ifndef FURLAB_BLOCKS_GLSL\n#define FURLAB_BLOCKS_GLSL\n"
           "uniform mat4 u_view_proj;\nuniform mat4 u_model_matrix;\nuniform vec3 u_eye_pos;\n"
           "uniform int u_noise_seed;\nuniform vec3 u_light_dir;\nuniform float u_wind_strength;\n"
           "uniform vec3 u_wind_direction;\nuniform float u_wind_speed;\nuniform vec3 u_lag_center;\n"
           "uniform float u_wind_turbulence;\nuniform float u_gravity;\nuniform float u_fin_opacity;\n"
           "uniform int u_noise_cells;\nuniform vec3 u_root_color;\nuniform float u_length;\n"
           "uniform vec3 u_tip_color;\nuniform float u_frequency;\nuniform vec3 u_lag_rotation;\n"
           "uniform float u_frequency_s;\nuniform vec3 u_lag_offset;\nuniform int u_shells;\n"
           "uniform vec2 u_strand_cells;\nuniform float u_strand_reach;\nuniform float u_density;\n"
           "uniform float u_sharpness;\nuniform float u_noise_distortion;\n"
           "uniform float u_noise_frequency_variation;\nuniform float u_strand_jitter;\n"
           "uniform float u_length_variation;\nuniform float u_thickness;\nuniform float u_taper;\n"
           "uniform float u_clumping;\nuniform float u_clump_size;\nuniform float u_curl;\n"
           "uniform float u_curl_radius;\nuniform float u_color_variation;\nuniform float u_ambient;\n"
           "uniform float u_diffuse;\nuniform float u_specular;\nuniform float u_shininess;\n"
           "uniform float u_inner_shadow;\nuniform float u_normal_tilt;\nuniform int u_normal_tilt_mode;\n"
           "uniform float u_tilt_spread;\nuniform float u_primary_shift;\nuniform float u_secondary_shift;\n"
           "uniform float u_primary_gloss;\nuniform float u_secondary_gloss;\nuniform float u_primary_strength;\n"
           "uniform float u_secondary_strength;\nuniform float u_subpixel_alpha[256];\n"
           "uniform float u_subpixel_mean[256];\n#endif\n";
    std::vector<ShaderDiagnostic> diags;
    EXPECT_FALSE(Renderer::create(dir, diags, test::assets()));
    auto says = [&](const std::string& what) {
        return std::any_of(diags.begin(), diags.end(),
                           [&](const ShaderDiagnostic& d) { return d.to_string().find(what) != std::string::npos; });
    };
    EXPECT_TRUE(says("reads no FurCoat block")) << (diags.empty() ? "no diagnostics" : diags.front().to_string());
    EXPECT_TRUE(says("uniform u_length is a setting"));
    fs::remove_all(dir);
}
