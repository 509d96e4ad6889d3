// On-disk cache of programs built from source: a source build costs seconds
// on some drivers (PoCL: LLVM over the whole program), a load from a binary
// a fraction of that. Entries are keyed by device, driver, source hash and
// build options, stored as binary + record (cl/program_binary.hpp) and
// checked like any binary on load, so a stale or torn entry is rebuilt, not
// trusted.
//
// Where: $MRT_PROGRAM_CACHE if set ("off" disables the cache), else
// $XDG_CACHE_HOME/mrt, else ~/.cache/mrt.
#pragma once

#include <CL/cl.h>

#include <string>

#include "cl/cl_handles.hpp"
#include "cl/program_binary.hpp"

namespace mrt::cl {

class ProgramCache {
 public:
  // The cache the environment asks for (disabled when no folder is known).
  static ProgramCache from_environment();

  bool enabled() const { return !dir_.empty(); }
  const std::string &dir() const { return dir_; }
  // The entry's binary file for this device and options.
  std::string entry_path(const DeviceIdentity &id, const std::string &options) const;

  // The cached program, built; an empty Program on a miss or on an entry
  // that does not fit or that the driver rejects.
  Program load(cl_context ctx, cl_device_id device, const DeviceIdentity &id,
               const std::string &options) const;
  // Stores a freshly built program. Best effort: a read-only or full disk
  // must not fail context creation, so failures are swallowed.
  void store(cl_program program, const DeviceIdentity &id, const std::string &options) const;

 private:
  std::string dir_;
};

}  // namespace mrt::cl
