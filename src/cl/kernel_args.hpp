// The parameters of every kernel of kernels/*.cl, by name: one enumeration
// per kernel, its enumerators the kernel's parameters in the kernel's order,
// spelled as the kernel spells them. Host code and tests bind each argument
// by what it is (cl::TypedKernel, cl/typed_kernel.hpp), so that a reordered
// or inserted kernel parameter cannot silently take another one's value.
//
// Each enum mirrors its kernel's signature by hand. The kernels suite
// (tests/kernels/test_kernel_args.cpp) builds every form of the program with
// -cl-kernel-arg-info and holds each enum's names and count to the kernel's
// own (clGetKernelArgInfo(CL_KERNEL_ARG_NAME)): a signature changed in
// kernels/ and not here fails it, naming the kernel and the argument.
#pragma once

#include <CL/cl.h>

#include <string_view>

namespace mrt::cl {

// What an argument enum knows of its kernel: the kernel's name and its
// parameters' names, as MRT_KERNEL_ARGS writes them. Only the enums below
// have one, so nothing else can be taken for a kernel's arguments.
template <typename Arg>
struct KernelArgs;

namespace detail {

// The i-th name of "a, b, c" (the preprocessor's spelling of a macro's
// argument list), without the spaces around it; empty past the last one.
constexpr std::string_view nth_name(std::string_view list, cl_uint i) {
  for (; i > 0; --i) {
    const size_t comma = list.find(',');
    if (comma == std::string_view::npos) return {};
    list.remove_prefix(comma + 1);
  }
  list = list.substr(0, list.find(','));
  while (!list.empty() && list.front() == ' ') list.remove_prefix(1);
  while (!list.empty() && list.back() == ' ') list.remove_suffix(1);
  return list;
}

constexpr cl_uint name_count(std::string_view list) {
  cl_uint n = list.empty() ? 0 : 1;
  for (char c : list) n += c == ',';
  return n;
}

static_assert(nth_name("a, bc,d", 1) == "bc" && nth_name("a, bc,d", 2) == "d" && nth_name("a", 1).empty() &&
              name_count("a, bc,d") == 3);

}  // namespace detail

// One list of names makes both the enum and its names, so that they cannot
// drift apart: the enumerators count 0, 1, 2 ... as the kernel's arguments do.
#define MRT_KERNEL_ARGS(Enum, kernel_name, ...)                          \
  enum class Enum : cl_uint { __VA_ARGS__ };                             \
  template <>                                                            \
  struct KernelArgs<Enum> {                                              \
    static constexpr const char *kernel = kernel_name;                   \
    static constexpr const char *enum_name = #Enum;                      \
    static constexpr std::string_view names = #__VA_ARGS__;              \
    static constexpr cl_uint count = detail::name_count(names);          \
  }

// The NDRange form.

// kernels/segment.cl
MRT_KERNEL_ARGS(SegmentColorsArg, "segment_colors",
                mosaic, stride, width, height, bayer, step, out_width, out_height, range0_lo, range0_hi,
                range1_lo, range1_hi, num_colors, wb_gains, wb_cols, wb_rows, wb_region_width,
                wb_region_height, mask, flags);
// The plain demosaic, which only the kernel tests launch.
MRT_KERNEL_ARGS(DebayerRgbArg, "debayer_rgb",
                mosaic, stride, width, height, bayer, rgb);
// kernels/sobel.cl
MRT_KERNEL_ARGS(SobelEdgesArg, "sobel_edges",
                mask, width, height, threshold, exact, edges, mask_flags, edge_flags);
// kernels/csw.cl
MRT_KERNEL_ARGS(CswVotesArg, "csw_votes",
                edges, width, height, offsets, n_points, num_colors, scores, edge_flags, score_flags, reach,
                threshold, capacity, counter, list);
// kernels/cht.cl
MRT_KERNEL_ARGS(ChtVotesArg, "cht_votes",
                edges, width, height, offsets, n_points, max_offset, num_colors, scores);
// kernels/compact.cl
MRT_KERNEL_ARGS(CompactCandidatesArg, "compact_candidates",
                scores, width, height, num_colors, threshold, capacity, counter, list);

// The streaming form, emulated over buffers (-DMRT_STREAM_EMULATE=1,
// kernels/stream_pipeline.cl): every stage is a kernel the host launches.
MRT_KERNEL_ARGS(StreamReadEmulatedArg, "stream_read",
                mosaic, height, out);
MRT_KERNEL_ARGS(StreamSegmentArg, "stream_segment",
                band, height, bayer, r0lo, r0hi, r1lo, r1hi, num_colors, in, out);
MRT_KERNEL_ARGS(StreamSobelArg, "stream_sobel",
                band, height, threshold, exact, in, out);
MRT_KERNEL_ARGS(StreamCswArg, "stream_csw",
                band, height, in, out);
MRT_KERNEL_ARGS(StreamWriteEmulatedArg, "stream_write",
                height, num_colors, threshold, capacity, in, counter, list);

// The streaming form with channels (aoc, INTELFPGA_CL): the host launches
// only the two ends, and stream_read sends the frame's parameters down the
// channels; stream_segment, stream_sobel and stream_csw run free (autorun)
// and take no arguments.
MRT_KERNEL_ARGS(StreamReadChannelsArg, "stream_read",
                mosaic, height, bayer, r0lo, r0hi, r1lo, r1hi, num_colors, sobel_threshold, sobel_exact);
MRT_KERNEL_ARGS(StreamWriteChannelsArg, "stream_write",
                height, num_colors, threshold, capacity, counter, list);

#undef MRT_KERNEL_ARGS

// "mosaic" for SegmentColorsArg::mosaic: the kernel's own name of arg.
template <typename Arg>
constexpr std::string_view arg_name(Arg arg) {
  return detail::nth_name(KernelArgs<Arg>::names, cl_uint(arg));
}

// How many arguments Arg's kernel takes.
template <typename Arg>
constexpr cl_uint arg_count() {
  return KernelArgs<Arg>::count;
}

}  // namespace mrt::cl
