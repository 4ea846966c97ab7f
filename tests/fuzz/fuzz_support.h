#pragma once
// Shared by the fuzz targets: the bytes of one input as a file (the readers take paths), and the
// libFuzzer entry point's signature.
//
// Each target checks one reader's contract: any input either loads or throws the error type the
// reader documents. Anything else (a crash, a sanitizer report, another exception type escaping,
// a broken round trip) is a finding. Inputs are bounded where a target says so, to keep each
// execution fast; the bounds are the fuzzer's, not the reader's.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace furrow::fuzz {

// Writes the input to <tmp>/furrow_fuzz_<pid><extension> (one file per process, rewritten by
// every execution) and returns its path.
inline std::filesystem::path inputAsFile(const uint8_t* data, size_t size, const std::string& extension) {
  static const std::filesystem::path folder = [] {
    const char* shm = "/dev/shm";  // tmpfs when present: no disk traffic per execution
    return std::filesystem::is_directory(shm) ? std::filesystem::path(shm) : std::filesystem::temp_directory_path();
  }();
  const std::filesystem::path path = folder / ("furrow_fuzz_" + std::to_string(static_cast<long long>(::getpid())) + extension);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

// A broken promise of the code under test (not an input error): report and crash so the fuzzer
// saves the input.
[[noreturn]] inline void contractViolated(const std::string& what) {
  std::fprintf(stderr, "fuzz: contract violated: %s\n", what.c_str());
  std::abort();
}

}  // namespace furrow::fuzz
