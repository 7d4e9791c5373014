// main.cpp: furlab's entry point: hands argv to the command dispatcher.
#include "app/cli/commands.hpp"

#include <iostream>

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    return furlab::cli::run(args, std::cout, std::cerr);
}
