// Atomic output: write to a temporary name in the same directory, then rename.
// A crash or an exception never leaves a half-written result under the final name.
#pragma once

#include <fstream>
#include <string>

namespace drft {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws Error when the temp file cannot be created
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless commit() succeeded

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flush, close and rename over the final path. Throws Error on any I/O failure.
  void commit();

 private:
  std::string path_;
  std::string temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Convenience: write a whole string atomically.
void write_file_atomic(const std::string& path, const std::string& content);

// Create a directory (and parents); throws Error when it cannot.
void ensure_directory(const std::string& dir);

}  // namespace drft
