// renderer_coats.cpp: a look of several coats, method=shells. Each coat has its own
// length, pattern, lighting and maps, so its own program variant and uniforms; the
// layers of all coats are drawn in order of their height above the skin, so that a
// guard hair above the undercoat's tips blends over them and the undercoat shows
// between the guard hairs' roots (one coat's stack after the other would blend the
// second's roots over the first's tips). The coats keep one spacing between layers:
// `shells` is the longest coat's count, a shorter coat gets proportionally fewer,
// which is also what keeps a two-coat frame near the cost of its guard coat alone.
// Not here: a one-coat look, which draws as it always did (renderer.cpp), the base,
// fins and post (renderer.cpp), and the march, which composites one coat.
#include "renderer/renderer_parts.hpp"

#include <cmath>
#include <tuple>

namespace furlab {

std::vector<Renderer::CoatPass> Renderer::coat_passes(const Look& look, Model& model) {
    std::vector<CoatPass> out;
    const float reach = fur_reach(look);
    for (int c = 0; c < coat_count(look); ++c) {
        if (!coat_draws(look, c)) continue;
        Look p = coat_params(look, c);
        // The model's own colour texture stands in for any coat's empty colour map.
        if (std::optional<Look> patched = with_model_maps(p, model)) p = std::move(*patched);
        const float share = reach > 0 ? p.coats[0].length / reach : 1.0f;
        p.view.shells = std::max(1, static_cast<int>(std::lround(static_cast<float>(look.view.shells) * share)));
        std::vector<ShaderDiagnostic> diags;
        const ProgramSet* progs = programs_for(p, diags);
        if (!progs) {
            for (const ShaderDiagnostic& d : diags) notes_.push_back(p.coats[0].name + ": " + d.to_string());
            continue;
        }
        out.push_back({std::move(p), progs});
    }
    return out;
}

void Renderer::draw_coat_shells(GpuMesh& mesh, const std::vector<CoatPass>& coats, GLsizei front_count,
                                double time) {
    // Every layer of every coat, by height; at equal heights the lower coat first.
    struct Layer {
        float height;
        size_t coat;
        int layer;
    };
    std::vector<Layer> layers;
    for (size_t c = 0; c < coats.size(); ++c) {
        const Look& p = coats[c].params;
        for (int k = 1; k <= p.view.shells; ++k)
            layers.push_back({p.coats[0].length * static_cast<float>(k) / static_cast<float>(p.view.shells), c, k});
    }
    std::sort(layers.begin(), layers.end(), [](const Layer& a, const Layer& b) {
        return std::tie(a.height, a.coat, a.layer) < std::tie(b.height, b.coat, b.layer);
    });
    mesh.bind_front();
    size_t bound = coats.size();  // the coat whose program and maps are in use
    int since_check = 0;
    for (size_t i = 0; i < layers.size();) {
        // A run: consecutive layers of one coat, one instanced draw.
        size_t j = i + 1;
        while (j < layers.size() && layers[j].coat == layers[i].coat && layers[j].layer == layers[j - 1].layer + 1) ++j;
        const CoatPass& coat = coats[layers[i].coat];
        const ShaderProgram& shell = program(*coat.programs, ProgramId::shell);
        if (bound != layers[i].coat) {
            use(shell, 1 + layers[i].coat, coat.params, time);
            bind_maps(coat.params);
            glUniform1i(shell.uniform("u_pass"), 1);
            bound = layers[i].coat;
        }
        glUniform1i(shell.uniform("u_first_layer"), layers[i].layer);
        glDrawElementsInstanced(GL_TRIANGLES, front_count, GL_UNSIGNED_INT, nullptr, static_cast<GLsizei>(j - i));
        since_check += static_cast<int>(j - i);
        i = j;
        // As the one-coat path: finished batches, then the stop check (Ctrl+C).
        if (stop_ && since_check >= kStopCheckShells && i < layers.size()) {
            since_check = 0;
            glFinish();
            if (stop_()) {
                interrupted_ = true;
                return;
            }
        }
    }
}

}  // namespace furlab
