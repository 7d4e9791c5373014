// field_visit_test.cpp: the field visitor (params/field_visit.hpp) and the one number
// formatter (params/number_format.hpp): every field is reached once with the kind its
// row declares, writes go through to the member, the const visit and the pair visit
// see the same members, and the formatter's three styles keep their exact texts.
#include "params/field_visit.hpp"
#include "params/number_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <string>

using namespace furlab;

namespace {

// The kind a visit reached, as the FieldType it stands for.
FieldType kind_of(const FieldInfo& f, Look& p) {
    return visit_field(f, p, overloaded{
        [](IntRef) { return FieldType::Int; },
        [](FloatRef) { return FieldType::Float; },
        [](BoolRef) { return FieldType::Bool; },
        [](EnumRef) { return FieldType::Enum; },
        [](ColorRef) { return FieldType::Color; },
        [](Vec3Ref) { return FieldType::Vec3; },
        [](PathRef) { return FieldType::Path; },
    });
}

}  // namespace

TEST(FieldVisit, ReachesEachFieldOnceWithItsKind) {
    Look p;
    std::map<std::string, int> calls;
    for (const FieldInfo& f : fields()) {
        int n = 0;
        FieldType kind = visit_field(f, p, [&](auto k) {
            ++n;
            using K = decltype(k);
            if constexpr (std::is_same_v<K, IntRef>) return FieldType::Int;
            else if constexpr (std::is_same_v<K, FloatRef>) return FieldType::Float;
            else if constexpr (std::is_same_v<K, BoolRef>) return FieldType::Bool;
            else if constexpr (std::is_same_v<K, EnumRef>) return FieldType::Enum;
            else if constexpr (std::is_same_v<K, ColorRef>) return FieldType::Color;
            else if constexpr (std::is_same_v<K, PathRef>) return FieldType::Path;
            else return FieldType::Vec3;
        });
        EXPECT_EQ(n, 1) << f.key;
        EXPECT_EQ(kind, f.type) << f.key;
        EXPECT_EQ(kind_of(f, p), f.type) << f.key;
        ++calls[std::string(f.key)];
    }
    EXPECT_EQ(calls.size(), fields().size());
}

TEST(FieldVisit, ReferencesAreTheMembers) {
    Look p;
    visit_field(*find_field("shells"), p, overloaded{[](IntRef k) { k.value = 77; }, [](auto) {}});
    EXPECT_EQ(p.view.shells, 77);
    visit_field(*find_field("model"), p, overloaded{[](EnumRef k) {
        ASSERT_EQ(k.options.size(), 2u);
        EXPECT_EQ(k.options[1], "teapot");
        k.value = 1;
    }, [](auto) {}});
    EXPECT_EQ(p.scene.model, Model::teapot);
    visit_field(*find_field("tip_color"), p, overloaded{[](ColorRef k) { k.value = glm::vec3(0.5f); }, [](auto) {}});
    EXPECT_EQ(p.coats[0].tip_color, glm::vec3(0.5f));
    visit_field(*find_field("light_dir"), p, overloaded{[](Vec3Ref k) { k.value.x = -1; }, [](auto) {}});
    EXPECT_EQ(p.scene.light_dir.x, -1.0f);
    visit_field(*find_field("antialias"), p, overloaded{[](BoolRef k) { k.value = false; }, [](auto) {}});
    EXPECT_FALSE(p.view.antialias);
    visit_field(*find_field("length"), p, overloaded{[](FloatRef k) { k.value = 0.25f; }, [](auto) {}});
    EXPECT_EQ(p.coats[0].length, 0.25f);
    visit_field(*find_field("length_map"), p, overloaded{[](PathRef k) { k.value = "short.png"; }, [](auto) {}});
    EXPECT_EQ(p.coats[0].length_map, "short.png");

    // The const visit sees the same member, read-only.
    const Look& c = p;
    const float* seen = nullptr;
    visit_field(*find_field("length"), c, overloaded{[&](FloatCRef k) { seen = &k.value; }, [](auto) {}});
    EXPECT_EQ(seen, &p.coats[0].length);
}

TEST(FieldVisit, PairVisitComparesTheSameMember) {
    Look a, b;
    b.motion.wind_direction.y = 0.5f;
    b.coats[0].color_map = "fox.png";
    for (const FieldInfo& f : fields()) {
        bool same = visit_field_pair(f, a, b, [](auto ka, auto kb) { return ka.value == kb.value; });
        EXPECT_EQ(same, f.key != "wind_direction" && f.key != "color_map") << f.key;
    }
}

TEST(NumberFormat, StylesKeepTheirTexts) {
    EXPECT_EQ(format_number(0.36f), "0.36");
    EXPECT_EQ(format_number(1000000), "1e+06");
    EXPECT_EQ(format_number(1.01), "1.01");
    EXPECT_EQ(format_number(0.123456789), "0.123457");
    EXPECT_EQ(format_number(0.36f, NumberStyle::exact_float), "0.36");
    EXPECT_EQ(format_number(0.1, NumberStyle::exact_double), "0.1");
    EXPECT_EQ(format_number(0.36f, NumberStyle::exact_double), "0.36000001430511475");
    EXPECT_EQ(format_number(300, NumberStyle::exact_double), "300");
    EXPECT_EQ(format_number(std::numeric_limits<double>::infinity(), NumberStyle::exact_float), "inf");
}

TEST(FieldVisit, AnEnumIsItsIndexToTheTableAndTypedToTheCode) {
    Look p, q;
    q.view.method = Method::march;
    EnumIndex a(p.view.method);
    const EnumIndex b(q.view.method);
    EXPECT_EQ(static_cast<int>(a), 0);
    a = b;  // assigns the value: `a` still views p.view.method
    EXPECT_EQ(p.view.method, Method::march);
    a = 0;
    EXPECT_EQ(p.view.method, Method::shells);
    EXPECT_EQ(q.view.method, Method::march);
    // The table's visit gives every Enum row its index.
    for (const FieldInfo& f : fields())
        if (f.type == FieldType::Enum) {
            const int index = visit_field(f, default_params(), overloaded{[](EnumCRef k) { return static_cast<int>(k.value); },
                                                                          [](auto) { return -1; }});
            EXPECT_GE(index, 0) << f.key;
            EXPECT_LT(index, static_cast<int>(f.options.size()) + (f.path_member ? 1 : 0)) << f.key;
        }
}
