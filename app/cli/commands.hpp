// commands.hpp: the furlab sub-commands. Each takes its arguments (after the command
// name) and the streams to write to, and returns the process exit code, so the tests
// can run them in-process.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace furlab::cli {

int cmd_render(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_bench(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_params(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_preset(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_model(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_groom(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int cmd_shaders(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The file name of a preset's thumbnail (NAME.png beside NAME.json).
std::string thumbnail_path(const std::string& preset_path);

// Dispatches argv (without the program name) to a command.
int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace furlab::cli
