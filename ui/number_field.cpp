// number_field.cpp: the scrubbing, typing number field (see header).
#include "ui/number_field.hpp"

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace furlab {
namespace {
bool logarithmic(const NumberSpec& s) { return s.logarithmic && s.min > 0.0 && s.max > s.min; }

// 1, 2 or 5 times a power of ten, the largest not above x.
double round_step(double x) {
    if (!(x > 0.0)) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(x)));
    const double m = x / p;
    return p * (m >= 5.0 ? 5.0 : m >= 2.0 ? 2.0 : 1.0);
}

// The one scrub in progress: ImGui lets one item be active at a time. The fraction is
// kept unrounded, so that a slow drag on a coarse field still moves, and unsnapped,
// so that Ctrl let go mid-drag goes on from where the pointer is.
struct Scrub {
    ImGuiID id = 0;
    double t = 0.0;
    bool moved = false;
    int started = -1;  // the frame of the press
};
Scrub scrub;

template <class T>
bool field(const char* label, T& v, const NumberSpec& s, ImGuiDataType type) {
    ImGuiWindow* window = ImGui::GetCurrentWindow();
    if (window->SkipItems) return false;
    ImGuiContext& g = *GImGui;
    ImGuiIO& io = g.IO;
    const ImGuiID id = window->GetID(label);
    const ImVec2 at = window->DC.CursorPos;
    const ImRect bb(at, ImVec2(at.x + ImGui::CalcItemWidth(), at.y + ImGui::GetFrameHeight()));
    ImGui::ItemSize(bb, g.Style.FramePadding.y);
    if (!ImGui::ItemAdd(bb, id, &bb, ImGuiItemFlags_Inputable)) return false;
    const bool hovered = ImGui::ItemHoverable(bb, id);
    const bool clicked = hovered && io.MouseClicked[0];
    const bool tabbed = (g.LastItemData.StatusFlags & ImGuiItemStatusFlags_FocusedByTabbing) != 0 ||
                        g.NavActivateInputId == id;
    // Typing: what ImGui's Ctrl+click on a slider gives, its text without the unit.
    char format[16];
    std::snprintf(format, sizeof format, "%%.%df", s.decimals);
    const char* typed_format = type == ImGuiDataType_S32 ? "%d" : format;
    const T lo = static_cast<T>(s.min), hi = static_cast<T>(s.max);
    if (ImGui::TempInputIsActive(id) || tabbed || (clicked && (io.KeyCtrl || io.MouseDoubleClicked[0]))) {
        if (!ImGui::TempInputIsActive(id)) {
            ImGui::SetActiveID(id, window);
            ImGui::SetFocusID(id, window);
            ImGui::FocusWindow(window);
        }
        return ImGui::TempInputScalar(bb, id, label, type, &v, typed_format, &lo, &hi);
    }
    bool changed = false;
    auto set = [&](double next) {
        const T n = static_cast<T>(number_rounded(s, next));
        if (n == v) return;
        v = n;
        changed = true;
        ImGui::MarkItemEdited(id);
    };
    if (clicked) {
        ImGui::SetActiveID(id, window);
        ImGui::SetFocusID(id, window);
        ImGui::FocusWindow(window);
        scrub = {id, number_fraction(s, static_cast<double>(v)), false, g.FrameCount};
    }
    if (g.ActiveId == id && scrub.id == id) {
        // The press frame's delta is the way to the field, not a drag; the release
        // frame's is not one either (ImGui's drags also move only while held: the
        // release is seen where it was made, which may be behind the pointer).
        if (g.FrameCount != scrub.started && io.MouseDown[0] && io.MouseDelta.x != 0.0f) {
            scrub.moved = true;
            scrub.t = number_scrubbed_fraction(scrub.t, io.MouseDelta.x, bb.GetWidth(), io.KeyShift);
            const double next = number_from_fraction(s, scrub.t);
            set(io.KeyCtrl ? number_snapped(s, next) : next);
        }
        if (!io.MouseDown[0]) {
            ImGui::ClearActiveID();
            // A click that did not move types the value, from the next frame on.
            if (!scrub.moved) ImGui::SetKeyboardFocusHere(-1);
            scrub.id = 0;
        }
    } else if (g.NavId == id && g.ActiveId == 0 && g.NavWindow == window && !io.WantTextInput) {
        const int up = ImGui::GetKeyIndex(ImGuiKey_UpArrow), down = ImGui::GetKeyIndex(ImGuiKey_DownArrow);
        const int steps = (ImGui::IsKeyPressed(up, true) ? 1 : 0) - (ImGui::IsKeyPressed(down, true) ? 1 : 0);
        if (steps != 0) set(number_stepped(s, static_cast<double>(v), steps * (io.KeyCtrl ? 10 : 1), io.KeyShift));
        if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false) ||
            ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_KeyPadEnter), false))
            ImGui::SetKeyboardFocusHere(-1);
    }
    // The bar: the frame, filled to the value, the number (and unit) in its middle.
    const ImU32 frame = ImGui::GetColorU32(g.ActiveId == id ? ImGuiCol_FrameBgActive
                                           : hovered       ? ImGuiCol_FrameBgHovered
                                                           : ImGuiCol_FrameBg);
    ImGui::RenderNavHighlight(bb, id);
    ImGui::RenderFrame(bb.Min, bb.Max, frame, true, g.Style.FrameRounding);
    const float fill = static_cast<float>(number_fraction(s, static_cast<double>(v)));
    if (fill > 0.0f)
        window->DrawList->AddRectFilled(bb.Min, ImVec2(bb.Min.x + bb.GetWidth() * fill, bb.Max.y),
                                        ImGui::GetColorU32(ImGuiCol_SliderGrab, 0.45f), g.Style.FrameRounding);
    char text[96];
    if (type == ImGuiDataType_S32)
        std::snprintf(text, sizeof text, "%d%s%s", static_cast<int>(v), s.unit.empty() ? "" : " ", s.unit.c_str());
    else
        std::snprintf(text, sizeof text, "%.*f%s%s", s.decimals, static_cast<double>(v), s.unit.empty() ? "" : " ",
                      s.unit.c_str());
    ImGui::RenderTextClipped(bb.Min, bb.Max, text, nullptr, nullptr, ImVec2(0.5f, 0.5f));
    return changed;
}
}  // namespace

double number_fraction(const NumberSpec& s, double value) {
    if (!(s.max > s.min)) return 0.0;
    const double t = logarithmic(s) ? std::log(std::max(value, s.min) / s.min) / std::log(s.max / s.min)
                                    : (value - s.min) / (s.max - s.min);
    return std::clamp(t, 0.0, 1.0);
}

double number_from_fraction(const NumberSpec& s, double t) {
    t = std::clamp(t, 0.0, 1.0);
    return logarithmic(s) ? s.min * std::pow(s.max / s.min, t) : s.min + (s.max - s.min) * t;
}

double number_rounded(const NumberSpec& s, double value) {
    const double unit = std::pow(10.0, -s.decimals);
    return std::clamp(std::round(value / unit) * unit, s.min, s.max);
}

double number_snap_step(const NumberSpec& s, double value) {
    double step = logarithmic(s) ? round_step(std::abs(value) / 10.0) : round_step((s.max - s.min) / 20.0);
    if (s.decimals == 0) step = std::max(1.0, std::round(step));
    return std::max(step, std::pow(10.0, -s.decimals));
}

double number_snapped(const NumberSpec& s, double value) {
    const double step = number_snap_step(s, value);
    return number_rounded(s, std::round(value / step) * step);
}

double number_stepped(const NumberSpec& s, double value, int steps, bool fine) {
    if (s.decimals == 0) return number_rounded(s, value + steps);
    const double t = number_fraction(s, value) + steps * (fine ? 0.001 : 0.01);
    // At least one unit of the last decimal, so that a fine step on a short range moves.
    const double next = number_rounded(s, number_from_fraction(s, t));
    if (next != number_rounded(s, value)) return next;
    return number_rounded(s, value + steps * std::pow(10.0, -s.decimals));
}

double number_scrubbed_fraction(double t, float pixels, float width, bool fine) {
    if (!(width > 0.0f)) return t;
    return std::clamp(t + pixels / width * (fine ? 0.1 : 1.0), 0.0, 1.0);
}

bool number_field(const char* label, float& value, const NumberSpec& s) {
    return field(label, value, s, ImGuiDataType_Float);
}
bool number_field(const char* label, int& value, const NumberSpec& s) {
    return field(label, value, s, ImGuiDataType_S32);
}

}  // namespace furlab
