#include <iostream>

#include "cli/command.hpp"

namespace {
funsheet::cli::Command reg{"version", "Print funsheet's version", [](CLI::App& app) {
                             app.callback([] { std::cout << "funsheet 0.1\n"; });
                           }};
}
