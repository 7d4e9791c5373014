// shader_source_test.cpp: every field of the table that shades has its u_<key>
// uniform declared in the shell shaders, and nothing in the table is left unused.
#include "renderer/fur_params.hpp"
#include "renderer/shader_files.hpp"

#include <gtest/gtest.h>

#include <regex>

using namespace furlab;

TEST(ShaderSources, EveryShadingFieldHasItsUniform) {
    std::string err;
    auto vert = read_text_file(std::string(FURLAB_TEST_SHADER_DIR) + "/shell.vert", err);
    auto frag = read_text_file(std::string(FURLAB_TEST_SHADER_DIR) + "/shell.frag", err);
    ASSERT_TRUE(vert && frag) << err;
    const std::string all = *vert + *frag;
    for (const FieldInfo& f : fields()) {
        std::regex decl("uniform\\s+\\w+\\s+u_" + std::string(f.key) + "\\s*;");
        bool declared = std::regex_search(all, decl);
        if (f.shades) EXPECT_TRUE(declared) << "u_" << f.key << " is not declared in shell.vert/shell.frag";
        else EXPECT_FALSE(declared) << "u_" << f.key << " is declared but the field is marked as not shading";
    }
}
