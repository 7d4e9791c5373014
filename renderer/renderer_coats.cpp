// renderer_coats.cpp: a look of several coats. Each coat has its own
// length, pattern, lighting and maps, so its own program variant and uniforms; the
// layers of all coats are drawn in order of their height above the skin, so that a
// guard hair above the undercoat's tips blends over them and the undercoat shows
// between the guard hairs' roots (one coat's stack after the other would blend the
// second's roots over the first's tips). The coats keep one spacing between layers:
// `shells` is the longest coat's count, a shorter coat gets proportionally fewer,
// which is also what keeps a two-coat frame near the cost of its guard coat alone.
// Marched (method=march), a coat's layers cannot take turns with another's inside one
// pass: the march walks one coat's layers per pass. The heights are cut into slabs at
// the coats' lengths instead (an undercoat's tips bound the lowest), each slab that
// several coats share cut in two again; the slabs are drawn bottom up, each pass over the last, so everything above an undercoat's tips
// covers it, as with the shells. Inside a slab the coats that reach through it are
// drawn longest first, the shortest (whose tips the slab holds, the densest there)
// last: a guard hair's root inside the undercoat shows only where the undercoat is
// open, which is what the shells show of it too, but not per layer.
// Not here: a one-coat look, which draws as it always did (renderer.cpp), the base,
// fins and post (renderer.cpp).
#include "renderer/renderer_parts.hpp"

#include <algorithm>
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

bool Renderer::coats_marchable(const std::vector<CoatPass>& coats) {
    for (const CoatPass& c : coats)
        if (program(*c.programs, ProgramId::march).uniform("u_march_top") < 0) {
            notes_.push_back("method=march: march.frag reads no u_march_top, so it cannot march one coat's height "
                             "slab; this look's coats are drawn as shells");
            return false;
        }
    return true;
}

void Renderer::draw_coat_march(Model& model, const std::vector<CoatPass>& coats, const RenderTarget& scene,
                               const glm::mat4& view_proj, double time) {
    auto length = [&](size_t c) { return coats[c].params.coats[0].length; };
    auto height = [&](size_t c, int k) {  // as draw_coat_shells orders the layers
        return length(c) * static_cast<float>(k) / static_cast<float>(coats[c].params.view.shells);
    };
    std::vector<float> tops;
    for (size_t c = 0; c < coats.size(); ++c) tops.push_back(length(c));
    std::sort(tops.begin(), tops.end());
    tops.erase(std::unique(tops.begin(), tops.end()), tops.end());
    std::vector<size_t> longest_first;
    for (size_t c = 0; c < coats.size(); ++c) longest_first.push_back(c);
    std::stable_sort(longest_first.begin(), longest_first.end(), [&](size_t a, size_t b) { return length(a) > length(b); });
    // Where several coats share a slab (every slab but the top one) it is cut in two:
    // on the husky, the mean difference to the shells' frame falls from 6.2 to 5.2 of
    // 255 for 5% of the frame (16 cuts: 4.1, the two methods' own difference).
    constexpr int kSharedSlabCuts = 2;
    std::vector<float> cuts;
    float from = 0.0f;
    for (size_t i = 0; i < tops.size(); ++i) {
        const int n = i + 1 < tops.size() ? kSharedSlabCuts : 1;
        for (int k = 1; k <= n; ++k) cuts.push_back(from + (tops[i] - from) * static_cast<float>(k) / static_cast<float>(n));
        from = tops[i];
    }
    bool first = true;
    float below = 0.0f;
    for (float top : cuts) {
        for (size_t c : longest_first) {
            const int n = coats[c].params.view.shells;
            int lo = 1, hi = n;
            while (lo <= n && height(c, lo) <= below) ++lo;
            while (hi >= lo && height(c, hi) > top) --hi;
            if (lo > hi) continue;
            const ShaderProgram& march = program(*coats[c].programs, ProgramId::march);
            bind_maps(coats[c].params);
            if (!draw_march(model, march, coats[c].params, scene, view_proj, time, {1 + c, hi, lo, first})) return;
            first = false;
        }
        below = top;
    }
}

}  // namespace furlab
