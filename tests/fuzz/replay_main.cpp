// Replays files through a fuzz target without libFuzzer (GCC builds, the normal test suite):
// every argument is a file or a folder of files, each passed once to LLVMFuzzerTestOneInput.
#include "fuzz_support.h"

#include <algorithm>
#include <iterator>
#include <vector>

namespace {

int replayFile(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (!in.eof() && in.fail()) {
    std::fprintf(stderr, "replay: cannot read %s\n", file.c_str());
    return 1;
  }
  std::printf("replay: %s (%zu bytes)\n", file.c_str(), bytes.size());
  std::fflush(stdout);
  LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  int failures = 0, files = 0;
  for (int i = 1; i < argc; ++i) {
    std::vector<std::filesystem::path> inputs;
    if (std::filesystem::is_directory(argv[i])) {
      for (const auto& entry : std::filesystem::directory_iterator(argv[i])) {
        if (entry.is_regular_file()) inputs.push_back(entry.path());
      }
      std::sort(inputs.begin(), inputs.end());  // a fixed order: reproducible runs
    } else {
      inputs.emplace_back(argv[i]);
    }
    for (const auto& file : inputs) failures += replayFile(file), ++files;
  }
  if (files == 0) {
    std::fprintf(stderr, "replay: no input files given\n");
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
