# a tiny hand-written map: 12 x 8 cells at 0.1 m (grid_tiny.pgm, P2, maxval 15)
image: grid_tiny.pgm
resolution: 0.1
origin: [0.0, 0.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary   # the default
