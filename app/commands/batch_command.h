// `dkgrasp batch MANIFEST -o DIR [--jobs N] [--shard i/N]`: a report over a manifest that
// skips objects already complete (resumable after a crash or a kill) and can be split into
// shards run anywhere (Slurm job arrays, Kubernetes indexed Jobs, GNU parallel; docs/scale.md).
#pragma once

#include <string>
#include <utility>

#include "app/commands/command_line.h"

namespace dk {

/// The file names of a shard's pages: index.html and report.md for the whole manifest,
/// index-shard-I-of-N.html and report-shard-I-of-N.md for shard I of N > 1 (so that shards
/// sharing one DIR do not overwrite each other's pages).
std::pair<std::string, std::string> shardPageNames(int index, int count);

/// Registers `batch`.
void addBatchCommand(CommandLine& cli);

}  // namespace dk
