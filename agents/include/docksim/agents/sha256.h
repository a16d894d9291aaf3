// docksim agents — SHA-256 (FIPS 180-4) of bytes or of a file's content, as lowercase hex:
// what `sha256sum FILE` and Python's hashlib.sha256 print. Policy files record the scenario's.
#pragma once

#include <span>
#include <string>

namespace docksim::agents {

std::string sha256_hex(std::span<const unsigned char> bytes);
// Throws LoadError if the file cannot be read.
std::string sha256_file(const std::string& path);

}  // namespace docksim::agents
