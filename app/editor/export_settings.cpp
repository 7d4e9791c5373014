// export_settings.cpp: checking the export dialog's settings (see header).
#include "app/editor/export_settings.hpp"

#include "params/setting_text.hpp"

#include "params/coats.hpp"
#include "params/field_visit.hpp"
#include "params/number_format.hpp"

#include <glm/trigonometric.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace furlab::cli {

namespace fs = std::filesystem;

std::string expand_home(const std::string& path) {
    const char* home = std::getenv("HOME");
    if (!home || !*home || !(path == "~" || path.rfind("~/", 0) == 0)) return path;
    return std::string(home) + path.substr(1);
}

std::string default_export_path(const std::string& preset_path, ExportFormat format,
                                const std::string& last_folder) {
    const std::string name = preset_path.empty() ? "furlab-turntable" : fs::path(preset_path).stem().string() + "-turntable";
    std::string stem = "~/" + name;
    std::error_code ec;
    if (!last_folder.empty() && fs::is_directory(expand_home(last_folder), ec))
        stem = (fs::path(last_folder) / name).string();
    else if (!preset_path.empty())
        stem = (fs::path(preset_path).parent_path() / name).string();
    return path_for_format(stem, format);
}

std::optional<ExportSettings> export_settings_from(const ExportDialogState& d, ExportKind& kind,
                                                   std::string& message) {
    if (d.frames < 1 || d.frames > kMaxExportFrames) {
        message = "frames: " + std::to_string(d.frames) + " is not 1 to " + std::to_string(kMaxExportFrames);
        return std::nullopt;
    }
    if (!(d.fps > 0.0f && d.fps <= 240.0f)) {
        message = "frames per second: more than 0 and at most 240";
        return std::nullopt;
    }
    if (d.width < 1 || d.height < 1 || d.width > kMaxExportSize || d.height > kMaxExportSize) {
        message = "size: " + std::to_string(d.width) + "x" + std::to_string(d.height) + " is not 1 to " +
                  std::to_string(kMaxExportSize) + " pixels a side";
        return std::nullopt;
    }
    const std::string path = expand_home(d.path);
    if (path.empty()) {
        message = "file: name the file to write";
        return std::nullopt;
    }
    const bool webp = path.size() >= 5 && path.compare(path.size() - 5, 5, ".webp") == 0;
    if (d.format == ExportFormat::webp && !webp) {
        message = "file: an animated WebP's name ends in .webp";
        return std::nullopt;
    }
    if (d.format == ExportFormat::png_sequence && (webp || path.find('%') == std::string::npos)) {
        message = "file: a PNG sequence needs %03d in the name for the frame number (turn-%03d.png)";
        return std::nullopt;
    }
    const fs::path dir = fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path();
    std::error_code ec;
    const fs::file_status st = fs::status(dir, ec);
    if (!fs::exists(st)) {
        message = "file: the folder " + dir.string() + " does not exist";
        return std::nullopt;
    }
    if (!fs::is_directory(st)) {
        message = "file: " + dir.string() + " is not a folder";
        return std::nullopt;
    }
    if (fs::is_directory(fs::status(path, ec))) {
        message = "file: " + path + " is a folder";
        return std::nullopt;
    }
    ExportSettings s{d.frames, d.fps, true, d.degrees, path};
    std::string error;
    const auto checked = check_export(s, error);
    if (!checked) {
        // The command line's words name its option; the dialog's field is "file".
        const std::string opt = "--out " + path + ": ";
        message = "file: " + (error.rfind(opt, 0) == 0 ? error.substr(opt.size()) : error);
        return std::nullopt;
    }
    kind = *checked;
    return s;
}

std::string export_command(const ExportSettings& s, const Look& look, const Camera& camera, int width,
                           int height, const std::string& shader_dir, bool& left_out) {
    // %.17g: a double that reads back as itself; the camera's float angles go through
    // degrees in double, and come back to the same float.
    auto num = [](double v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.17g", v);
        return std::string(buf);
    };
    auto flt = [](float v) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
        return std::string(buf);
    };
    std::string cmd = "furlab render --size " + std::to_string(width) + "x" + std::to_string(height) +
                      " --frames " + std::to_string(s.frames) + " --fps " + num(s.fps);
    if (s.turntable) cmd += " --turntable " + num(s.degrees);
    cmd += " --view " + num(glm::degrees(static_cast<double>(camera.yaw))) + "," +
           num(glm::degrees(static_cast<double>(camera.pitch))) + "," + flt(camera.distance);
    cmd += " --target " + flt(camera.target.x) + "," + flt(camera.target.y) + "," + flt(camera.target.z);
    if (!shader_dir.empty()) cmd += " --shaders " + shell_word(shader_dir);
    const Look defaults;
    // A look of several coats: that many coats at their defaults, then each coat's own
    // differences (coats.N.key); one coat keeps the bare keys.
    const int coats = coat_count(look);
    if (coats > 1) cmd += " --coats " + std::to_string(coats);
    for (int c = 0; c < coats; ++c) {
        const Coat& coat = coat_holder(look, c);
        const std::string at = coats > 1 ? "coats." + std::to_string(c) + "." : "";
        for (const FieldInfo& f : fields()) {
            if (c > 0 && f.scope != Scope::coat) continue;
            const std::string v = exact_value(f, look, c);
            const std::string key = f.scope == Scope::coat ? at + std::string(f.key) : std::string(f.key);
            if (v != exact_value(f, defaults, 0)) cmd += " --set " + shell_word(key + "=" + v);
        }
        if (coats > 1 && coat.visible != defaults.coats[0].visible)
            cmd += " --set " + shell_word(at + "visible=" + (coat.visible ? "true" : "false"));
    }
    left_out = !look.shader_params.empty();
    return cmd + " --out " + shell_word(s.out);
}

}  // namespace furlab::cli
