// map_browser.cpp: the map field's browser and its preview (see map_browser.hpp).
#include "app/editor/map_browser.hpp"

#include "assets/image_io.hpp"
#include "renderer/uv_layout.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <utility>

namespace furlab::cli {

namespace fs = std::filesystem;

namespace {

// A box filter down to at most `side` a side (a preview, not a mip chain).
Image shrink(const Image& img, int side) {
    const int f = std::max(1, (std::max(img.width, img.height) + side - 1) / side);
    if (f == 1) return img;
    Image out;
    out.width = std::max(1, img.width / f);
    out.height = std::max(1, img.height / f);
    out.rgba.resize(static_cast<size_t>(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            for (int c = 0; c < 4; ++c) {
                unsigned sum = 0;
                for (int dy = 0; dy < f; ++dy)
                    for (int dx = 0; dx < f; ++dx) sum += img.at(x * f + dx, y * f + dy)[c];
                out.at(x, y)[c] = static_cast<uint8_t>(sum / static_cast<unsigned>(f * f));
            }
    return out;
}

}  // namespace

std::string write_uv_layout(const Mesh& mesh, const Look& look, const std::string& fallback_folder,
                            std::string& error) {
    int map_w = 0, map_h = 0;
    fs::path folder;
    for (const std::string* map : {&look.coats[0].density_map, &look.coats[0].length_map, &look.coats[0].color_map}) {
        if (map->empty() || map_w > 0) continue;
        std::string ignored;  // a map that does not read: the default size, and its folder still
        if (std::optional<Image> img = read_image(*map, ignored)) {
            map_w = img->width;
            map_h = img->height;
        }
        folder = fs::path(*map).parent_path();
    }
    const bool file_model = look.scene.model == Model::file;
    if (folder.empty() && file_model) folder = fs::path(look.scene.model_path).parent_path();
    if (folder.empty()) folder = fallback_folder.empty() ? fs::path(".") : fs::path(fallback_folder);
    const std::string stem =
        (file_model ? fs::path(look.scene.model_path).stem().string() : look.scene.model == Model::teapot ? "teapot" : "sphere") +
        "-uv-layout";
    fs::path out = folder / (stem + ".png");
    std::error_code ec;
    for (int n = 2; fs::exists(out, ec) && n < 1000; ++n) out = folder / (stem + "-" + std::to_string(n) + ".png");
    int w = 0, h = 0;
    uv_layout_size(map_w, map_h, w, h);
    if (!write_png(out.string(), uv_layout_image(mesh, w, h), error)) return "";
    return out.string();
}

void MapBrowser::open(const std::string& key, const std::string& current, const std::string& model_path) {
    std::error_code ec;
    fs::path folder;
    if (!current.empty() && fs::is_directory(fs::path(current).parent_path(), ec)) folder = fs::path(current).parent_path();
    else if (!model_path.empty()) folder = fs::path(model_path).parent_path();
    browser_.field = key;
    browser_.pointed.clear();
    open_file_browser(browser_, folder, BrowseFor::map);
    if (!current.empty()) browser_.pointed = fs::absolute(current, ec).lexically_normal().string();
}

void MapBrowser::poll_preview() {
    if (decoding_.valid() && decoding_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        Decoded d = decoding_.get();
        decoding_path_.clear();
        browser_.preview_of = d.path;
        browser_.preview_note = d.error;
        browser_.preview = {};
        if (d.image) {
            if (!texture_) texture_ = gl::make_texture();
            glBindTexture(GL_TEXTURE_2D, texture_.get());
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, d.image->width, d.image->height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                         d.image->rgba.data());
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            glBindTexture(GL_TEXTURE_2D, 0);
            // The OpenGL backend of ImGui reads an ImTextureID as the texture's name;
            // the size shown is the file's, the texture only a preview of it.
            browser_.preview = {reinterpret_cast<ImTextureID>(static_cast<intptr_t>(texture_.get())), d.width, d.height};
        }
    }
    // One decode at a time: the newest file pointed at starts when the last is in.
    if (!decoding_.valid() && !browser_.pointed.empty() && browser_.pointed != browser_.preview_of) {
        decoding_path_ = browser_.pointed;
        decoding_ = std::async(std::launch::async, [path = decoding_path_] {
            Decoded d;
            d.path = path;
            if (std::optional<Image> img = read_image(path, d.error)) {
                d.width = img->width;
                d.height = img->height;
                d.image = shrink(*img, kPreviewSide);
            }
            return d;
        });
    }
}

std::optional<std::string> MapBrowser::draw(const std::function<void(const std::string&)>& tell) {
    if (browser_.open) poll_preview();
    std::optional<std::string> chosen = draw_file_browser(browser_);
    if (std::exchange(browser_.uv_layout_asked, false)) uv_layout_asked_ = true;
    if (browser_.open != told_open_) {
        told_open_ = browser_.open;
        tell(told_open_ ? "map browser open in " + browser_.folder.string() : "map browser closed");
        told_entries_.clear();
    }
    if (browser_.open) {
        std::string entries;
        char buf[64];
        for (const auto& [name, r] : browser_.rects) {
            std::snprintf(buf, sizeof buf, " at %.0f %.0f", r.center().x, r.center().y);
            entries += "map browser entry " + name + buf + "\n";
        }
        if (entries != told_entries_) {
            told_entries_ = entries;
            for (size_t at = 0, nl; (nl = entries.find('\n', at)) != std::string::npos; at = nl + 1)
                tell(entries.substr(at, nl - at));
        }
        const std::string preview = browser_.preview.texture && browser_.preview_of == browser_.pointed
                                        ? browser_.preview_of + " " + std::to_string(browser_.preview.width) + "x" +
                                              std::to_string(browser_.preview.height)
                                        : "";
        if (!preview.empty() && preview != told_preview_) tell("map preview " + (told_preview_ = preview));
    }
    return chosen;
}

}  // namespace furlab::cli
