// field_visit.hpp: the one place that turns a field's FieldType into a typed
// reference to its member. Every consumer of the field table (formatting, parsing,
// presets, uniforms, the panel, the `params` listing) calls visit_field() with one
// overload per kind instead of its own switch, so a new field type is added here and
// the compiler names every visitor that lacks an overload for it.
// Not a place for behaviour: what a kind means to a consumer stays in the consumer.
#pragma once

#include "params/fur_params.hpp"

#include <algorithm>
#include <span>
#include <string>
#include <string_view>
#include <cstdlib>
#include <type_traits>
#include <utility>
#include <variant>

namespace furlab {

// One small struct per kind, so that Int and Enum (both int) and Color and Vec3 (both
// glm::vec3) stay distinguishable to overload resolution. T is the member's type,
// const-qualified when visiting a const Look.
namespace field_kind {
template <class T> struct Int { T& value; };
template <class T> struct Float { T& value; };
template <class T> struct Bool { T& value; };
template <class T> struct Enum {
    T value;  // EnumIndex or EnumCIndex: the member seen as its index into options
    std::span<const std::string_view> options;
};
template <class T> struct Color { T& value; };  // r, g, b in the field's range
template <class T> struct Vec3 { T& value; };   // a direction (never zero)
template <class T> struct Path { T& value; };   // a file path, empty for none
}  // namespace field_kind

// An enumeration member (an enum class of Look) seen as its index into the
// field's options, which the table's consumers read and write as an int: parsing,
// formatting, presets, the panel's combo. Only this view converts; code that knows
// the field uses the enum itself.
class EnumIndex {
public:
    template <class E>
        requires std::is_enum_v<E>
    explicit EnumIndex(E& member)
        : member_(&member),
          get_([](const void* m) { return static_cast<int>(*static_cast<const E*>(m)); }),
          set_([](void* m, int v) { *static_cast<E*>(m) = static_cast<E>(v); }) {}
    operator int() const { return get_(member_); }
    EnumIndex& operator=(int v) {
        set_(member_, v);
        return *this;
    }
    // Assigns the other's value (a copy of the view would otherwise re-point it).
    EnumIndex& operator=(const EnumIndex& other) { return *this = static_cast<int>(other); }
    EnumIndex(const EnumIndex&) = default;

private:
    void* member_;
    int (*get_)(const void*);
    void (*set_)(void*, int);
};
class EnumCIndex {
public:
    template <class E>
        requires std::is_enum_v<E>
    explicit EnumCIndex(const E& member)
        : member_(&member), get_([](const void* m) { return static_cast<int>(*static_cast<const E*>(m)); }) {}
    operator int() const { return get_(member_); }

private:
    const void* member_;
    int (*get_)(const void*);
};

using IntRef = field_kind::Int<int>;
using FloatRef = field_kind::Float<float>;
using BoolRef = field_kind::Bool<bool>;
using EnumRef = field_kind::Enum<EnumIndex>;
using ColorRef = field_kind::Color<glm::vec3>;
using Vec3Ref = field_kind::Vec3<glm::vec3>;
using PathRef = field_kind::Path<std::string>;
using IntCRef = field_kind::Int<const int>;
using FloatCRef = field_kind::Float<const float>;
using BoolCRef = field_kind::Bool<const bool>;
using EnumCRef = field_kind::Enum<EnumCIndex>;
using ColorCRef = field_kind::Color<const glm::vec3>;
using Vec3CRef = field_kind::Vec3<const glm::vec3>;
using PathCRef = field_kind::Path<const std::string>;

// Builds one visitor out of several lambdas: visit_field(f, p, overloaded{...}).
template <class... Fs> struct overloaded : Fs... { using Fs::operator()...; };
template <class... Fs> overloaded(Fs...) -> overloaded<Fs...>;

namespace detail {
// The typed reference to member `m` of `holder` (a Coat, Scene, Motion or View, or
// its const), whose constness the references carry.
template <class Holder, class S, class Vis>
decltype(auto) visit_member(const FieldInfo& f, const MemberPtr<S>& m, Holder& holder, Vis&& vis) {
    constexpr bool is_const = std::is_const_v<Holder>;
    using I = std::conditional_t<is_const, const int, int>;
    using F = std::conditional_t<is_const, const float, float>;
    using B = std::conditional_t<is_const, const bool, bool>;
    using V = std::conditional_t<is_const, const glm::vec3, glm::vec3>;
    using T = std::conditional_t<is_const, const std::string, std::string>;
    switch (f.type) {
    case FieldType::Int: return vis(field_kind::Int<I>{holder.*std::get<int S::*>(m)});
    case FieldType::Float: return vis(field_kind::Float<F>{holder.*std::get<float S::*>(m)});
    case FieldType::Bool: return vis(field_kind::Bool<B>{holder.*std::get<bool S::*>(m)});
    case FieldType::Enum: {
        using Index = std::conditional_t<is_const, EnumCIndex, EnumIndex>;
        // The one enum alternative of the member (every enum of the look is one).
        using R = decltype(vis(std::declval<field_kind::Enum<Index>>()));
        return std::visit(
            [&](auto member) -> R {
                using M = std::remove_cvref_t<decltype(holder.*member)>;
                if constexpr (std::is_enum_v<M>) return vis(field_kind::Enum<Index>{Index(holder.*member), f.options});
                else std::abort();  // an Enum row whose member is no enum (the table's test catches it)
            },
            m);
    }
    case FieldType::Color: return vis(field_kind::Color<V>{holder.*std::get<glm::vec3 S::*>(m)});
    case FieldType::Path: return vis(field_kind::Path<T>{holder.*std::get<std::string S::*>(m)});
    case FieldType::Vec3: break;
    }
    // Vec3, the last kind, outside the switch so every path returns.
    return vis(field_kind::Vec3<V>{holder.*std::get<glm::vec3 S::*>(m)});
}

template <class L, class Vis> decltype(auto) visit_in_look(const FieldInfo& f, L& look, int coat, Vis&& vis) {
    switch (f.scope) {
    case Scope::coat:
        return visit_member(f, std::get<MemberPtr<Coat>>(f.member), look.coats.at(static_cast<size_t>(std::max(coat, 0))),
                            vis);
    case Scope::scene: return visit_member(f, std::get<MemberPtr<Scene>>(f.member), look.scene, vis);
    case Scope::motion: return visit_member(f, std::get<MemberPtr<Motion>>(f.member), look.motion, vis);
    case Scope::view: break;
    }
    return visit_member(f, std::get<MemberPtr<View>>(f.member), look.view, vis);
}
}  // namespace detail

// Calls `vis` with the typed reference to `f`'s member in `look`: for a coat's
// setting, coat `coat`'s (0, the first, when negative); every overload of `vis`
// must return the same type, which visit_field returns.
template <class Vis> decltype(auto) visit_field(const FieldInfo& f, Look& look, int coat, Vis&& vis) {
    return detail::visit_in_look(f, look, coat, std::forward<Vis>(vis));
}
template <class Vis> decltype(auto) visit_field(const FieldInfo& f, const Look& look, int coat, Vis&& vis) {
    return detail::visit_in_look(f, look, coat, std::forward<Vis>(vis));
}
template <class Vis> decltype(auto) visit_field(const FieldInfo& f, Look& look, Vis&& vis) {
    return detail::visit_in_look(f, look, 0, std::forward<Vis>(vis));
}
template <class Vis> decltype(auto) visit_field(const FieldInfo& f, const Look& look, Vis&& vis) {
    return detail::visit_in_look(f, look, 0, std::forward<Vis>(vis));
}
// visit_field<S>: `f`'s member in one struct of the look (a Coat, Scene, Motion or
// View); `f` must be one of S's rows (f.scope == scope_of<S>()).
template <class S, class Vis>
    requires(!std::is_same_v<std::remove_const_t<S>, Look>)
decltype(auto) visit_field(const FieldInfo& f, S& holder, Vis&& vis) {
    return detail::visit_member(f, std::get<MemberPtr<std::remove_const_t<S>>>(f.member), holder,
                                std::forward<Vis>(vis));
}

// The same field of two parameter sets at once (comparisons): `vis(a_ref, b_ref)`,
// both references of the same kind.
template <class H, class Vis> decltype(auto) visit_field_pair(const FieldInfo& f, const H& a, const H& b, Vis&& vis) {
    // Named template parameters, not decltype of a captured parameter: GCC 12 gets the
    // latter wrong inside a nested generic lambda.
    return visit_field(f, a, [&]<class KA>(KA ka) {
        return visit_field(f, b, [&]<class KB>(KB kb) {
            if constexpr (std::is_same_v<KA, KB>) return vis(ka, kb);
            else return decltype(vis(ka, ka)){};  // never reached: one field, one kind
        });
    });
}

}  // namespace furlab
