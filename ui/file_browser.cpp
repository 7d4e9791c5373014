// file_browser.cpp: the file browser for models and maps (see file_browser.hpp): the
// listing, the typed path, the window. No GL, no GLFW.
#include "ui/file_browser.hpp"

#include "params/fur_params.hpp"

#include <imgui.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

namespace furlab {

namespace fs = std::filesystem;

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// Folders, and paths typed, made absolute and normal so that ".." goes up by name.
fs::path normal(const fs::path& p) {
    std::error_code ec;
    fs::path a = fs::absolute(p, ec);
    if (ec) a = p;
    a = a.lexically_normal();
    if (a.has_relative_path() && a.filename().empty()) a = a.parent_path();  // no trailing "/"
    return a;
}

}  // namespace

bool is_image_file_name(const std::string& name) {
    const std::string ext = lower(fs::path(name).extension().string());
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

namespace {
bool is_chosen_kind(const std::string& name, BrowseFor what) {
    return what == BrowseFor::map ? is_image_file_name(name) : is_mesh_file_name(name);
}
}  // namespace

bool is_mesh_file_name(const std::string& name) {
    static const std::array<const char*, 7> kExt = {".obj", ".gltf", ".glb", ".fbx", ".ply", ".stl", ".dae"};
    const std::string ext = lower(fs::path(name).extension().string());
    for (const char* e : kExt)
        if (ext == e) return true;
    return false;
}

std::vector<BrowserEntry> list_folder(const fs::path& folder, std::string& error, BrowseFor what) {
    std::vector<BrowserEntry> folders, files;
    std::error_code ec;
    fs::directory_iterator it(folder, fs::directory_options::skip_permission_denied, ec);
    if (ec) {
        error = folder.string() + ": " + ec.message();
        return {};
    }
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) break;
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        std::error_code type_ec;
        if (it->is_directory(type_ec)) folders.push_back({name, true});
        else if (it->is_regular_file(type_ec) && is_chosen_kind(name, what)) files.push_back({name, false});
    }
    auto by_name = [](const BrowserEntry& a, const BrowserEntry& b) { return a.name < b.name; };
    std::sort(folders.begin(), folders.end(), by_name);
    std::sort(files.begin(), files.end(), by_name);
    std::vector<BrowserEntry> out;
    if (normal(folder).has_relative_path()) out.push_back({"..", true});
    out.insert(out.end(), folders.begin(), folders.end());
    out.insert(out.end(), files.begin(), files.end());
    error.clear();
    return out;
}

void remember_model(std::vector<std::string>& recent, const std::string& path) {
    recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
    recent.insert(recent.begin(), path);
    if (recent.size() > kRecentModels) recent.resize(kRecentModels);
}

void browse_to(FileBrowserState& s, const fs::path& folder) {
    s.folder = normal(folder);
    std::snprintf(s.typed, sizeof s.typed, "%s", s.folder.string().c_str());
    s.entries = list_folder(s.folder, s.error, s.what);
}

void open_file_browser(FileBrowserState& s, const fs::path& folder, BrowseFor what) {
    std::error_code ec;
    s.what = what;
    browse_to(s, fs::is_directory(folder, ec) ? folder : fs::current_path(ec));
    s.open = true;
    s.focus_path = true;
}

std::optional<std::string> enter_path(FileBrowserState& s, const std::string& text) {
    if (text.empty()) return std::nullopt;
    fs::path p(text);
    if (p.is_relative()) p = s.folder / p;
    p = normal(p);
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
        browse_to(s, p);
        return std::nullopt;
    }
    if (!fs::exists(p, ec)) s.error = p.string() + ": no such file or folder";
    else if (!is_chosen_kind(p.filename().string(), s.what))
        s.error = p.filename().string() + (s.what == BrowseFor::map ? ": not an image furlab reads as a map (PNG or JPEG)"
                                                                    : ": not a mesh file (OBJ, glTF, GLB, FBX, PLY, STL or Collada)");
    else return p.string();
    return std::nullopt;
}

namespace {

// A map browser's right-hand column: the image under the pointer, fitted, with its
// size; or why it cannot be shown.
void draw_preview(const FileBrowserState& s) {
    if (s.pointed.empty()) {
        ImGui::TextDisabled("Point at an image");
        ImGui::TextDisabled("to see it here.");
        return;
    }
    ImGui::TextUnformatted(fs::path(s.pointed).filename().string().c_str());
    if (s.preview_of == s.pointed && s.preview.texture) {
        const float room = ImGui::GetContentRegionAvail().x;
        const float scale = std::min(room / static_cast<float>(s.preview.width), room / static_cast<float>(s.preview.height));
        ImGui::Image(s.preview.texture, ImVec2(s.preview.width * scale, s.preview.height * scale));
        ImGui::TextDisabled("%d x %d pixels", s.preview.width, s.preview.height);
    } else if (s.preview_of == s.pointed && !s.preview_note.empty()) {
        ImGui::PushTextWrapPos(0.0f);
        ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", s.preview_note.c_str());
        ImGui::PopTextWrapPos();
    } else {
        ImGui::TextDisabled("reading...");
    }
}

}  // namespace

std::optional<std::string> draw_file_browser(FileBrowserState& s) {
    if (!s.open) return std::nullopt;
    std::optional<std::string> chosen;
    const bool map = s.what == BrowseFor::map;
    s.rects.clear();
    const float em = ImGui::GetFontSize();
    ImGui::SetNextWindowSize(ImVec2((map ? 44 : 34) * em, 26 * em), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    std::string title = "Open model";
    if (map) {
        const FieldInfo* f = find_field(s.field);
        title = std::string("Choose a map: ") + (f ? std::string(f->label) : s.field) + "###map browser";
    }
    if (ImGui::Begin(title.c_str(), &s.open, ImGuiWindowFlags_NoCollapse)) {
        ImGui::SetNextItemWidth(-1);
        if (s.focus_path) {
            ImGui::SetKeyboardFocusHere();
            s.focus_path = false;
        }
        // Selected whole when it takes the keyboard, so a typed path replaces the folder
        // shown (a second click places the cursor to edit part of it).
        if (ImGui::InputText("##path", s.typed, sizeof s.typed,
                             ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll))
            chosen = enter_path(s, s.typed);
        s.path_rect = WidgetRect::of_last_item();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip(map ? "Type a folder or an image file and press Enter" : "Type a folder or a mesh file and press Enter");
        if (!s.error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.4f, 1.0f), "%s", s.error.c_str());
        if (map) {
            if (ImGui::Button("No map")) chosen = std::string();
            s.rects["No map"] = WidgetRect::of_last_item();
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("Clear the field: the coat draws without this map");
            ImGui::SameLine();
            if (ImGui::Button("Export UV layout")) s.uv_layout_asked = true;
            s.rects["Export UV layout"] = WidgetRect::of_last_item();
            if (ImGui::IsItemHovered())
                ImGui::SetTooltip("Write a PNG of the model's faces over its texture, at this map's size, to paint on");
        }
        const float recent_h = s.recent.empty() || map ? 0.0f : (s.recent.size() + 1.5f) * ImGui::GetTextLineHeightWithSpacing();
        const float list_w = map ? ImGui::GetContentRegionAvail().x * 0.55f : 0.0f;
        ImGui::BeginChild("##entries", ImVec2(list_w, -recent_h), true);
        std::optional<fs::path> go;
        for (const BrowserEntry& e : s.entries) {
            const std::string label = e.folder ? e.name + "/" : e.name;
            // One click: a folder is gone into, a file is chosen (a browser for one kind of file).
            if (ImGui::Selectable(label.c_str())) {
                if (e.folder) go = e.name == ".." ? s.folder.parent_path() : s.folder / e.name;
                else chosen = (s.folder / e.name).string();
            }
            s.rects[e.name] = WidgetRect::of_last_item();
            if (!e.folder && ImGui::IsItemHovered()) s.pointed = (s.folder / e.name).string();
        }
        if (s.entries.empty() && s.error.empty())
            ImGui::TextDisabled(map ? "no folders or images here" : "no folders or mesh files here");
        ImGui::EndChild();
        if (map) {
            ImGui::SameLine();
            ImGui::BeginChild("##preview", ImVec2(0, 0), true);
            draw_preview(s);
            ImGui::EndChild();
        }
        if (go) browse_to(s, *go);
        if (!s.recent.empty() && !map) {
            ImGui::TextDisabled("recent models");
            for (const std::string& r : s.recent) {
                ImGui::PushID(r.c_str());
                if (ImGui::Selectable(fs::path(r).filename().string().c_str())) chosen = r;
                if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r.c_str());
                ImGui::PopID();
            }
        }
    }
    ImGui::End();
    if (chosen) s.open = false;
    return chosen;
}

}  // namespace furlab
