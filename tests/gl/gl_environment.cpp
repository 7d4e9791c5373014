// gl_environment.cpp: context + renderer for the GL tests, and their main().
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

namespace furlab::test {
namespace {
std::unique_ptr<HeadlessContext> g_context;
AssetCache g_assets;
std::unique_ptr<Renderer> g_renderer;
}  // namespace

Renderer& renderer() { return *g_renderer; }
AssetCache& assets() { return g_assets; }

}  // namespace furlab::test

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    // gtest_discover_tests runs us with --gtest_list_tests: no GL needed for that.
    if (::testing::GTEST_FLAG(list_tests)) return RUN_ALL_TESTS();
    std::string error;
    furlab::test::g_context = furlab::HeadlessContext::create(error);
    if (!furlab::test::g_context) {
        std::fprintf(stderr, "GL tests: %s\n", error.c_str());
        return 1;
    }
    std::vector<furlab::ShaderDiagnostic> diags;
    // FURLAB_TEST_SHADERS runs the GL tests against another shader folder (an
    // artist's edited copy, or an experiment).
    const char* dir = std::getenv("FURLAB_TEST_SHADERS");
    furlab::test::g_renderer = furlab::Renderer::create(dir && *dir ? dir : FURLAB_TEST_SHADER_DIR, diags,
                                                        furlab::test::g_assets);
    if (!furlab::test::g_renderer) {
        for (auto& d : diags) std::fprintf(stderr, "%s\n", d.to_string().c_str());
        return 1;
    }
    int rc = RUN_ALL_TESTS();
    furlab::test::g_renderer.reset();
    furlab::test::g_context.reset();
    return rc;
}
