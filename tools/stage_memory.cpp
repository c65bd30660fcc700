// Peak resident memory of each stage of `dkgrasp analyze` (docs/robustness.md): the pipeline of
// app/pipeline/analysis.cpp, with the kernel's high-water mark (VmHWM) reset after each stage
// by writing 5 to /proc/self/clear_refs, so each line is that stage's own peak.
// Build: cmake --build build --target stage_memory. Usage: build/tools/stage_memory MESH [LEVEL]
#include <fstream>
#include <iostream>
#include <string>

#include "app/pipeline/analysis.h"

namespace {

long statusMegabytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key, 0) == 0) return std::stol(line.substr(key.size())) / 1024;
  }
  return -1;
}

// Prints the peak since the last reset and what is resident now, then resets the peak.
void stageDone(const std::string& stage) {
  std::cout << stage << ": peak " << statusMegabytes("VmHWM:") << " MB, resident after "
            << statusMegabytes("VmRSS:") << " MB\n";
  std::ofstream("/proc/self/clear_refs") << "5";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: stage_memory MESH [LEVEL]\n";
    return 2;
  }
  stageDone("start");
  dk::AnalysisOptions options;
  options.mesh_path = argv[1];
  if (argc > 2) options.model.level = std::stoi(argv[2]);
  const dk::Analysis analysis = dk::analyze(options, stageDone);
  std::cout << analysis.grasps.search.top.size() << " grasps\n";
  return 0;
}
