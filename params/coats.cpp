// coats.cpp: the coats of a look (see coats.hpp), and the comparisons of looks,
// which run over every coat.
#include "params/coats.hpp"

#include "params/field_visit.hpp"

#include <glm/common.hpp>

#include <algorithm>
#include <stdexcept>
#include <charconv>
#include <variant>

namespace furlab {

int coat_count(const Look& look) { return static_cast<int>(look.coats.size()); }

Coat& coat_holder(Look& look, int i) { return look.coats.at(static_cast<size_t>(std::max(i, 0))); }
const Coat& coat_holder(const Look& look, int i) { return look.coats.at(static_cast<size_t>(std::max(i, 0))); }

Look coat_params(const Look& look, int i) {
    Look out;
    out.scene = look.scene;
    out.coats = {coat_holder(look, i)};
    out.motion = look.motion;
    out.view = look.view;
    out.shader_params = look.shader_params;
    return out;
}

void store_coat(Look& look, int i, const Coat& coat) { coat_holder(look, i) = coat; }

bool insert_coat(Look& look, int at, const Coat& coat) {
    const int n = coat_count(look);
    if (n >= kMaxCoats || at < 0 || at > n) return false;
    const Coat copy = coat;  // `coat` may be one of look's own
    look.coats.insert(look.coats.begin() + at, copy);
    return true;
}

bool remove_coat(Look& look, int i) {
    const int n = coat_count(look);
    if (n <= 1 || i < 0 || i >= n) return false;
    look.coats.erase(look.coats.begin() + i);
    return true;
}

bool move_coat(Look& look, int from, int to) {
    const int n = coat_count(look);
    if (from < 0 || from >= n || to < 0 || to >= n || from == to) return false;
    const Coat moving = look.coats[static_cast<size_t>(from)];
    remove_coat(look, from);
    return insert_coat(look, to, moving);
}

Coat coat_template(const Look& look, int like, CoatTemplate kind) {
    Coat c = coat_holder(look, like);
    if (kind == CoatTemplate::undercoat) {
        // Wool: half as long, dense and fine, little shine, a shade darker.
        c.name = "undercoat";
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
        c.name = "guard hairs";
        c.length = std::min(0.5f, c.length * 1.5f);
        c.pattern = Pattern::strands;
        c.density = 0.35f;
        c.thickness = 0.16f;
        c.taper = 0.9f;
        c.length_variation = 0.4f;
        c.lighting = Lighting::kajiya_kay;
        c.tip_color = glm::min(glm::vec3(1.0f), c.tip_color * 1.1f);
    }
    c.name = unused_coat_name(look, c.name);
    c.visible = true;
    return c;
}

std::string unused_coat_name(const Look& look, std::string_view wanted) {
    auto taken = [&](const std::string& name) {
        for (int i = 0; i < coat_count(look); ++i)
            if (coat_holder(look, i).name == name) return true;
        return false;
    };
    std::string name(wanted.empty() ? "coat" : wanted);
    for (int n = 2; taken(name); ++n) name = std::string(wanted.empty() ? "coat" : wanted) + " " + std::to_string(n);
    return name;
}

bool coat_draws(const Look& look, int i) {
    const Coat& c = coat_holder(look, i);
    return c.visible && c.length > 0.0f;
}

float fur_reach(const Look& look) {
    float reach = -1.0f;
    for (int i = 0; i < coat_count(look); ++i)
        if (coat_holder(look, i).visible) reach = std::max(reach, coat_holder(look, i).length);
    return reach < 0.0f ? look.coats[0].length : reach;
}

bool split_coat_path(const Look& look, std::string_view path, int& coat, std::string_view& rest,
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

const FieldInfo* find_setting(const Look& look, std::string_view path, int& coat, std::string& error) {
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

// Comparisons: the look's own fields, then each coat's fields, name and visibility.

namespace {
// `same(f, a, b, coat)` on every look-level field once, then on every coat's fields.
template <class SameField> bool same_over_coats(const Look& a, const Look& b, SameField same) {
    if (a.coats.size() != b.coats.size()) return false;
    for (const FieldInfo& f : fields())
        if (f.scope != Scope::coat && !same(f, a, b, 0)) return false;
    for (int i = 0; i < coat_count(a); ++i) {
        const Coat &ca = coat_holder(a, i), &cb = coat_holder(b, i);
        if (ca.name != cb.name || ca.visible != cb.visible) return false;
        for (const FieldInfo* f : field_table<Coat>())
            if (!same(*f, a, b, i)) return false;
    }
    return a.shader_params == b.shader_params;
}
}  // namespace

bool equal_as_saved(const Look& a, const Look& b) {
    return same_over_coats(a, b, [](const FieldInfo& f, const Look& x, const Look& y, int c) {
        return format_value(f, x, c) == format_value(f, y, c);
    });
}

bool is_scene_field(const FieldInfo& field) {
    return field.key == "model" || field.key == "up_axis" || field.key == "model_rotation" ||
           field.key == "animation" || field.key == "animation_time" || field.key == "animation_speed";
}

bool same_look(const Look& a, const Look& b) {
    return same_over_coats(a, b, [](const FieldInfo& f, const Look& x, const Look& y, int c) {
        return is_scene_field(f) || format_value(f, x, c) == format_value(f, y, c);
    });
}

Look keeping_scene(Look preset, const Look& current) {
    if (preset.scene.model != Model::sphere) return preset;
    preset.scene.model = current.scene.model;
    preset.scene.model_path = current.scene.model_path;
    preset.scene.up_axis = current.scene.up_axis;
    preset.scene.model_rotation = current.scene.model_rotation;
    preset.scene.animation = current.scene.animation;  // the model's clip, with the model
    preset.scene.animation_time = current.scene.animation_time;
    preset.scene.animation_speed = current.scene.animation_speed;
    return preset;
}

bool exactly_equal(const Look& a, const Look& b) {
    return same_over_coats(a, b, [](const FieldInfo& f, const Look& x, const Look& y, int c) {
        if (f.scope == Scope::coat)
            return visit_field_pair(f, coat_holder(x, c), coat_holder(y, c),
                                    [](auto ka, auto kb) { return ka.value == kb.value; });
        if (!visit_field_pair(f, x, y, [](auto ka, auto kb) { return ka.value == kb.value; })) return false;
        return !f.path_member || x.scene.*f.path_member == y.scene.*f.path_member;
    });
}

}  // namespace furlab
