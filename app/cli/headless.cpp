// headless.cpp: context + renderer + target set-up for the headless commands.
#include "app/cli/headless.hpp"

#include "io/printable.hpp"
#include "renderer/shader_files.hpp"

namespace furlab::cli {

int open_headless(Options& opts, const std::string& command, Headless& h, std::ostream& err) {
    const std::string prefix = "furlab " + command + ": ";
    std::string error;
    auto dir = find_shader_dir(opts.shader_dir, error);
    if (!dir) {
        err << prefix << error << "\n";
        return kBadInput;
    }
    h.context = HeadlessContext::create(error);
    if (!h.context) {
        err << prefix << error << "\n";
        return kBadInput;
    }
    std::vector<ShaderDiagnostic> diags;
    h.renderer = Renderer::create(*dir, diags, h.assets);
    for (const ShaderDiagnostic& d : unique_diagnostics(diags)) err << d.to_string() << "\n";
    if (!h.renderer) {
        err << prefix << "the shaders in " << dir->string() << " do not build (see above)\n";
        return kBadInput;
    }
    // A file the preset named (and no --model or --set replaced) says whose it is.
    auto from_preset = [&](const std::string& key) {
        const FieldInfo* f = find_field(key);
        const std::string* path = f ? file_path_of(*f, opts.params) : nullptr;
        auto it = opts.preset_files.find(key);
        return path && it != opts.preset_files.end() && it->second == *path;
    };
    std::vector<std::string> warnings;
    std::string key;
    error = h.assets.prepare(opts.params, &warnings, &key);
    for (const std::string& w : warnings) err << prefix << "warning: " << printable(w) << "\n";
    if (!error.empty()) {
        // The cache's messages name the model or map file as given: escaped here.
        err << prefix << printable(error);
        if (from_preset(key)) err << " (the " << key << " of preset " << printable(opts.preset) << ")";
        err << "\n";
        return kBadInput;
    }
    if (!opts.animation.empty()) {
        // The clip by its name or number, among the model's own (skeleton.hpp).
        const Skeleton& skeleton = h.renderer->cpu_mesh_for(opts.params).skeleton;
        const int clip = skeleton.find_clip(opts.animation);
        if (clip < 0) {
            err << prefix << "--animation " << printable(opts.animation) << ": ";
            if (skeleton.clips.empty()) err << "the model has no clips";
            else err << "the model's clips are";
            for (size_t c = 0; c < skeleton.clips.size(); ++c)
                err << (c ? ", " : " ") << c << " \"" << printable(skeleton.clips[c].name) << "\"";
            err << "\n";
            return kBadInput;
        }
        opts.params.scene.animation = clip;
    }
    if (!h.target.create(opts.width, opts.height, error)) {
        err << prefix << error << "\n";
        return kBadInput;
    }
    return kOk;
}

}  // namespace furlab::cli
