// docksim fuzzing — the one helper every libFuzzer harness uses: docksim's readers take file
// paths, so each input is written to a file in a private directory made once per process
// (mkdtemp under $TMPDIR, removed at exit). The directory mirrors the source tree's layout
// (scenarios/, sweeps/, and assets/ and configs/ as links to the source tree's), so a fuzzed
// scenario's `vehicle: ../assets/vehicles/deepleng.yaml` or a sweep's `../configs/...` resolves as
// it does for a shipped file.
//
// The contract under test: a reader either returns or throws docksim::LoadError (the one
// "file:line:col: key: problem" error, exit status 2 in the CLI). Anything else — another
// exception, a crash, a leak, a sanitizer report, a slow input — is a bug, and libFuzzer stops on
// it (an exception other than LoadError escapes LLVMFuzzerTestOneInput and aborts).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace docksim::fuzz {

// Writes `size` bytes to <private dir>/<relative_path> (replacing the file) and returns its path.
std::string write_input(const std::string& relative_path, const std::uint8_t* data, std::size_t size);

// The source tree (DOCKSIM_SOURCE_DIR at configure time), for shipped files.
std::string source_dir();

}  // namespace docksim::fuzz
