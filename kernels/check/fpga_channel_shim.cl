// Check-only stand-ins for kernels/stream_channels.cl (aoc-only syntax), so
// that compilers other than aoc can take the FPGA form of
// kernels/stream_pipeline.cl (-DINTELFPGA_CL), included after the prelude:
// scripts/check-kernels.sh parses it with clang, and the kernels suite
// (tests/kernels/test_kernel_args.cpp) builds it on PoCL to read its kernels'
// parameter names. Never part of a program the tracker runs.
#define MRT_STREAM(type) int
uint mrt_check_read_channel(int band) { return (uint)band; }
#define MRT_PUT(chan, band, buf, index, value) ((void)(band), (void)(value))
#define MRT_GET(chan, band, buf, index) ((uchar)mrt_check_read_channel(band))
#define MRT_GET_NB(chan, band, buf, index, ok) ((ok) = true, (uchar)mrt_check_read_channel(band))
// aoc's compute unit id of a num_compute_units kernel.
int get_compute_id(uint dimension) {
  (void)dimension;
  return 0;
}
