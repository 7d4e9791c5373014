// coats.cpp: the coats of a look (see coats.hpp), and the comparisons of looks,
// which run over every coat.
#include "params/coats.hpp"

#include "params/field_visit.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <charconv>
#include <variant>

namespace furlab {

int coat_count(const FurParams& look) { return 1 + static_cast<int>(look.extra_coats.size()); }

FurParams& coat_holder(FurParams& look, int i) {
    return i <= 0 ? look : look.extra_coats.at(static_cast<size_t>(i - 1));
}
const FurParams& coat_holder(const FurParams& look, int i) {
    return i <= 0 ? look : look.extra_coats.at(static_cast<size_t>(i - 1));
}

void copy_coat_fields(FurParams& to, const FurParams& from) {
    for (const FieldInfo& f : fields()) {
        if (f.scope != Scope::coat) continue;
        std::visit([&](auto member) { to.*member = from.*member; }, f.member);
        if (f.path_member) to.*f.path_member = from.*f.path_member;
    }
    to.coat_name = from.coat_name;
    to.coat_visible = from.coat_visible;
}

FurParams coat_params(const FurParams& look, int i) {
    FurParams out = look;
    out.extra_coats.clear();
    if (i > 0) copy_coat_fields(out, coat_holder(look, i));
    return out;
}

void store_coat(FurParams& look, int i, const FurParams& coat) { copy_coat_fields(coat_holder(look, i), coat); }

bool insert_coat(FurParams& look, int at, const FurParams& coat) {
    const int n = coat_count(look);
    if (n >= kMaxCoats || at < 0 || at > n) return false;
    // Coat 0 lives in the look itself: inserting below it moves it up into the list.
    FurParams held;
    copy_coat_fields(held, coat);
    if (at == 0) {
        FurParams old_first;
        copy_coat_fields(old_first, look);
        look.extra_coats.insert(look.extra_coats.begin(), old_first);
        copy_coat_fields(look, held);
    } else {
        look.extra_coats.insert(look.extra_coats.begin() + (at - 1), held);
    }
    return true;
}

bool remove_coat(FurParams& look, int i) {
    const int n = coat_count(look);
    if (n <= 1 || i < 0 || i >= n) return false;
    if (i == 0) {
        copy_coat_fields(look, look.extra_coats.front());
        look.extra_coats.erase(look.extra_coats.begin());
    } else {
        look.extra_coats.erase(look.extra_coats.begin() + (i - 1));
    }
    return true;
}

bool move_coat(FurParams& look, int from, int to) {
    const int n = coat_count(look);
    if (from < 0 || from >= n || to < 0 || to >= n || from == to) return false;
    FurParams moving = coat_params(look, from);
    remove_coat(look, from);
    return insert_coat(look, to, moving);
}

FurParams coat_template(const FurParams& look, int like, CoatTemplate kind) {
    FurParams c = coat_params(look, like);
    if (kind == CoatTemplate::undercoat) {
        // Wool: half as long, dense and fine, little shine, a shade darker.
        c.coat_name = "undercoat";
        c.length = std::max(0.01f, c.length * 0.55f);
        c.frequency = std::min(2000.0f, c.frequency * 1.5f);
        c.density = 1.0f;
        c.specular = std::min(c.specular, 0.1f);
        c.primary_strength *= 0.3f;
        c.secondary_strength *= 0.3f;
        c.root_color *= 0.8f;
        c.tip_color *= 0.85f;
    } else {
        // Guard hairs: longer, sparse thin strands that taper, with a strand's highlight.
        c.coat_name = "guard hairs";
        c.length = std::min(0.5f, c.length * 1.5f);
        c.pattern = Pattern::strands;
        c.density = 0.35f;
        c.thickness = 0.16f;
        c.taper = 0.9f;
        c.length_variation = 0.4f;
        c.lighting = Lighting::kajiya_kay;
        c.tip_color = glm::min(glm::vec3(1.0f), c.tip_color * 1.1f);
    }
    c.coat_name = unused_coat_name(look, c.coat_name);
    c.coat_visible = true;
    return c;
}

std::string unused_coat_name(const FurParams& look, std::string_view wanted) {
    auto taken = [&](const std::string& name) {
        for (int i = 0; i < coat_count(look); ++i)
            if (coat_holder(look, i).coat_name == name) return true;
        return false;
    };
    std::string name(wanted.empty() ? "coat" : wanted);
    for (int n = 2; taken(name); ++n) name = std::string(wanted.empty() ? "coat" : wanted) + " " + std::to_string(n);
    return name;
}

bool coat_draws(const FurParams& look, int i) {
    const FurParams& c = coat_holder(look, i);
    return c.coat_visible && c.length > 0.0f;
}

float fur_reach(const FurParams& look) {
    float reach = -1.0f;
    for (int i = 0; i < coat_count(look); ++i)
        if (coat_holder(look, i).coat_visible) reach = std::max(reach, coat_holder(look, i).length);
    return reach < 0.0f ? look.length : reach;
}

bool split_coat_path(const FurParams& look, std::string_view path, int& coat, std::string_view& rest,
                     std::string& error) {
    coat = -1;
    rest = path;
    if (path.substr(0, 6) != "coats.") return true;
    const std::string_view tail = path.substr(6);
    const size_t dot = tail.find('.');
    int index = -1;
    const std::string_view number = tail.substr(0, dot);
    auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), index);
    if (dot == std::string_view::npos || ec != std::errc() || end != number.data() + number.size() || index < 0) {
        error = std::string(path) + ": expected coats.N.key, N a coat's number from 0";
        return false;
    }
    if (index >= coat_count(look)) {
        error = std::string(path) + ": there is no coat " + std::to_string(index) + " (the look has " +
                std::to_string(coat_count(look)) + (coat_count(look) == 1 ? " coat, 0)" : " coats, 0.." +
                std::to_string(coat_count(look) - 1) + ")");
        return false;
    }
    coat = index;
    rest = tail.substr(dot + 1);
    return true;
}

const FieldInfo* find_setting(const FurParams& look, std::string_view path, int& coat, std::string& error) {
    std::string_view key;
    if (!split_coat_path(look, path, coat, key, error)) return nullptr;
    const FieldInfo* f = find_field(key);
    if (f && coat >= 0 && f->scope != Scope::coat) {
        error = std::string(path) + ": " + std::string(f->key) + " is the look's (" + scope_name(f->scope) +
                "), not a coat's; set it as " + std::string(f->key) + "=...";
        coat = -1;
        return nullptr;
    }
    return f;
}

std::string json_pointer(const FieldInfo& field, int coat) {
    if (field.scope == Scope::coat) return "/coats/" + std::to_string(std::max(coat, 0)) + "/" + std::string(field.key);
    return "/" + std::string(scope_name(field.scope)) + "/" + std::string(field.key);
}

// Comparisons: the look's fields (the first coat's among them), then each further
// coat's coat fields, names and visibility.

namespace {
template <class SameField> bool same_over_coats(const FurParams& a, const FurParams& b, SameField same) {
    for (const FieldInfo& f : fields())
        if (!same(f, a, b)) return false;
    if (a.coat_name != b.coat_name || a.coat_visible != b.coat_visible) return false;
    if (a.extra_coats.size() != b.extra_coats.size()) return false;
    for (size_t i = 0; i < a.extra_coats.size(); ++i) {
        const FurParams &ca = a.extra_coats[i], &cb = b.extra_coats[i];
        if (ca.coat_name != cb.coat_name || ca.coat_visible != cb.coat_visible) return false;
        for (const FieldInfo& f : fields())
            if (f.scope == Scope::coat && !same(f, ca, cb)) return false;
    }
    return a.shader_params == b.shader_params;
}
}  // namespace

bool equal_as_saved(const FurParams& a, const FurParams& b) {
    return same_over_coats(a, b, [](const FieldInfo& f, const FurParams& x, const FurParams& y) {
        return format_value(f, x) == format_value(f, y);
    });
}

bool is_scene_field(const FieldInfo& field) {
    return field.key == "model" || field.key == "up_axis" || field.key == "model_rotation";
}

bool same_look(const FurParams& a, const FurParams& b) {
    return same_over_coats(a, b, [](const FieldInfo& f, const FurParams& x, const FurParams& y) {
        return is_scene_field(f) || format_value(f, x) == format_value(f, y);
    });
}

FurParams keeping_scene(FurParams preset, const FurParams& current) {
    if (preset.model != Model::sphere) return preset;
    preset.model = current.model;
    preset.model_path = current.model_path;
    preset.up_axis = current.up_axis;
    preset.model_rotation = current.model_rotation;
    return preset;
}

bool exactly_equal(const FurParams& a, const FurParams& b) {
    return same_over_coats(a, b, [](const FieldInfo& f, const FurParams& x, const FurParams& y) {
        if (!visit_field_pair(f, x, y, [](auto ka, auto kb) { return ka.value == kb.value; })) return false;
        return !f.path_member || x.*f.path_member == y.*f.path_member;
    });
}

}  // namespace furlab
