// param_search_test.cpp: the panel's search words (ui/param_search.hpp): British and
// American spellings find each other, in the query and in the field's texts alike,
// and every word must be found. Not the panel's drawing (the window tests type).
#include "ui/param_search.hpp"

#include <gtest/gtest.h>

using namespace furlab;

TEST(ParamSearch, EitherSpellingFindsTheOther) {
    const FieldInfo& color_map = *find_field("color_map");
    EXPECT_TRUE(field_matches(color_map, "colour"));
    EXPECT_TRUE(field_matches(color_map, "COLOR map"));
    EXPECT_TRUE(field_matches(*find_field("root_color"), "colour root"));
    FieldInfo gray{};
    gray.key = "u_gray_level";
    gray.label = "Gray level";
    EXPECT_TRUE(field_matches(gray, "grey"));
    FieldInfo grey{};
    grey.label = "Grey level";
    EXPECT_TRUE(field_matches(grey, "gray lev"));
    FieldInfo centre{};
    centre.description = "the clump's centre";
    EXPECT_TRUE(field_matches(centre, "center"));
    EXPECT_FALSE(field_matches(*find_field("shells"), "colour"));
    EXPECT_FALSE(field_matches(color_map, "colour wind")) << "every word must be found";
}
