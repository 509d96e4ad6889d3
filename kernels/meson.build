# The kernel sources, concatenated in this order into one program and
# embedded in the library at build time (prelude first: macros and defaults).
kernel_files = files('prelude.cl', 'segment.cl', 'sobel.cl', 'csw.cl', 'cht.cl', 'compact.cl')
# The streaming (FPGA) form; empty unless built with INTELFPGA_CL or
# MRT_STREAM_EMULATE. stream_channels.cl holds the only aoc-only syntax.
kernel_files += files('stream_channels.cl', 'stream_pipeline.cl')
