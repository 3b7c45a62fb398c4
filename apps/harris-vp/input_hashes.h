// What a run read, for its report: each input spec with a content hash of every file
// it uses, so that a report names its inputs by their bytes, not only their names.
#pragma once

#include "options.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace hvp::app {

// The files an input spec reads, in the order its source reads them: a folder's pictures in
// name order (regular files only), a numbered sequence's first `frames`, a file. The built-in
// scene's name is no file: callers tell it apart first. Reads no file.
std::vector<std::string> files_of(const std::string& spec, uint64_t frames);

constexpr uint64_t fnv1a64_basis = 0xcbf29ce484222325ull;  // FNV-1a's offset basis: the hash of no bytes
// FNV-1a, 64 bits, of a file's bytes, continuing from `h` (the basis: the file's own hash);
// with `also`, *also continues over the same bytes too (a hash of several files in one pass).
// Throws std::runtime_error when the file cannot be read.
uint64_t fnv1a64_file(const std::string& path, uint64_t h = fnv1a64_basis, uint64_t* also = nullptr);

// {"spec": ..., "files": [{"path", "fnv1a64"}], "fnv1a64": the hash of all their bytes in
// order} for files, a folder (its pictures in name order) and a numbered sequence (the
// first `frames` of them), a video (its file); {"spec", "scene": name} for the built-in scene.
nlohmann::ordered_json describe_input(const std::string& spec, uint64_t frames);

// report.json's "provenance": {"version", "git_revision", "inputs": {"left", "right"}}.
nlohmann::ordered_json provenance(const options& o);

}  // namespace hvp::app
