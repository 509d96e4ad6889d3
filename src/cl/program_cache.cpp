#include "cl/program_cache.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cl/kernel_sources.hpp"

namespace mrt::cl {

namespace {

// mkdir -p; false when some level cannot be made.
bool make_dirs(const std::string &dir) {
  for (size_t at = 1; at <= dir.size(); ++at) {
    if (at < dir.size() && dir[at] != '/') continue;
    const std::string part = dir.substr(0, at);
    if (::mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
  }
  struct stat st {};
  return ::stat(dir.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace

ProgramCache ProgramCache::from_environment() {
  ProgramCache c;
  const char *env = std::getenv("MRT_PROGRAM_CACHE");
  if (env && *env) {
    if (std::string(env) != "off") c.dir_ = env;
  } else if (const char *xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) {
    c.dir_ = std::string(xdg) + "/mrt";
  } else if (const char *home = std::getenv("HOME"); home && *home) {
    c.dir_ = std::string(home) + "/.cache/mrt";
  }
  return c;
}

std::string ProgramCache::entry_path(const DeviceIdentity &id, const std::string &options) const {
  // Every field ends in a NUL, so no two different keys hash the same text.
  std::string key = id.platform + '\0' + id.device + '\0' + id.driver + '\0' + options + '\0';
  std::uint64_t h = fnv1a64(key.data(), key.size());
  h = fnv1a64(&kernels::kSourceHash, sizeof kernels::kSourceHash, h);
  char name[40];
  std::snprintf(name, sizeof name, "/%016llx.clbin", static_cast<unsigned long long>(h));
  return dir_ + name;
}

Program ProgramCache::load(cl_context ctx, cl_device_id device, const DeviceIdentity &id,
                           const std::string &options) const {
  if (!enabled()) return Program();
  const std::string path = entry_path(id, options);
  std::vector<unsigned char> bin, meta;
  if (!read_file(path, bin) || !read_file(record_path(path), meta) || bin.empty()) return Program();
  try {
    const BinaryRecord r = parse_record(std::string(meta.begin(), meta.end()), record_path(path));
    if (r.options != options || !record_mismatch(r, id, fnv1a64(bin.data(), bin.size())).empty())
      return Program();
    return program_from_binary(ctx, device, bin, options, "cached program '" + path + "'");
  } catch (const ClError &) {
    // A damaged or foreign entry costs one source build, which then
    // overwrites it.
    return Program();
  }
}

void ProgramCache::store(cl_program program, const DeviceIdentity &id, const std::string &options) const {
  if (!enabled()) return;
  try {
    if (!make_dirs(dir_)) return;
    std::vector<unsigned char> bin = program_binary(program);
    BinaryRecord r;
    r.source_hash = kernels::kSourceHash;
    r.binary_hash = fnv1a64(bin.data(), bin.size());
    r.identity = id;
    r.options = options;
    save_binary(entry_path(id, options), bin, r);
  } catch (const std::exception &) {
    // Best effort (see the header): the program is built and usable.
  }
}

}  // namespace mrt::cl
