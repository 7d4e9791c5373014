// headless.cpp: context + renderer + target set-up for the headless commands.
#include "app/cli/headless.hpp"

#include "renderer/shader_files.hpp"

namespace furlab::cli {

int open_headless(const Options& opts, const std::string& command, Headless& h, std::ostream& err) {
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
    h.renderer = Renderer::create(*dir, diags);
    for (const ShaderDiagnostic& d : unique_diagnostics(diags)) err << d.to_string() << "\n";
    if (!h.renderer) {
        err << prefix << "the shaders in " << dir->string() << " do not build (see above)\n";
        return kBadInput;
    }
    if (!h.renderer->load_model(opts.params, error)) {
        err << prefix << error;
        // A model the preset named (and no --model or --set replaced) says whose it is.
        if (!opts.preset_model_path.empty() && opts.preset_model_path == opts.params.model_path &&
            opts.params.model == static_cast<int>(Model::file))
            err << " (the model of preset " << opts.preset << ")";
        err << "\n";
        return kBadInput;
    }
    if (!h.target.create(opts.width, opts.height, error)) {
        err << prefix << error << "\n";
        return kBadInput;
    }
    return kOk;
}

}  // namespace furlab::cli
