// editor.hpp: `furlab` with no command: the editor window. A GLFW window with the
// live fur preview behind the ImGui panel (parameters, stats), an orbit camera, undo
// and redo, screenshots. The only code that knows GLFW; it owns the frame loop.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace furlab::cli {

int cmd_editor(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace furlab::cli
