// param_search.cpp: case-insensitive word matching over a field's texts (see header).
#include "ui/param_search.hpp"

#include <algorithm>
#include <cctype>
#include <string>
#include <utility>

namespace furlab {
namespace {

// Lower case, with British spellings made American, so that "colour" finds "color_map"
// and "Tint"'s "colour" and "grey" finds "gray" (and the other way round).
std::string folded(std::string_view text) {
    std::string s(text);
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    static const std::pair<std::string_view, std::string_view> kSpellings[] = {
        {"colour", "color"}, {"grey", "gray"}, {"normalis", "normaliz"}, {"centre", "center"}};
    for (const auto& [british, american] : kSpellings)
        for (size_t at = s.find(british); at != std::string::npos; at = s.find(british, at + american.size()))
            s.replace(at, british.size(), american);
    return s;
}

bool contains(std::string_view text, std::string_view word) { return folded(text).find(folded(word)) != std::string::npos; }

}  // namespace

bool field_matches(const FieldInfo& field, std::string_view query) {
    size_t i = 0;
    while (i < query.size()) {
        while (i < query.size() && std::isspace(static_cast<unsigned char>(query[i]))) ++i;
        size_t j = i;
        while (j < query.size() && !std::isspace(static_cast<unsigned char>(query[j]))) ++j;
        if (j > i) {
            const std::string_view word = query.substr(i, j - i);
            if (!contains(field.label, word) && !contains(field.key, word) && !contains(field.group, word) &&
                !contains(field.description, word))
                return false;
        }
        i = j;
    }
    return true;
}

}  // namespace furlab
