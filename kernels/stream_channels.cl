// ===== AOC-ONLY SYNTAX: cl_intel_channels. ==================================
// The one place of the kernels that only Intel's aoc compiles: the channels
// that join the streaming kernels of stream_pipeline.cl on the FPGA, and the
// macros through which every stage reads and writes them. clang and
// PoCL do not know the `channel` type, so this file is empty unless aoc
// builds the FPGA form (INTELFPGA_CL, the macro aoc defines), and
// scripts/check-kernels.sh leaves it out of the offline parse. The emulated
// form (MRT_STREAM_EMULATE, for PoCL) defines the same macros over plain
// buffers in stream_pipeline.cl.
#if defined(INTELFPGA_CL) && !defined(MRT_STREAM_EMULATE)
#pragma OPENCL EXTENSION cl_intel_channels : enable

// Depths cover the skew between two stages' start-up (a stage emits its
// first value a line or more after it read its first), so that a stage is
// never stalled by the one after it while that one fills its line buffer.
channel uchar mrt_ch_mosaic[MRT_STREAM_BANDS] __attribute__((depth(64)));
channel uchar mrt_ch_mask[MRT_STREAM_BANDS] __attribute__((depth(64)));
channel uchar mrt_ch_edges[MRT_STREAM_BANDS] __attribute__((depth(64)));
channel uchar2 mrt_ch_scores[MRT_STREAM_BANDS] __attribute__((depth(64)));
// Per-frame parameters, sent ahead of each frame's pixels (the autorun
// stages in between have no kernel arguments).
channel uint mrt_ch_seg_params[MRT_STREAM_BANDS] __attribute__((depth(8)));
channel uint mrt_ch_sobel_params[MRT_STREAM_BANDS] __attribute__((depth(8)));
channel uint mrt_ch_csw_params[MRT_STREAM_BANDS] __attribute__((depth(8)));

// A stream argument is a placeholder on the FPGA: the data flows through
// the channel, the index and buffer are there for the emulated form.
#define MRT_STREAM(type) int
#define MRT_PUT(chan, band, buf, index, value) write_channel_intel(chan[band], (value))
#define MRT_GET(chan, band, buf, index) read_channel_intel(chan[band])
#define MRT_GET_NB(chan, band, buf, index, ok) read_channel_nb_intel(chan[band], &(ok))
#endif
// ===== END OF AOC-ONLY SYNTAX ===============================================
