// docksim sensing — reporting bad definitions (internal).
#pragma once

#include <optional>
#include <string>

#include "docksim/error.h"

namespace docksim::sensing {

// Throws LoadError(*where, key, problem) if where is set, else std::invalid_argument with the
// text "key: problem".
[[noreturn]] void throw_input_error(const std::optional<SourceLocation>& where, const std::string& key,
                                    const std::string& problem);

// A number for messages: shortest "%.*g" form that reads back to the same double.
std::string number_text(double x);

}  // namespace docksim::sensing
