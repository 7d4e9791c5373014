// strokes.cpp: strokes files and applying a stroke (see header).
#include "groom/strokes.hpp"

#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace furlab {
namespace {
using json = nlohmann::json;

// A number that is finite as a float: a double past a float's range (1e39) would
// become inf, which the file written back says as null (fuzz-strokes found it in a
// fill's "from", the one point with no range check of its own).
bool number(const json& v, float& out) {
    if (!v.is_number()) return false;
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > static_cast<double>(std::numeric_limits<float>::max())) return false;
    out = static_cast<float>(d);
    return true;
}

bool three(const json& v, glm::vec3& out) {
    if (!v.is_array() || v.size() != 3) return false;
    for (size_t i = 0; i < 3; ++i)
        if (!number(v[i], out[static_cast<int>(i)])) return false;
    return true;
}

// One dab, and its mirror image across x = 0 when asked.
TexelRect dab_twice(GroomMaps& maps, const TexelSurface& surface, const Stroke& s, glm::vec3 at, glm::vec3 way) {
    Dab d;
    d.brush = s.brush;
    d.radius = s.radius;
    d.strength = s.strength;
    d.falloff = s.falloff;
    d.invert = s.invert;
    d.value = s.value;
    d.color = s.color;
    d.active = s.map;
    d.center = at;
    d.direction = way;
    TexelRect changed = apply_dab(maps, surface, d);
    if (s.mirror_x) {
        d.center = surface.nearest_point(glm::vec3(-at.x, at.y, at.z));
        d.direction = glm::vec3(-way.x, way.y, way.z);
        changed.add(apply_dab(maps, surface, d));
    }
    return changed;
}
}  // namespace

// A fill entry into s; its error is "/key: what", for the caller to put the file and
// the entry before.
bool parse_fill(const json& j, Stroke& s, std::string& error) {
    s.is_fill = true;
    Fill& f = s.fill;
    auto bad = [&](const std::string& key, const std::string& what) {
        error = "/" + key + ": " + what;  // the caller puts "FILE: /N" before it
        return false;
    };
    if (!j["fill"].is_string() || !fill_from_name(j["fill"].get<std::string>(), f.kind))
        return bad("fill", "expected one of height, facing_up, facing_down, curvature, distance");
    if (j.contains("map")) {
        const std::string m = j["map"].is_string() ? j["map"].get<std::string>() : "";
        if (m == "length") f.map = GroomMap::length;
        else if (m == "density") f.map = GroomMap::density;
        else if (m == "color") f.map = GroomMap::color;
        else return bad("map", "expected one of length, density, color (a comb is not filled)");
    }
    for (auto [key, target] : {std::pair{"low", &f.low}, std::pair{"high", &f.high}, std::pair{"strength", &f.strength}})
        if (j.contains(key) && (!number(j[key], *target) || *target < 0.0f || *target > 1.0f))
            return bad(key, "expected a number in 0..1");
    if (j.contains("radius") && (!number(j["radius"], f.radius) || f.radius <= 0.0f || f.radius > 4.0f))
        return bad("radius", "expected a number in (0, 4] (model units)");
    if (j.contains("from") && !three(j["from"], f.from)) return bad("from", "expected [x, y, z]");
    if (f.kind == FillKind::distance && !j.contains("from")) return bad("from", "a distance fill needs its point [x, y, z]");
    for (const auto& [key, value] : j.items())
        if (key != "fill" && key != "map" && key != "low" && key != "high" && key != "strength" && key != "radius" &&
            key != "from" && key != "coat")
            return bad(key, "not a fill's key");
    return true;
}

bool parse_strokes(std::string_view text, const std::string& file, std::vector<Stroke>& out, std::string& error) {
    auto fail = [&](const std::string& where, const std::string& what) {
        error = file + ": " + where + ": " + what;
        return false;
    };
    json doc;
    try {
        doc = json::parse(text);
    } catch (const json::exception& e) {
        // nlohmann says where: "[json.exception.parse_error.101] parse error at line 1,
        // column 39: syntax error ...", or a number past a double's range.
        const std::string what = e.what();
        const size_t bracket = what.find("] ");
        error = file + ": not JSON: " + (bracket == std::string::npos ? what : what.substr(bracket + 2));
        return false;
    }
    if (!doc.is_array()) return fail("/", "expected an array of strokes");
    size_t points = 0;
    out.clear();
    for (size_t i = 0; i < doc.size(); ++i) {
        const json& j = doc[i];
        const std::string at = "/" + std::to_string(i);
        if (!j.is_object()) return fail(at, "expected a stroke (an object)");
        Stroke s;
        if (j.contains("fill")) {
            if (!parse_fill(j, s, error)) {
                error = file + ": " + at + error;
                return false;
            }
            // Range-checked before the narrowing (4294967297 is not coat 1).
            if (j.contains("coat") &&
                (!j["coat"].is_number_integer() || j["coat"].get<int64_t>() < 0 || j["coat"].get<int64_t>() > 3))
                return fail(at + "/coat", "expected a coat's index, 0..3");
            s.coat = j.contains("coat") ? static_cast<int>(j["coat"].get<int64_t>()) : -1;
            out.push_back(std::move(s));
            continue;
        }
        if (!j.contains("brush") || !j["brush"].is_string() || !brush_from_name(j["brush"].get<std::string>(), s.brush))
            return fail(at + "/brush", "expected one of comb, length, cut, density, color, puff, smooth, erase");
        if (j.contains("radius") && (!number(j["radius"], s.radius) || s.radius <= 0.0f || s.radius > 2.0f))
            return fail(at + "/radius", "expected a number in (0, 2] (model units; the model's radius is 1)");
        if (j.contains("strength") && (!number(j["strength"], s.strength) || s.strength < 0.0f || s.strength > 1.0f))
            return fail(at + "/strength", "expected a number in 0..1");
        if (j.contains("falloff") && (!number(j["falloff"], s.falloff) || s.falloff < 0.0f || s.falloff > 1.0f))
            return fail(at + "/falloff", "expected a number in 0..1 (1 soft, 0 a hard edge)");
        if (j.contains("value") && (!number(j["value"], s.value) || s.value < 0.0f || s.value > 1.0f))
            return fail(at + "/value", "expected a number in 0..1 (the length a cut leaves)");
        if (j.contains("color") && (!three(j["color"], s.color) || glm::min(s.color, 0.0f) != glm::vec3(0.0f) ||
                                    glm::max(s.color, 1.0f) != glm::vec3(1.0f)))
            return fail(at + "/color", "expected [r, g, b] in 0..1");
        if (j.contains("mirror_x")) {
            if (!j["mirror_x"].is_boolean()) return fail(at + "/mirror_x", "expected true or false");
            s.mirror_x = j["mirror_x"].get<bool>();
        }
        if (j.contains("invert")) {
            if (!j["invert"].is_boolean()) return fail(at + "/invert", "expected true or false");
            s.invert = j["invert"].get<bool>();
        }
        if (j.contains("coat")) {
            if (!j["coat"].is_number_integer() || j["coat"].get<int64_t>() < 0 || j["coat"].get<int64_t>() > 3)
                return fail(at + "/coat", "expected a coat's index, 0..3");
            s.coat = static_cast<int>(j["coat"].get<int64_t>());
        }
        if (j.contains("map")) {
            const std::string m = j["map"].is_string() ? j["map"].get<std::string>() : "";
            if (m == "comb") s.map = GroomMap::comb;
            else if (m == "length") s.map = GroomMap::length;
            else if (m == "density") s.map = GroomMap::density;
            else if (m == "color") s.map = GroomMap::color;
            else return fail(at + "/map", "expected one of comb, length, density, color");
        }
        if (!j.contains("points") || !j["points"].is_array() || j["points"].empty())
            return fail(at + "/points", "expected an array of points [x, y, z]");
        for (size_t k = 0; k < j["points"].size(); ++k) {
            glm::vec3 p;
            if (!three(j["points"][k], p) || glm::length(p) > 100.0f)
                return fail(at + "/points/" + std::to_string(k), "expected [x, y, z], finite, within 100 of the model");
            s.points.push_back(p);
        }
        if ((points += s.points.size()) > kStrokesMaxPoints)
            return fail(at + "/points", "more than " + std::to_string(kStrokesMaxPoints) + " points in all");
        for (const auto& [key, value] : j.items())
            if (key != "brush" && key != "radius" && key != "strength" && key != "points" && key != "mirror_x" &&
                key != "color" && key != "value" && key != "coat" && key != "invert" && key != "map" &&
                key != "falloff")
                return fail(at + "/" + key, "not a stroke's key");
        out.push_back(std::move(s));
    }
    return true;
}

std::string strokes_to_json(const std::vector<Stroke>& strokes) {
    json doc = json::array();
    for (const Stroke& s : strokes) {
        if (s.is_fill) {
            json j = {{"fill", fill_name(s.fill.kind)}, {"map", groom_map_name(s.fill.map)}, {"low", s.fill.low},
                      {"high", s.fill.high}, {"strength", s.fill.strength}};
            if (s.fill.kind == FillKind::distance) {
                j["from"] = {s.fill.from.x, s.fill.from.y, s.fill.from.z};
                j["radius"] = s.fill.radius;
            }
            if (s.coat >= 0) j["coat"] = s.coat;
            doc.push_back(j);
            continue;
        }
        json j = {{"brush", brush_name(s.brush)}, {"radius", s.radius}, {"strength", s.strength}};
        json pts = json::array();
        for (const glm::vec3& p : s.points) pts.push_back({p.x, p.y, p.z});
        j["points"] = pts;
        if (s.mirror_x) j["mirror_x"] = true;
        if (s.falloff != 1.0f) j["falloff"] = s.falloff;
        if (s.brush == Brush::color) j["color"] = {s.color.r, s.color.g, s.color.b};
        if (s.brush == Brush::cut) j["value"] = s.value;
        if (s.coat >= 0) j["coat"] = s.coat;
        if (s.invert) j["invert"] = true;
        if (s.brush == Brush::smooth || s.brush == Brush::erase) j["map"] = groom_map_name(s.map);
        doc.push_back(j);
    }
    return doc.dump(2) + "\n";
}

TexelRect apply_stroke(GroomMaps& maps, const TexelSurface& surface, const Stroke& stroke) {
    if (stroke.is_fill) return apply_fill(maps, surface, stroke.fill);
    StrokePainter painter(stroke);
    TexelRect changed;
    for (const glm::vec3& p : stroke.points) changed.add(painter.add(maps, surface, p));
    changed.add(painter.finish(maps, surface));
    return changed;
}

StrokePainter::StrokePainter(Stroke settings) : stroke_(std::move(settings)) { stroke_.points.clear(); }

TexelRect StrokePainter::add(GroomMaps& maps, const TexelSurface& surface, glm::vec3 point) {
    TexelRect changed;
    // The same point again (a frame where the cursor stood still) adds nothing.
    if (finished_ || (!stroke_.points.empty() && stroke_.points.back() == point)) return changed;
    const glm::vec3 b = surface.nearest_point(point);
    stroke_.points.push_back(point);
    if (stroke_.points.size() == 1) {
        last_ = b;
        return changed;
    }
    const glm::vec3 a = last_;
    last_ = b;
    const float len = glm::length(b - a);
    if (len < 1e-7f) return changed;
    const float spacing = std::max(stroke_.radius * 0.25f, 1e-4f);
    const glm::vec3 way = (b - a) / len;
    float at = carry_;
    for (; at <= len; at += spacing) {
        // Between two points the dab goes back onto the surface, which a chord leaves.
        const glm::vec3 c = surface.nearest_point(a + way * at);
        changed.add(dab_twice(maps, surface, stroke_, c, way));
    }
    carry_ = at - len;
    return changed;
}

TexelRect StrokePainter::finish(GroomMaps& maps, const TexelSurface& surface) {
    TexelRect changed;
    if (finished_) return changed;
    finished_ = true;
    if (stroke_.is_fill) return apply_fill(maps, surface, stroke_.fill);
    // A click without a drag: one dab where it was, with no way for a comb.
    if (stroke_.points.size() == 1) changed = dab_twice(maps, surface, stroke_, last_, glm::vec3(0.0f));
    return changed;
}

}  // namespace furlab
