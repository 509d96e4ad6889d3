# The kernel sources, concatenated in this order into one program and
# embedded in the library at build time (prelude first: macros and defaults).
kernel_files = files('prelude.cl', 'segment.cl', 'sobel.cl', 'csw.cl', 'cht.cl', 'compact.cl')
