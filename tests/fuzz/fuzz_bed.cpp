// libFuzzer target: bytes -> a file -> load_bed (native bed format) and import_bed (LAMMPS
// dump, LAMMPS data, table, auto-detect). Only ConfigError (naming the file) may escape.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "drft/common/error.hpp"
#include "drft/dem/bed_io.hpp"

namespace {

const std::string& scratch_path() {
  static const std::string p = "/tmp/drft-fuzz-bed-" + std::to_string(::getpid()) + ".bed";
  return p;
}

template <class F>
void expect_config_error_only(F&& f) {
  try {
    f();
  } catch (const drft::ConfigError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = scratch_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return 0;
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  using namespace drft::dem;
  expect_config_error_only([&] { (void)load_bed(path); });
  for (ImportFormat fmt : {ImportFormat::Auto, ImportFormat::LammpsDump, ImportFormat::LammpsData, ImportFormat::Table}) {
    ImportOptions o;
    o.format = fmt;
    expect_config_error_only([&] { (void)import_bed(path, o); });
  }
  return 0;
}
