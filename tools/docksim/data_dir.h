// docksim CLI — where the shipped data is: scenarios/, assets/, configs/, tools/ (plot scripts).
//
// An installed docksim (`cmake --install`, bin/docksim) finds it at <prefix>/share/docksim, the
// prefix being the parent of the directory the executable is in (/proc/self/exe), so a moved
// prefix still works; the CLI a `pip install` puts in the Python package (docksim/bin/docksim)
// finds it in docksim/data; the build-tree binary, which has neither next to it, uses the source
// tree it was built from.
#pragma once

#include <string>

namespace docksim::cli {

// The data directory, without a trailing slash (computed once).
const std::string& data_dir();

// data_dir() + "/" + rel.
std::string data_path(const std::string& rel);

}  // namespace docksim::cli
