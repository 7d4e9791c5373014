// setting_text.cpp: a setting's command-line text (see header).
#include "params/setting_text.hpp"

#include "params/coats.hpp"
#include "params/field_visit.hpp"
#include "params/number_format.hpp"

namespace furlab {

std::string exact_value(const FieldInfo& f, const Look& look, int coat) {
    auto three = [](const glm::vec3& v) {
        return format_number(v.x, NumberStyle::exact_float) + "," + format_number(v.y, NumberStyle::exact_float) +
               "," + format_number(v.z, NumberStyle::exact_float);
    };
    return visit_field(f, look, coat, overloaded{
        [](FloatCRef k) { return format_number(k.value, NumberStyle::exact_float); },
        [&](ColorCRef k) { return three(k.value); },
        [&](Vec3CRef k) { return three(k.value); },
        [&](auto) { return format_value(f, look, coat); },
    });
}

std::string setting_path(const FieldInfo& f, const Look& look, int coat) {
    if (f.scope != Scope::coat || coat_count(look) == 1) return std::string(f.key);
    return "coats." + std::to_string(std::max(coat, 0)) + "." + std::string(f.key);
}

std::string shell_word(const std::string& text) {
    const bool plain = !text.empty() && text.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                                               "0123456789_./,=:%+-") == std::string::npos;
    if (plain) return text;
    std::string out = "'";
    for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string set_argument(const FieldInfo& f, const Look& look, int coat) {
    return "--set " + shell_word(setting_path(f, look, coat) + "=" + exact_value(f, look, coat));
}

}  // namespace furlab
