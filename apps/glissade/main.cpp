// glissade command-line tool: argument parsing only; the work is done by the library.
#include <exception>
#include <new>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "glissade/io/atomic_file.hpp"
#include "glissade/io/input_error.hpp"

namespace glissade::cli {
// One line per subcommand (defined in <name>_command.cpp).
Command addBench(CLI::App&);
Command addCheckModel(CLI::App&);
Command addMpc(CLI::App&);
Command addOptimize(CLI::App&);
Command addReport(CLI::App&);
Command addTrack(CLI::App&);
Command addSweep(CLI::App&);
}  // namespace glissade::cli

int main(int argc, char** argv) {
  using namespace glissade::cli;
  CLI::App app{"glissade: contact-implicit trajectory optimization for legged robots"};
  app.require_subcommand(1);
  std::vector<Command> commands = {addOptimize(app), addReport(app), addSweep(app), addTrack(app), addMpc(app), addCheckModel(app), addBench(app)};
  if (argc >= 2 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const Command& c : commands) {
      known = known || c.subcommand->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + c.subcommand->get_name();
    }
    if (!known) {
      std::cerr << "error: '" << std::string(argv[1]).substr(0, 64) << "': a command (one of " << names << ")\n"
                << "Run with --help for more information.\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
    for (const Command& c : commands)
      if (c.subcommand->parsed()) return c.run();
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "error: " << e.what() << "\nRun with --help for more information.\n";
    return 2;
  } catch (const glissade::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const glissade::WriteError& e) {  // the work was done but could not be written
    std::cerr << "error: " << e.what() << "; the previous files are unchanged\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
