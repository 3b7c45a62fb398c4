# The board top, memory map and interconnect (filled by the memory-path and board issues).
