// export_settings.cpp: checking the export dialog's settings (see header).
#include "app/editor/export_settings.hpp"

#include <cstdlib>
#include <filesystem>

namespace furlab::cli {

namespace fs = std::filesystem;

std::string expand_home(const std::string& path) {
    const char* home = std::getenv("HOME");
    if (!home || !*home || !(path == "~" || path.rfind("~/", 0) == 0)) return path;
    return std::string(home) + path.substr(1);
}

std::string default_export_path(const std::string& preset_path, ExportFormat format) {
    std::string stem = "~/furlab-turntable";
    if (!preset_path.empty()) {
        const fs::path p(preset_path);
        stem = (p.parent_path() / (p.stem().string() + "-turntable")).string();
    }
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

}  // namespace furlab::cli
