// shader_log_test.cpp: the driver's info log becomes file:line diagnostics, for the
// log formats of Mesa and NVIDIA.
#include "renderer/shader_program.hpp"

#include <gtest/gtest.h>

using namespace furlab;

TEST(ShaderLog, ParsesMesaFormat) {
    auto d = parse_info_log("0:12(5): error: `foo' undeclared\n0:20(1): warning: unused\n", {"shaders/shell.frag"});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].line, 12);
    EXPECT_EQ(d[0].severity, "error");
    EXPECT_EQ(d[0].message, "`foo' undeclared");
    EXPECT_EQ(d[0].to_string(), "shaders/shell.frag:12: error: `foo' undeclared");
    EXPECT_EQ(d[1].severity, "warning");
}

TEST(ShaderLog, ParsesNvidiaFormat) {
    auto d = parse_info_log("0(7) : error C0000: syntax error, unexpected '}'\n", {"a.vert"});
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 7);
    EXPECT_EQ(d[0].message, "syntax error, unexpected '}'");
}

TEST(ShaderLog, KeepsUnparsedLines) {
    auto d = parse_info_log("something odd happened", {"a.frag"});
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].line, 0);
    EXPECT_EQ(d[0].to_string(), "a.frag: error: something odd happened");
}

TEST(ShaderLog, SourceStringNumberNamesTheIncludedFile) {
    auto d = parse_info_log("1:3(2): error: bad\n0:9(1): error: worse\n", {"shell.frag", "fur.glsl"});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].to_string(), "fur.glsl:3: error: bad");
    EXPECT_EQ(d[1].to_string(), "shell.frag:9: error: worse");
}
