#pragma once
// Every command lives in its own cmd_<name>.cpp and registers itself:
//
//   static funsheet::cli::Command reg{"check", "Check a hex mesh for the paper's definitions",
//                                     [](CLI::App& app) { ... set options, app.callback(...) }};
//
// main.cpp creates one CLI11 subcommand per registered command. A callback reports failure
// by throwing funsheet::Error (one line, naming the file and the problem; exit 2) or by
// throwing cli::Exit{code} for a clean non-zero exit (e.g. --require-fundamental).
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace funsheet::cli {

struct Command {
  std::string name, description;
  std::function<void(CLI::App&)> setup;
  Command(std::string n, std::string d, std::function<void(CLI::App&)> s);
};

std::vector<const Command*>& registry();

struct Exit {
  int code;
};

}  // namespace funsheet::cli
