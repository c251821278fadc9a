// Where an input file came from: the path as the user gave it, the absolute path it resolved
// to and a hash of its content, recorded in the summaries of every command that reads a medium
// or a bed file (docs/architecture.md "Provenance of input files").
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace drft {

// 16 lower-case hex digits: standard FNV-1a 64 of the bytes (offset basis 0xcbf29ce484222325, prime
// 0x100000001b3), as any FNV implementation computes it. (map_fingerprint is a variant of its own.)
std::string fnv1a64_hex(const std::string& bytes);
// The same with another offset basis (map_fingerprint keeps its own, for existing checkpoints).
std::string fnv1a64_hex(const std::string& bytes, std::uint64_t offset_basis);

// The file's whole content; throws Error when it cannot be read.
std::string read_file_bytes(const std::string& path);

struct FileProvenance {
  std::string path_given;       // as written in the config or on the command line
  std::string path_absolute;    // absolute, lexically normalised
  std::string content_fnv1a64;  // fnv1a64_hex of the file's bytes
};

// Reads the file once for its hash. Throws Error when it cannot be read.
FileProvenance file_provenance(const std::string& path_given, const std::string& resolved_path);

// {"path_given", "path_absolute", "content_fnv1a64"}.
nlohmann::json to_json(const FileProvenance& p);

}  // namespace drft
