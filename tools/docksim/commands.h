// docksim CLI — one function per subcommand registers its options on the CLI11 app and
// returns the action that runs it. Each action returns the process exit status.
#pragma once

#include <functional>

#include <CLI/CLI.hpp>

namespace docksim::cli {

using Action = std::function<int()>;

Action add_simulate(CLI::App& app);
Action add_run(CLI::App& app);
Action add_validate(CLI::App& app);
Action add_train(CLI::App& app);
Action add_eval(CLI::App& app);
Action add_map(CLI::App& app);
Action add_render(CLI::App& app);
Action add_report(CLI::App& app);
Action add_sweep(CLI::App& app);
Action add_compare(CLI::App& app);

}  // namespace docksim::cli
