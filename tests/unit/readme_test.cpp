// readme_test.cpp: README.md shows the parameter table exactly as `furlab params
// --markdown` prints it, so the documentation cannot drift from the field table.
#include "renderer/shader_files.hpp"
#include "tests/cli_runner.hpp"

#include <gtest/gtest.h>

TEST(Readme, ParameterTableMatchesFieldTable) {
    std::string err;
    auto readme = furlab::read_text_file(std::string(FURLAB_TEST_SOURCE_DIR) + "/README.md", err);
    ASSERT_TRUE(readme) << err;
    furlab::test::CliRun r = furlab::test::run_cli({"params", "--markdown"});
    ASSERT_EQ(r.rc, 0);
    EXPECT_NE(readme->find(r.out), std::string::npos)
        << "README.md's parameter table is out of date; paste the output of 'build/furlab params --markdown'";
}
