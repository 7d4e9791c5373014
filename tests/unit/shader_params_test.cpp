// shader_params_test.cpp: the @param/@color/@toggle annotations: the issue's examples
// parse, every kind of malformed annotation is an issue with file and line (and the
// other uniforms still parse), and stored values are checked against the declaration.
#include "params/shader_params.hpp"

#include <gtest/gtest.h>

using namespace furlab;

TEST(ShaderParams, TheThreeKindsParse) {
    std::vector<ShaderParamIssue> issues;
    auto d = parse_shader_params(
        "#version 330 core\n"
        "uniform float u_curl; // @param min=0 max=2 default=0.5 label=\"Curl amount\"\n"
        "uniform vec3 u_tint; // @color default=1,0.8,0.6\n"
        "uniform bool u_sparkle; // @toggle default=true\n"
        "uniform float u_plain;  // an ordinary comment\n",
        "x.frag", issues);
    EXPECT_TRUE(issues.empty()) << issues[0].to_string();
    ASSERT_EQ(d.size(), 3u);
    EXPECT_EQ(d[0].name, "u_curl");
    EXPECT_EQ(d[0].kind, ShaderParamKind::Float);
    EXPECT_EQ(d[0].min, 0.0f);
    EXPECT_EQ(d[0].max, 2.0f);
    EXPECT_EQ(d[0].default_value, std::vector<float>{0.5f});
    EXPECT_EQ(d[0].label, "Curl amount");
    EXPECT_EQ(d[0].line, 2);
    EXPECT_EQ(d[1].kind, ShaderParamKind::Color);
    EXPECT_EQ(d[1].default_value, (std::vector<float>{1.0f, 0.8f, 0.6f}));
    EXPECT_EQ(d[1].label, "tint");
    EXPECT_EQ(d[2].kind, ShaderParamKind::Toggle);
    EXPECT_EQ(d[2].default_value, std::vector<float>{1.0f});
}

TEST(ShaderParams, MalformedAnnotationsAreIssuesWithFileAndLine) {
    const char* bad[][2] = {
        {"uniform float u_a; // @slider min=0", "unknown annotation @slider"},
        {"uniform vec3 u_a; // @param min=0 max=1", "@param needs a float uniform; u_a is vec3"},
        {"uniform float u_a; // @param min=zero max=1", "min=zero: expected a number"},
        {"uniform float u_a; // @param min=0 max=1 step=0.1", "unknown key 'step'"},
        {"uniform float u_a; // @param min=2 max=1", "min must be below max"},
        {"uniform float u_a; // @param min=0 max=1 default=3", "default is outside min..max"},
        {"uniform vec3 u_a; // @color default=1,0", "expected three numbers r,g,b"},
        {"uniform bool u_a; // @toggle default=yes", "expected true or false"},
        {"// @param min=0 max=1", "must follow a declaration"},
        {"uniform float u_a; // @param min=0 max=1 \"stray", "expected key=value pairs"},
    };
    for (const auto& [line, expected] : bad) {
        std::vector<ShaderParamIssue> issues;
        std::string text = std::string("#version 330 core\n") + line + "\nuniform float u_ok; // @param max=4\n";
        auto d = parse_shader_params(text, "dir/lighting.glsl", issues);
        ASSERT_EQ(issues.size(), 1u) << line;
        EXPECT_EQ(issues[0].line, 2) << line;
        EXPECT_NE(issues[0].to_string().find("dir/lighting.glsl:2: error: "), std::string::npos);
        EXPECT_NE(issues[0].message.find(expected), std::string::npos) << issues[0].message;
        ASSERT_EQ(d.size(), 1u) << "the good uniform still parses: " << line;
        EXPECT_EQ(d[0].name, "u_ok");
        EXPECT_EQ(d[0].default_value, std::vector<float>{0.0f}) << "default: min";
    }
}

TEST(ShaderParams, StoredValuesAreCheckedAgainstTheDeclaration) {
    std::vector<ShaderParamIssue> issues;
    auto d = parse_shader_params("uniform float u_c; // @param min=0 max=2 default=0.5\n"
                                 "uniform vec3 u_t; // @color default=1,1,1\n",
                                 "f", issues);
    ASSERT_EQ(d.size(), 2u);
    ShaderParamValues v;
    EXPECT_EQ(shader_param_value(d[0], v).numbers, std::vector<float>{0.5f}) << "absent: default";
    v["u_c"] = {{7.0f}, false};
    EXPECT_EQ(shader_param_value(d[0], v).numbers, std::vector<float>{2.0f}) << "clamped";
    v["u_t"] = {{0.5f}, false};
    EXPECT_EQ(shader_param_value(d[1], v).numbers, (std::vector<float>{1, 1, 1})) << "wrong shape: default";
}
