// look_revision_test.cpp: a look's revision changes with any change of the look (a
// field of any coat, a coat's name, a shader parameter) and only then, and a kept
// comparison runs again only when a revision changed: what lets the editor format
// its looks once per change instead of every frame.
#include "params/coats.hpp"
#include "params/look_revision.hpp"

#include <gtest/gtest.h>

using namespace furlab;

TEST(LookRevision, ChangesWithTheLookAndOnlyThen) {
    LookRevision rev;
    Look look;
    const uint64_t first = rev.observe(look);
    EXPECT_EQ(rev.observe(look), first);
    look.coats[0].length = 0.2f;
    const uint64_t second = rev.observe(look);
    EXPECT_NE(second, first);
    EXPECT_EQ(rev.observe(look), second);
    // A second coat's setting, its name, a shader parameter: each a new revision.
    ASSERT_TRUE(insert_coat(look, 1, coat_template(look, 0, CoatTemplate::guard_hairs)));
    const uint64_t third = rev.observe(look);
    EXPECT_NE(third, second);
    look.coats[1].density = 0.5f;
    const uint64_t fourth = rev.observe(look);
    EXPECT_NE(fourth, third);
    look.coats[1].name = "guard";
    const uint64_t fifth = rev.observe(look);
    EXPECT_NE(fifth, fourth);
    look.shader_params["u_tint"] = ShaderParamValue{{0.5f, 0.5f, 0.5f}};
    EXPECT_NE(rev.observe(look), fifth);
    // Back to an earlier look is a change too (a new number, not the old one).
    const uint64_t now = rev.revision();
    EXPECT_NE(rev.observe(Look{}), now);
}

TEST(KeptComparison, RunsAgainOnlyWhenARevisionChanged) {
    KeptComparison kept;
    int runs = 0;
    auto compare = [&] {
        ++runs;
        return true;
    };
    EXPECT_TRUE(kept.get(1, 1, compare));
    EXPECT_TRUE(kept.get(1, 1, compare));
    EXPECT_EQ(runs, 1);
    kept.get(2, 1, compare);
    kept.get(2, 1, compare);
    kept.get(2, 3, compare);
    EXPECT_EQ(runs, 3);
    kept.forget();
    kept.get(2, 3, compare);
    EXPECT_EQ(runs, 4);
}
