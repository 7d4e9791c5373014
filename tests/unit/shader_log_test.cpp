// shader_log_test.cpp: the driver's info log becomes file:line diagnostics, for the
// log formats of Mesa and NVIDIA.
#include "renderer/shader_program.hpp"
#include "renderer/shader_source.hpp"

#include <gtest/gtest.h>

using namespace furlab;

namespace {
// A source of `n` lines, all from one file.
ShaderSource one_file(const std::string& name, int n = 100) {
    ShaderSource s;
    s.files = {name};
    for (int i = 1; i <= n; ++i) s.lines.push_back({0, i});
    return s;
}
}  // namespace

TEST(ShaderLog, ParsesMesaFormat) {
    auto d = parse_info_log("0:12(5): error: `foo' undeclared\n0:20(1): warning: unused\n", one_file("shaders/shell.frag"));
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].line, 12);
    EXPECT_EQ(d[0].severity, "error");
    EXPECT_EQ(d[0].message, "`foo' undeclared");
    EXPECT_EQ(d[0].to_string(), "shaders/shell.frag:12: error: `foo' undeclared");
    EXPECT_EQ(d[1].severity, "warning");
}

TEST(ShaderLog, ParsesNvidiaFormat) {
    auto d = parse_info_log("0(7) : error C0000: syntax error, unexpected '}'\n", one_file("a.vert"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 7);
    EXPECT_EQ(d[0].message, "syntax error, unexpected '}'");
}

TEST(ShaderLog, KeepsUnparsedLines) {
    auto d = parse_info_log("something odd happened", one_file("a.frag"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 0);
    EXPECT_EQ(d[0].to_string(), "a.frag: error: something odd happened");
}

TEST(ShaderLog, LineMapNamesTheIncludedFile) {
    // shell.frag lines 1-2, then fur.glsl lines 1-5, then shell.frag from line 4.
    ShaderSource src;
    src.files = {"shell.frag", "fur.glsl"};
    src.lines = {{0, 1}, {0, 2}, {1, 1}, {1, 2}, {1, 3}, {1, 4}, {1, 5}, {0, 4}, {0, 5}, {0, 6}};
    auto d = parse_info_log("0:5(2): error: bad\n0:10(1): error: worse\n", src);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].to_string(), "fur.glsl:3: error: bad");
    EXPECT_EQ(d[1].to_string(), "shell.frag:6: error: worse");
}
