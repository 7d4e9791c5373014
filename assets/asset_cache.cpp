// asset_cache.cpp: loading models and maps into the cache (see header).
#include "assets/asset_cache.hpp"

#include "assets/image_io.hpp"
#include "geometry/mesh_worker.hpp"
#include "params/coats.hpp"

#include <algorithm>
#include <cmath>

namespace furlab {

namespace {
// What the length and density maps read: the colour's luminance (Rec. 709).
uint8_t luminance(const uint8_t* rgb) {
    const double y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    return static_cast<uint8_t>(std::lround(std::min(255.0, y)));
}
}  // namespace

ModelAsset AssetCache::prepare_model(Mesh mesh) {
    SilhouetteEdges::Adjacency adjacency = SilhouetteEdges::adjacency(mesh);
    return {std::make_shared<const Mesh>(std::move(mesh)), std::move(adjacency), 0};
}

bool AssetCache::load_model(const std::string& path, std::string& error, std::vector<std::string>* warnings) {
    if (models_.count(path)) return true;
    if (auto failed = errors_.find(path); failed != errors_.end()) {
        error = failed->second;
        return false;
    }
    ImportDetails details;
    std::optional<Mesh> mesh = import_mesh(path, error, {}, &details);
    if (warnings)
        for (std::string& w : details.warnings) warnings->push_back(std::move(w));
    if (!mesh) {
        errors_[path] = error;
        return false;
    }
    add_model(path, prepare_model(std::move(*mesh)));
    return true;
}

void AssetCache::add_model(const std::string& path, ModelAsset&& model) {
    model.id = next_id_++;
    models_[path] = std::move(model);
    errors_.erase(path);
    deferred_.erase(path);
    embedded_done_.erase(path);  // a new file's texture replaces the old one's
}

void AssetCache::model_failed(const std::string& path, const std::string& error) {
    errors_[path] = error;
    deferred_.erase(path);
}

const ModelAsset* AssetCache::model(const std::string& path) const {
    auto it = models_.find(path);
    return it == models_.end() ? nullptr : &it->second;
}

const std::string* AssetCache::model_error(const std::string& path) const {
    auto it = errors_.find(path);
    return it == errors_.end() ? nullptr : &it->second;
}

AssetCache::Stamp AssetCache::stamp_of(const std::string& path) {
    std::error_code ec;
    Stamp s;
    s.time = std::filesystem::last_write_time(path, ec);
    if (ec) return {};
    s.size = std::filesystem::file_size(path, ec);
    s.exists = !ec;
    return s;
}

bool AssetCache::decode(MapEntry& e, const std::string& name, std::string_view bytes, bool from_file) {
    std::optional<Image> img = from_file ? read_image(name, e.error) : decode_image(bytes, name, e.error);
    e.loaded = true;
    if (!img) {
        // A file that no longer reads keeps no stale picture: the map is off until fixed.
        e.map = {};
        return false;
    }
    flip_rows(*img);
    for (size_t i = 0; i < img->rgba.size(); i += 4) img->rgba[i + 3] = luminance(img->rgba.data() + i);
    e.map.image = std::move(*img);
    e.map.id = next_id_++;
    e.error.clear();
    return true;
}

const MapImage* AssetCache::load_map(const std::string& path, std::string& error) {
    auto it = maps_.find(path);
    if (it != maps_.end() && it->second.embedded) return map(path, error);  // never changes on disk
    const Stamp now = stamp_of(path);
    if (it == maps_.end() || !(it->second.stamp == now) || !it->second.loaded) {
        MapEntry& e = maps_[path];
        e.stamp = now;
        decode(e, path, {}, true);
    }
    return map(path, error);
}

const MapImage* AssetCache::map(const std::string& path, std::string& error) const {
    auto it = maps_.find(path);
    if (it == maps_.end() || !it->second.loaded) {
        error = path + ": not loaded";
        return nullptr;
    }
    error = it->second.error;
    return it->second.error.empty() ? &it->second.map : nullptr;
}

const EnvironmentAsset* AssetCache::load_environment(const Look& look, std::string& error) {
    const std::string& path = look.scene.environment_path;
    if (look.scene.environment == Environment::file && !path.empty()) {
        auto it = environments_.find(path);
        const Stamp now = stamp_of(path);
        if (it == environments_.end() || !(it->second.stamp == now)) {
            EnvironmentEntry& e = environments_[path];
            e.stamp = now;
            std::optional<FloatImage> img = read_hdr(path, e.error);
            e.asset = {};
            if (img) {
                e.asset.sh = irradiance_sh(*img);
                e.asset.panorama = std::move(*img);
                e.asset.id = next_id_++;
                e.error.clear();
            }
        }
    }
    return environment(look, error);
}

const EnvironmentAsset* AssetCache::environment(const Look& look, std::string& error) const {
    const Environment kind = look.scene.environment;
    if (kind == Environment::studio || kind == Environment::sky) {
        // Generated once per process: the same light for every look that names it.
        auto make = [](Environment k, uint64_t id) {
            EnvironmentAsset a;
            a.panorama = generated_environment(k);
            a.sh = irradiance_sh(a.panorama);
            a.id = id;  // above any id the cache counts to
            return a;
        };
        static const EnvironmentAsset studio = make(Environment::studio, 1ull << 62);
        static const EnvironmentAsset sky = make(Environment::sky, (1ull << 62) + 1);
        return kind == Environment::sky ? &sky : &studio;
    }
    if (kind != Environment::file) return nullptr;
    auto it = environments_.find(look.scene.environment_path);
    if (it == environments_.end()) {
        error = look.scene.environment_path + ": not loaded";
        return nullptr;
    }
    error = it->second.error;
    return error.empty() ? &it->second.asset : nullptr;
}

void AssetCache::put_map(const std::string& key, const Image& painted, const PaintRect* rect) {
    MapEntry& e = maps_[key];
    e.embedded = true;  // never looked for on disk
    e.loaded = true;
    e.error.clear();
    Image& img = e.map.image;
    const bool same = img.width == painted.width && img.height == painted.height && e.map.id != 0;
    if (!same || !rect) {
        img = painted;
        flip_rows(img);
        for (size_t i = 0; i < img.rgba.size(); i += 4) img.rgba[i + 3] = luminance(img.rgba.data() + i);
        e.map.id = next_id_++;
        e.map.changes.clear();
        return;
    }
    const int h = img.height;
    for (int y = rect->y0; y <= rect->y1; ++y) {
        const uint8_t* from = painted.at(rect->x0, y);
        uint8_t* to = img.at(rect->x0, h - 1 - y);
        for (int x = rect->x0; x <= rect->x1; ++x, from += 4, to += 4) {
            std::copy(from, from + 3, to);
            to[3] = luminance(from);
        }
    }
    // Kept short: a reader further behind than the log takes the whole map.
    constexpr size_t kKept = 64;
    if (e.map.changes.size() >= kKept) e.map.changes.erase(e.map.changes.begin());
    e.map.changes.push_back({++e.map.revision, rect->x0, h - 1 - rect->y1, rect->x1, h - 1 - rect->y0});
}

void AssetCache::add_embedded(const std::string& key, std::string_view bytes) {
    MapEntry& e = maps_[key];
    e.embedded = true;
    decode(e, key, bytes, false);
}

bool AssetCache::maps_changed(const std::vector<std::string>& paths) const {
    for (const std::string& p : paths) {
        auto it = maps_.find(p);
        if (it == maps_.end() || !it->second.loaded) return true;  // never loaded: the next frame loads it
        if (!it->second.embedded && !(it->second.stamp == stamp_of(p))) return true;
    }
    return false;
}

Look AssetCache::with_model_maps(const Look& look) const {
    const std::string texture = model_color_texture(look);
    if (!look.coats[0].color_map.empty() || texture.empty()) return look;
    Look out = look;
    out.coats[0].color_map = texture;
    return out;
}

std::string AssetCache::model_color_texture(const Look& look) const {
    if (look.scene.model != Model::file) return {};
    const ModelAsset* m = model(look.scene.model_path);
    return m ? m->mesh->color_texture : std::string();
}

std::vector<std::string> AssetCache::map_paths(const Look& look) const {
    // Each coat's, the model's texture standing in for each empty color_map.
    std::vector<std::string> paths;
    for (int c = 0; c < coat_count(look); ++c) {
        const Look coat = with_model_maps(coat_params(look, c));
        for (const FieldInfo& f : fields())
            if (const std::string* path = f.type == FieldType::Path && f.shades ? file_path_of(f, coat) : nullptr)
                paths.push_back(*path);
    }
    return paths;
}

std::string AssetCache::prepare(const Look& look, std::vector<std::string>* notes, std::string* failed_key,
                                bool import_models) {
    std::string first;
    auto failed = [&](const std::string& error, std::string_view key) {
        if (!first.empty()) return;
        first = error;
        if (failed_key) *failed_key = std::string(key);
    };
    if (import_models && look.scene.model == Model::file && !deferred(look.scene.model_path)) {
        std::string error;
        if (!load_model(look.scene.model_path, error, notes)) failed(error, "model");
    }
    // A texture inside the model file is decoded once, under its "FILE#*N" key.
    if (const ModelAsset* m = look.scene.model == Model::file ? model(look.scene.model_path) : nullptr;
        m && !m->mesh->color_texture_bytes.empty() && !embedded_done_.count(look.scene.model_path)) {
        add_embedded(m->mesh->color_texture, m->mesh->color_texture_bytes);
        embedded_done_.insert(look.scene.model_path);
    }
    if (std::string error; look.scene.environment == Environment::file && !load_environment(look, error))
        failed(error, "environment");
    for (int c = 0; c < coat_count(look); ++c) {
        const Look coat = with_model_maps(coat_params(look, c));
        for (const FieldInfo& f : fields()) {
            if (f.type != FieldType::Path || !f.shades) continue;
            const std::string* path = file_path_of(f, coat);
            std::string error;
            // The model's own texture that does not read is no failure of the look:
            // the frame draws without it and says so.
            const bool own = file_path_of(f, look, c) != nullptr;
            if (path && !load_map(*path, error) && own) failed(error, f.key);
        }
    }
    return first;
}

}  // namespace furlab
