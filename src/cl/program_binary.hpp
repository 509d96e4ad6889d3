// Program binaries and the record kept beside each one (FILE.mrtmeta): the
// source hash, build options and the platform, device and driver it was
// built for. A binary is only worth loading when all of them match what the
// library would build now; the record is how that is checked before the
// driver is handed bytes it may crash on. Shared by mrt-clc, the context spec
// (a path to a binary) and the program cache.
#pragma once

#include <CL/cl.h>

#include <cstdint>
#include <string>
#include <vector>

#include "cl/cl_handles.hpp"

namespace mrt::cl {

// What a binary is specific to, as the driver names it.
struct DeviceIdentity {
  std::string platform, device, driver;
};
DeviceIdentity identity_of(cl_device_id device);

struct BinaryRecord {
  std::uint64_t source_hash = 0;  // kernels::kSourceHash of the library that built it
  std::uint64_t binary_hash = 0;  // FNV-1a 64 of the binary file's bytes
  DeviceIdentity identity;
  std::string options;  // clBuildProgram options it was built with
};

// FNV-1a 64, the hash scripts/embed_kernels.py gives the source.
std::uint64_t fnv1a64(const void *data, std::size_t n,
                      std::uint64_t h = 0xcbf29ce484222325ull);

// FILE -> FILE.mrtmeta
std::string record_path(const std::string &binary_path);

std::string format_record(const BinaryRecord &r);
// Throws ClError(CL_INVALID_BINARY) naming `where` on any malformed line.
BinaryRecord parse_record(const std::string &text, const std::string &where);

// Whole file; false when it cannot be read.
bool read_file(const std::string &path, std::vector<unsigned char> &out);
// Writes into a temporary name in the same folder and renames it over
// `path`, so that readers never see a half-written file. Throws
// std::runtime_error with the reason.
void write_file_atomically(const std::string &path, const void *data, std::size_t n);

// The binary of a program built for exactly one device.
std::vector<unsigned char> program_binary(cl_program program);

// Writes `binary` to path and its record beside it (binary first: a record
// whose binary hash does not match the file marks a torn pair).
void save_binary(const std::string &path, const std::vector<unsigned char> &binary,
                 const BinaryRecord &record);

// Why `record` does not fit (empty when it fits): source hash, device and
// driver must equal the running library's and the device's; `binary_hash`
// is the hash of the bytes actually read.
std::string record_mismatch(const BinaryRecord &record, const DeviceIdentity &device,
                            std::uint64_t binary_hash);

// clCreateProgramWithBinary + clBuildProgram with the record's options.
// Throws ClError(CL_INVALID_BINARY) when the driver rejects the bytes.
Program program_from_binary(cl_context ctx, cl_device_id device,
                            const std::vector<unsigned char> &binary, const std::string &options,
                            const std::string &what);

}  // namespace mrt::cl
