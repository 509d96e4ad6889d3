#include "cl/program_binary.hpp"
#include "cl/build_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "cl/device_select.hpp"
#include "cl/kernel_sources.hpp"

namespace mrt::cl {

namespace {

// First line of every record: a format change bumps the number, so an old
// library refuses a new record instead of misreading it.
const char kMagic[] = "mrt-program-binary 1";

std::string hex64(std::uint64_t v) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
  return buf;
}

}  // namespace

DeviceIdentity identity_of(cl_device_id device) {
  cl_platform_id platform = nullptr;
  clGetDeviceInfo(device, CL_DEVICE_PLATFORM, sizeof(platform), &platform, nullptr);
  return {platform_info_string(platform, CL_PLATFORM_NAME), device_info_string(device, CL_DEVICE_NAME),
          device_info_string(device, CL_DRIVER_VERSION)};
}

std::uint64_t fnv1a64(const void *data, std::size_t n, std::uint64_t h) {
  const auto *p = static_cast<const unsigned char *>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ull;
  }
  return h;
}

std::string record_path(const std::string &binary_path) { return binary_path + ".mrtmeta"; }

std::string format_record(const BinaryRecord &r) {
  std::ostringstream o;
  o << kMagic << "\n"
    << "source_hash " << hex64(r.source_hash) << "\n"
    << "binary_hash " << hex64(r.binary_hash) << "\n"
    << "platform " << r.identity.platform << "\n"
    << "device " << r.identity.device << "\n"
    << "driver " << r.identity.driver << "\n"
    << "options " << r.options << "\n";
  return o.str();
}

BinaryRecord parse_record(const std::string &text, const std::string &where) {
  auto bad = [&](const std::string &why) {
    return ClError(CL_INVALID_BINARY, "program binary record '" + where + "': " + why);
  };
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kMagic)
    throw bad("first line is not '" + std::string(kMagic) + "' (not written by mrt-clc?)");
  BinaryRecord r;
  unsigned seen = 0;
  auto hash = [&](const std::string &v, const char *key) {
    char *end = nullptr;
    errno = 0;
    unsigned long long x = std::strtoull(v.c_str(), &end, 16);
    if (v.size() != 18 || v.compare(0, 2, "0x") != 0 || errno || *end) throw bad(std::string("bad ") + key);
    return static_cast<std::uint64_t>(x);
  };
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    const std::string key = line.substr(0, sp), value = sp == std::string::npos ? "" : line.substr(sp + 1);
    if (key == "source_hash") r.source_hash = hash(value, "source_hash"), seen |= 1;
    else if (key == "binary_hash") r.binary_hash = hash(value, "binary_hash"), seen |= 2;
    else if (key == "platform") r.identity.platform = value, seen |= 4;
    else if (key == "device") r.identity.device = value, seen |= 8;
    else if (key == "driver") r.identity.driver = value, seen |= 16;
    else if (key == "options") r.options = value, seen |= 32;
    else throw bad("unknown key '" + key + "'");
  }
  if (seen != 63) throw bad("incomplete (needs source_hash, binary_hash, platform, device, driver, options)");
  return r;
}

bool read_file(const std::string &path, std::vector<unsigned char> &out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return !f.bad();
}

void write_file_atomically(const std::string &path, const void *data, std::size_t n) {
  std::string tmp = path + ".tmp." + std::to_string(::getpid()) + "XXXXXX";
  int fd = ::mkstemp(tmp.data());
  if (fd < 0) throw std::runtime_error("cannot create '" + tmp + "': " + std::strerror(errno));
  // mkstemp makes the file owner-only; binaries and cache entries are
  // ordinary files that others on the machine may load.
  ::fchmod(fd, 0644);
  const auto *p = static_cast<const char *>(data);
  std::size_t left = n;
  while (left) {
    ssize_t w = ::write(fd, p, left);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      ::unlink(tmp.c_str());
      throw std::runtime_error("cannot write '" + tmp + "': " + why);
    }
    p += w;
    left -= size_t(w);
  }
  // fsync before rename: otherwise a crash can leave the new name pointing
  // at an empty file on some file systems.
  if (::fsync(fd) != 0 || ::close(fd) != 0 || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + why);
  }
}

std::vector<unsigned char> program_binary(cl_program program) {
  cl_uint devices = 0;
  cl_check(clGetProgramInfo(program, CL_PROGRAM_NUM_DEVICES, sizeof(devices), &devices, nullptr),
           "clGetProgramInfo(CL_PROGRAM_NUM_DEVICES)");
  if (devices != 1) throw ClError(CL_INVALID_PROGRAM, "program_binary: program is not for exactly one device");
  size_t size = 0;
  cl_check(clGetProgramInfo(program, CL_PROGRAM_BINARY_SIZES, sizeof(size), &size, nullptr),
           "clGetProgramInfo(CL_PROGRAM_BINARY_SIZES)");
  if (size == 0) throw ClError(CL_INVALID_PROGRAM, "the driver gives no binary for this program");
  std::vector<unsigned char> bin(size);
  unsigned char *ptr = bin.data();
  cl_check(clGetProgramInfo(program, CL_PROGRAM_BINARIES, sizeof(ptr), &ptr, nullptr),
           "clGetProgramInfo(CL_PROGRAM_BINARIES)");
  return bin;
}

void save_binary(const std::string &path, const std::vector<unsigned char> &binary, const BinaryRecord &record) {
  write_file_atomically(path, binary.data(), binary.size());
  const std::string text = format_record(record);
  write_file_atomically(record_path(path), text.data(), text.size());
}

std::string record_mismatch(const BinaryRecord &r, const DeviceIdentity &d, std::uint64_t binary_hash) {
  if (r.binary_hash != binary_hash)
    return "the binary's bytes do not match its record (hash " + hex64(binary_hash) + ", record says " +
           hex64(r.binary_hash) + "): it was changed or replaced after it was written";
  if (r.source_hash != kernels::kSourceHash)
    return "it was built from other kernel sources (source hash " + hex64(r.source_hash) +
           ", this library has " + hex64(kernels::kSourceHash) + "): rebuild it with this mrt's mrt-clc";
  if (r.identity.platform != d.platform || r.identity.device != d.device)
    return "it was built for '" + r.identity.platform + " / " + r.identity.device + "', not for '" + d.platform +
           " / " + d.device + "'";
  if (r.identity.driver != d.driver)
    return "it was built with driver '" + r.identity.driver + "', the device has '" + d.driver + "'";
  return "";
}

Program program_from_binary(cl_context ctx, cl_device_id device, const std::vector<unsigned char> &binary,
                            const std::string &options, const std::string &what) {
  const unsigned char *data = binary.data();
  size_t len = binary.size();
  cl_int status = CL_SUCCESS, err = CL_SUCCESS;
  Program p(clCreateProgramWithBinary(ctx, 1, &device, &len, &data, &status, &err));
  if (err == CL_SUCCESS) err = status;
  if (err != CL_SUCCESS) throw ClError(CL_INVALID_BINARY, "the driver rejected " + what + " (" + cl_error_name(err) + ")");
  err = clBuildProgram(p.get(), 1, &device, options.c_str(), nullptr, nullptr);
  if (err != CL_SUCCESS)
    throw ClError(CL_INVALID_BINARY, "building " + what + " failed:\n" + build_log(p.get(), device));
  return p;
}

}  // namespace mrt::cl
