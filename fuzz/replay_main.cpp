// Runs the fuzz target on files, without libFuzzer: the normal build (gcc) compiles the
// target with this driver, so a change that breaks the target fails the build, and ctest
// replays the seeds and the bad-input corpus through its invariants (also under ASan, in
// scripts/sanitize.sh). Usage: load_analyze_replay [--mesh] FILE...
// A FILE is a fuzzer input (its first byte picks the extension, as the fuzzer's artifacts
// are); with --mesh each FILE is a mesh file, given the first byte its extension stands for,
// as scripts/fuzz.sh does with its seeds. A broken invariant aborts, as under the fuzzer.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

// The byte scripts/fuzz.sh puts before a seed of this extension (kExtensions in the target).
std::uint8_t selectorFor(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".obj") return 0;
  if (ext == ".stl") return 1;
  if (ext == ".off") return 2;
  if (ext == ".ply") return 3;
  return 4;
}

}  // namespace

int main(int argc, char** argv) {
  bool mesh = false;
  int replayed = 0;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--mesh") == 0) {
      mesh = true;
      continue;
    }
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "load_analyze_replay: %s: cannot read\n", argv[i]);
      return 2;
    }
    std::vector<std::uint8_t> bytes;
    if (mesh) bytes.push_back(selectorFor(argv[i]));
    bytes.insert(bytes.end(), std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    ++replayed;
  }
  std::printf("load_analyze_replay: %d inputs, every invariant held\n", replayed);
  return 0;
}
