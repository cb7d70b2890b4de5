// funsheet: the command-line front end. See docs/commands.md for the commands.
#include <algorithm>
#include <iostream>

#include "cli/command.hpp"
#include "mesh/hex_mesh.hpp"

namespace funsheet::cli {

std::vector<const Command*>& registry() {
  static std::vector<const Command*> r;
  return r;
}

Command::Command(std::string n, std::string d, std::function<void(CLI::App&)> s)
    : name(std::move(n)), description(std::move(d)), setup(std::move(s)) {
  registry().push_back(this);
}

}  // namespace funsheet::cli

int main(int argc, char** argv) {
  using namespace funsheet;
  CLI::App app{"funsheet: fundamental hex meshes and fun sheet matching (Kowalski et al. 2012)"};
  app.require_subcommand(1);
  auto& reg = cli::registry();
  std::sort(reg.begin(), reg.end(), [](auto* a, auto* b) { return a->name < b->name; });
  for (const cli::Command* c : reg) c->setup(*app.add_subcommand(c->name, c->description));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // A usage error: one line and exit 2, as for any other bad input (docs/commands.md, exit codes).
    std::cerr << "funsheet: error: " << e.what() << " (see --help)\n";
    return 2;
  } catch (const Error& e) {
    std::cerr << "funsheet: error: " << e.what() << "\n";
    return 2;
  } catch (const cli::Exit& e) {
    return e.code;
  } catch (const std::bad_alloc&) {
    std::cerr << "funsheet: error: out of memory\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "funsheet: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
