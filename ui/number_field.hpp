// number_field.hpp: a number that scrubs and types, as Blender's and Houdini's number
// fields do, drawn as a bar filled to the value. Dragging on it scrubs: the bar's width
// spans the whole range (a logarithmic field's by its logarithm), Shift moves a tenth
// as far, Ctrl snaps to a round step. A click that does not move, a double-click,
// Ctrl+click, Enter on the focused field or Tab into it types the value exactly (Tab
// and Shift+Tab then move on to the next and previous value, typing). Up and Down step
// the focused field (Shift finer, Ctrl ten times coarser). ImGui's own slider sets the
// value to where it is clicked and has neither fine drags nor snapping.
// The arithmetic is pure and tested alone; the widget is ImGui only.
#pragma once

#include <string>

namespace furlab {

struct NumberSpec {
    double min = 0.0, max = 1.0;
    bool logarithmic = false;  // only where min > 0
    int decimals = 3;          // kept and shown; 0 for an integer
    std::string unit;          // shown after the number
};

// Where `value` lies on the field's bar, 0..1, and back.
double number_fraction(const NumberSpec& s, double value);
double number_from_fraction(const NumberSpec& s, double t);
// The value kept: clamped to the range and rounded to the decimals.
double number_rounded(const NumberSpec& s, double value);
// The step Ctrl snaps to near `value`: 1, 2 or 5 times a power of ten, a twentieth of
// the range (a logarithmic field's two significant digits); an integer's is at least 1.
double number_snap_step(const NumberSpec& s, double value);
double number_snapped(const NumberSpec& s, double value);
// `value` moved `steps` hundredths of the bar (thousandths when `fine`); an integer
// moves by whole steps.
double number_stepped(const NumberSpec& s, double value, int steps, bool fine);
// A scrub of `pixels` across a bar `width` wide, from the bar's fraction `t`.
double number_scrubbed_fraction(double t, float pixels, float width, bool fine);

// The widget; `label` is its ImGui ID ("##key"). True on the frames it changes the value.
bool number_field(const char* label, float& value, const NumberSpec& s);
bool number_field(const char* label, int& value, const NumberSpec& s);

}  // namespace furlab
