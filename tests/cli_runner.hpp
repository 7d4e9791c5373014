// cli_runner.hpp: runs a furlab command in-process and captures what it printed.
#pragma once

#include "app/cli/commands.hpp"

#include <sstream>
#include <string>
#include <vector>

namespace furlab::test {

struct CliRun {
    int rc;
    std::string out, err;
};

inline CliRun run_cli(std::vector<std::string> args) {
    std::ostringstream out, err;
    int rc = cli::run(args, out, err);
    return {rc, out.str(), err.str()};
}

}  // namespace furlab::test
