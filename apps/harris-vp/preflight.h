// What harris-vp checks before the simulation starts: everything that can be wrong
// with the input is found here, so that a refused run prints one line, exits with
// exit_usage and has not run or written anything.
#pragma once

#include "imaging/frame_sources.h"
#include "options.h"

#include <nlohmann/json.hpp>

#include <memory>

namespace hvp::app {

// The file harris-vp writes into every --out folder it uses (cli-output writes it):
// a non-empty folder without it is not a harris-vp output and is refused unless --force.
constexpr const char* output_manifest = ".harris-vp-outputs";

struct checked_inputs {
    std::unique_ptr<hvp::frame_source> sources[2];  // left, right
    // report.json's "provenance" (input_hashes.h): every input file read and hashed here, so
    // that a file that cannot be read is refused before anything is removed or written.
    nlohmann::ordered_json provenance;
};

// Opens and checks the inputs and outputs the options name: every frame the run will
// use (frame_source::check_frames), every input file (a regular file, read whole for its
// hash, neither one of the outputs in --out that the run removes nor an output file the
// run writes), --out (without creating it: it is made when the first output is written)
// and --trace, --timeline and --record; on a problem calls usage_error (one line,
// exit_usage). Creates nothing.
checked_inputs preflight(const options& o);

// Does `path` (an output file: --trace, --timeline, --record) lie directly in an --out folder
// that does not exist yet?
bool in_new_out_folder(const options& o, const std::string& path);
// Is any of them there? Then the run makes the --out folder before it opens them: with
// nothing in it yet, making it early removes nothing a refusal should have kept.
bool out_folder_needed_first(const options& o);

}  // namespace hvp::app
