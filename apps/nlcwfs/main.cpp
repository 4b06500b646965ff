// The `nlcwfs` command. Exit codes: 0 success, 2 bad usage or bad input (the
// message names the value and what is allowed), 1 a failure while running.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <new>
#include <stdexcept>

#include "apps/nlcwfs/commands.hpp"
#include "apps/nlcwfs/config_args.hpp"
#include "apps/nlcwfs/flag_origin.hpp"
#include "apps/nlcwfs/interrupt.hpp"
#include "apps/nlcwfs/keep_freed_memory.hpp"
#ifdef NLCWFS_HAVE_MPI
#include "apps/nlcwfs/study_mpi.hpp"
#endif

namespace {

// A failing exit status. Under mpirun a rank other than 0 first lets rank 0
// print the message and exit (study_mpi.hpp, let_rank_0_speak_first).
int failing(int rc) {
#ifdef NLCWFS_HAVE_MPI
  nlcwfs::app::let_rank_0_speak_first();
#endif
  return rc;
}

}  // namespace

int main(int argc, char** argv) {
  nlcwfs::app::keep_freed_memory();
  nlcwfs::app::install_interrupt_handling();  // before any other thread exists
  CLI::App app{"nlcwfs: nonlinear curvature wavefront sensor reconstructor"};
  app.require_subcommand(1);
  // The last value given wins: config-file flags come first, the command line after.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  nlcwfs::app::register_design(app);
  nlcwfs::app::register_screen(app);
  nlcwfs::app::register_propagate(app);
  nlcwfs::app::register_simulate(app);
  nlcwfs::app::register_reconstruct(app);
  nlcwfs::app::register_run(app);
  nlcwfs::app::register_study(app);
  nlcwfs::app::register_compare(app);
  nlcwfs::app::register_cosim(app);
  try {
    std::vector<std::string> args(argv + 1, argv + argc);
    args = nlcwfs::app::expand_config(app, args);
    // CLI11 reads "--flag=" as "--flag" and takes the next argument as its value: refuse it here.
    for (const std::string& a : args)
      if (a.size() > 3 && a.rfind("--", 0) == 0 && a.back() == '=' && a.find('=') == a.size() - 1) {
        const std::string flag = a.substr(0, a.size() - 1);
        throw std::invalid_argument(nlcwfs::app::flag_label(flag) + " is empty; allowed: a value (" + flag +
                                    " VALUE or " + flag + "=VALUE)");
      }
    // CLI11 reports an unknown first word only as "A subcommand is required": name it.
    if (!args.empty() && args[0].rfind("-", 0) != 0) {
      std::string names;
      bool known = false;
      for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; })) {
        known = known || s->get_name() == args[0];
        names += (names.empty() ? "" : ", ") + s->get_name();
      }
      if (!known) throw std::invalid_argument("unknown subcommand '" + args[0] + "'; allowed: " + names);
    }
    std::reverse(args.begin(), args.end());  // CLI11 takes a vector in reverse order
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : failing(2);
  } catch (const std::invalid_argument& e) {
    std::cerr << "nlcwfs: error: " << e.what() << "\n";
    return failing(2);
  } catch (const std::bad_alloc&) {
    // The estimate (memory_limit.hpp) let the run start, and the system then had less.
    std::cerr << "nlcwfs: failed: out of memory while running; allowed: a smaller grid, fewer planes, or a lower "
                 "--max-memory so the run is refused before it starts\n";
    return failing(1);
  } catch (const std::exception& e) {
    std::cerr << "nlcwfs: failed: " << e.what() << "\n";
    return failing(1);
  }
  return 0;
}
