// main.cpp: furlab's entry point: hands argv to the command dispatcher. The hidden
// command `__import-mesh` is the import worker (geometry/mesh_worker.hpp): furlab
// starts itself as its own mesh importer, so that command is taken here, before
// anything else starts, and is never seen by the dispatcher or listed in help.
#include "app/cli/commands.hpp"
#include "geometry/mesh_worker.hpp"

#include <iostream>

int main(int argc, char** argv) {
    if (argc >= 2 && std::string(argv[1]) == "__import-mesh")
        return furlab::run_import_worker(std::vector<std::string>(argv + 2, argv + argc));
    // The same executable as it runs now, even if the file on disk is rebuilt meanwhile.
    furlab::set_import_worker("/proc/self/exe");
    std::vector<std::string> args(argv + 1, argv + argc);
    return furlab::cli::run(args, std::cout, std::cerr);
}
