// fur_params_test.cpp: the field table's invariants: unique keys, defaults inside
// their ranges, member pointers of the declared type, the seed's defaults.
#include "params/fur_params.hpp"

#include "params/field_visit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>
#include <string>

using namespace furlab;

namespace {

// The default of a field as numbers (one per component), for range checks.
std::vector<double> default_components(const FieldInfo& f) {
    auto one = [](double v) { return std::vector<double>{v}; };
    auto three = [](const glm::vec3& v) { return std::vector<double>{v.x, v.y, v.z}; };
    return visit_field(f, default_params(), overloaded{
        [&](IntCRef k) { return one(k.value); },
        [&](EnumCRef k) { return one(k.value); },
        [&](FloatCRef k) { return one(k.value); },
        [&](BoolCRef k) { return one(k.value ? 1.0 : 0.0); },
        [&](ColorCRef k) { return three(k.value); },
        [&](Vec3CRef k) { return three(k.value); },
        [](PathCRef) { return std::vector<double>{}; },  // a path has no range
    });
}

}  // namespace

TEST(FieldTable, KeysAreUniqueAndWellFormed) {
    std::set<std::string> seen;
    for (const FieldInfo& f : fields()) {
        EXPECT_TRUE(seen.insert(std::string(f.key)).second) << "duplicate key " << f.key;
        for (char c : f.key) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_' || (c >= '0' && c <= '9')) << f.key;
        EXPECT_FALSE(f.label.empty()) << f.key;
        EXPECT_FALSE(f.group.empty()) << f.key;
        EXPECT_FALSE(f.description.empty()) << f.key;
        if (f.type != FieldType::Path) {  // a path has no range
            EXPECT_LT(f.min, f.max) << f.key;
        }
    }
}

TEST(FieldTable, RequiredKeysExist) {
    for (const char* key : {"shells", "length", "frequency", "sharpness", "density", "root_color", "tip_color",
                            "ambient", "diffuse", "specular", "shininess", "inner_shadow", "normal_tilt",
                            "normal_tilt_mode", "light_dir", "background", "model"})
        EXPECT_NE(find_field(key), nullptr) << key;
    EXPECT_EQ(find_field("no_such_key"), nullptr);
}

TEST(FieldTable, MemberPointerMatchesType) {
    // visit_field reads the member through the alternative its type names: a row whose
    // member pointer has another type throws std::bad_variant_access here.
    for (const FieldInfo& f : fields()) {
        std::optional<FieldType> seen;
        EXPECT_NO_THROW(seen = visit_field(f, default_params(), overloaded{
            [](IntCRef) { return FieldType::Int; },
            [](EnumCRef) { return FieldType::Enum; },
            [](FloatCRef) { return FieldType::Float; },
            [](BoolCRef) { return FieldType::Bool; },
            [](ColorCRef) { return FieldType::Color; },
            [](Vec3CRef) { return FieldType::Vec3; },
            [](PathCRef) { return FieldType::Path; },
        })) << f.key;
        EXPECT_EQ(seen, f.type) << f.key;
    }
}

TEST(FieldTable, DefaultsLieInsideRanges) {
    for (const FieldInfo& f : fields()) {
        for (double v : default_components(f)) {
            EXPECT_GE(v, f.min) << f.key;
            EXPECT_LE(v, f.max) << f.key;
        }
        if (f.type == FieldType::Enum) {
            EXPECT_EQ(f.max, static_cast<double>(f.options.size() - 1)) << f.key;
            EXPECT_EQ(f.min, 0.0) << f.key;
        }
    }
}

TEST(FieldTable, SeedDefaults) {
    const Look& d = default_params();
    EXPECT_EQ(d.view.shells, 30);
    EXPECT_FLOAT_EQ(d.coats[0].sharpness, 1.4f);
    EXPECT_FLOAT_EQ(d.coats[0].density, 1.0f);  // 1 is exactly the seed's threshold
    EXPECT_EQ(find_field("shells")->min, 1);
    EXPECT_EQ(find_field("shells")->max, 256);
    EXPECT_EQ(format_value(*find_field("model"), d), "sphere");
    EXPECT_EQ(format_value(*find_field("normal_tilt_mode"), d), "analytic");
}

TEST(FieldTable, VariantSwitchesAreTwoWay) {
    // variant_defines writes 0 or 1 for each: a Bool, or an Enum of exactly two options.
    for (const FieldInfo& f : fields()) {
        if (!f.variant) continue;
        EXPECT_TRUE(f.type == FieldType::Bool || (f.type == FieldType::Enum && f.options.size() == 2)) << f.key;
    }
    Look p;
    EXPECT_NE(variant_defines(p).find("#define FURLAB_PATTERN 0\n"), std::string::npos);
    p.coats[0].pattern = Pattern::strands;
    EXPECT_NE(variant_defines(p).find("#define FURLAB_PATTERN 1\n"), std::string::npos);
    EXPECT_NE(variant_key(p), variant_key(Look{}));
    EXPECT_EQ(format_value(*find_field("pattern"), Look{}), "seed");
}

TEST(FieldTable, NearestKeySuggestsCloseKeys) {
    EXPECT_EQ(nearest_key("shell"), "shells");
    EXPECT_EQ(nearest_key("frequncy"), "frequency");
    EXPECT_EQ(nearest_key("root_colour"), "root_color");
    EXPECT_EQ(nearest_key("tilt"), "normal_tilt");
    EXPECT_EQ(nearest_key("zzzzzzzzzzzz"), "");
}

TEST(FieldTable, SameValuesIsExactWhereTheTextIsNot) {
    Look a, b;
    EXPECT_TRUE(exactly_equal(a, b));
    b.coats[0].length = std::nextafter(a.coats[0].length, 1.0f);  // prints the same with %g
    EXPECT_EQ(format_value(*find_field("length"), a), format_value(*find_field("length"), b));
    EXPECT_FALSE(exactly_equal(a, b)) << "a drag by one float step must redraw the preview";
    b = a;
    b.coats[0].tip_color.z += 0.01f;
    EXPECT_FALSE(exactly_equal(a, b));
    b = a;
    b.view.silhouette = Silhouette::none;
    EXPECT_FALSE(exactly_equal(a, b));
    b = a;
    b.shader_params["u_tint"] = ShaderParamValue{{0.5f, 0.5f, 0.5f}, false};
    EXPECT_FALSE(exactly_equal(a, b));
    b = a;
    b.coats[0].density_map = "spots.png";
    EXPECT_FALSE(exactly_equal(a, b));
    EXPECT_FALSE(equal_as_saved(a, b));
}

// Two files are two models, and a file called "sphere" is not the sphere.
TEST(Look, ModelKeyNamesTheModelNotOnlyItsKind) {
    Look p;
    EXPECT_EQ(model_key(p), "sphere");
    p.scene.model = Model::teapot;
    EXPECT_EQ(model_key(p), "teapot");
    p.scene.model = Model::file;
    p.scene.model_path = "/m/a.obj";
    Look q = p;
    q.scene.model_path = "/m/b.obj";
    EXPECT_NE(model_key(p), model_key(q));
    q.scene.model_path = "sphere";
    EXPECT_NE(model_key(q), "sphere");
}
