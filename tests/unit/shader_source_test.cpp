// shader_source_test.cpp: every field of the table that shades has its u_<key>
// declared in the shaders (a member of a block in blocks.glsl, or a plain uniform:
// the maps' samplers, the blur's radius), and no field marked as not shading has one.
#include "params/fur_params.hpp"
#include "renderer/shader_files.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

using namespace furlab;

TEST(ShaderSources, EveryShadingFieldHasItsUniform) {
    std::string err, all;
    for (const auto& e : std::filesystem::directory_iterator(FURLAB_TEST_SHADER_DIR)) {
        auto text = read_text_file(e.path(), err);
        ASSERT_TRUE(text) << err;
        all += *text;
    }
    for (const FieldInfo& f : fields()) {
        std::regex decl("(^|\\n)[ \\t]*(uniform[ \\t]+)?(float|int|bool|vec[234]|mat4|sampler2D)[ \\t]+u_" +
                        std::string(f.key) + "[ \\t]*;");
        bool declared = std::regex_search(all, decl);
        if (f.shades) EXPECT_TRUE(declared) << "u_" << f.key << " is not declared in any shader";
        else EXPECT_FALSE(declared) << "u_" << f.key << " is declared but the field is marked as not shading";
    }
}
