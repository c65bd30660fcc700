// This process's memory as the kernel counts it, for the per-object log of report and batch.
#pragma once

namespace dk {

/// Resident memory now (VmRSS) and at its peak (VmHWM), in MiB, from /proc/self/status;
/// both 0 where that file does not exist.
struct ProcessMemory {
  double resident_mib = 0;  ///< VmRSS
  double peak_mib = 0;      ///< VmHWM
};

/// Reads /proc/self/status. Never throws.
ProcessMemory processMemory();

}  // namespace dk
