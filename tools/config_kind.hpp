// Which drft command a config file is written for, guessed from its top-level sections, so that a
// config given to the wrong command gets a message that names the right one.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace drft::cli {

// "run", "map", "dem bed", "dem impact", "dem intrude", "dem map", "calibrate", or "" when the
// sections do not say.
std::string guess_command(const nlohmann::json& root);

// When `config_file` reads as JSON and looks like a config of another command than `command`, the text
// to append to an error message: "; CONFIG looks like a `drft map` config (it has a map section): run
// it with drft map". Empty otherwise. `command` "dem export-lammps" takes dem impact configs.
std::string wrong_command_hint(const std::string& config_file, const std::string& command);

}  // namespace drft::cli
