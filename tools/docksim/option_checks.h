// docksim CLI — checks every numeric option of every subcommand gets, whatever the command: an
// unsigned option (seeds, counts) refuses a negative value (CLI11 would wrap "-1" to 2^64 - 1),
// and a number option refuses NaN and infinities (a NaN start pose or current would run and
// write files). The message names the option; main() exits with status 2.
#pragma once

#include <CLI/CLI.hpp>

namespace docksim::cli {

// Adds the checks to every option of `app` and of its subcommands, by the option's type name.
void check_numeric_options(CLI::App& app);

}  // namespace docksim::cli
