// skeleton.cpp: posing a skeleton at a time (see skeleton.hpp) and the checks a skeleton read from an
// untrusted file must pass before anything draws with it. Keys are interpolated
// linearly (rotations by slerp), as glTF's LINEAR and assimp's own evaluator do.
#include "geometry/skeleton.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/quaternion.hpp>

#include <algorithm>
#include <cmath>

namespace furlab {
namespace {

template <typename T>
T sample(const std::vector<Key<T>>& keys, double t, T fallback) {
    if (keys.empty()) return fallback;
    if (t <= keys.front().time) return keys.front().value;
    if (t >= keys.back().time) return keys.back().value;
    auto after = std::upper_bound(keys.begin(), keys.end(), t, [](double v, const Key<T>& k) { return v < k.time; });
    const Key<T>& b = *after;
    const Key<T>& a = *(after - 1);
    const float f = static_cast<float>((t - a.time) / (b.time - a.time));
    if constexpr (std::is_same_v<T, glm::quat>)
        return glm::slerp(a.value, b.value, f);
    else
        return glm::mix(a.value, b.value, f);
}

glm::mat4 compose(glm::vec3 t, glm::quat r, glm::vec3 s) {
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(r) * glm::scale(glm::mat4(1.0f), s);
}

bool finite(const float* f, int n) {
    for (int i = 0; i < n; ++i)
        if (!std::isfinite(f[i])) return false;
    return true;
}
bool finite(const glm::mat4& m) { return finite(&m[0][0], 16); }

template <typename T>
std::string key_problem(const std::vector<Key<T>>& keys, const std::string& where) {
    for (size_t k = 0; k < keys.size(); ++k) {
        if (!std::isfinite(keys[k].time) || !finite(&keys[k].value[0], sizeof(T) / sizeof(float)))
            return where + " has a key that is not a finite number";
        if (k > 0 && !(keys[k].time > keys[k - 1].time))
            return where + " has keys out of order (" + std::to_string(keys[k - 1].time) + " s, then " +
                   std::to_string(keys[k].time) + " s)";
    }
    return "";
}

}  // namespace

int Skeleton::find_clip(const std::string& name) const {
    for (size_t i = 0; i < clips.size(); ++i)
        if (clips[i].name == name) return static_cast<int>(i);
    if (!name.empty() && name.find_first_not_of("0123456789") == std::string::npos && name.size() < 6) {
        const int i = std::stoi(name);
        if (i < static_cast<int>(clips.size())) return i;
    }
    return -1;
}

double clip_time(const Clip& clip, double seconds, bool loop) {
    if (!(clip.duration > 0) || !std::isfinite(seconds)) return 0.0;
    if (!loop) return std::clamp(seconds, 0.0, clip.duration);
    const double t = std::fmod(seconds, clip.duration);
    return t < 0 ? t + clip.duration : t;
}

void pose(const Skeleton& skeleton, int clip, double time, std::vector<glm::mat4>& out) {
    out.assign(skeleton.joints.size(), glm::mat4(1.0f));
    if (clip < 0 || clip >= static_cast<int>(skeleton.clips.size())) return;
    const Clip& c = skeleton.clips[static_cast<size_t>(clip)];
    std::vector<glm::mat4> local(skeleton.nodes.size());
    for (size_t i = 0; i < skeleton.nodes.size(); ++i) {
        const RigNode& n = skeleton.nodes[i];
        local[i] = compose(n.translation, n.rotation, n.scale);
    }
    for (const Channel& ch : c.channels) {
        if (ch.node >= skeleton.nodes.size()) continue;
        const RigNode& n = skeleton.nodes[ch.node];
        local[ch.node] = compose(sample(ch.translation, time, n.translation), sample(ch.rotation, time, n.rotation),
                                 sample(ch.scale, time, n.scale));
    }
    // Parents come first, so one pass makes every node's transform global.
    for (size_t i = 0; i < skeleton.nodes.size(); ++i)
        if (skeleton.nodes[i].parent >= 0) local[i] = local[static_cast<size_t>(skeleton.nodes[i].parent)] * local[i];
    const glm::mat4 from_unit = glm::inverse(skeleton.to_unit);
    for (size_t j = 0; j < skeleton.joints.size(); ++j)
        out[j] = skeleton.to_unit * local[skeleton.joints[j].node] * skeleton.joints[j].offset * from_unit;
}

glm::vec3 skinned(const VertexSkin& skin, const std::vector<glm::mat4>& m, glm::vec3 p) {
    glm::vec4 sum(0.0f);
    for (int k = 0; k < 4; ++k)
        if (skin.weight[k] > 0.0f) sum += skin.weight[k] * (m[skin.joint[k]] * glm::vec4(p, 1.0f));
    return glm::vec3(sum);
}

std::string skeleton_problem(const Skeleton& skeleton, const std::vector<VertexSkin>& skin, size_t vertex_count) {
    if (skeleton.joints.size() > kMaxJoints)
        return "has " + std::to_string(skeleton.joints.size()) + " joints; furlab skins at most " +
               std::to_string(kMaxJoints);
    if (skeleton.joints.empty()) return skin.empty() && skeleton.clips.empty() ? "" : "has a skin or clips but no joints";
    if (skin.size() != vertex_count)
        return "has a skin for " + std::to_string(skin.size()) + " of its " + std::to_string(vertex_count) +
               " vertices";
    if (skeleton.clips.size() > kMaxClips)
        return "has " + std::to_string(skeleton.clips.size()) + " clips; furlab reads at most " + std::to_string(kMaxClips);
    if (!finite(skeleton.to_unit)) return "has a scale that is not a finite number";
    for (size_t i = 0; i < skeleton.nodes.size(); ++i) {
        const RigNode& n = skeleton.nodes[i];
        if (n.parent >= static_cast<int32_t>(i)) return "has a node whose parent comes after it";
        if (!finite(&n.translation.x, 3) || !finite(&n.scale.x, 3) || !finite(&n.rotation.x, 4))
            return "node \"" + n.name + "\" has a transform that is not finite numbers (NaN)";
    }
    for (const RigJoint& j : skeleton.joints) {
        if (j.node >= skeleton.nodes.size()) return "joint \"" + j.name + "\" names a node that is not there";
        if (!finite(j.offset)) return "joint \"" + j.name + "\" has a bind matrix that is not finite numbers (NaN)";
    }
    for (size_t v = 0; v < skin.size(); ++v) {
        float sum = 0.0f;
        for (int k = 0; k < 4; ++k) {
            const float w = skin[v].weight[k];
            if (!std::isfinite(w) || w < 0.0f)
                return "vertex " + std::to_string(v) + " has a joint weight that is negative or not a number";
            if (skin[v].joint[k] >= skeleton.joints.size())
                return "vertex " + std::to_string(v) + " names joint " + std::to_string(skin[v].joint[k]) +
                       ", but there are only " + std::to_string(skeleton.joints.size());
            sum += w;
        }
        if (std::abs(sum - 1.0f) > 1e-3f)
            return "vertex " + std::to_string(v) + " has joint weights summing to " + std::to_string(sum) +
                   ", not 1";
    }
    size_t keys = 0;
    for (const Clip& c : skeleton.clips) {
        const std::string where = "clip \"" + c.name + "\"";
        if (!(c.duration > 0) || !std::isfinite(c.duration)) return where + " has a length of 0";
        for (const Channel& ch : c.channels) {
            if (ch.node >= skeleton.nodes.size()) return where + " moves a node that is not there";
            keys += ch.translation.size() + ch.rotation.size() + ch.scale.size();
            if (keys > kMaxKeys) return "has more than " + std::to_string(kMaxKeys) + " animation keys";
            const std::string on = where + " on \"" + skeleton.nodes[ch.node].name + "\"";
            for (const std::string& p : {key_problem(ch.translation, on), key_problem(ch.rotation, on),
                                         key_problem(ch.scale, on)})
                if (!p.empty()) return p;
        }
    }
    return "";
}

}  // namespace furlab
