// library_gltest.cpp: the shipped looks. Every preset in presets/library/ loads with
// no warning, renders, and matches its thumbnail within a mean absolute difference of
// 2/255: a change that alters a shipped look fails here until the thumbnails are
// re-rendered on purpose (build/furlab preset thumbnail presets/library/*.json).
#include "app/cli/commands.hpp"
#include "presets/preset.hpp"
#include "assets/image_io.hpp"
#include "tests/gl/gl_environment.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace furlab;
namespace fs = std::filesystem;

TEST(Library, EveryLookLoadsRendersAndMatchesItsThumbnail) {
    fs::path dir = fs::path(FURLAB_TEST_SOURCE_DIR) / "presets" / "library";
    int count = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".json") continue;
        ++count;
        const std::string path = e.path().string();
        PresetLoad load = load_preset_file(path);
        ASSERT_TRUE(load.ok) << load.errors[0];
        EXPECT_TRUE(load.warnings.empty()) << load.warnings[0];
        EXPECT_FALSE(load.preset.name.empty()) << path;
        std::string err;
        auto thumb = read_png(cli::thumbnail_path(path), err);
        ASSERT_TRUE(thumb) << err;
        RenderTarget target;
        ASSERT_TRUE(target.create(thumb->width, thumb->height, err)) << err;
        Renderer& r = test::renderer();
        const Look& p = load.preset.params;
        test::assets().prepare(p);  // its maps (a groomed look's), as the thumbnail command reads them
        r.draw(p, r.default_camera(p, static_cast<float>(thumb->width) / thumb->height), 0.0, target);
        Image now = target.read_pixels();
        double sum = 0;
        for (size_t i = 0; i < now.rgba.size(); ++i) sum += std::abs(now.rgba[i] - thumb->rgba[i]);
        EXPECT_LE(sum / static_cast<double>(now.rgba.size()), 2.0) << path << " no longer looks like its thumbnail";
    }
    EXPECT_GE(count, 6);
}
