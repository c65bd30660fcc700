// The list of meshes a batch runs on, and the share of it one shard takes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace dk {

/// Reads a manifest: a text file with one mesh path a line (relative paths are relative to
/// the manifest's folder; blank lines and lines starting with '#' are skipped; surrounding
/// spaces and a CR are trimmed), or a folder, whose mesh files (by extension, see
/// isMeshFileName) are taken in byte order of their names, not recursively. Returns the paths
/// as they are to be opened. Throws InputError naming the manifest when it cannot be read or
/// lists no mesh.
std::vector<std::string> readManifest(const std::filesystem::path& manifest);

/// Whether `name` ends in an extension dkgrasp reads (obj, stl, ply, off, gltf, glb, 3ds, dae,
/// fbx; any case).
bool isMeshFileName(const std::string& name);

/// `--shard i/N`: this run takes the manifest's entries at positions p with p mod N = i.
struct Shard {
  int index = 0;  ///< i, 0-based (Kubernetes' JOB_COMPLETION_INDEX, Slurm's --array=0-...)
  int count = 1;  ///< N >= 1
};

/// Parses "i/N" with 0 <= i < N. Throws OptionError (field "batch.shard") otherwise.
Shard parseShard(const std::string& text);

/// The positions (0-based, ascending) of the entries among `total` that `shard` takes.
std::vector<size_t> shardPositions(size_t total, const Shard& shard);

}  // namespace dk
