// param_widget.hpp: the widget of one field of the table, by its type (number field, colour
// editor, checkbox, combo, direction, angles or a path), its label hidden (the grid's
// name cell says it), and its tooltip (description, range, default). Drawn by the
// panel's rows (param_panel.cpp) and the coats' compare view (coat_compare.cpp).
// ImGui only.
#pragma once

#include "params/fur_params.hpp"
#include "ui/number_field.hpp"
#include "ui/param_panel.hpp"

#include <string>

namespace furlab {

// The widget of `f` (coat `coat`'s, for a coat's setting) in `p`; true if it changed
// the value. `swatch`: where a colour field's square is (left empty for other types).
bool field_widget(Look& p, const FieldInfo& f, int coat, WidgetRect& swatch);
// A number field's range, scale, decimals and unit, from the table.
NumberSpec number_spec(const FieldInfo& f);
// The default's text (as format_value gives it), formatted once per field.
std::string default_text(const FieldInfo& f);
// What the widget is for: its description, what it expects, its default.
std::string tooltip_text(const FieldInfo& f);

}  // namespace furlab
